// The model-based controllers of the thesis (§3.3): the PID terms of (3.5) plus the rigid-body
// model of (2.6) as feedforward.
//   MBL  (3.9):  f = M v̇_d + C(v) v + D(v) v + g(η₂) + b(η₂) + PID       (cancels the nonlinear
//                terms at the measured velocity)
//   MBNL (3.12): f = M v̇_d + C(v_d) v_d + D(v_d) v_d + g(η₂) + b(η₂) + PID  (the force the
//                desired motion needs)
// The model terms are those of the thesis's (2.6), from body.hpp; the hull's lift (hull_lift.hpp,
// our addition to the model) is not in them, as it is not in the thesis's controllers.
//
//   ModelBasedController mbnl(parameters, thesis_simulation_gains(), ModelBasedForm::nonlinear);
#pragma once

#include <string>

#include "aqua/controllers/pid.hpp"
#include "aqua/params.hpp"

namespace aqua {

enum class ModelBasedForm {
  linearizing,  // MBL, (3.9)
  nonlinear     // MBNL, (3.12)
};

class ModelBasedController final : public Controller {
 public:
  // Throws floquet::InputError for bad gains.
  ModelBasedController(const VehicleParameters& parameters, const PidGains& gains,
                       ModelBasedForm form);
  std::string name() const override;  // "mbl" or "mbnl"
  ControllerState initial_state(const ControllerInput& first) const override;
  Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const override;

  // The model-based part alone (the first five terms of 3.9 or 3.12).
  Vector6 model_force(const ControllerInput& input) const;

 private:
  VehicleParameters parameters_;
  Matrix6 mass_;
  PidTerms pid_;
  ModelBasedForm form_;
};

}  // namespace aqua
