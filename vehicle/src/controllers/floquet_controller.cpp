#include "aqua/controllers/floquet_controller.hpp"

#include <cmath>
#include <utility>

#include "aqua/body.hpp"
#include "aqua/controllers/pid.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/gain_table.hpp"
#include "floquet/status.hpp"

namespace aqua {
namespace {

constexpr int state_count = 12;  // (u, v, w, p, q, r, X, Y, Z, φ, θ, ψ), (2.32)

void require_straight_swim_model(const VehicleLinearization& linearization) {
  const floquet::Model& model = linearization.model;
  if (model.A.rows() != state_count || !model.B || model.B->cols() != 6)
    throw floquet::InputError("", "linearization",
                              "the Floquet controller needs the 12-state straight-swim model "
                              "with the six body-force inputs (no paddle states)");
}

floquet::PlacementResult placed(const VehicleLinearization& linearization,
                                const FloquetControllerOptions& options) {
  floquet::require_valid(options);
  require_straight_swim_model(linearization);
  return vehicle_gain_table(linearization.model, options.gains);
}

// The table over the six body-force inputs: a five-input placement (without_sway_force) gets a
// zero F_y row, so the controller never commands a sway force.
std::vector<Eigen::MatrixXd> six_input_table(const floquet::PlacementResult& placement) {
  const bool five = !placement.gains.empty() && placement.gains.front().rows() == 5;
  if (placement.gains.empty() || (placement.gains.front().rows() != 6 && !five) ||
      placement.gains.front().cols() != state_count)
    throw floquet::InputError(
        "", "placement", "needs a 6x12 (or, without F_y, 5x12) gain table of the linear model");
  if (!five) return placement.gains;
  std::vector<Eigen::MatrixXd> table;
  for (const Eigen::MatrixXd& k : placement.gains) {
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(6, state_count);
    full.row(0) = k.row(0);
    full.bottomRows(4) = k.bottomRows(4);
    table.push_back(full);
  }
  return table;
}

// x̃*(τ): the orbit's velocities minus their mean; for the positions and angles the zero-mean
// integral of their rates (2.3) minus the mean rate, term by term on the samples' trigonometric
// interpolant (the positions drift, X by U P per period, so their samples are not periodic).
floquet::PeriodicMatrix orbit_oscillation_of(const VehicleLinearization& linearization) {
  const std::vector<Eigen::VectorXd>& orbit = linearization.linearization.orbit;
  const double P = linearization.model.period;
  if (orbit.empty() || orbit.front().size() != state_count)
    throw floquet::InputError("", "linearization", "has no orbit samples of the 12 states");
  std::vector<Eigen::MatrixXd> rates;
  for (const Eigen::VectorXd& x : orbit) {
    Eigen::VectorXd r(state_count);
    r.head<6>() = x.head<6>();
    r.tail<6>() = kinematics(x.tail<6>(), x.head<6>());
    rates.push_back(r);
  }
  const floquet::PeriodicMatrix series = floquet::PeriodicMatrix::sampled(P, rates);
  std::vector<floquet::Harmonic> terms = series.harmonics();
  for (floquet::Harmonic& h : terms) {
    const double w = h.order * 2.0 * floquet::pi / P;
    const Eigen::MatrixXd c = h.cos.bottomRows(6), sn = h.sin.bottomRows(6);
    h.cos.bottomRows(6) = -sn / w;  // ∫ (c cos wt + s sin wt) = (c sin wt − s cos wt) / w
    h.sin.bottomRows(6) = c / w;
  }
  return floquet::PeriodicMatrix::harmonic(P, Eigen::MatrixXd::Zero(state_count, 1), terms);
}

}  // namespace

bool FloquetControllerOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why).nested(gains, "gains").ok();
}

FloquetControllerOptions paddle_loop_options() {
  FloquetControllerOptions o;
  o.gains.axis_exponents = (Vector6() << -1.0, -1.0, -0.5, -0.5, -0.5, -0.5).finished();
  o.gains.without_sway_force = true;
  o.gains.surge_velocity_exponent = critically_damped_exponent;
  return o;
}

FloquetController::FloquetController(const VehicleParameters& parameters,
                                     const VehicleLinearization& linearization,
                                     const FloquetControllerOptions& options)
    : FloquetController(parameters, linearization, placed(linearization, options),
                        options.follow_orbit) {}

FloquetController::FloquetController(const VehicleParameters& parameters,
                                     const VehicleLinearization& linearization,
                                     floquet::PlacementResult placement, bool follow_orbit)
    : placement_(std::move(placement)), reference_phase_(parameters.gait.delta_corners) {
  require_straight_swim_model(linearization);
  if (!placement_.is_usable())
    throw floquet::NumericalError("the Floquet gain table is not usable: " +
                                  placement_.brief_report());
  interpolant_ =
      floquet::interpolate_gain_table(linearization.model.period, six_input_table(placement_));
  trim_force_[0] = linearization.swim.surge_force;
  orbit_ = follow_orbit ? orbit_oscillation_of(linearization)
                        : floquet::PeriodicMatrix::constant(linearization.model.period,
                                                            Eigen::MatrixXd::Zero(state_count, 1));
}

ControllerState FloquetController::initial_state(const ControllerInput& first) const {
  ControllerState s;
  s.values = Eigen::VectorXd::Constant(1, table_time(first.paddle_phase));
  return s;
}

Vector6 FloquetController::update(const ControllerInput& input, double /*dt*/,
                                  ControllerState& state) const {
  const double tau = table_time(input.paddle_phase);
  const Vector6 f = trim_force_ + interpolant_(tau) * state_deviation(input);
  if (!f.allFinite())
    throw floquet::NumericalError(
        "the Floquet controller's force is not finite at t = " + std::to_string(input.t) + " s");
  state.values = Eigen::VectorXd::Constant(1, tau);
  return f;
}

std::vector<double> FloquetController::diagnostics(const ControllerState& state) const {
  return {state.values.size() > 0 ? state.values[0] : 0.0};
}

double FloquetController::table_time(double paddle_phase) const {
  const double turn = 2.0 * floquet::pi;
  double phase = std::fmod(paddle_phase - reference_phase_, turn);
  if (phase < 0.0) phase += turn;
  return phase / turn * period();
}

Eigen::MatrixXd FloquetController::gain(double paddle_phase) const {
  return interpolant_(table_time(paddle_phase));
}

Eigen::VectorXd FloquetController::state_deviation(const ControllerInput& input) const {
  Eigen::VectorXd x(state_count);
  x.head<6>() = input.nu - input.reference.velocity;
  x.tail<6>() = -position_error(input.reference.position, input.eta);
  return x - orbit_oscillation(input.paddle_phase);
}

Eigen::VectorXd FloquetController::orbit_oscillation(double paddle_phase) const {
  return orbit_(table_time(paddle_phase)).col(0);
}

}  // namespace aqua
