// `aqua control --controller NAME (--maneuver NAME | --reference FILE) [--out RUN.csv] [--json]
//  [--plot RUN.png] …`: one closed-loop run (thesis Fig. 4-1) and its tracking metrics.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "aqua/closed_loop.hpp"
#include "aqua/tracking_metrics.hpp"
#include "commands.hpp"
#include "control_run.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "plot.hpp"

namespace aqua::cli {
namespace {

struct ControlArguments {
  ControlRunArguments run;
  std::string controller;
  std::string out, plot;
  bool json = false;
};

void print_json(const ControlArguments& a, const ClosedLoopResult& r, const TrackingMetrics& m) {
  floquet::cli::JsonWriter w;
  w.begin_object();
  w.key("controller").value(r.controller);
  w.key("maneuver").value(r.maneuver);
  w.key("status").value(floquet::to_string(r.status));
  w.key("warnings").begin_array();
  for (const std::string& warning : r.warnings)
    w.value(warning);
  w.end_array();
  w.key("duration").value(r.simulation.samples.empty() ? 0.0 : r.simulation.samples.back().t);
  w.key("updates").value(static_cast<long long>(r.updates.size()));
  write_metrics_json(w, m);
  w.key("diagnostics").begin_object();
  if (!r.updates.empty())
    for (std::size_t k = 0; k < r.diagnostic_names.size(); ++k)
      w.key(r.diagnostic_names[k]).value(r.updates.back().diagnostics.at(k));
  w.end_object();
  w.key("out").value(a.out);
  w.end_object();
  std::cout << w.str() << "\n";
}

void print_text(const ControlArguments& a, const Maneuver& maneuver, const ClosedLoopResult& r,
                const TrackingMetrics& m) {
  const std::string unit = tracked_unit(maneuver.tracked);
  std::printf("aqua control: %s on %s: %s\n", r.controller.c_str(), maneuver.description.c_str(),
              r.brief_report().c_str());
  std::printf(
      "tracked %s (period-averaged): settling %s, overshoot %.2f %%, RMS error %.4g %s, "
      "final error %.4g %s\n",
      tracked_column(maneuver.tracked).c_str(), settling_text(m.settling_time, maneuver).c_str(),
      m.overshoot, m.rms_error, unit.c_str(), m.final_error, unit.c_str());
  std::printf("largest translational force %.4g N; largest heading error %.4g rad\n", m.max_force,
              m.max_heading_error);
  if (m.peak_deviation)
    std::printf("current: peak deviation %.4g %s, recovery %s\n", *m.peak_deviation, unit.c_str(),
                m.recovery_time ? (floquet::format_number(*m.recovery_time, 4) + " s").c_str()
                                : "not within the run");
  if (!a.out.empty())
    std::printf("run: %s (%zu rows)\n", a.out.c_str(), r.simulation.samples.size());
  if (!a.plot.empty()) std::printf("plot: %s\n", a.plot.c_str());
}

// Writes the CSV (--out, or a scratch file for --plot alone) and the plot.
void write_outputs(const ControlArguments& a, const Maneuver& maneuver, const ClosedLoopResult& r) {
  if (a.out.empty() && a.plot.empty()) return;
  std::unique_ptr<ScratchFile> scratch;
  if (a.out.empty()) scratch = std::make_unique<ScratchFile>(".csv");
  const std::string csv = a.out.empty() ? scratch->path().string() : a.out;
  floquet::cli::write_outputs({{csv, closed_loop_csv(r), "--out"}});
  if (!a.plot.empty())
    floquet::cli::run_plot_script(
        "plot_control.py", {csv, a.plot, "--tracked", tracked_column(maneuver.tracked), "--labels",
                            r.controller, "--title", r.controller + " on " + maneuver.name});
}

int run(const ControlArguments& a) {
  check_control_run_arguments(a.run);
  if (!a.plot.empty()) floquet::cli::check_plot_path(a.plot);
  const VehicleParameters parameters = load(a.run.model);
  const Maneuver maneuver = chosen_maneuver(a.run, parameters);
  const std::unique_ptr<Controller> controller =
      make_controller(a.controller, parameters, controller_settings(a.run));
  const std::optional<PaddleForceMap> map = control_force_map(parameters, a.run);
  const ClosedLoopResult r =
      fly(parameters, map, *controller, maneuver, closed_loop_options(a.run, maneuver, ""));
  const TrackingMetrics m = tracking_metrics(r, maneuver);
  write_outputs(a, maneuver, r);
  if (a.json)
    print_json(a, r, m);
  else
    print_text(a, maneuver, r, m);
  for (const std::string& warning : r.warnings)
    std::cerr << "aqua: warning: " << warning << "\n";
  return 0;
}

}  // namespace

Action add_control_command(CLI::App& app) {
  auto arguments = std::make_shared<ControlArguments>();
  ControlArguments& a = *arguments;
  CLI::App* command = app.add_subcommand(
      "control", "fly a maneuver under a trajectory-tracking controller (thesis ch. 3-4)");
  command
      ->add_option("--controller", a.controller,
                   "pid (3.5), mbl (3.9), mbnl (3.12), miac (3.4) or floquet (3.5)")
      ->required()
      ->check(CLI::IsMember(controller_names()));
  command->add_option("--maneuver", a.run.maneuver,
                      "a thesis maneuver: surge-step, surge-parabolic, surge-sine, roll-ramps, "
                      "roll-sine, roll-step, pitch-pulses, pitch-sine, surge-current");
  command->add_option("--reference", a.run.reference,
                      "a reference CSV (t and any of u_d..r_d, x_d..psi_d; "
                      "examples/references/surge-ramp.csv)");
  add_control_run_options(*command, a.run);
  command->add_option("--out", a.out,
                      "run CSV: state, reference, commanded force, paddle commands, diagnostics");
  command->add_flag("--json", a.json, "machine-readable summary on standard output");
  command->add_option(
      "--plot", a.plot,
      "also draw the tracked variable, its reference, the error and the force (PNG)");
  return [arguments] { return run(*arguments); };
}

}  // namespace aqua::cli
