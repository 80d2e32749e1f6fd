#include "reverse_choice.hpp"

#include <iostream>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"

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

void warn_if_yaw_limited(const ForceAllocation& allocation) {
  if (allocation.yaw_scale >= 1.0) return;
  std::cerr << "aqua: warning: --force: the yaw moment is limited to "
            << floquet::format_number(allocation.achieved[5], 4) << " of "
            << floquet::format_number(allocation.command[5], 4)
            << " N m, so that every paddle keeps a forward force of at least "
               "gait.min_thrust_share x Fx/6\n";
}

}  // namespace aqua::cli
