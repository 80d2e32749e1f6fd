// The settling times the thesis reports, for `aqua compare-controllers` to print beside ours.
// Source: the thesis "Modeling and Control of a Biomimetic Underwater Vehicle" (the Aqua vehicle),
// Table 4-3 "Settling time for the constant speed maneuver" (the surge step of Fig. 4-9, 2 % band,
// MATLAB lsiminfo): PID 15 s, MBNL 15 s, Adaptive (MIAC) 4.5 s, Floquet 1.4 s. MBL is not in the
// table: §4.3.1 reports that it "fails to accelerate or even to maintain the speed constant".
#pragma once

#include <optional>
#include <string>

namespace aqua::cli {

// The thesis's settling time of `controller` on `maneuver` (s); nullopt where it gives none.
inline std::optional<double> thesis_settling_time(const std::string& maneuver,
                                                  const std::string& controller) {
  if (maneuver != "surge-step") return std::nullopt;
  if (controller == "pid" || controller == "mbnl") return 15.0;
  if (controller == "miac") return 4.5;
  if (controller == "floquet") return 1.4;
  return std::nullopt;
}

}  // namespace aqua::cli
