// The Floquet controller of the thesis (§3.5.3, 3.45–3.54; §4.1.4, 4.11–4.12): modal pole
// placement on the vehicle's linear time-periodic model about the straight swim at U
// (vehicle_linearization.hpp), with the gain table indexed by the measured paddle phase.
//
// The thesis's law (3.47), u = K(t)(η_d − η) with the modal variable η = F⁻¹(t) x (3.45), is
// applied in the state domain with the project's positive-feedback convention (closed loop
// A + B K_x, floquet/pole_placement.hpp):
//   f = f* + K_x(τ) (x − x_d),   x = (ν, η) in the linear model's order (2.32),
//                                x_d = (v_d, s_d), the angle errors wrapped (pid.hpp)
// where f* = (F_x*, 0, …, 0) is the surge force of the trimmed gait (StraightSwim::surge_force):
// the linear model's input is a force added to the trimmed gait's paddle forces, while in the
// closed loop the controller's f is the whole command to the reverse model, so the trim's own
// force must be commanded on top of the correction (docs/controllers-floquet.md).
//
// τ is the table time the measured paddle phase gives (§4.1.4): the linearization's t = 0 is the
// start of the trimmed orbit, where the front-left paddle's phase is δ_corners, so
//   τ = ((paddle_phase − δ_corners) mod 2π) / 2π · P.
// (The thesis's 4.11 reads cos(2πt/P) off the paddle angle γ; a cosine does not tell the two
// halves of a period apart, so we use the phase itself, ControllerInput::paddle_phase.)
//
//   const VehicleLinearization lin = linearize_straight_swim(parameters, swim_options, options);
//   const FloquetController floquet(parameters, lin, {});  // the thesis's targets
//   const FloquetController paddles(parameters, lin, paddle_loop_options());  // through the
//   paddles
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "aqua/controllers/controller.hpp"
#include "aqua/params.hpp"
#include "aqua/vehicle_gains.hpp"
#include "aqua/vehicle_linearization.hpp"
#include "floquet/periodic_matrix.hpp"
#include "floquet/pole_placement.hpp"

namespace aqua {

struct FloquetControllerOptions {
  // The placement: by default the six integrator modes η1–η6 at −1 1/s ("critically damped",
  // §4.1.4), the gain table's phase count chosen automatically, harmonics 8.
  VehicleGainOptions gains;
  // Measure the deviation from the trimmed orbit's own oscillation about the reference as well:
  // x − x_d − x̃*(τ), x̃* the orbit's periodic part (ν* minus its mean, the positions and angles
  // its zero-mean integral), which the linear model's δx is taken from. false: x − x_d, the
  // thesis's (3.47) with η_d = F⁻¹ x_d, which feeds the gait's own oscillation back. (Measured
  // worse through the paddles, docs/controllers-floquet.md; hence off.)
  bool follow_orbit = false;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// The targets for the closed loop through the paddles (reverse model on the PaddleForceMap): the
// thesis's −1 1/s on the X integrator mode, −0.5 1/s on Z, φ, θ, ψ, designed without F_y
// (VehicleGainOptions::without_sway_force: the paddles turn F_y into yaw, 2.26), so the sway
// position mode is not placed; and the surge-velocity mode placed too, at −1 1/s, in a second
// stage (VehicleGainOptions::surge_velocity_exponent; open loop −0.42 1/s, which bounds the surge
// step's settling at ~8.3 s when it is left alone, 5.2 s placed). Measured on the surge step: with
// −1 on all six the heave–pitch loop diverges (|θ| 0.83 rad by t = 28 s), and from a perturbed
// start (Y, Z, φ, θ, ψ = 0.05) −1 on φ and ψ diverges too (|ψ| 3.7 rad); these targets hold both.
// docs/controllers-floquet.md.
FloquetControllerOptions paddle_loop_options();

class FloquetController final : public Controller {
 public:
  // Places the exponents on linearization.model (12 states, thesis position rows). Throws
  // floquet::InputError for bad options or a model that is not the 12-state straight-swim model,
  // floquet::NumericalError when the placement fails or is not usable.
  FloquetController(const VehicleParameters& parameters, const VehicleLinearization& linearization,
                    const FloquetControllerOptions& options);
  // The same with a placement already computed on linearization.model (e.g. by
  // vehicle_gain_table), so that one table can serve several controllers.
  FloquetController(const VehicleParameters& parameters, const VehicleLinearization& linearization,
                    floquet::PlacementResult placement, bool follow_orbit = false);

  std::string name() const override { return "floquet"; }
  ControllerState initial_state(const ControllerInput& first) const override;
  Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const override;
  std::vector<std::string> diagnostic_names() const override { return {"table_time"}; }
  std::vector<double> diagnostics(const ControllerState& state) const override;

  // τ in [0, P) for a paddle phase (rad).
  double table_time(double paddle_phase) const;
  // K_x(τ) (6×12): the table's trigonometric interpolant at the phase's table time (its F_y row
  // zero for a placement without_sway_force).
  Eigen::MatrixXd gain(double paddle_phase) const;
  // x − x_d (12) in the linear model's order, the angle errors wrapped to (−π, π]; with
  // follow_orbit also minus x̃*(τ).
  Eigen::VectorXd state_deviation(const ControllerInput& input) const;
  // x̃*(τ) (12), zero without follow_orbit.
  Eigen::VectorXd orbit_oscillation(double paddle_phase) const;

  const Vector6& trim_force() const { return trim_force_; }
  double period() const { return interpolant_.period(); }
  const floquet::PlacementResult& placement() const { return placement_; }

 private:
  floquet::PlacementResult placement_;
  floquet::PeriodicMatrix interpolant_;  // K̃(τ) from placement_.gains
  floquet::PeriodicMatrix orbit_;        // x̃*(τ), 12×1 (zero without follow_orbit)
  Vector6 trim_force_ = Vector6::Zero();
  double reference_phase_ = 0.0;  // δ_corners: the paddle phase at τ = 0
};

}  // namespace aqua
