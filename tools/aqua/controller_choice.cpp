#include "controller_choice.hpp"

#include "aqua/controllers/floquet_controller.hpp"
#include "aqua/controllers/miac.hpp"
#include "aqua/controllers/model_based.hpp"
#include "floquet/errors.hpp"

namespace aqua::cli {

const VehicleLinearization& ControllerSettings::linearization() const {
  if (!linear_cache->value)
    linear_cache->value = linearize_vehicle(linear, linear.speed, "linear model: ");
  return *linear_cache->value;
}

std::vector<std::string> controller_names() {
  return {"pid", "mbl", "mbnl", "miac", "floquet"};
}

std::unique_ptr<Controller> make_controller(const std::string& name,
                                            const VehicleParameters& parameters,
                                            const ControllerSettings& settings) {
  if (name == "pid") return std::make_unique<PidController>(settings.gains);
  if (name == "mbl")
    return std::make_unique<ModelBasedController>(parameters, settings.gains,
                                                  ModelBasedForm::linearizing);
  if (name == "mbnl")
    return std::make_unique<ModelBasedController>(parameters, settings.gains,
                                                  ModelBasedForm::nonlinear);
  if (name == "miac") {
    const VehicleLinearization& lin = settings.linearization();
    MiacOptions options =
        settings.miac_law == "thesis" ? MiacOptions{} : miac_paddle_loop_options(lin.swim);
    options.pid = settings.gains;
    return std::make_unique<MiacController>(parameters, lin.model, options);
  }
  if (name == "floquet")
    // The targets for the loop through the paddles (−1 on X, −0.5 on Z, φ, θ, ψ, no F_y): the
    // thesis's −1 on all six diverges in heave–pitch (docs/controllers-floquet.md).
    return std::make_unique<FloquetController>(parameters, settings.linearization(),
                                               paddle_loop_options());
  throw floquet::InputError(
      "", "--controller",
      "unknown controller '" + name + "' (known: pid, mbl, mbnl, miac, floquet)");
}

}  // namespace aqua::cli
