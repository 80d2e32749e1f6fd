// MIAC (thesis §3.4, §4.1.3): the identification laws (3.15)–(3.25) on a known linear plant, the
// control law (4.5), the options, the Γ tuning of Fig. 4-3, and the closed loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "aqua/body.hpp"
#include "aqua/closed_loop.hpp"
#include "aqua/controllers/miac.hpp"
#include "aqua/controllers/pid.hpp"
#include "aqua/vehicle_linearization.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"
#include "floquet/linearize.hpp"
#include "vehicle_maneuvers.hpp"

namespace {

using aqua::testing::surge_step;

using aqua::Matrix6;
using aqua::Vector6;

// P of (3.21), P A + Aᵀ P = −I, by the Kronecker form (independent of any library solver).
Matrix6 lyapunov_p(const Matrix6& A) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(36, 36);
  const Matrix6 I = Matrix6::Identity();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      Matrix6 block = A(j, i) * I;         // Aᵀ ⊗ I: vec(P A)
      if (i == j) block += A.transpose();  // I ⊗ Aᵀ: vec(Aᵀ P)
      K.block(6 * i, 6 * j, 6, 6) = block;
    }
  const Eigen::VectorXd p = K.fullPivLu().solve(-Eigen::VectorXd(I.reshaped()));
  return p.reshaped(6, 6);
}

// (3.20) with scalar Γ₁ = g1, Γ₂ = g2 (the law 3.25 makes it a Lyapunov function when Γ commutes
// with P; a scalar Γ always does).
double lyapunov_v(const aqua::MiacEstimate& e, const Vector6& x, const Matrix6& A, const Matrix6& B,
                  const Matrix6& P, double g1, double g2) {
  const Vector6 eps = x - e.x_hat;
  const Matrix6 At = e.A_hat - A, Bt = e.B_hat - B;
  return eps.dot(P * eps) + (At.transpose() * P * At).trace() / g1 +
         (Bt.transpose() * P * Bt).trace() / g2;
}

Matrix6 known_plant_A() {
  Matrix6 A;
  A << -1.0, 0.2, 0.0, 0.1, 0.0, 0.0,  //
      0.0, -1.5, 0.3, 0.0, 0.0, 0.1,   //
      0.1, 0.0, -2.0, 0.0, 0.2, 0.0,   //
      0.0, 0.0, 0.0, -3.0, 0.0, 0.4,   //
      0.0, 0.2, 0.0, 0.0, -2.5, 0.0,   //
      0.1, 0.0, 0.0, -0.3, 0.0, -1.2;
  return A;
}

Matrix6 known_plant_B() {
  Matrix6 B = Matrix6::Zero();
  B.diagonal() << 0.5, 0.8, 0.4, 2.0, 1.0, 1.5;
  B(0, 3) = 0.1;
  B(4, 2) = -0.2;
  return B;
}

// Persistent excitation: six sinusoids at distinct frequencies and a surge bias.
Vector6 excitation(double t) {
  Vector6 u;
  u << 1.0 + std::sin(0.9 * t), std::sin(1.3 * t), std::cos(1.7 * t), 0.5 * std::sin(2.3 * t),
      std::cos(2.9 * t), 0.7 * std::sin(3.7 * t);
  return u;
}

Vector6 rk4_linear(const Matrix6& A, const Matrix6& B, const Vector6& x, const Vector6& u,
                   double h) {
  auto f = [&](const Vector6& z) -> Vector6 { return A * z + B * u; };
  const Vector6 k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
  return x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(MiacEstimator, ConvergesToAKnownLinearPlantAndTheLyapunovFunctionNeverRises) {
  const Matrix6 A = known_plant_A(), B = known_plant_B(), P = lyapunov_p(A);
  ASSERT_LT((P * A + A.transpose() * P + Matrix6::Identity()).norm(), 1e-12);
  const double g1 = 10.0, g2 = 10.0;
  aqua::MiacEstimate e;
  e.A_hat = 0.5 * A;  // a wrong start
  e.B_hat = 1.5 * B;
  Vector6 x = Vector6::Zero();
  e.x_hat = x;
  const double dt = 0.02;  // the plant sees u held over dt, as the estimator assumes
  double v_previous = lyapunov_v(e, x, A, B, P, g1, g2), largest_rise = 0.0;
  const double v0 = v_previous;
  for (int k = 0; k < 100000; ++k) {  // 2000 s: the parallel model converges slowly
    const Vector6 u = excitation(k * dt);
    Vector6 x_next = x;
    for (int m = 0; m < 4; ++m)
      x_next = rk4_linear(A, B, x_next, u, dt / 4);
    aqua::advance_estimate(e, x, x_next, u, dt, Vector6::Constant(g1), Vector6::Constant(g2), 4);
    x = x_next;
    const double v = lyapunov_v(e, x, A, B, P, g1, g2);
    largest_rise = std::max(largest_rise, v - v_previous);
    v_previous = v;
  }
  const double a_error = (e.A_hat - A).norm() / A.norm(), b_error = (e.B_hat - B).norm() / B.norm();
  std::printf(
      "known plant, 2000 s: |A_hat - A|/|A| %.2e, |B_hat - B|/|B| %.2e, V %.3e -> %.3e, "
      "largest rise of V in a step %.2e\n",
      a_error, b_error, v0, v_previous, largest_rise);
  EXPECT_LT(a_error, 2e-3);
  EXPECT_LT(b_error, 2e-3);
  EXPECT_LT(v_previous, 1e-4 * v0);
  // V' = −εᵀε: rises are the linear interpolation of x between updates only.
  EXPECT_LT(largest_rise, 1e-7 * v0);
}

TEST(MiacEstimator, TakesMoreSubstepsWhenTheAdaptationIsFast) {
  aqua::MiacEstimate e;
  e.A_hat = -Matrix6::Identity();
  e.B_hat = Matrix6::Identity();
  const Vector6 v = Vector6::Constant(0.5), u = Vector6::Constant(1.0);
  aqua::MiacEstimate slow = e, fast = e;
  const int n_slow = aqua::advance_estimate(slow, v, v, u, 0.05, Vector6::Constant(1.0),
                                            Vector6::Constant(1.0), 2);
  const int n_fast = aqua::advance_estimate(fast, v, v, u, 0.05, Vector6::Constant(1e4),
                                            Vector6::Constant(1e4), 2);
  EXPECT_EQ(n_slow, 2);
  // h λ <= 1 with λ = 6 max|Â_ij| + sqrt(Γ ‖x̂‖² + Γ ‖u‖²) = 6 + sqrt(1e4 · (1.5 + 6)).
  EXPECT_EQ(n_fast, static_cast<int>(std::ceil(0.05 * (6.0 + std::sqrt(1e4 * 7.5)))));
  EXPECT_TRUE(fast.A_hat.allFinite());
}

// A 12-state model with a constant A (top-left `A_top`, the kinematic rows zero) and B = [M⁻¹; 0].
floquet::Model synthetic_model(const aqua::VehicleParameters& p, const Matrix6& A_top) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12), B = Eigen::MatrixXd::Zero(12, 6);
  A.topLeftCorner(6, 6) = A_top;
  A.block(6, 0, 6, 6) = Matrix6::Identity();
  B.topRows(6) = aqua::mass_matrix(p.body).inverse();
  floquet::Model m;
  m.period = 0.5;
  m.A = floquet::PeriodicMatrix::harmonic(0.5, A, {});
  m.B = floquet::PeriodicMatrix::harmonic(0.5, B, {});
  return m;
}

aqua::ControllerInput sample_input(double t) {
  aqua::ControllerInput in;
  in.t = t;
  in.eta << 1.0, -0.5, 0.2, 0.1, -0.05, 0.3;
  in.nu << 0.4, 0.02, -0.01, 0.03, 0.01, -0.02;
  in.reference.position << 1.2, -0.4, 0.1, 0.0, 0.0, 0.0;
  in.reference.velocity << 0.5, 0.0, 0.0, 0.0, 0.0, 0.0;
  return in;
}

// The PID part of (4.5) written out: K_d e_v + diag(J₁ᵀ, I) (K_p e_s + K_I ∫e_s).
Vector6 pid_by_hand(const aqua::PidGains& g, const aqua::ControllerInput& in,
                    const Vector6& integral) {
  const Vector6 e_s = aqua::position_error(in.reference.position, in.eta);
  const Vector6 e_v = in.reference.velocity - in.nu;
  const Matrix6 T = aqua::inertial_to_body(in.eta);
  return g.Kd.cwiseProduct(e_v) + T * (g.Kp.cwiseProduct(e_s) + g.KI.cwiseProduct(integral));
}

TEST(MiacController, ForceIsEquation45WithTheStabilizerFoldedIntoTheModel) {
  const aqua::VehicleParameters p;
  Matrix6 A_top = known_plant_A();
  aqua::MiacOptions o;
  o.yaw_stabilizer = -0.3;
  const aqua::MiacController miac(p, synthetic_model(p, A_top), o);
  const Matrix6 M = aqua::mass_matrix(p.body), B0 = M.inverse();
  // Â₀ = A + B K_s (4.2): only the yaw-rate column changes.
  Matrix6 expected_A0 = A_top;
  expected_A0.col(5) += B0.col(5) * o.yaw_stabilizer;
  EXPECT_LT((miac.initial_model().A_hat - expected_A0).norm(), 1e-14);
  EXPECT_LT((miac.initial_model().B_hat - B0).norm(), 1e-14);

  // First update: with Â = A + B K_s exactly, −B̂⁻¹Â v + K_s r = −M A v.
  aqua::ControllerInput in = sample_input(0.0);
  aqua::ControllerState s = miac.initial_state(in);
  const Vector6 f0 = miac.update(in, 0.0, s);
  const Vector6 expected0 = -M * A_top * in.nu + pid_by_hand(o.pid, in, Vector6::Zero());
  EXPECT_LT((f0 - expected0).norm(), 1e-12 * expected0.norm());

  // Second update: the estimate moved over dt with v interpolated and u = f0 − K_s r0 held; the
  // force is (4.5) on the moved estimate.
  const aqua::ControllerInput in0 = in;
  in = sample_input(0.05);
  in.nu << 0.43, 0.01, -0.02, 0.05, 0.0, 0.01;
  const Vector6 f1 = miac.update(in, 0.05, s);
  aqua::MiacEstimate e = miac.initial_model();
  e.x_hat = in0.nu;
  Vector6 u0 = f0;  // the command without the stabilizer, as the paddles realise it (2.26)
  u0[5] -= o.yaw_stabilizer * in0.nu[5];
  u0[5] += p.gait.k_yaw_from_Fy * u0[1];
  u0[1] = 0.0;
  aqua::advance_estimate(e, in0.nu, in.nu, u0, 0.05, o.gamma_A, o.gamma_B, o.substeps);
  const aqua::MiacEstimate held = miac.estimate(s);
  EXPECT_LT((held.A_hat - e.A_hat).norm(), 1e-14);
  EXPECT_LT((held.B_hat - e.B_hat).norm(), 1e-14);
  EXPECT_GT((held.A_hat - miac.initial_model().A_hat).norm(), 1e-8);  // it did adapt
  const Vector6 e_s0 = aqua::position_error(in0.reference.position, in0.eta);
  const Vector6 e_s1 = aqua::position_error(in.reference.position, in.eta);
  Vector6 expected1 =
      -e.B_hat.inverse() * e.A_hat * in.nu + pid_by_hand(o.pid, in, 0.5 * 0.05 * (e_s0 + e_s1));
  expected1[5] += o.yaw_stabilizer * in.nu[5];
  EXPECT_LT((f1 - expected1).norm(), 1e-10 * expected1.norm());

  const std::vector<double> d = miac.diagnostics(s);
  ASSERT_EQ(d.size(), miac.diagnostic_names().size());
  EXPECT_EQ(miac.diagnostic_names()[3], "A_hat_44");
  EXPECT_EQ(d[3], held.A_hat(3, 3));
  EXPECT_NEAR(d[6], (in.nu - held.x_hat).norm(), 1e-15);
}

TEST(MiacController, CancelledRowsKeepOnlyThoseRowsOfTheModelTerm) {
  const aqua::VehicleParameters p;
  const Matrix6 A_top = known_plant_A();
  aqua::MiacOptions o;
  o.cancelled_rows << 1, 0, 0, 0, 0, 0;  // surge only
  const aqua::MiacController miac(p, synthetic_model(p, A_top), o);
  aqua::ControllerInput in = sample_input(0.0);
  aqua::ControllerState s = miac.initial_state(in);
  const Vector6 f = miac.update(in, 0.0, s);
  const Matrix6 M = aqua::mass_matrix(p.body);
  Vector6 model = -M * A_top * in.nu;
  model.tail<5>().setZero();
  const Vector6 expected = model + pid_by_hand(o.pid, in, Vector6::Zero());
  EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm());
}

// The plant the linear model describes: v' = A (v − v₀) + B (f − f₀), its trim (v₀, f₀) a
// motion with a force (as the linearization's straight swim at 0.5 m/s is). The MIAC drives it
// with the cancelled loop (PID on e_v only: the position reference is the position itself).
struct TrimmedPlantRun {
  double first_force_error = 0.0;  // |f − (f₀ − B⁻¹A(v − v₀) + K_d e_v)| at the first update
  double max_epsilon = 0.0;  // largest ‖ε‖ = ‖v − v₀ − x̂‖ (or ‖v − x̂‖) over the updates
  double A_hat_drift = 0.0;      // ‖Â − A‖ at the end
  double final_deviation = 0.0;  // ‖v − v₀‖ at the end
};

TrimmedPlantRun run_on_trimmed_plant(const aqua::MiacOptions& o, const Vector6& v0,
                                     const Vector6& f0) {
  const aqua::VehicleParameters p;
  const Matrix6 A = known_plant_A(), M = aqua::mass_matrix(p.body), B = M.inverse();
  const aqua::MiacController miac(p, synthetic_model(p, A), o);
  aqua::ControllerInput in = sample_input(0.0);
  in.reference.position = in.eta;  // e_s = 0: only K_d e_v of the PID acts
  in.reference.velocity = v0;
  in.nu = v0 + (Vector6() << 0.1, -0.05, 0.02, 0.1, -0.1, 0.05).finished();
  aqua::ControllerState s = miac.initial_state(in);
  TrimmedPlantRun run;
  const double dt = 0.05;
  for (int k = 0; k <= 200; ++k) {
    in.t = k * dt;
    const Vector6 f = miac.update(in, k == 0 ? 0.0 : dt, s);
    if (k == 0)
      run.first_force_error =
          (f - (f0 - M * A * (in.nu - v0) + o.pid.Kd.cwiseProduct(v0 - in.nu))).norm();
    run.max_epsilon = std::max(run.max_epsilon, miac.diagnostics(s)[6]);
    for (int j = 0; j < 10; ++j)  // the plant over dt under the held force
      in.nu = v0 + rk4_linear(A, B, in.nu - v0, f - f0, dt / 10);
  }
  run.A_hat_drift = (miac.estimate(s).A_hat - A).norm();
  run.final_deviation = (in.nu - v0).norm();
  return run;
}

TEST(MiacController, AboutTheTrimTheParallelModelIsThePlantAndTheCancellationAddsTheTrimForce) {
  const Vector6 v0 = (Vector6() << 0.5, 0, 0, 0, 0, 0).finished();
  const Vector6 f0 = (Vector6() << 1.1, 0, 0, 0, 0, 0).finished();  // A v₀ + B f₀ ≠ 0
  aqua::MiacOptions o;
  o.lateral_force_to_yaw = false;  // the plant takes f as it is
  o.gamma_A = Vector6::Constant(5.0);
  o.gamma_B = Vector6::Constant(5.0);
  aqua::MiacOptions about_trim = o;
  about_trim.trim_velocity = v0;
  about_trim.trim_force = f0;

  const TrimmedPlantRun trim = run_on_trimmed_plant(about_trim, v0, f0);
  const TrimmedPlantRun absolute = run_on_trimmed_plant(o, v0, f0);
  std::printf(
      "about the trim: |eps| <= %.2e, |A_hat - A| %.2e; absolute (thesis) form: |eps| <= "
      "%.2e, |A_hat - A| %.2e\n",
      trim.max_epsilon, trim.A_hat_drift, absolute.max_epsilon, absolute.A_hat_drift);
  // (4.5) about the trim: f₀ − B̂⁻¹Â(v − v₀) + PID, with Â = A, B̂ = B at the first update.
  EXPECT_LT(trim.first_force_error, 1e-12);
  // The parallel model (3.15) in deviations is the plant: ε is only what the estimator's linear
  // interpolation of v between updates leaves (measured 1.2e-4), and Â hardly moves (2.6e-6).
  EXPECT_LT(trim.max_epsilon, 1e-3);
  EXPECT_LT(trim.A_hat_drift, 1e-5);
  // The absolute form sees the trim's A v₀ + B f₀ as a model error: ε grows 350 times larger
  // and Â leaves A (measured 4.2e-2 and 3.9e-2).
  EXPECT_GT(absolute.max_epsilon, 1e-2);
  EXPECT_GT(absolute.A_hat_drift, 1e-2);
  // About the trim the loop is M δv' = −K_d δv (the cancellation exact): it decays.
  EXPECT_LT(trim.final_deviation, 0.5 * Vector6(0.1, -0.05, 0.02, 0.1, -0.1, 0.05).norm());
}

std::string input_error(const std::function<void()>& make) {
  try {
    make();
  } catch (const floquet::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(MiacController, BadOptionsAndModelsThrowInputErrorNamingTheField) {
  const aqua::VehicleParameters p;
  const floquet::Model good = synthetic_model(p, known_plant_A());
  auto with = [&](auto change) {
    aqua::MiacOptions o;
    change(o);
    return input_error([&] { aqua::MiacController c(p, good, o); });
  };
  EXPECT_NE(with([](aqua::MiacOptions& o) { o.gamma_A[2] = -1.0; }).find("gamma_A[2]"),
            std::string::npos);
  EXPECT_NE(with([](aqua::MiacOptions& o) { o.gamma_B[5] = std::nan(""); }).find("gamma_B[5]"),
            std::string::npos);
  EXPECT_NE(with([](aqua::MiacOptions& o) { o.yaw_stabilizer = 0.5; }).find("yaw_stabilizer"),
            std::string::npos);
  EXPECT_NE(with([](aqua::MiacOptions& o) { o.substeps = 0; }).find("substeps"), std::string::npos);
  EXPECT_NE(with([](aqua::MiacOptions& o) { o.pid.Kd[1] = -2.0; }).find("pid.Kd[1]"),
            std::string::npos);
  // An unstable A' (3.21 has no P), a model of another mass, a model of the wrong shape.
  Matrix6 unstable = known_plant_A();
  unstable(5, 5) = 0.5;
  const aqua::MiacOptions o;
  EXPECT_NE(input_error([&] {
              aqua::MiacController c(p, synthetic_model(p, unstable), o);
            }).find("yaw_stabilizer"),
            std::string::npos);
  aqua::VehicleParameters heavier = p;
  heavier.body.mass *= 1.1;
  EXPECT_NE(input_error([&] { aqua::MiacController c(heavier, good, o); }).find("linear_model"),
            std::string::npos);
  floquet::Model small = good;
  small.B.reset();
  EXPECT_NE(input_error([&] { aqua::MiacController c(p, small, o); }).find("linear_model"),
            std::string::npos);
  aqua::MiacTuningOptions t;
  t.initial_error = 1.5;
  EXPECT_NE(input_error([&] {
              aqua::tune_miac_gains(known_plant_A(), known_plant_B(), t);
            }).find("initial_error"),
            std::string::npos);
}

TEST(MiacTuning, LogIntervalSearchFindsAKnownMinimum) {
  int evaluations = 0;
  const double x = aqua::minimize_on_log_interval(
      [](double g) { return std::pow(std::log(g / 37.0), 2); }, 1.0, 1e4, 13, 30, &evaluations);
  EXPECT_NEAR(x, 37.0, 37.0 * 1e-5);
  EXPECT_EQ(evaluations, 13 + 2 + 30 + 1);
  // At the interval's end when the minimum lies beyond it.
  const double end =
      aqua::minimize_on_log_interval([](double g) { return -g; }, 1.0, 100.0, 5, 30, nullptr);
  EXPECT_NEAR(end, 100.0, 1e-3);
}

// The linearization at 0.5 m/s as the gain table is made (96 phases, 16 harmonics), once.
const aqua::VehicleLinearization& linearization() {
  static const aqua::VehicleLinearization lin = [] {
    floquet::LinearizationOptions o;
    o.phases = 96;
    o.harmonics = 16;
    const aqua::StraightSwimOptions swim;                    // U = 0.5 m/s
    o.steady_state.tolerance = swim.steady_state.tolerance;  // as `aqua linearize` does
    return aqua::linearize_straight_swim(aqua::VehicleParameters{}, swim, o);
  }();
  return lin;
}

TEST(MiacTuning, VehicleGainsMeetTheOvershootLimitAreLocallyOptimalAndAreTheDefaults) {
  const aqua::MiacEstimate model = aqua::miac_initial_model(linearization().model, 0.0);
  const aqua::MiacTuningOptions o;
  const aqua::MiacTuning r = aqua::tune_miac_gains(model.A_hat, model.B_hat, o);
  std::printf("tuning: %s\n", r.brief_report().c_str());
  EXPECT_EQ(r.status, floquet::Status::converged);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(r.trial.overshoot[i], o.max_overshoot * 1.001) << i;
    for (double factor : {1.15, 1.0 / 1.15}) {
      Vector6 g = r.gamma_A;
      g[i] *= factor;
      const double cost = aqua::miac_tuning_trial(model.A_hat, model.B_hat, g, g, o).cost[i];
      EXPECT_GE(cost, r.trial.cost[i] * (1.0 - 1e-3)) << i << " x" << factor;
    }
    EXPECT_NEAR(aqua::miac_default_adaptive_gains()[i], r.gamma_A[i], 0.01 * r.gamma_A[i]) << i;
  }
}

struct SurgeFigures {
  std::optional<double> settling;  // last exit of the 0.5 s moving average of u from the 2 % band
  double final_speed = 0.0;        // that average at the end (m/s)
  double max_yaw = 0.0;            // max |ψ| (rad)
};

SurgeFigures surge_figures(const aqua::ClosedLoopResult& r, double to, double step) {
  SurgeFigures f;
  const auto& s = r.simulation.samples;
  const double dt = s[1].t - s[0].t;
  const int window = std::max(1, static_cast<int>(std::lround(0.5 / dt)));
  double sum = 0.0, last_out = 0.0;
  bool ever_in = false;
  for (size_t k = 0; k < s.size(); ++k) {
    sum += aqua::surge_speed(s[k].x);
    if (k >= static_cast<size_t>(window)) sum -= aqua::surge_speed(s[k - window].x);
    f.max_yaw = std::max(f.max_yaw, std::abs(s[k].x[aqua::state_index::yaw]));
    if (k + 1 < static_cast<size_t>(window)) continue;
    f.final_speed = sum / window;
    if (std::abs(f.final_speed - to) > 0.02 * step)
      last_out = s[k].t, ever_in = false;
    else
      ever_in = true;
  }
  if (ever_in) f.settling = last_out;
  return f;
}

// The 0.5 m/s linearization with its finite-difference noise (entries below 1e-6 of the largest,
// measured ~1e-9) set to zero, so that the symmetric vehicle's planes decouple exactly. The
// ideal-force body has none of the paddles' damping that (4.5) cancels (roll −31 1/s, heave
// −1.9 1/s), so on it MIAC's lateral and heave/pitch loops are unstable; a surge-only run stays
// surge-only only when nothing couples into them (with the noise left in and Γ = 100, ψ reached
// 8.6 rad).
floquet::Model decoupled(const floquet::Model& model) {
  floquet::Model m = model;
  Eigen::MatrixXd A = model.A.mean();
  const double largest = A.cwiseAbs().maxCoeff();
  A = A.unaryExpr([&](double a) { return std::abs(a) < 1e-6 * largest ? 0.0 : a; });
  m.A = floquet::PeriodicMatrix::harmonic(model.period, A, {});
  m.B = floquet::PeriodicMatrix::harmonic(model.period, model.B->mean(), {});
  return m;
}

TEST(MiacController, IdealForceSurgeStepSettles) {
  const aqua::VehicleParameters p;
  aqua::MiacOptions mo;
  mo.lateral_force_to_yaw = false;  // the ideal-force loop applies F_y as it is
  // The tuned Γ (surge 5.7) make this loop chatter (f swinging 0–6 N, u ±0.1 m/s to the end:
  // the identification's Lyapunov argument is open-loop, and a surge step does not excite Â₁₁
  // and B̂₁₁ apart); 1 % of them settle it (docs/controllers-miac.md).
  mo.gamma_A *= 0.01;
  mo.gamma_B *= 0.01;
  const aqua::MiacController miac(p, decoupled(linearization().model), mo);
  const aqua::PidController pid(mo.pid);
  aqua::ClosedLoopOptions o;
  o.ideal_force = true;
  o.simulation.output_interval = 0.01;
  const aqua::Maneuver m = surge_step(0.3, 0.5, 30.0);
  const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, miac, m, o);
  const aqua::ClosedLoopResult r_pid = aqua::run_closed_loop(p, pid, m, o);
  const SurgeFigures f = surge_figures(r, 0.5, 0.2), f_pid = surge_figures(r_pid, 0.5, 0.2);
  const std::vector<double>& d = r.updates.back().diagnostics;
  std::printf(
      "ideal-force surge step: miac settles %.2f s (pid %.2f s), final u %.4f m/s, "
      "max |psi| %.2e rad; A_hat diagonal at the end %.4f %.4f %.4f %.4f %.4f %.4f, "
      "|eps| %.2e\n",
      f.settling.value_or(-1.0), f_pid.settling.value_or(-1.0), f.final_speed, f.max_yaw, d[0],
      d[1], d[2], d[3], d[4], d[5], d[6]);
  ASSERT_TRUE(f.settling.has_value());
  EXPECT_LT(*f.settling, 25.0);
  EXPECT_NEAR(f.final_speed, 0.5, 0.004);
}

// The paddle-loop MIAC (miac_paddle_loop_options: about the trim, the surge row, Γ/100) through
// the paddles: the surge step settles with the heading held, and the estimate of the surge
// damping stays at the linear model's (about the trim there is no bias to identify; the
// absolute form's Â₁₁ drifts to −0.384 in the same run, docs/controllers-miac.md).
TEST(MiacPaddleLoop, SurgeStepSettlesWithTheHeadingHeldAndAnUnbiasedEstimate) {
  const aqua::VehicleParameters p;
  const aqua::PaddleForceMap map(p);
  const aqua::VehicleLinearization& lin = linearization();
  const aqua::MiacController miac(p, lin.model, aqua::miac_paddle_loop_options(lin.swim));
  aqua::ClosedLoopOptions o;
  o.simulation.output_interval = 0.01;
  const aqua::ClosedLoopResult r =
      aqua::run_closed_loop(p, map, miac, surge_step(0.3, 0.5, 30.0), o);
  const SurgeFigures f = surge_figures(r, 0.5, 0.2);
  const double A11 = r.updates.back().diagnostics[0], A11_model = miac.initial_model().A_hat(0, 0);
  std::printf(
      "paddle-loop miac: %s; settles %.2f s, final u %.4f m/s, max |psi| %.2e rad, "
      "A_hat_11 %.5f (model %.5f)\n",
      r.brief_report().c_str(), f.settling.value_or(-1.0), f.final_speed, f.max_yaw, A11,
      A11_model);
  ASSERT_TRUE(f.settling.has_value());
  EXPECT_LT(*f.settling, 20.0);
  EXPECT_NEAR(f.final_speed, 0.5, 0.01);
  EXPECT_LT(f.max_yaw, 0.1);
  EXPECT_NEAR(A11, A11_model, 0.01 * std::abs(A11_model));
}

}  // namespace
