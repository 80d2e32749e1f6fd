// The trajectory-tracking controller interface (thesis ch. 3): every controller maps the desired
// and the measured motion (§3.1, 3.1–3.4) to the body force f of (2.6); the reverse model (§2.5)
// turns f into paddle commands (closed_loop.hpp).
//
// State lives outside the controller, as in Drake's System/Context: a Controller is const and
// `update` advances a ControllerState it is given (the PID integral, MIAC's parallel model and
// estimates), so one controller object can drive any number of runs, and a run is reproducible
// from its state alone.
//
//   PidController pid(thesis_simulation_gains());
//   ControllerState s = pid.initial_state(first_input);
//   Vector6 f = pid.update(input, 0.05, s);  // every control update
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "aqua/body.hpp"

namespace aqua {

// The desired motion at one instant.
struct Reference {
  // s_d of (3.2): inertial position and Euler angles (x_d, y_d, z_d, φ_d, θ_d, ψ_d) (m, rad).
  Vector6 position = Vector6::Zero();
  // v_d of (3.1): body-frame velocities (u_d, v_d, w_d, p_d, q_d, r_d) (m/s, rad/s).
  Vector6 velocity = Vector6::Zero();
  // v̇_d, for the model-based terms M v̇_d of (3.9) and (3.12) (m/s², rad/s²).
  Vector6 acceleration = Vector6::Zero();
};

// What a controller sees at an update: the measured state (§3.1 assumes every entry of 3.3–3.4
// is sensed) and the paddle phase it would read from the paddle encoders.
struct ControllerInput {
  double t = 0.0;                 // (s)
  Vector6 eta = Vector6::Zero();  // s of (3.4): (X, Y, Z, φ, θ, ψ) (m, rad)
  Vector6 nu = Vector6::Zero();   // v of (3.3): (u, v, w, p, q, r) (m/s, rad/s)
  // Phase of the gait's reference paddle (front left, δ = delta_corners) in [0, 2π): the paddle
  // angle is λ + (A/2) sin(paddle_phase). The Floquet controller indexes its gain table by it.
  double paddle_phase = 0.0;
  // The commanded paddle period in force (s).
  double paddle_period = 0.5;
  Reference reference;
};

// A controller's internal state; its layout belongs to the controller that made it.
struct ControllerState {
  Eigen::VectorXd values;
};

class Controller {
 public:
  virtual ~Controller() = default;

  // "pid", "mbl", "mbnl", "miac", "floquet".
  virtual std::string name() const = 0;

  // The state at the first update (integrals zero, estimates at their initial values).
  virtual ControllerState initial_state(const ControllerInput& first) const = 0;

  // The force f (N, N m, body frame) at this update. dt is the time since the previous update
  // (0 at the first); the controller advances `state` over it using the previous and the present
  // input. Throws floquet::NumericalError when its internal state stops being finite.
  virtual Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const = 0;

  // Named internal quantities worth logging (e.g. MIAC's Â diagonal), read from a state; the
  // names are fixed per controller, so a run's CSV has one column per name.
  virtual std::vector<std::string> diagnostic_names() const { return {}; }
  virtual std::vector<double> diagnostics(const ControllerState& /*state*/) const { return {}; }
};

}  // namespace aqua
