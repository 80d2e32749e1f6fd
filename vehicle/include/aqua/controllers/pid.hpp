// The PID controller of the thesis, eq. (3.5):
//   f = K_d e_v + J⁻¹(η₂) K_p e_s + J⁻¹(η₂) K_I ∫ e_s dt,  e_v = v_d − v (3.6), e_s = s_d − s (3.7)
// with K_d, K_p, K_I diagonal. The thesis writes J₁⁻¹, the inertial-to-body rotation, in front of
// 6-vectors; we read it as diag(J₁ᵀ(η₂), I₃): the position errors are rotated into the body frame
// and the Euler-angle errors act directly as moments (docs/controllers.md). The yaw error is
// wrapped to (−π, π]. The integral is the trapezoidal sum of e_s over the control updates.
//
//   PidController pid(thesis_simulation_gains());
#pragma once

#include <optional>
#include <string>

#include "aqua/controllers/controller.hpp"

namespace aqua {

struct PidGains {
  Vector6 Kd = Vector6::Zero();           // (N s/m ×3, N m s/rad ×3)
  Vector6 Kp = Vector6::Zero();           // (N/m ×3, N m/rad ×3)
  Vector6 KI = Vector6::Zero();           // (N/(s m) ×3, N m/(s rad) ×3)
  bool is_valid(std::string* why) const;  // finite and >= 0, else "Kd[3]: reason"
};

// Table 4-2 (simulation): Kd (12, 12, 12, 1, 1, 0.35), Kp (12, 12, 12, 4, 6, 0.35),
// KI (1, 1, 6, 0.5, 1, 0.35) in x, y, z, roll, pitch, yaw.
PidGains thesis_simulation_gains();
// Table 4-2 retuned for this project's vehicle model (the default of the controllers): x as in
// Table 4-2, y × 0.05, z × 0.02, roll, pitch and yaw × 0.2 (each DOF's K_d, K_p and K_I scaled
// together). Through the paddles our model's attitude responds weakly and with a lag to a moment
// command (the paddles are also fins in the stream, docs/aqua-model.md §4.3), and Table 4-2's
// gains make the closed loop unstable: measured on the surge step from a perturbed start
// (φ, θ, ψ, Y, Z = 0.05), the attitude reaches 12 rad with Table 4-2 and stays within 0.05 rad,
// settling to 0.024 rad, with these (docs/controllers.md §PID gains).
PidGains aqua_model_gains();
// Table 4-5 (experiment): roll, pitch, yaw Kd (3, 3, 0.5), Kp (5, 6, 0.5); the translational
// degrees of freedom uncontrolled and no integral gain (§4.4: they could not be used on the robot).
PidGains thesis_experiment_gains();

// The presets above by name: "model" (aqua_model_gains), "simulation", "experiment"; nullopt for
// another name. pid_gains_preset_names() lists them, for messages.
std::optional<PidGains> pid_gains_preset(const std::string& name);
std::string pid_gains_preset_names();  // "model, simulation, experiment"

// The PID terms alone, shared by every controller that adds a model-based part (3.9, 3.12, 4.5).
// State layout: [∫e_s (6), e_s at the previous update (6)].
class PidTerms {
 public:
  explicit PidTerms(const PidGains& gains);  // throws floquet::InputError for bad gains
  static constexpr int state_size = 12;
  // Writes the initial PID state into state.segment(offset, 12).
  void initialize(const ControllerInput& first, Eigen::VectorXd& state, int offset) const;
  // The PID force, advancing the integral in state.segment(offset, 12) over dt.
  Vector6 force(const ControllerInput& input, double dt, Eigen::VectorXd& state, int offset) const;
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
};

// e_s = s_d − s with the yaw (and roll) error wrapped to (−π, π] (rad).
Vector6 position_error(const Vector6& reference, const Vector6& eta);

// diag(J₁ᵀ(η₂), I₃): inertial position errors into the body frame (the J⁻¹ of 3.5).
Matrix6 inertial_to_body(const Vector6& eta);

class PidController final : public Controller {
 public:
  explicit PidController(const PidGains& gains) : terms_(gains) {}
  std::string name() const override { return "pid"; }
  ControllerState initial_state(const ControllerInput& first) const override;
  Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const override;

 private:
  PidTerms terms_;
};

}  // namespace aqua
