#include "aqua/controllers/model_based.hpp"

#include <string>

#include "aqua/body.hpp"
#include "floquet/errors.hpp"

namespace aqua {

ModelBasedController::ModelBasedController(const VehicleParameters& parameters,
                                           const PidGains& gains, ModelBasedForm form)
    : parameters_(parameters), mass_(mass_matrix(parameters.body)), pid_(gains), form_(form) {}

std::string ModelBasedController::name() const {
  return form_ == ModelBasedForm::linearizing ? "mbl" : "mbnl";
}

Vector6 ModelBasedController::model_force(const ControllerInput& input) const {
  // MBL evaluates C and D at the measured velocity, MBNL at the desired one.
  const Vector6& v = form_ == ModelBasedForm::linearizing ? input.nu : input.reference.velocity;
  const BodyParameters& body = parameters_.body;
  return mass_ * input.reference.acceleration + coriolis_matrix(body, v) * v +
         damping_matrix(body, v) * v + restoring_forces(parameters_, input.eta);
}

ControllerState ModelBasedController::initial_state(const ControllerInput& first) const {
  ControllerState s;
  s.values.setZero(PidTerms::state_size);
  pid_.initialize(first, s.values, 0);
  return s;
}

Vector6 ModelBasedController::update(const ControllerInput& input, double dt,
                                     ControllerState& state) const {
  const Vector6 f = model_force(input) + pid_.force(input, dt, state.values, 0);
  if (!f.allFinite())
    throw floquet::NumericalError(
        name() + " controller: the force is not finite at t = " + std::to_string(input.t) + " s");
  return f;
}

}  // namespace aqua
