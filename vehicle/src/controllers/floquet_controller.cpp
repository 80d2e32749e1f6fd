#include "aqua/controllers/floquet_controller.hpp"

#include <cmath>
#include <utility>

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

}  // namespace

bool FloquetControllerOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why).nested(gains, "gains").ok();
}

FloquetController::FloquetController(const VehicleParameters& parameters,
                                     const VehicleLinearization& linearization,
                                     const FloquetControllerOptions& options)
    : FloquetController(parameters, linearization, placed(linearization, options)) {}

FloquetController::FloquetController(const VehicleParameters& parameters,
                                     const VehicleLinearization& linearization,
                                     floquet::PlacementResult placement)
    : placement_(std::move(placement)), reference_phase_(parameters.gait.delta_corners) {
  require_straight_swim_model(linearization);
  if (!placement_.is_usable())
    throw floquet::NumericalError("the Floquet gain table is not usable: " +
                                  placement_.brief_report());
  if (placement_.gains.empty() || placement_.gains.front().rows() != 6 ||
      placement_.gains.front().cols() != state_count)
    throw floquet::InputError("", "placement", "needs a 6x12 gain table of the linear model");
  interpolant_ = floquet::interpolate_gain_table(linearization.model.period, placement_.gains);
  trim_force_[0] = linearization.swim.surge_force;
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
  return x;
}

}  // namespace aqua
