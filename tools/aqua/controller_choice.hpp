// The controllers of `aqua control` and `aqua compare-controllers` by name (thesis ch. 3):
// pid (3.5), mbl (3.9), mbnl (3.12), miac (§3.4) and floquet (§3.5).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aqua/controllers/controller.hpp"
#include "aqua/controllers/miac.hpp"
#include "aqua/controllers/pid.hpp"
#include "aqua/params.hpp"
#include "vehicle_linear_model.hpp"

namespace aqua::cli {

// What the factory needs beyond the vehicle parameters. The MIAC and Floquet controllers are
// designed on the linear periodic model of the straight swim; `linear` says how to make it
// (linearize_vehicle at `linear.speed`, 0.5 m/s as in the thesis's §4.1.3–4.1.4), so a factory
// can build it only when one of them is asked for.
struct ControllerSettings {
  PidGains gains =
      aqua_model_gains();  // Table 4-2 retuned (--pid-gains model|simulation|experiment)
  // The MIAC's law (--miac-law): "paddles" (miac_paddle_loop_options about the linearization's
  // trim) or "thesis" ((4.5) as printed, MiacOptions{}); its PID part is `gains`.
  std::string miac_law = "paddles";
  LinearModelArguments linear = [] {
    LinearModelArguments a;
    a.speed = 0.5;
    return a;
  }();
  // The linearization, made on first use and shared by every controller made with these
  // settings (compare-controllers makes MIAC and Floquet from one).
  struct LinearModelCache {
    std::optional<VehicleLinearization> value;
  };
  std::shared_ptr<LinearModelCache> linear_cache = std::make_shared<LinearModelCache>();
  const VehicleLinearization& linearization() const;
};

// "pid", "mbl", "mbnl", "miac", "floquet" (the order of the thesis's Table 4-3, MBL after PID).
std::vector<std::string> controller_names();

// Throws floquet::InputError("", "--controller", ...) for an unknown name.
std::unique_ptr<Controller> make_controller(const std::string& name,
                                            const VehicleParameters& parameters,
                                            const ControllerSettings& settings);

}  // namespace aqua::cli
