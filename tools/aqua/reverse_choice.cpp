#include "reverse_choice.hpp"

#include "floquet/errors.hpp"

namespace aqua::cli {

ReverseModelChoice::ReverseModelChoice(const VehicleParameters& parameters, const std::string& name,
                                       MotorModel motor)
    : parameters_(parameters), name_(name) {
  if (name == "force-map") {
    PaddleForceMapOptions options;
    options.paddle.motor = motor;
    force_map_.emplace(parameters, options);
  } else if (name == "thrust-map") {
    ThrustMapOptions options;
    options.paddle.motor = motor;
    thrust_map_.emplace(parameters, options);
  } else if (name != "thesis-law") {
    throw floquet::InputError(
        "", "--reverse-model",
        "unknown reverse model '" + name + "' (known: force-map, thrust-map, thesis-law)");
  }
}

ReverseSolution ReverseModelChoice::solve(const Vector6& force, double surge_speed) const {
  if (force_map_) return reverse_model(parameters_, *force_map_, force, surge_speed);
  if (thrust_map_) return reverse_model(parameters_, *thrust_map_, force, surge_speed);
  return reverse_model(parameters_, force, surge_speed);
}

std::string ReverseModelChoice::description() const {
  return force_map_    ? "forward-model force map"
         : thrust_map_ ? "forward-model thrust map"
                       : "thesis law 2.29";
}

std::string ReverseModelChoice::json_name() const {
  return force_map_ ? "force-map" : thrust_map_ ? "forward-model-map" : "thesis-law-2.29";
}

}  // namespace aqua::cli
