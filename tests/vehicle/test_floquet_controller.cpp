// The Floquet controller (thesis §3.5.3, §4.1.4): on its own linear time-periodic plant, where
// the controlled modal coordinates must decay exactly as placed, and in the closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "aqua/closed_loop.hpp"
#include "aqua/controllers/floquet_controller.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/vehicle_gains.hpp"
#include "aqua/vehicle_linearization.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"
#include "floquet/floquet_factors.hpp"
#include "vehicle_maneuvers.hpp"

namespace {

using aqua::testing::surge_step;

using aqua::Vector6;
using std::numbers::pi;

// One linearization and one gain table per test binary (the trim ≈ 2 s, the rest 0.3 s): the
// straight swim at 0.5 m/s, as the thesis's controller (§4.1.4), 96 phases and 16 harmonics.
struct SwimController {
  aqua::VehicleParameters parameters = aqua::default_parameters();
  aqua::VehicleLinearization linearization;
  std::unique_ptr<aqua::FloquetController> controller;
};

const SwimController& swim_controller() {
  static const SwimController fixture = [] {
    SwimController f;
    aqua::StraightSwimOptions swim;
    swim.speed = 0.5;
    floquet::LinearizationOptions options;
    options.phases = 96;
    options.harmonics = 16;
    options.steady_state.tolerance = swim.steady_state.tolerance;  // as `aqua linearize`
    f.linearization = aqua::linearize_straight_swim(f.parameters, swim, options);
    f.controller = std::make_unique<aqua::FloquetController>(f.parameters, f.linearization,
                                                             aqua::FloquetControllerOptions{});
    return f;
  }();
  return fixture;
}
const aqua::VehicleParameters& parameters() {
  return swim_controller().parameters;
}
const aqua::VehicleLinearization& linearization() {
  return swim_controller().linearization;
}
const aqua::FloquetController& controller() {
  return *swim_controller().controller;
}

// paddle_loop_options() without its second stage (the surge-velocity mode): the integrator modes
// alone, whose modal coordinates decay exactly at their targets.
aqua::FloquetControllerOptions first_stage_of_paddle_loop() {
  aqua::FloquetControllerOptions o = aqua::paddle_loop_options();
  o.gains.surge_velocity_exponent.reset();
  return o;
}

// The controller on its own linear plant x' = A(t) x + B(t) (f − f*), x the deviation from a
// zero reference (x_d = 0), with the controller evaluated at every RK4 stage (a continuous
// controller) and the paddle phase a clock 2π t/P + δ_corners + phase_error.
struct LinearRun {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x;
};

LinearRun run_linear_plant(const aqua::FloquetController& controller, const floquet::Model& model,
                           double reference_phase, const Eigen::VectorXd& x0, double duration,
                           double phase_error = 0.0) {
  const double P = model.period, h = P / 100.0;
  const auto rate = [&](double t, const Eigen::VectorXd& x) {
    aqua::ControllerInput in;
    in.t = t;
    in.nu = x.head<6>();
    in.eta = x.tail<6>();
    in.paddle_phase = std::fmod(2.0 * pi * t / P + reference_phase + phase_error, 2.0 * pi);
    aqua::ControllerState state = controller.initial_state(in);
    const Vector6 df = controller.update(in, 0.0, state) - controller.trim_force();
    return Eigen::VectorXd(model.A(t) * x + (*model.B)(t)*df);
  };
  LinearRun run;
  Eigen::VectorXd x = x0;
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int n = 0; n <= steps; ++n) {
    const double t = n * h;
    run.t.push_back(t);
    run.x.push_back(x);
    const Eigen::VectorXd k1 = rate(t, x), k2 = rate(t + h / 2, x + h / 2 * k1),
                          k3 = rate(t + h / 2, x + h / 2 * k2), k4 = rate(t + h, x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return run;
}

// The controlled modal coordinates η_c = E_c F⁻¹(t) x (3.45), E_c the rows of the controlled
// (1×1) blocks.
Eigen::VectorXd controlled_modes(const floquet::FloquetFactors& factors,
                                 const std::vector<int>& modes, double t,
                                 const Eigen::VectorXd& x) {
  const Eigen::VectorXd eta = factors.F_inverse(t) * x;
  Eigen::VectorXd out(modes.size());
  for (std::size_t i = 0; i < modes.size(); ++i)
    out[i] = eta[factors.blocks()[modes[i]].start];
  return out;
}

// max_t ‖η_c(t) − e^{J'_c t} η_c(0)‖ / ‖η_c(0)‖, J'_c = diag(rates): (3.51) with K_i = 0
// decouples the controlled modes, η_c' = J'_c η_c, whatever the ignored modes do.
double largest_modal_deviation(const LinearRun& run, const floquet::FloquetFactors& factors,
                               const std::vector<int>& modes, const Eigen::VectorXd& rates) {
  const Eigen::VectorXd eta0 = controlled_modes(factors, modes, 0.0, run.x.front());
  double largest = 0.0;
  for (std::size_t n = 0; n < run.t.size(); ++n) {
    const Eigen::VectorXd expected = (rates * run.t[n]).array().exp().matrix().cwiseProduct(eta0);
    largest =
        std::max(largest, (controlled_modes(factors, modes, run.t[n], run.x[n]) - expected).norm());
  }
  return largest / eta0.norm();
}

double largest_modal_deviation(const LinearRun& run, const floquet::FloquetFactors& factors,
                               const std::vector<int>& modes) {
  return largest_modal_deviation(run, factors, modes,
                                 -Eigen::VectorXd::Ones(static_cast<Eigen::Index>(modes.size())));
}

// The settling time of Table 4-3 as lsiminfo defines it, on the one-period trailing average of u
// (the paddles make u oscillate at their period): the first time after which the average stays
// within 2 % of the step around its final value; negative if it never settles.
double surge_settling_time(const aqua::SimulationResult& run, const aqua::Maneuver& m,
                           double period) {
  const double band = 0.02 * std::abs(m.step_to - m.step_from);
  const auto& samples = run.samples;
  double settled = -1.0, sum = 0.0;
  std::size_t first = 0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    sum += aqua::surge_speed(samples[n].x);
    while (samples[n].t - samples[first].t > period - 1e-9)
      sum -= aqua::surge_speed(samples[first++].x);
    const double average = sum / static_cast<double>(n - first + 1);
    const bool inside = std::abs(average - m.step_to) <= band;
    if (!inside) settled = -1.0;
    if (inside && settled < 0.0) settled = samples[n].t;
  }
  return settled;
}

// The mean of state k over the run's last period.
double last_period_mean(const aqua::SimulationResult& run, int k, double period) {
  double sum = 0.0;
  int n = 0;
  for (const aqua::TrajectorySample& s : run.samples)
    if (s.t > run.samples.back().t - period + 1e-9) sum += s.x[k], ++n;
  return sum / n;
}

double largest_abs_yaw(const aqua::SimulationResult& run) {
  double largest = 0.0;
  for (const aqua::TrajectorySample& s : run.samples)
    largest = std::max(largest, std::abs(s.x[aqua::state_index::yaw]));
  return largest;
}

Eigen::VectorXd some_deviation() {
  Eigen::VectorXd x0(12);
  x0 << 0.05, -0.02, 0.03, 0.1, -0.05, 0.04, 0.2, -0.1, 0.15, 0.05, -0.04, 0.1;
  return x0;
}

// The modal coordinates are the closed-form check: with the table indexed by the measured phase
// they follow e^{−t} to the plant integration's accuracy (measured 1.8e-9 over 6 s). Also with
// δ_corners ≠ 0: the phase is then read relative to the corner paddles' phase at t = 0.
TEST(FloquetControllerSwim, ControlledModesDecayAtThePlacedRateOnTheLinearPlant) {
  const floquet::Model& model = linearization().model;
  const floquet::FloquetFactors factors = floquet::compute_floquet_factors(model.A);
  const std::vector<int>& modes = controller().placement().controlled_modes;
  ASSERT_EQ(modes.size(), 6u);
  const LinearRun run =
      run_linear_plant(controller(), model, parameters().gait.delta_corners, some_deviation(), 6.0);
  EXPECT_LT(largest_modal_deviation(run, factors, modes), 1e-6);

  aqua::VehicleParameters shifted = parameters();
  shifted.gait.delta_corners = 1.0;
  const aqua::FloquetController other(shifted, linearization(), controller().placement());
  const LinearRun again = run_linear_plant(other, model, 1.0, some_deviation(), 6.0);
  EXPECT_LT(largest_modal_deviation(again, factors, modes), 1e-6);

  // Five modes at their axis targets, designed and run without F_y (its table row is zero).
  const aqua::FloquetController five(parameters(), linearization(), first_stage_of_paddle_loop());
  EXPECT_EQ(five.gain(0.3).row(1).norm(), 0.0);
  const Eigen::VectorXd rates = five.placement().J_controlled.diagonal();
  const LinearRun without_fy =
      run_linear_plant(five, model, parameters().gait.delta_corners, some_deviation(), 6.0);
  EXPECT_LT(largest_modal_deviation(without_fy, factors, five.placement().controlled_modes, rates),
            1e-6);
}

// The alignment matters: the same run with the table half a period (or a quarter) off misses
// e^{−t} by 2e-2 (1.2e-2) of the initial modal error, 10⁴ times the tolerance above.
TEST(FloquetControllerSwim, ATableOffByHalfAPeriodMissesThePlacedDecay) {
  const floquet::Model& model = linearization().model;
  const floquet::FloquetFactors factors = floquet::compute_floquet_factors(model.A);
  const std::vector<int>& modes = controller().placement().controlled_modes;
  const double delta = parameters().gait.delta_corners;
  for (double error : {pi, pi / 2}) {
    const LinearRun run =
        run_linear_plant(controller(), model, delta, some_deviation(), 6.0, error);
    EXPECT_GT(largest_modal_deviation(run, factors, modes), 1e-3) << "phase error " << error;
  }
}

TEST(FloquetControllerSwim, GainIsTheTableAtTheMeasuredPhase) {
  const aqua::FloquetController& c = controller();
  const std::vector<Eigen::MatrixXd>& table = c.placement().gains;
  const double N = static_cast<double>(table.size()), P = c.period();
  const double delta = parameters().gait.delta_corners;
  for (std::size_t j : {std::size_t{0}, std::size_t{7}, table.size() / 2, table.size() - 1}) {
    const double phase = delta + 2.0 * pi * static_cast<double>(j) / N;
    EXPECT_NEAR(c.table_time(phase), P * static_cast<double>(j) / N, 1e-12);
    EXPECT_NEAR(c.table_time(phase + 4.0 * pi), c.table_time(phase), 1e-12);
    EXPECT_LT((c.gain(phase) - table[j]).norm(), 1e-9 * table[j].norm()) << "phase point " << j;
  }
  EXPECT_NEAR(c.table_time(delta - 0.5 * pi), 0.75 * P, 1e-12);
}

// f = f* + K_x(τ)(x − x_d): x = (ν, η), x_d = (v_d, s_d), the yaw error the short way round.
TEST(FloquetControllerSwim, ForceIsTheTrimForcePlusTheGainTimesTheStateDeviation) {
  const aqua::FloquetController& c = controller();
  Vector6 expected_trim = Vector6::Zero();
  expected_trim[0] = linearization().swim.surge_force;
  EXPECT_EQ(c.trim_force(), expected_trim);
  aqua::ControllerInput in;
  in.t = 3.0;
  in.paddle_phase = 2.0;
  in.nu << 0.45, 0.01, -0.02, 0.03, -0.01, 0.02;
  in.eta << 1.4, 0.1, -0.05, 0.02, -0.03, -pi + 0.1;
  in.reference.velocity << 0.5, 0.0, 0.0, 0.0, 0.0, 0.0;
  in.reference.position << 1.5, 0.0, 0.0, 0.0, 0.0, pi - 0.1;
  Eigen::VectorXd deviation(12);
  deviation << -0.05, 0.01, -0.02, 0.03, -0.01, 0.02, -0.1, 0.1, -0.05, 0.02, -0.03, 0.2;
  EXPECT_LT((c.state_deviation(in) - deviation).norm(), 1e-12);
  aqua::ControllerState state = c.initial_state(in);
  const Vector6 f = c.update(in, 0.05, state);
  EXPECT_LT((f - expected_trim - c.gain(2.0) * deviation).norm(), 1e-12 * f.norm());
  ASSERT_EQ(c.diagnostics(state).size(), c.diagnostic_names().size());
  EXPECT_DOUBLE_EQ(c.diagnostics(state)[0], c.table_time(2.0));
  EXPECT_EQ(c.name(), "floquet");
  // On the reference the force is the trim's alone.
  in.nu = in.reference.velocity;
  in.eta = in.reference.position;
  EXPECT_LT((c.update(in, 0.05, state) - expected_trim).norm(), 1e-15);
}

// x̃*(τ) against the orbit's own samples (integrated by the steady-state solver, independently
// of the rates' harmonic series): the velocities about their mean, the positions and angles
// about the mean motion from τ = 0. Without follow_orbit it is zero.
TEST(FloquetControllerSwim, OrbitOscillationIsTheTrimmedOrbitAboutItsMeanMotion) {
  const aqua::FloquetController follow(parameters(), linearization(), controller().placement(),
                                       true);
  const std::vector<Eigen::VectorXd>& orbit = linearization().linearization.orbit;
  const std::vector<double>& t = linearization().linearization.phase_times;
  const double N = static_cast<double>(orbit.size()), P = follow.period();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(12);
  for (const Eigen::VectorXd& x : orbit)
    mean += x / N;
  const double delta = parameters().gait.delta_corners;
  const Eigen::VectorXd x0 = follow.orbit_oscillation(delta);
  double largest_velocity = 0.0, largest_position = 0.0;
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(6);
  rate[0] = linearization().swim.mean_speed;  // X advances by the mean u (the attitude is small)
  for (std::size_t i = 0; i < orbit.size(); ++i) {
    const Eigen::VectorXd x = follow.orbit_oscillation(delta + 2.0 * pi * t[i] / P);
    largest_velocity = std::max(largest_velocity,
                                (x.head<6>() - (orbit[i] - mean).head<6>()).cwiseAbs().maxCoeff());
    const Eigen::VectorXd moved = orbit[i].tail<6>() - orbit[0].tail<6>() - rate * t[i];
    largest_position =
        std::max(largest_position, (x.tail<6>() - x0.tail<6>() - moved).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(largest_velocity, 1e-10);
  EXPECT_LT(largest_position, 1e-5);  // measured 1.2e-6
  EXPECT_EQ(controller().orbit_oscillation(1.0).norm(), 0.0);
  std::printf("orbit oscillation: velocities %.2e, positions %.2e\n", largest_velocity,
              largest_position);
}

// A stand-in for the straight-swim model with a hand-computable placement: per axis
// ν' = −ν + f, η' = ν (exponents −1 and 0), constant, period 0.5 s.
aqua::VehicleLinearization damped_integrators() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12), B = Eigen::MatrixXd::Zero(12, 6);
  A.topLeftCorner(6, 6) = -Eigen::MatrixXd::Identity(6, 6);
  A.bottomLeftCorner(6, 6) = Eigen::MatrixXd::Identity(6, 6);
  B.topRows(6) = Eigen::MatrixXd::Identity(6, 6);
  aqua::VehicleLinearization lin;
  lin.swim.surge_force = 1.25;
  lin.model.period = 0.5;
  lin.model.A = floquet::PeriodicMatrix::constant(0.5, A);
  lin.model.B = floquet::PeriodicMatrix::constant(0.5, B);
  return lin;
}

// Per axis the zero mode's left eigenvector is (1, 1), so the modal law K_x = [K_c 0] F⁻¹ is
// k (1, 1) and the closed loop s² + (1 − k) s − k = (s + 1)(s − p) places p with k = p: the
// integrator modes at −2 need K_x = −2 [I I], the damped modes stay at −1.
TEST(FloquetController, PlacesTheIntegratorModesOfAnLtiStandInByHand) {
  const aqua::VehicleLinearization lin = damped_integrators();
  const std::vector<int> modes = aqua::integrator_modes(lin.model);
  EXPECT_EQ(modes, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(aqua::integrator_mode_axes(lin.model), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  aqua::FloquetControllerOptions o;
  o.gains.exponents.assign(6, {-2.0, 0.0});
  const aqua::FloquetController c(aqua::default_parameters(), lin, o);
  Eigen::MatrixXd expected(6, 12);
  expected << -2.0 * Eigen::MatrixXd::Identity(6, 6), -2.0 * Eigen::MatrixXd::Identity(6, 6);
  for (double phase : {0.0, 1.0, 4.0})
    EXPECT_LT((c.gain(phase) - expected).cwiseAbs().maxCoeff(), 1e-8) << "phase " << phase;
  EXPECT_EQ(c.trim_force()[0], 1.25);
  // The default targets: −1 on the six integrator modes.
  const floquet::PlacementResult d = aqua::vehicle_gain_table(lin.model, {});
  EXPECT_EQ(d.J_controlled, aqua::critically_damped_exponent * Eigen::MatrixXd::Identity(6, 6));
}

TEST(FloquetController, BadOptionsOrAWrongModelAreInputErrors) {
  const aqua::VehicleParameters p = aqua::default_parameters();
  const aqua::VehicleLinearization lin = damped_integrators();
  const auto expect_input_error = [&](const aqua::VehicleLinearization& model,
                                      const aqua::FloquetControllerOptions& o,
                                      const std::string& field) {
    try {
      aqua::FloquetController c(p, model, o);
      FAIL() << "accepted bad " << field;
    } catch (const floquet::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  aqua::FloquetControllerOptions o;
  o.gains.phases = -1;
  expect_input_error(lin, o, "gains.phases");
  o = {};
  o.gains.harmonics = -2;
  expect_input_error(lin, o, "gains.harmonics");
  o = {};
  o.gains.exponents.assign(6, {std::nan(""), 0.0});
  expect_input_error(lin, o, "gains.exponents[0]");
  o = {};
  o.gains.modes = {0, 1, -3};
  expect_input_error(lin, o, "gains.modes[2]");
  o = {};
  o.gains.surge_velocity_exponent = 0.5;  // must be < 0
  expect_input_error(lin, o, "gains.surge_velocity_exponent");
  o = {};
  o.gains.exponents.assign(5, {-1.0, 0.0});  // six inputs need six exponents
  EXPECT_THROW(aqua::FloquetController(p, lin, o), floquet::InputError);

  aqua::VehicleLinearization small = lin;
  small.model.A = floquet::PeriodicMatrix::constant(0.5, Eigen::MatrixXd::Zero(3, 3));
  small.model.B = floquet::PeriodicMatrix::constant(0.5, Eigen::MatrixXd::Zero(3, 1));
  expect_input_error(small, {}, "linearization");
  // Without six zero exponents there are no integrator modes to default to.
  aqua::VehicleLinearization stable = lin;
  stable.model.A = floquet::PeriodicMatrix::constant(0.5, -Eigen::MatrixXd::Identity(12, 12));
  expect_input_error(stable, {}, "modes");
}

// The ideal-force vehicle (no paddles): the surge step 0.3 → 0.5 m/s settles.
TEST(FloquetControllerSwim, IdealForceSurgeStepSettles) {
  const aqua::Maneuver m = surge_step(0.3, 0.5, 30.0);
  aqua::ClosedLoopOptions o;
  o.ideal_force = true;
  const aqua::ClosedLoopResult r = aqua::run_closed_loop(parameters(), controller(), m, o);
  ASSERT_EQ(r.status, floquet::Status::converged) << r.brief_report();
  const double settling = surge_settling_time(r.simulation, m, parameters().gait.P0);
  const double final_u = aqua::surge_speed(r.simulation.samples.back().x);
  std::printf("ideal-force surge step: settling %.2f s, final u %.5f m/s, max |psi| %.2e rad\n",
              settling, final_u, largest_abs_yaw(r.simulation));
  RecordProperty("settling_time_s", std::to_string(settling));
  // The loop's paddle phase is a clock at P0 from δ_corners: the table time is t mod P.
  for (const aqua::ControlUpdate& u : r.updates) {
    const double expected = std::fmod(u.input.t, controller().period());
    const double difference = std::remainder(u.diagnostics.at(0) - expected, controller().period());
    ASSERT_LT(std::abs(difference), 1e-9) << "t " << u.input.t;
  }
  EXPECT_GT(settling, 0.0);
  EXPECT_NEAR(final_u, 0.5, 0.01);
  EXPECT_LT(largest_abs_yaw(r.simulation), 0.1);
}

aqua::ClosedLoopResult full_vehicle_surge_step(const aqua::Controller& c, const Vector6& eta0) {
  static const aqua::PaddleForceMap map(parameters());  // ~2 s, shared by the tests
  aqua::Maneuver m = surge_step(0.3, 0.5, 30.0);
  m.initial.eta = eta0;
  return aqua::run_closed_loop(parameters(), map, c, m, {});
}

// The thesis's surge step on the full vehicle (paddles, reverse model on the force map, period
// P0) with the paddle-loop targets: settles, keeps its heading, ends at 0.5 m/s (the last
// period's mean u).
TEST(FloquetControllerSwim, FullVehicleSurgeStepSettles) {
  const aqua::FloquetController c(parameters(), linearization(), aqua::paddle_loop_options());
  const aqua::ClosedLoopResult r = full_vehicle_surge_step(c, Vector6::Zero());
  const double P = parameters().gait.P0;
  const double settling = surge_settling_time(r.simulation, surge_step(0.3, 0.5, 30.0), P);
  const double final_u = last_period_mean(r.simulation, aqua::state_index::u, P);
  std::printf(
      "full-vehicle surge step: %s; settling %.2f s (thesis 1.4 s), final mean u %.5f m/s, "
      "max |psi| %.2e rad\n",
      r.brief_report().c_str(), settling, final_u, largest_abs_yaw(r.simulation));
  EXPECT_EQ(r.status, floquet::Status::converged) << r.brief_report();
  EXPECT_GT(settling, 0.0);
  EXPECT_NEAR(final_u, 0.5, 0.01);
  EXPECT_LT(largest_abs_yaw(r.simulation), 0.1);
}

// The same from a perturbed start (Y, Z, φ, θ, ψ = 0.05 m or rad): the attitude comes back
// (measured: max |θ| 0.107 rad, final |θ| 0.009, |ψ| 0.002 rad; the sway position is not
// controlled and drifts, 0.27 m).
TEST(FloquetControllerSwim, FullVehicleHoldsItsAttitudeFromAPerturbedStart) {
  const aqua::FloquetController c(parameters(), linearization(), aqua::paddle_loop_options());
  const aqua::ClosedLoopResult r =
      full_vehicle_surge_step(c, (Vector6() << 0.0, 0.05, 0.05, 0.05, 0.05, 0.05).finished());
  EXPECT_EQ(r.status, floquet::Status::converged) << r.brief_report();
  const double P = parameters().gait.P0;
  for (int k : {aqua::state_index::roll, aqua::state_index::pitch, aqua::state_index::yaw})
    EXPECT_LT(std::abs(last_period_mean(r.simulation, k, P)), 0.02) << "state " << k;
  double largest = 0.0;
  for (const aqua::TrajectorySample& s : r.simulation.samples)
    for (int k : {aqua::state_index::roll, aqua::state_index::pitch, aqua::state_index::yaw})
      largest = std::max(largest, std::abs(s.x[k]));
  EXPECT_LT(largest, 0.2);
  EXPECT_NEAR(last_period_mean(r.simulation, aqua::state_index::u, P), 0.5, 0.01);
}

// The integrator modes of the swim are X, Y, Z, φ, θ, ψ in block order, and the axis targets
// reach the right modes: the placed J'_c is the axis targets in that order.
TEST(FloquetControllerSwim, AxisTargetsGoToTheModesOfTheirAxes) {
  EXPECT_EQ(aqua::integrator_mode_axes(linearization().model),
            (std::vector<int>{0, 1, 2, 3, 4, 5}));
  aqua::FloquetControllerOptions all_six = first_stage_of_paddle_loop();
  all_six.gains.without_sway_force = false;
  const aqua::FloquetController c(parameters(), linearization(), all_six);
  const Eigen::VectorXd placed = c.placement().J_controlled.diagonal();
  EXPECT_EQ(placed, *all_six.gains.axis_exponents);
  // Without F_y the sway mode (block 1) is left out and keeps its zero exponent.
  const aqua::FloquetController five(parameters(), linearization(), first_stage_of_paddle_loop());
  EXPECT_EQ(five.placement().controlled_modes, (std::vector<int>{0, 2, 3, 4, 5}));
  EXPECT_EQ(Eigen::VectorXd(five.placement().J_controlled.diagonal()),
            (Eigen::VectorXd(5) << -1.0, -0.5, -0.5, -0.5, -0.5).finished());
  aqua::FloquetControllerOptions both = aqua::paddle_loop_options();
  both.gains.modes = {0, 1, 2, 3, 4, 5};
  EXPECT_THROW(aqua::FloquetController(parameters(), linearization(), both), floquet::InputError);
}

// The paddle-loop design places the surge-velocity mode too (second stage): the open-loop mode led
// by u (−0.42 1/s at 0.5 m/s) is gone from the closed loop, −1 appears twice (X and u), the five
// first-stage targets and the untouched modes stay, and the whole loop is verified as designed.
TEST(FloquetControllerSwim, PaddleLoopDesignAlsoPlacesTheSurgeVelocityMode) {
  const double surge = aqua::surge_velocity_mode_exponent(linearization().model);
  EXPECT_NEAR(surge, -0.42, 0.01);
  const aqua::FloquetController staged(parameters(), linearization(), aqua::paddle_loop_options());
  const floquet::PlacementResult& p = staged.placement();
  EXPECT_TRUE(p.converged()) << p.brief_report();
  // The second stage's closed loop is A + B K̃₁ with K̃₁ a 64-phase interpolant: its check is
  // accurate to ~1e-6 1/s (measured 1.2e-6), not the first stage's 1e-10.
  EXPECT_LT(p.largest_deviation, 1e-5);
  const auto count_near = [](const Eigen::VectorXcd& z, double value) {
    int n = 0;
    for (Eigen::Index i = 0; i < z.size(); ++i)
      n += std::abs(z[i] - value) < 1e-5 ? 1 : 0;
    return n;
  };
  EXPECT_EQ(count_near(p.achieved, -1.0), 2);
  EXPECT_EQ(count_near(p.achieved, -0.5), 4);
  EXPECT_EQ(count_near(p.achieved, surge), 0);
  EXPECT_EQ(count_near(p.achieved, 0.0), 1);  // the sway position, not placed (no F_y)
  // The table's F_y row stays zero; only F_x gained the second stage.
  EXPECT_EQ(staged.gain(0.3).row(1).norm(), 0.0);
  const aqua::FloquetController first(parameters(), linearization(), first_stage_of_paddle_loop());
  const Eigen::MatrixXd change = staged.gain(0.3) - first.gain(0.3);
  EXPECT_GT(change.row(0).norm(), 0.1);
  EXPECT_LT(change.bottomRows(5).norm(), 1e-12);
}

}  // namespace
