#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/linearize.hpp"
#include "floquet/model_file.hpp"
#include "floquet/nonlinear_model_file.hpp"
#include "json_values.hpp"
#include "output_files.hpp"

namespace floquet::cli {
namespace {

struct LinearizeArguments {
  std::string model;
  std::string out;
  std::string report;
  std::string jacobian = "central";  // central | averaged-perturbation
  int phases = 24;
  int harmonics = 4;
  double fit_tolerance = 1e-3;  // on A_fit_residual and B_fit_residual
  int max_phases = 1024;
};

// Phases and harmonics doubled from the given ones until both fit residuals meet
// --fit-tol (the residual measures what the kept harmonics miss at the sample phases); a fit that
// still misses at --max-phases is a numerical failure. Updates args->phases/harmonics to the
// values used (the report records them).
Linearization linearize_to_tolerance(const NonlinearModel& nonlinear, LinearizationOptions options,
                                     LinearizeArguments& args) {
  for (;;) {
    Linearization r;
    try {
      r = linearize(nonlinear.system, nonlinear.guess, options);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string("linearize: ") + e.what());
    }
    args.phases = options.phases;
    args.harmonics = options.harmonics;
    const double residual = std::max(r.A_fit_residual, r.B_fit_residual);
    if (residual <= args.fit_tolerance) return r;
    if (2 * options.phases > args.max_phases)
      throw NumericalError("linearize: the fit residual " + format_number(residual) +
                           " is above --fit-tol " + format_number(args.fit_tolerance) + " with " +
                           std::to_string(options.phases) + " phases and " +
                           std::to_string(options.harmonics) + " harmonics (--max-phases " +
                           std::to_string(args.max_phases) + "); raise --max-phases or --fit-tol");
    options.progress("fit residual " + format_number(residual) + " above --fit-tol " +
                     format_number(args.fit_tolerance) + ": doubling phases and harmonics");
    options.phases *= 2;
    options.harmonics = std::max(1, 2 * options.harmonics);
  }
}

std::string report_json(const NonlinearModel& model, const Linearization& r,
                        const LinearizeArguments& args) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("jacobian").value(args.jacobian);
  w.key("phases").value(args.phases);
  w.key("harmonics").value(args.harmonics);
  w.key("steady_state").begin_object();
  w.key("residual").value(r.steady_state.residual);
  w.key("newton_iterations").value(r.steady_state.newton_iterations);
  const Eigen::VectorXd& x0 = r.steady_state.initial_state;
  w.key("initial_state").inline_array(x0.data(), static_cast<std::size_t>(x0.size()));
  w.end_object();
  w.key("A_mean");
  write_matrix(w, r.A_mean);
  w.key("A_rms");
  write_matrix(w, r.A_rms);
  w.key("A_fit_residual").value(r.A_fit_residual);
  w.key("B_fit_residual").value(r.B_fit_residual);
  w.key("aliasing_change").value(r.aliasing_change);
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace

Action add_linearize_command(CLI::App& app) {
  auto args = std::make_shared<LinearizeArguments>();
  CLI::App* sub = app.add_subcommand(
      "linearize",
      "linear time-periodic model of a nonlinear periodic system about its periodic steady state");
  sub->add_option("NONLINEAR", args->model, "nonlinear model file (floquet-nonlinear/1)")
      ->required();
  sub->add_option("--out", args->out, "output model file (floquet-model/1)")->required();
  sub->add_option("--phases", args->phases, "Jacobians at N phases over one period")
      ->check(floquet::cli::positive_number);
  sub->add_option("--harmonics", args->harmonics, "highest harmonic order kept in A(t) and B(t)")
      ->check(floquet::cli::non_negative_number);
  // The Jacobian method is --jacobian (--method means the step rule in every other command).
  // It was `--method central|thesis` before; neither the old option nor the value `thesis` is
  // accepted any more (docs/nonlinear-model-format.md).
  sub->add_option("--jacobian", args->jacobian,
                  "Jacobian method: central (central differences, default) or "
                  "averaged-perturbation (the thesis's one-sided finite perturbation of 10 % of "
                  "the orbit mean, eqs. 2.35-2.36)")
      ->check(CLI::IsMember({"central", "averaged-perturbation"}));
  sub->add_option("--report", args->report,
                  "JSON report: steady state, A mean and RMS, fit residuals, aliasing");
  sub->add_option("--fit-tol", args->fit_tolerance,
                  "largest fit residual of A(t) and B(t) accepted; above it --phases and "
                  "--harmonics are doubled until it is met")
      ->check(floquet::cli::positive_number);
  sub->add_option("--max-phases", args->max_phases,
                  "cap of the automatic doubling of --phases (a fit still above --fit-tol there "
                  "exits 1)")
      ->check(floquet::cli::positive_number);
  return [args]() {
    require_distinct_outputs({{"--out", args->out}, {"--report", args->report}});
    const NonlinearModel nonlinear = load_nonlinear_model(args->model);
    LinearizationOptions options;
    options.phases = args->phases;
    options.harmonics = args->harmonics;
    options.method = args->jacobian == "averaged-perturbation"
                         ? JacobianMethod::averaged_perturbation
                         : JacobianMethod::central;
    options.progress = [](const std::string& line) { std::cerr << "linearize: " << line << "\n"; };
    const Linearization r = linearize_to_tolerance(nonlinear, options, *args);
    Model model;
    model.name = nonlinear.name.empty() ? "linearized" : nonlinear.name + " (linearized)";
    model.period = nonlinear.period;
    model.omega = nonlinear.omega;
    model.states = nonlinear.states;
    model.inputs = nonlinear.inputs;
    model.A = r.A;
    if (!nonlinear.inputs.empty()) model.B = r.B;
    std::vector<OutputFile> outputs{{args->out, format_model(model), "--out"}};
    if (!args->report.empty())
      outputs.push_back({args->report, report_json(nonlinear, r, *args), "--report"});
    write_outputs(outputs);
    std::cout << "linearized " << (nonlinear.name.empty() ? args->model : nonlinear.name)
              << ": steady-state residual " << r.steady_state.residual << " after "
              << r.steady_state.newton_iterations << " Newton iterations, A fit residual "
              << r.A_fit_residual << ", aliasing change " << r.aliasing_change << "; written to "
              << args->out << "\n";
    for (const std::string& warning : r.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return 0;
  };
}

}  // namespace floquet::cli
