// Which reverse model (§2.5) `aqua reverse` and `aqua simulate --force` invert:
//   force-map (default)  the forward model's period-mean force VECTOR (PaddleForceMap, with the
//                        fins' lift in a cross-flow; what the closed control loop uses), at P0
//   thrust-map           the forward model's mean thrust along the thrust line (ThrustMap, 2.27:
//                        right for surge, 10-30 times off for heave, roll and pitch at speed)
//   thesis-law           the thesis's corrected law (2.29) along the thrust line
// docs/aqua-model.md §4.2-4.3 measure what each realises.
#pragma once

#include <optional>
#include <string>

#include "aqua/allocation.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/params.hpp"
#include "aqua/thrust_map.hpp"

namespace aqua::cli {

class ReverseModelChoice {
 public:
  // Builds the map the choice needs (force map ~3 s, thrust map ~1 s). Throws
  // floquet::InputError("", "--reverse-model", ...) for an unknown name.
  ReverseModelChoice(const VehicleParameters& parameters, const std::string& name,
                     MotorModel motor);

  ReverseSolution solve(const Vector6& force, double surge_speed) const;
  const std::string& name() const { return name_; }  // force-map, thrust-map or thesis-law
  // "forward-model force map", "forward-model thrust map" or "thesis law 2.29".
  std::string description() const;
  // The JSON value of `aqua reverse`'s thrust_model: "force-map", "forward-model-map" (the
  // thrust map, its earlier name) or "thesis-law-2.29".
  std::string json_name() const;

 private:
  VehicleParameters parameters_;
  std::string name_;
  std::optional<PaddleForceMap> force_map_;
  std::optional<ThrustMap> thrust_map_;
};

// "aqua: warning: --force: the yaw moment is limited to ... of ... N m, ..." on stderr when the
// allocation's thrust floor scaled the yaw moment (allocation.hpp); nothing otherwise.
void warn_if_yaw_limited(const ForceAllocation& allocation);

// The names, for CLI11's IsMember check and the help text.
inline constexpr const char* reverse_model_help =
    "force-map (default: the forward model's mean force vector, fins' lift included, at P0; as "
    "the control loop), thrust-map (mean thrust along the thrust line, 2.27: right for surge "
    "only) or thesis-law (2.29)";

}  // namespace aqua::cli
