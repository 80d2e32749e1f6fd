// `aqua compare-controllers --maneuver NAME [--controllers LIST] [--json] [--plot FILE.png]
//  [--out-dir DIR]`: every controller on one maneuver, in the layout of the thesis's Table 4-3.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "aqua/closed_loop.hpp"
#include "aqua/tracking_metrics.hpp"
#include "commands.hpp"
#include "control_run.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "plot.hpp"
#include "thesis_settling_times.hpp"

namespace aqua::cli {
namespace {

struct CompareArguments {
  ControlRunArguments run;
  std::string controllers = "pid,mbl,mbnl,miac,floquet";
  std::string out_dir, plot;
  bool json = false;
};

// One controller's run; `failure` holds the reason when the run could not finish.
struct ControllerRun {
  std::string controller;
  std::optional<ClosedLoopResult> result;
  TrackingMetrics metrics;
  std::string failure;
};

std::vector<std::string> controller_list(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    const std::vector<std::string> known = controller_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw floquet::InputError(
          "", "--controllers",
          "unknown controller '" + name + "' (known: pid, mbl, mbnl, miac, floquet)");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw floquet::InputError("", "--controllers", "'" + name + "' given twice");
    names.push_back(name);
  }
  if (names.empty()) throw floquet::InputError("", "--controllers", "give at least one");
  return names;
}

void check_out_dir(const std::string& folder) {
  if (!folder.empty() && std::filesystem::exists(folder) && !std::filesystem::is_directory(folder))
    throw floquet::InputError(folder, "--out-dir", "exists and is not a folder");
}

std::string seconds_or_dash(const std::optional<double>& s) {
  if (!s) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", *s);
  return text;
}

void print_table(const Maneuver& maneuver, const std::vector<ControllerRun>& runs) {
  const std::string unit = tracked_unit(maneuver.tracked);
  std::printf("aqua compare-controllers: %s\n", maneuver.description.c_str());
  std::printf(
      "tracked %s, period-averaged; settling: 2 %% band of the step, from t = 0 "
      "(thesis: Table 4-3)\n",
      tracked_column(maneuver.tracked).c_str());
  std::printf("%-10s %12s %11s %14s %13s %13s  %s\n", "controller", "settling (s)", "thesis (s)",
              "overshoot (%)", ("RMS (" + unit + ")").c_str(), ("final (" + unit + ")").c_str(),
              "status");
  for (const ControllerRun& r : runs) {
    const std::string thesis = seconds_or_dash(thesis_settling_time(maneuver.name, r.controller));
    if (!r.result) {
      std::printf("%-10s %12s %11s %14s %13s %13s  failed: %s\n", r.controller.c_str(), "-",
                  thesis.c_str(), "-", "-", "-", r.failure.c_str());
      continue;
    }
    const TrackingMetrics& m = r.metrics;
    const std::string settling = maneuver.step_from == maneuver.step_to ? "-"
                                 : m.settling_time ? seconds_or_dash(m.settling_time)
                                                   : "never";
    std::printf("%-10s %12s %11s %14.2f %13.4g %13.4g  %s\n", r.controller.c_str(),
                settling.c_str(), thesis.c_str(), m.overshoot, m.rms_error, m.final_error,
                floquet::to_string(r.result->status).c_str());
  }
}

void print_json(const Maneuver& maneuver, const std::vector<ControllerRun>& runs) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  floquet::cli::JsonWriter w;
  w.begin_object();
  w.key("maneuver").value(maneuver.name);
  w.key("tracked").value(tracked_column(maneuver.tracked));
  w.key("runs").begin_array();
  for (const ControllerRun& r : runs) {
    w.begin_object();
    w.key("controller").value(r.controller);
    w.key("status").value(r.result ? floquet::to_string(r.result->status) : "failed");
    w.key("failure").value(r.failure);
    w.key("thesis_settling_time")
        .value(thesis_settling_time(maneuver.name, r.controller).value_or(none));
    if (r.result) write_metrics_json(w, r.metrics);
    w.key("warnings").begin_array();
    if (r.result)
      for (const std::string& warning : r.result->warnings)
        w.value(warning);
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.end_object();
  std::cout << w.str() << "\n";
}

// The CSVs into --out-dir (<controller>.csv) or scratch files, then the overlay plot.
void write_outputs(const CompareArguments& a, const Maneuver& maneuver,
                   const std::vector<ControllerRun>& runs) {
  if (a.out_dir.empty() && a.plot.empty()) return;
  std::error_code error;
  if (!a.out_dir.empty() && (std::filesystem::create_directories(a.out_dir, error), error))
    throw floquet::InputError(a.out_dir, "--out-dir", "cannot create the folder");
  std::vector<std::unique_ptr<ScratchFile>> scratch;
  std::vector<std::string> arguments;
  std::vector<floquet::cli::OutputFile> outputs;
  std::string labels;
  for (const ControllerRun& r : runs) {
    if (!r.result) continue;
    std::string csv;
    if (a.out_dir.empty()) {
      scratch.push_back(std::make_unique<ScratchFile>(".csv"));
      csv = scratch.back()->path().string();
    } else {
      csv = (std::filesystem::path(a.out_dir) / (r.controller + ".csv")).string();
    }
    outputs.push_back({csv, closed_loop_csv(*r.result), "--out-dir"});
    arguments.push_back(csv);
    labels += (labels.empty() ? "" : ",") + r.controller;
  }
  floquet::cli::write_outputs(outputs);  // every run's CSV, or none of them
  if (a.plot.empty() || arguments.empty()) return;
  arguments.insert(arguments.end(), {a.plot, "--tracked", tracked_column(maneuver.tracked),
                                     "--labels", labels, "--title", maneuver.name});
  floquet::cli::run_plot_script("plot_control.py", arguments);
}

int run(const CompareArguments& a) {
  check_control_run_arguments(a.run);
  check_out_dir(a.out_dir);
  if (!a.plot.empty()) floquet::cli::check_plot_path(a.plot);
  const VehicleParameters parameters = load(a.run.model);
  const Maneuver maneuver = chosen_maneuver(a.run, parameters);
  const ControllerSettings settings = controller_settings(a.run);
  std::vector<std::unique_ptr<Controller>> controllers;
  for (const std::string& name : controller_list(a.controllers))
    controllers.push_back(make_controller(name, parameters, settings));
  const std::optional<PaddleForceMap> map = control_force_map(parameters, a.run);  // one for all
  std::vector<ControllerRun> runs;
  for (const auto& controller : controllers) {
    ControllerRun r;
    r.controller = controller->name();
    try {
      r.result = fly(parameters, map, *controller, maneuver,
                     closed_loop_options(a.run, maneuver, r.controller + ": "));
      r.metrics = tracking_metrics(*r.result, maneuver);
    } catch (const floquet::NumericalError& e) {
      r.failure = e.what();
      std::cerr << "aqua: warning: " << r.controller << " failed: " << e.what() << "\n";
    }
    if (r.result)
      for (const std::string& warning : r.result->warnings)
        std::cerr << "aqua: warning: " << r.controller << ": " << warning << "\n";
    runs.push_back(std::move(r));
  }
  write_outputs(a, maneuver, runs);
  if (a.json)
    print_json(maneuver, runs);
  else
    print_table(maneuver, runs);
  const bool any = std::any_of(runs.begin(), runs.end(), [](const auto& r) { return r.result; });
  return any ? 0 : 1;
}

}  // namespace

Action add_compare_controllers_command(CLI::App& app) {
  auto arguments = std::make_shared<CompareArguments>();
  CompareArguments& a = *arguments;
  CLI::App* command = app.add_subcommand(
      "compare-controllers",
      "fly one maneuver under several controllers and tabulate the tracking (thesis Table 4-3)");
  command->add_option("--maneuver", a.run.maneuver, "a thesis maneuver (see aqua control --help)");
  command->add_option("--reference", a.run.reference, "or a reference CSV");
  command->add_option("--controllers", a.controllers, "comma-separated list")
      ->capture_default_str();
  add_control_run_options(*command, a.run);
  command->add_option("--out-dir", a.out_dir, "write each run's CSV as DIR/<controller>.csv");
  command->add_flag("--json", a.json, "machine-readable table on standard output");
  command->add_option("--plot", a.plot, "overlay the runs (PNG)");
  return [arguments] { return run(*arguments); };
}

}  // namespace aqua::cli
