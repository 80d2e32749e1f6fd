// `floquet chart MODEL --vary NAME=START:STOP:COUNT [--vary …] [--set NAME=VALUE] [--tol T]
//  [--threads N] [--method M] --out CHART.csv [--plot CHART.png]`
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "distributed_chart.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/chart.hpp"
#include "floquet/errors.hpp"
#include "floquet/parametric_model.hpp"
#include "output_files.hpp"
#include "plot.hpp"
#include "progress_bar.hpp"

namespace floquet::cli {
namespace {

struct ChartArguments {
  std::string model;
  std::vector<std::string> vary, set;
  double tolerance = 1e-10;
  int max_steps = 1 << 16;
  int threads = 0;
  std::string method = "magnus6";
  std::string out, plot;
};

double parse_number(const std::string& text, const std::string& spec) {
  double value = 0.0;
  std::string why;
  if (!read_number(text, value, why)) throw InputError("", "--vary", why + " (in '" + spec + "')");
  return value;
}

// NAME=START:STOP:COUNT
ChartAxis parse_axis(const std::string& spec) {
  const auto equals = spec.find('=');
  const auto c1 = spec.find(':', equals == std::string::npos ? 0 : equals);
  const auto c2 = c1 == std::string::npos ? c1 : spec.find(':', c1 + 1);
  if (equals == std::string::npos || equals == 0 || c1 == std::string::npos ||
      c2 == std::string::npos || spec.find(':', c2 + 1) != std::string::npos)
    throw InputError("", "--vary", "expected NAME=START:STOP:COUNT, got '" + spec + "'");
  ChartAxis axis;
  axis.name = spec.substr(0, equals);
  axis.start = parse_number(spec.substr(equals + 1, c1 - equals - 1), spec);
  axis.stop = parse_number(spec.substr(c1 + 1, c2 - c1 - 1), spec);
  const double count = parse_number(spec.substr(c2 + 1), spec);
  if (count != std::floor(count) || count < 1 || count > 100000)
    throw InputError("", "--vary", "COUNT in '" + spec + "' must be a whole number 1..100000");
  axis.count = static_cast<int>(count);
  return axis;
}

ChartOptions chart_options(const ChartArguments& a) {
  ChartOptions options;
  options.exponents.stepping.rule = parse_step_rule(a.method);
  options.exponents.tolerance = a.tolerance;
  options.exponents.max_steps = a.max_steps;
  options.threads = a.threads;
  return options;
}

int run(const ChartArguments& a) {
  if (!a.plot.empty()) check_plot_path(a.plot);
  const ParametricModel model = load_parametric_model(a.model);
  const std::vector<double> base = apply_settings(model, a.set);
  std::vector<ChartAxis> axes;
  std::vector<std::size_t> varied;
  for (const std::string& spec : a.vary) {
    axes.push_back(parse_axis(spec));
    varied.push_back(model.index_of(axes.back().name));
  }
  const ModelAtParameters model_at = [&](const std::vector<double>& values) {
    std::vector<double> all = base;
    for (std::size_t k = 0; k < varied.size(); ++k)
      all[varied[k]] = values[k];
    return model.instantiate(all).A;
  };
  ChartOptions options = chart_options(a);
  ProgressBar bar("chart", "points");
  options.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  Chart chart;
  if (launched_by_mpi()) {
    bool failed = false;
    std::optional<Chart> whole = distributed_chart(model_at, axes, options, failed);
    if (failed) return 1;
    if (!whole) return 0;  // not rank 0: rank 0 writes the output
    chart = std::move(*whole);
  } else {
    chart = compute_chart(model_at, axes, options);
  }
  write_outputs({{a.out, chart_csv(chart), "--out"}});
  if (!a.plot.empty()) run_plot_script("plot_chart.py", {a.out, a.plot});
  std::cout << "chart of " << a.model << ": " << chart.brief_report() << "; written to " << a.out
            << (a.plot.empty() ? "" : " and " + a.plot) << "\n";
  for (const std::string& warning : chart.warnings)
    std::cerr << "floquet: warning: " << warning << "\n";
  return 0;
}

}  // namespace

Action add_chart_command(CLI::App& app) {
  auto args = std::make_shared<ChartArguments>();
  CLI::App* sub = app.add_subcommand(
      "chart", "stability chart: Poincaré exponents over a grid of one or two model parameters");
  sub->add_option("MODEL", args->model, "parametric model file (floquet-model/1 with parameters)")
      ->required();
  sub->add_option("--vary", args->vary,
                  "NAME=START:STOP:COUNT, COUNT points with both ends included; once or twice "
                  "(the first parameter varies slowest in the CSV)")
      ->required()
      ->expected(1, 2)
      ->take_all();
  sub->add_option("--set", args->set, "NAME=VALUE for a parameter that is not varied");
  sub->add_option("--tol", args->tolerance, "relative tolerance of every point's exponents")
      ->capture_default_str();
  sub->add_option("--max-steps", args->max_steps, "cap of the automatic step count per point")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "points computed at once; 0 = all cores")
      ->capture_default_str();
  sub->add_option("--method", args->method, "step rule (as for 'floquet exponents')")
      ->capture_default_str();
  sub->add_option("--out", args->out,
                  "chart CSV: the varied parameters, max_real_exponent (1/s), spectral_radius, "
                  "stability, steps, error_estimate (written whole or not at all)")
      ->required();
  sub->add_option("--plot", args->plot, "also draw the chart (PNG, matplotlib)");
  return [args]() { return run(*args); };
}

}  // namespace floquet::cli
