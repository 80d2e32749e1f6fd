// The pieces `aqua control` and `aqua compare-controllers` share: the run options, the thrust map,
// the maneuver choice, the metrics in JSON and the column a run's plot shows.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "aqua/closed_loop.hpp"
#include "aqua/maneuvers.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/tracking_metrics.hpp"
#include "commands.hpp"
#include "controller_choice.hpp"
#include "json_writer.hpp"

namespace aqua::cli {

struct ControlRunArguments {
  ModelOptions model;
  std::string maneuver;           // --maneuver NAME
  std::string reference;          // --reference FILE
  double duration = 0.0;          // 0: the maneuver's own (s)
  double update_interval = 0.05;  // (s), §4.1
  bool ideal_force = false;       // f straight to the body
  // model (Table 4-2 retuned for our vehicle model, aqua_model_gains) | simulation (Table 4-2) |
  // experiment (Table 4-5) | a gains file (pid_gains_file.hpp)
  std::string pid_gains = "model";
  // paddles (miac_paddle_loop_options: about the trim, the model term on the surge row,
  // Γ × 0.01) | thesis
  // ((4.5) on all six rows with the tuned Γ)
  std::string miac_law = "paddles";
};

// --duration, --update-interval, --ideal-force, --pid-gains and the model options.
void add_control_run_options(CLI::App& command, ControlRunArguments& arguments);

// InputError naming the option for a bad duration or update interval.
void check_control_run_arguments(const ControlRunArguments& arguments);

// --maneuver NAME or --reference FILE (exactly one).
Maneuver chosen_maneuver(const ControlRunArguments& arguments, const VehicleParameters& parameters);

// --pid-gains: a preset by name, else a gains file (InputError naming the option when it is
// neither, or naming the file and field when the file is malformed).
PidGains chosen_pid_gains(const std::string& choice);

ControllerSettings controller_settings(const ControlRunArguments& arguments);

// The closed loop's options; progress lines on stderr as "aqua: <tag>t = 5 s of 30".
ClosedLoopOptions closed_loop_options(const ControlRunArguments& arguments,
                                      const Maneuver& maneuver, const std::string& tag);

// The reverse model's force map for the chosen motor (built once, ~2 s); none in ideal-force
// mode, which needs no paddles.
std::optional<PaddleForceMap> control_force_map(const VehicleParameters& parameters,
                                                const ControlRunArguments& arguments);

// run_closed_loop on the map, or without one in ideal-force mode.
ClosedLoopResult fly(const VehicleParameters& parameters, const std::optional<PaddleForceMap>& map,
                     const Controller& controller, const Maneuver& maneuver,
                     const ClosedLoopOptions& options);

// settling_time (null if none), overshoot, rms_error, final_error, max_force, max_heading_error,
// peak_deviation, recovery_time (null if none).
void write_metrics_json(floquet::cli::JsonWriter& w, const TrackingMetrics& metrics);

// The run CSV's column of a VehicleState index ("u", "phi", …) and its unit ("m/s", "rad", …).
std::string tracked_column(int tracked);
std::string tracked_unit(int tracked);

// "12.3 s" or "never" (or "-" without a step).
std::string settling_text(const std::optional<double>& seconds, const Maneuver& maneuver);

// A temporary file for a run CSV that is plotted but not kept; removed by the destructor.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& suffix);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace aqua::cli
