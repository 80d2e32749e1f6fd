// PID gains (3.5) from a YAML file, for gains other than the presets of pid.hpp:
//
//   format: aqua-pid-gains/1
//   base: model            # model (aqua_model_gains, the default) | simulation | experiment
//   Kd: {x: 24}            # a mapping overrides the named degrees of freedom of the base,
//   Kp: [6, 0.6, 0.24, 0.8, 1.2, 0.07]  # a list of six replaces them all
//   KI: {x: 0.5}           # x, y, z (N…/m) then roll, pitch, yaw (N m…/rad)
//
//   const PidGains g = load_pid_gains("surge-tuned.yaml");
//
// Errors are floquet::InputError naming the file, the line and the field ("gains.yaml:3: Kd.x:
// must be a finite number >= 0, got -1").
#pragma once

#include <filesystem>
#include <string>

#include "aqua/controllers/pid.hpp"

namespace aqua {

// `source` names the text in error messages (a path, or "<text>").
PidGains parse_pid_gains(const std::string& text, const std::string& source);
PidGains load_pid_gains(const std::filesystem::path& path);

}  // namespace aqua
