#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/model_file.hpp"
#include "json_values.hpp"
#include "leading_exponents_output.hpp"
#include "model_settings.hpp"
#include "plot.hpp"
#include "unconverged.hpp"

namespace floquet::cli {
namespace {

struct ExponentsArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  int steps = 0;
  double tolerance = 1e-10;
  double marginal_tolerance = ExponentOptions{}.marginal_tolerance;
  int max_steps = 1 << 16;
  std::string method = "magnus6";
  bool json = false;
  std::string plot;  // --plot MULT.png, empty when not asked for
  bool allow_unconverged = false;
  int leading = 0;   // --leading K: the sparse route
  int subspace = 0;  // --subspace M
  int initial_steps = 0;
  std::string route = "auto";  // --route
  int harmonics = 0;           // --harmonics (Hill)
  bool tolerance_given = false, max_steps_given = false;
  double shift = std::numeric_limits<double>::quiet_NaN();  // --shift (Hill)
};

// |Θ| = exp(Re ln Θ), written in scientific form when it is far from 1.
std::string modulus_text(double log_modulus) {
  char buffer[64];
  if (std::abs(log_modulus) > 700) {
    // Beyond the double range: mantissa and decimal exponent from the logarithm.
    const double log10_value = log_modulus / std::log(10.0);
    const double e = std::floor(log10_value);
    std::snprintf(buffer, sizeof buffer, "%.6fe%+.0f", std::pow(10.0, log10_value - e), e);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.10g", std::exp(log_modulus));
  }
  return buffer;
}

void print_table(const Model& model, const ExponentResult& r, double tolerance) {
  std::printf("model: %s (n = %ld, period = %.10g s)\n",
              model.name.empty() ? "(unnamed)" : model.name.c_str(), static_cast<long>(r.dimension),
              r.period);
  std::printf("method: %s, steps: %d, error estimate: %.2e (tolerance %.1e)%s\n\n",
              to_string(r.rule).c_str(), r.steps, r.error_estimate, tolerance,
              r.converged() ? "" : "  NOT CONVERGED");
  std::printf("  %3s  %-36s %-18s %-40s %s\n", "#", "multiplier", "|multiplier|", "exponent (1/s)",
              "verdict");
  for (Eigen::Index i = 0; i < r.exponents.size(); ++i) {
    const std::string multiplier = std::abs(r.log_multipliers[i].real()) > 700
                                       ? "(beyond double range, see exponent)"
                                       : complex_text(r.multipliers[i], 12);
    std::printf("  %3ld  %-36s %-18s %-40s %s\n", static_cast<long>(i + 1), multiplier.c_str(),
                modulus_text(r.log_multipliers[i].real()).c_str(),
                complex_text(r.exponents[i], 14).c_str(), to_string(r.verdicts[i]).c_str());
  }
  std::printf(
      "\nLiouville check: sum of exponents %.12g, mean trace of A %.12g (difference %.1e)\n",
      r.sum_exponents, r.mean_trace, std::abs(r.sum_exponents - r.mean_trace));
  std::printf("stability: %s\n", to_string(r.stability).c_str());
}

std::string exponents_json(const Model& model, const ExponentResult& r, double tolerance) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("n").value(static_cast<long long>(r.dimension));
  w.key("period").value(r.period);
  w.key("method").value(to_string(r.rule));
  w.key("steps").value(r.steps);
  w.key("error_estimate").value(r.error_estimate);
  w.key("absolute_error_estimate").value(r.absolute_error_estimate);
  w.key("tolerance").value(tolerance);
  w.key("converged").value(r.converged());
  w.key("multipliers");
  write_complex_list(w, r.multipliers);
  w.key("log_multipliers");
  write_complex_list(w, r.log_multipliers);
  w.key("exponents");
  write_complex_list(w, r.exponents);
  w.key("verdicts").begin_array();
  for (Stability v : r.verdicts)
    w.value(to_string(v));
  w.end_array();
  w.key("stability").value(to_string(r.stability));
  w.key("liouville").begin_object();
  w.key("sum_exponents").value(r.sum_exponents);
  w.key("mean_trace").value(r.mean_trace);
  w.end_object();
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

// A temporary file holding `content`, removed when the object goes out of scope.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& stem, const std::string& content) {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0)
      throw NumericalError("plot: cannot create a temporary file: " +
                           std::string(std::strerror(errno)));
    path_ = pattern;
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fd);
        fail();
      }
      written += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) fail();
  }
  ~TemporaryFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  // The destructor does not run when the constructor throws: remove the file here.
  [[noreturn]] void fail() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    throw NumericalError("plot: cannot write the temporary file " + path_);
  }
  std::string path_;
};

// --method hill: the harmonic-balance cross-check, on the model read sparse.
int run_hill_route(const ExponentsArguments& args) {
  if (!args.settings.empty())
    throw InputError("", "--set", "not with --method hill, which reads a model at its defaults");
  if (!args.plot.empty()) throw InputError("", "--plot", "not available with --method hill");
  if (args.steps > 0) throw InputError("", "--steps", "not with --method hill (no time steps)");
  if (args.initial_steps > 0 || args.max_steps_given)
    throw InputError("", args.initial_steps > 0 ? "--initial-steps" : "--max-steps",
                     "not with --method hill (no time steps; --harmonics sets its truncation)");
  if (args.route != "auto")
    throw InputError("", "--route", "not with --method hill (the routes step the monodromy)");
  HillRequest request;
  request.count = args.leading;
  request.harmonics = args.harmonics;
  request.subspace = args.subspace;
  request.shift = args.shift;
  // The Hill route's spectral accuracy levels off near 1e-12 (the eigenproblem's conditioning),
  // so its tolerance is not the monodromy routes' 1e-10 unless asked for.
  request.tolerance = args.tolerance_given ? args.tolerance : 1e-8;
  request.json = args.json;
  request.allow_unconverged = args.allow_unconverged;
  return run_hill_exponents(load_sparse_model(args.model), request);
}

// --leading K, or a model too large for the dense route.
int run_sparse_route(const ExponentsArguments& args, std::optional<SparseModel> model) {
  if (!args.settings.empty())
    throw InputError("", "--set",
                     "not with the sparse route (--leading), which reads a parametric model at "
                     "its defaults");
  if (!args.plot.empty()) throw InputError("", "--plot", "not available with the sparse route");
  if (args.method != "magnus6")
    throw InputError("", "--method",
                     "the sparse route has its own rules (see --route); leave --method out");
  if (!model) model = load_sparse_model(args.model);
  LeadingRequest request;
  if (args.leading > 0) {
    request.count = args.leading;
  } else {
    std::fprintf(stderr,
                 "floquet: n = %ld: the %d leading exponents by the sparse route (the dense "
                 "route would need %.0f MB per step factor); --leading K to choose K\n",
                 static_cast<long>(model->A.rows()), request.count,
                 8e-6 * static_cast<double>(model->A.rows()) * model->A.rows());
  }
  request.tolerance = args.tolerance;
  request.subspace = args.subspace;
  request.initial_steps = args.initial_steps;
  request.steps = args.steps;
  // The sparse route's own default cap (2^14 steps) unless --max-steps was given.
  request.max_steps = args.max_steps_given ? args.max_steps : 1 << 14;
  request.json = args.json;
  request.allow_unconverged = args.allow_unconverged;
  request.route = args.route == "implicit"      ? SparseRoute::implicit
                  : args.route == "exponential" ? SparseRoute::exponential
                                                : SparseRoute::automatic;
  return run_leading_exponents(*model, request);
}

}  // namespace

Action add_exponents_command(CLI::App& app) {
  auto args = std::make_shared<ExponentsArguments>();
  CLI::App* sub = app.add_subcommand(
      "exponents", "Floquet multipliers and Poincaré exponents of the model's A(t)");
  sub->add_option("MODEL", args->model, "model file (floquet-model/1, YAML or JSON)")->required();
  sub->add_option("--steps", args->steps,
                  "steps over one period; 0 = automatic until the error estimate meets --tol "
                  "(at most 4194304)")
      ->check(floquet::cli::whole_number_in(0, 1 << 22));
  sub->add_option("--tol", args->tolerance, "relative tolerance of the exponents")
      ->check(floquet::cli::positive_number);
  sub->add_option("--marginal-tol", args->marginal_tolerance,
                  "half-width of the marginal band: an exponent whose real part is within "
                  "max(this x scale, 10 x its absolute error estimate) of zero is 'marginal' "
                  "(scale: the largest |exponent|, at least 1/P)")
      ->check(floquet::cli::non_negative_number);
  sub->add_option("--max-steps", args->max_steps,
                  "cap of the automatic step count (the sparse route: 16384 unless given)")
      ->check(floquet::cli::positive_number);
  sub->add_option("--method", args->method,
                  "step rule: magnus6 (default, order 6), magnus4 (4), midpoint (2), pim (1, the "
                  "Cai-Gu-Zhong method), pim-richardson (2), npass (adaptive RKF78 per column), or "
                  "hill (no steps: the harmonic-balance eigenproblem, a cross-check; "
                  "docs/sparse-models.md)");
  sub->add_flag("--json", args->json, "print one JSON object instead of the table");
  sub->add_option("--leading", args->leading,
                  "only the K multipliers of largest modulus, by the sparse route (Matrix Market "
                  "matrices kept sparse, Arnoldi on the monodromy's action); automatic with "
                  "K = 10 for models of more than 2000 states")
      ->check(floquet::cli::whole_number_in(1, 100000));
  sub->add_option("--subspace", args->subspace,
                  "sparse route: the Krylov dimension of Arnoldi; 0 = automatic "
                  "(max(2K + 3, K + 13))")
      ->check(floquet::cli::whole_number_in(0, 100000));
  sub->add_option("--initial-steps", args->initial_steps,
                  "sparse route: the first step count of the doubling; 0 = automatic")
      ->check(floquet::cli::whole_number_in(0, 1 << 14));
  sub->add_option("--route", args->route,
                  "sparse route: exponential (commutator-free Magnus-4 with expmv), implicit "
                  "(Radau IIA with KLU, for stiff models) or auto (implicit when P·sup‖A(t)‖₁ > "
                  "1e4)")
      ->check(CLI::IsMember({"auto", "exponential", "implicit"}))
      ->default_str("auto");
  add_set_option(*sub, args->settings);
  add_allow_unconverged_flag(*sub, args->allow_unconverged);
  sub->add_option("--plot", args->plot,
                  "also draw the multipliers against the unit circle into this PNG file "
                  "(tools/plot/plot_multipliers.py, needs python3-matplotlib)");

  sub->add_option("--harmonics", args->harmonics,
                  "--method hill: the harmonics H of the truncation; 0 = automatic (doubled until "
                  "two truncations agree)")
      ->check(floquet::cli::whole_number_in(0, 4096));
  sub->add_option("--shift", args->shift,
                  "--method hill: the K exponents nearest this real shift (1/s) instead of the K "
                  "of largest real part");
  return [args, sub]() {
    args->tolerance_given = sub->count("--tol") > 0;
    args->max_steps_given = sub->count("--max-steps") > 0;
    if (args->method == "hill") return run_hill_route(*args);
    if (args->harmonics > 0 || !std::isnan(args->shift))
      throw InputError("", args->harmonics > 0 ? "--harmonics" : "--shift",
                       "only with --method hill");
    std::optional<SparseModel> large;
    if (args->leading == 0 && args->settings.empty()) large = large_sparse_model(args->model);
    if (args->leading > 0 || large) return run_sparse_route(*args, std::move(large));
    if (args->route != "auto")
      throw InputError("", "--route", "only with the sparse route (--leading K)");
    if (!args->plot.empty()) check_plot_path(args->plot);
    const Model model = load_model_with_settings(args->model, args->settings);
    ExponentOptions options;
    options.stepping.rule = parse_step_rule(args->method);
    options.stepping.steps = args->steps;
    options.tolerance = args->tolerance;
    options.max_steps = args->max_steps;
    options.marginal_tolerance = args->marginal_tolerance;
    const ExponentResult result = poincare_exponents(model.A, options);
    const std::string json = exponents_json(model, result, options.tolerance);
    if (!args->plot.empty()) {
      // Drawn before anything is printed, so that a failure leaves neither output nor PNG.
      const TemporaryFile data("floquet-exponents", json);
      run_plot_script("plot_multipliers.py", {data.path(), args->plot});
    }
    if (args->json) {
      std::cout << json;
    } else {
      print_table(model, result, options.tolerance);
    }
    for (const std::string& warning : result.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return unconverged_exit_code(result, args->allow_unconverged, "floquet", "the exponents");
  };
}

}  // namespace floquet::cli
