#include "aqua/controllers/miac.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "aqua/allocation.hpp"
#include "aqua/body.hpp"
#include "floquet/errors.hpp"

namespace aqua {
namespace {

// ControllerState layout: [PID (12) | x̂ (6) | Â (36, column-major) | B̂ (36) | v and u of the
// previous update (6 + 6)].
constexpr int pid_offset = 0;
constexpr int x_hat_offset = PidTerms::state_size;
constexpr int a_hat_offset = x_hat_offset + 6;
constexpr int b_hat_offset = a_hat_offset + 36;
constexpr int v_prev_offset = b_hat_offset + 36;
constexpr int u_prev_offset = v_prev_offset + 6;
constexpr int state_size = u_prev_offset + 6;

void pack(const MiacEstimate& e, Eigen::VectorXd& s) {
  s.segment<6>(x_hat_offset) = e.x_hat;
  s.segment<36>(a_hat_offset) = e.A_hat.reshaped();
  s.segment<36>(b_hat_offset) = e.B_hat.reshaped();
}

MiacEstimate unpack(const Eigen::VectorXd& s) {
  MiacEstimate e;
  e.x_hat = s.segment<6>(x_hat_offset);
  e.A_hat = s.segment<36>(a_hat_offset).reshaped(6, 6);
  e.B_hat = s.segment<36>(b_hat_offset).reshaped(6, 6);
  return e;
}

bool positive_entries(const Vector6& v, const char* name, floquet::OptionsCheck& check) {
  for (int i = 0; i < 6; ++i)
    check.require(std::isfinite(v[i]) && v[i] > 0.0,
                  std::string(name) + "[" + std::to_string(i) + "]", "must be a finite number > 0");
  return check.ok();
}

// The right-hand side of (3.15) and (3.25) at one instant.
MiacEstimate estimate_rates(const MiacEstimate& e, const Vector6& v, const Vector6& u,
                            const Vector6& gamma_A, const Vector6& gamma_B) {
  const Vector6 epsilon = v - e.x_hat;  // (3.16)
  MiacEstimate rate;
  rate.x_hat = e.A_hat * e.x_hat + e.B_hat * u;
  rate.A_hat = gamma_A.cwiseProduct(epsilon) * e.x_hat.transpose();
  rate.B_hat = gamma_B.cwiseProduct(epsilon) * u.transpose();
  return rate;
}

MiacEstimate axpy(const MiacEstimate& e, double h, const MiacEstimate& rate) {
  return {e.x_hat + h * rate.x_hat, e.A_hat + h * rate.A_hat, e.B_hat + h * rate.B_hat};
}

// RK4 steps needed for h·λ <= 1 (RK4 is stable to |hλ| ≈ 2.8 on both axes). Row i of (3.15)
// and (3.25) with the regressor φ = (x̂, u) frozen is x̂_i' = θ_iᵀφ, θ_i' = −Γ_i φ x̂_i + …: an
// oscillator of frequency sqrt(Γ_i ‖φ‖²), plus the model's own rates, bounded by 6 max|Â_ij|.
int substeps_needed(const MiacEstimate& e, const Vector6& v_start, const Vector6& v_end,
                    const Vector6& u, double dt, const Vector6& gamma_A, const Vector6& gamma_B,
                    int min_substeps) {
  const double x2 = std::max({e.x_hat.squaredNorm(), v_start.squaredNorm(), v_end.squaredNorm()});
  const double rate = e.A_hat.lpNorm<Eigen::Infinity>() * 6.0 +
                      std::sqrt(gamma_A.maxCoeff() * x2 + gamma_B.maxCoeff() * u.squaredNorm());
  const double needed = std::ceil(dt * rate);
  return static_cast<int>(std::clamp(needed, static_cast<double>(min_substeps), 1e6));
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// (4.2) wants a stable A' (the P of 3.21 exists only then).
void require_stable(const Matrix6& A) {
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Matrix6>(A, false).eigenvalues();
  double largest = -1e300;
  for (const std::complex<double>& z : eigenvalues)
    largest = std::max(largest, z.real());
  if (!(largest < 0.0))
    throw floquet::InputError(
        "", "yaw_stabilizer",
        "A' = A + B K_s of (4.2) is not stable (largest eigenvalue real part " + number(largest) +
            " 1/s); MIAC's (3.21) needs a stable A'");
}

void require_inverse_mass(const VehicleParameters& parameters, const Matrix6& B) {
  const Matrix6 inverse_mass = mass_matrix(parameters.body).inverse();
  const double deviation = (B - inverse_mass).norm() / inverse_mass.norm();
  if (!(deviation < 1e-6))
    throw floquet::InputError("", "linear_model",
                              "the period average of B(t) is not M^-1 of these parameters "
                              "(relative deviation " +
                                  number(deviation) + "): a model of another vehicle?");
}

// Before the PID terms are built, so that a bad PID gain is named "pid.Kd[1]".
const MiacOptions& validated(const MiacOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw floquet::InputError("", "miac options", why);
  return options;
}

}  // namespace

// tune_miac_gains(Ā', B̄, MiacTuningOptions{}) on the 0.5 m/s linearization of the default
// parameters (96 phases, 16 harmonics), 433 trials, 3 s; only Γ_44 is sharply determined.
Vector6 miac_default_adaptive_gains() {
  return (Vector6() << 5.71784, 1.07881, 41.9471, 321.454, 41.4771, 1.07715).finished();
}

MiacOptions miac_paddle_loop_options(const StraightSwim& trim) {
  MiacOptions options;
  options.trim_velocity = trim.mean_velocity;
  options.trim_force << trim.surge_force, 0.0, 0.0, 0.0, 0.0, 0.0;
  options.cancelled_rows << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  options.gamma_A = 0.01 * miac_default_adaptive_gains();
  options.gamma_B = 0.01 * miac_default_adaptive_gains();
  return options;
}

bool MiacOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.nested(pid, "pid");
  positive_entries(gamma_A, "gamma_A", check);
  positive_entries(gamma_B, "gamma_B", check);
  for (int i = 0; i < 6; ++i)
    check.require(cancelled_rows[i] == 0.0 || cancelled_rows[i] == 1.0,
                  "cancelled_rows[" + std::to_string(i) + "]", "must be 0 or 1");
  check.require(trim_velocity.allFinite(), "trim_velocity", "must be finite");
  check.require(trim_force.allFinite(), "trim_force", "must be finite");
  check.require(trim_force[1] == 0.0, "trim_force[1]",
                "must be 0 (the paddles make no sway force, 2.26)");
  check.require(std::isfinite(yaw_stabilizer) && yaw_stabilizer <= 0.0, "yaw_stabilizer",
                "must be a finite number <= 0 (a stabilizing yaw-rate gain)");
  check.require(substeps >= 1 && substeps <= 100000, "substeps", "must be in [1, 100000]");
  return check.ok();
}

int advance_estimate(MiacEstimate& estimate, const Vector6& v_start, const Vector6& v_end,
                     const Vector6& u, double dt, const Vector6& gamma_A, const Vector6& gamma_B,
                     int min_substeps) {
  if (dt <= 0.0) return 0;
  const int n =
      substeps_needed(estimate, v_start, v_end, u, dt, gamma_A, gamma_B, std::max(min_substeps, 1));
  const double h = dt / n;
  auto v_at = [&](double tau) -> Vector6 { return v_start + (v_end - v_start) * (tau / dt); };
  MiacEstimate& e = estimate;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const MiacEstimate k1 = estimate_rates(e, v_at(t), u, gamma_A, gamma_B);
    const MiacEstimate k2 =
        estimate_rates(axpy(e, 0.5 * h, k1), v_at(t + 0.5 * h), u, gamma_A, gamma_B);
    const MiacEstimate k3 =
        estimate_rates(axpy(e, 0.5 * h, k2), v_at(t + 0.5 * h), u, gamma_A, gamma_B);
    const MiacEstimate k4 = estimate_rates(axpy(e, h, k3), v_at(t + h), u, gamma_A, gamma_B);
    e.x_hat += h / 6.0 * (k1.x_hat + 2.0 * k2.x_hat + 2.0 * k3.x_hat + k4.x_hat);
    e.A_hat += h / 6.0 * (k1.A_hat + 2.0 * k2.A_hat + 2.0 * k3.A_hat + k4.A_hat);
    e.B_hat += h / 6.0 * (k1.B_hat + 2.0 * k2.B_hat + 2.0 * k3.B_hat + k4.B_hat);
  }
  return n;
}

MiacEstimate miac_initial_model(const floquet::Model& linear_model, double yaw_stabilizer) {
  if (linear_model.A.rows() != 12 || linear_model.A.cols() != 12 || !linear_model.B ||
      linear_model.B->rows() != 12 || linear_model.B->cols() != 6)
    throw floquet::InputError("", "linear_model",
                              "MIAC needs the 12-state, 6-input model of linearize_straight_swim");
  const Eigen::MatrixXd A = linear_model.A.mean(), B = linear_model.B->mean();
  MiacEstimate e;
  e.B_hat = B.topRows(6);
  e.A_hat = A.topLeftCorner(6, 6);
  e.A_hat.col(5) += e.B_hat.col(5) * yaw_stabilizer;  // A' = A + B K_s, K_s = K_s,66 e₆e₆ᵀ
  return e;
}

MiacController::MiacController(const VehicleParameters& parameters,
                               const floquet::Model& linear_model, const MiacOptions& options)
    : options_(validated(options)), parameters_(parameters), pid_(options.pid) {
  initial_ = miac_initial_model(linear_model, options.yaw_stabilizer);
  require_inverse_mass(parameters, initial_.B_hat);
  require_stable(initial_.A_hat);
}

ControllerState MiacController::initial_state(const ControllerInput& first) const {
  ControllerState s;
  s.values.setZero(state_size);
  pid_.initialize(first, s.values, pid_offset);
  MiacEstimate e = initial_;
  const Vector6 dv = first.nu - options_.trim_velocity;
  e.x_hat = dv;  // ε = 0 at the start
  pack(e, s.values);
  s.values.segment<6>(v_prev_offset) = dv;
  s.values.segment<6>(u_prev_offset) = -options_.trim_force;  // no force before the first update
  return s;
}

Vector6 MiacController::update(const ControllerInput& input, double dt,
                               ControllerState& state) const {
  Eigen::VectorXd& s = state.values;
  MiacEstimate e = unpack(s);
  // The parallel model, the estimates and the cancellation all work in the deviations from the
  // trim (v₀, f₀) of the linearization (both zero: the thesis's absolute form).
  const Vector6 dv = input.nu - options_.trim_velocity;
  advance_estimate(e, s.segment<6>(v_prev_offset), dv, s.segment<6>(u_prev_offset), dt,
                   options_.gamma_A, options_.gamma_B, options_.substeps);
  const Eigen::PartialPivLU<Matrix6> lu(e.B_hat);
  if (!(lu.rcond() > 1e-12))
    throw floquet::NumericalError("miac controller: the estimate B_hat became singular at t = " +
                                  std::to_string(input.t) + " s");
  // (4.5): the identified model's cancellation plus the PID terms of (3.5).
  const Vector6 model_term = -lu.solve(e.A_hat * dv);
  const Vector6 u = options_.trim_force + model_term.cwiseProduct(options_.cancelled_rows) +
                    pid_.force(input, dt, s, pid_offset);
  Vector6 f = u;
  f[5] += options_.yaw_stabilizer * input.nu[5];  // the stabilizer of (4.2) on the vehicle
  pack(e, s);
  s.segment<6>(v_prev_offset) = dv;
  // What the paddles are asked to make of u: the yaw moment scaled as the allocation scales the
  // command f (with the stabilizer) it is sent.
  s.segment<6>(u_prev_offset) =
      (options_.lateral_force_to_yaw ? realised(u, allocate_forces(parameters_, f).yaw_scale) : u) -
      options_.trim_force;
  if (!f.allFinite() || !s.allFinite())
    throw floquet::NumericalError(
        "miac controller: the force is not finite at t = " + std::to_string(input.t) + " s");
  return f;
}

Vector6 MiacController::realised(const Vector6& f, double yaw_scale) const {
  Vector6 r = f;
  r[5] += parameters_.gait.k_yaw_from_Fy * f[1];  // (2.26), as allocate_forces applies it
  r[1] = 0.0;
  r[5] *= yaw_scale;  // as far as the allocation's thrust floor lets the paddles make it
  return r;
}

std::vector<std::string> MiacController::diagnostic_names() const {
  std::vector<std::string> names;
  for (int i = 1; i <= 6; ++i)
    names.push_back("A_hat_" + std::to_string(i) + std::to_string(i));
  names.push_back("epsilon_norm");
  return names;
}

std::vector<double> MiacController::diagnostics(const ControllerState& state) const {
  const MiacEstimate e = unpack(state.values);
  std::vector<double> values;
  for (int i = 0; i < 6; ++i)
    values.push_back(e.A_hat(i, i));
  values.push_back((state.values.segment<6>(v_prev_offset) - e.x_hat).norm());
  return values;
}

MiacEstimate MiacController::estimate(const ControllerState& state) const {
  return unpack(state.values);
}

}  // namespace aqua
