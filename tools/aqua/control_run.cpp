#include "control_run.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>

#include "aqua/controllers/pid_gains_file.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace aqua::cli {

void add_control_run_options(CLI::App& command, ControlRunArguments& a) {
  add_model_options(command, a.model);
  command.add_option("--duration", a.duration, "simulated time (s; default: the maneuver's)");
  command
      .add_option("--update-interval", a.update_interval,
                  "control update period (s; the thesis's 0.05 s)")
      ->capture_default_str();
  command.add_flag("--ideal-force", a.ideal_force,
                   "apply the commanded force directly to the body (no paddles, no reverse "
                   "model; for debugging a controller)");
  command.add_option("--pid-gains", a.pid_gains,
                     "model (thesis Table 4-2 retuned for this vehicle model, default), simulation "
                     "(Table 4-2 as printed; unstable through our paddles), experiment (Table "
                     "4-5: attitude only, no integral) or a gains file (format "
                     "aqua-pid-gains/1; ./model for a file named like a preset)");
  command
      .add_option("--miac-law", a.miac_law,
                  "paddles (default: (4.5) about the linearization's trim, its model term on "
                  "the surge row only, adaptive gains 0.01 x the tuned ones) or thesis ((4.5) "
                  "as printed: absolute, all six rows, tuned gains; unstable through our "
                  "paddles)")
      ->check(CLI::IsMember({"paddles", "thesis"}));
}

void check_control_run_arguments(const ControlRunArguments& a) {
  using floquet::InputError;
  if (!std::isfinite(a.duration) || a.duration < 0.0)
    throw InputError("", "--duration", "must be a finite number > 0 (s)");
  if (!std::isfinite(a.update_interval) || a.update_interval <= 0.0)
    throw InputError("", "--update-interval", "must be a finite number > 0 (s)");
}

Maneuver chosen_maneuver(const ControlRunArguments& a, const VehicleParameters& parameters) {
  if (a.maneuver.empty() == a.reference.empty())
    throw floquet::InputError("", "--maneuver/--reference", "give exactly one of them");
  return a.maneuver.empty() ? load_reference(a.reference) : make_maneuver(a.maneuver, parameters);
}

PidGains chosen_pid_gains(const std::string& choice) {
  if (const std::optional<PidGains> preset = pid_gains_preset(choice)) return *preset;
  std::error_code error;
  if (!std::filesystem::is_regular_file(choice, error))
    throw floquet::InputError(
        "", "--pid-gains",
        "'" + choice + "' is neither a preset (" + pid_gains_preset_names() + ") nor a gains file");
  return load_pid_gains(choice);
}

ControllerSettings controller_settings(const ControlRunArguments& a) {
  ControllerSettings s;
  s.gains = chosen_pid_gains(a.pid_gains);
  s.miac_law = a.miac_law;
  s.linear.model = a.model;
  return s;
}

ClosedLoopOptions closed_loop_options(const ControlRunArguments& a, const Maneuver& maneuver,
                                      const std::string& tag) {
  ClosedLoopOptions o;
  const std::string of =
      " of " + floquet::format_number(a.duration > 0.0 ? a.duration : maneuver.duration, 6);
  o.duration = a.duration;
  o.update_interval = a.update_interval;
  o.ideal_force = a.ideal_force;
  o.simulation.paddle = paddle_options(a.model);
  o.simulation.motor = motor_model(a.model);
  o.progress = [tag, of](const std::string& line) {
    std::cerr << "aqua: " << tag << line << of << "\n";
  };
  return o;
}

std::optional<PaddleForceMap> control_force_map(const VehicleParameters& parameters,
                                                const ControlRunArguments& a) {
  if (a.ideal_force) return std::nullopt;
  PaddleForceMapOptions options;
  options.paddle.motor = motor_model(a.model);
  return PaddleForceMap(parameters, options);
}

ClosedLoopResult fly(const VehicleParameters& parameters, const std::optional<PaddleForceMap>& map,
                     const Controller& controller, const Maneuver& maneuver,
                     const ClosedLoopOptions& options) {
  return map ? run_closed_loop(parameters, *map, controller, maneuver, options)
             : run_closed_loop(parameters, controller, maneuver, options);
}

void write_metrics_json(floquet::cli::JsonWriter& w, const TrackingMetrics& m) {
  const double none = std::numeric_limits<double>::quiet_NaN();  // written as null
  w.key("settling_time").value(m.settling_time.value_or(none));
  w.key("overshoot").value(m.overshoot);
  w.key("rms_error").value(m.rms_error);
  w.key("final_error").value(m.final_error);
  w.key("max_force").value(m.max_force);
  w.key("max_heading_error").value(m.max_heading_error);
  w.key("peak_deviation").value(m.peak_deviation.value_or(none));
  w.key("recovery_time").value(m.recovery_time.value_or(none));
}

std::string tracked_column(int tracked) {
  static constexpr const char* names[12] = {"X", "Y", "Z", "phi", "theta", "psi",
                                            "u", "v", "w", "p",   "q",     "r"};
  return tracked >= 0 && tracked < 12 ? names[tracked] : "?";
}

std::string tracked_unit(int tracked) {
  return tracked < 3 ? "m" : tracked < 6 ? "rad" : tracked < 9 ? "m/s" : "rad/s";
}

std::string settling_text(const std::optional<double>& seconds, const Maneuver& maneuver) {
  if (maneuver.step_from == maneuver.step_to) return "-";
  if (!seconds) return "never";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", *seconds);
  return text;
}

ScratchFile::ScratchFile(const std::string& suffix) {
  std::string pattern = (std::filesystem::temp_directory_path() / "aqua-XXXXXX").string() + suffix;
  const int fd = ::mkstemps(pattern.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw floquet::NumericalError("cannot create a temporary file in " + pattern);
  ::close(fd);
  path_ = pattern;
}

ScratchFile::~ScratchFile() {
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

}  // namespace aqua::cli
