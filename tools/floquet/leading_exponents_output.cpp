#include "leading_exponents_output.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "floquet/errors.hpp"
#include "json_values.hpp"
#include "json_writer.hpp"
#include "progress_bar.hpp"
#include "unconverged.hpp"

namespace floquet::cli {
namespace {

// The first line of both tables and the first keys of both JSON objects.
void print_model_line(const SparseModel& model) {
  std::printf("model: %s (n = %ld, %ld nonzeros, period = %.10g s)\n",
              model.name.empty() ? "(unnamed)" : model.name.c_str(),
              static_cast<long>(model.A.rows()), static_cast<long>(model.A.nonzeros()),
              model.A.period());
}

void write_model_keys(JsonWriter& w, const SparseModel& model) {
  w.key("model").value(model.name);
  w.key("n").value(static_cast<long long>(model.A.rows()));
  w.key("nonzeros").value(static_cast<long long>(model.A.nonzeros()));
  w.key("period").value(model.A.period());
}

void print_table(const SparseModel& model, const LeadingExponentResult& r, double tolerance) {
  print_model_line(model);
  std::printf(
      "method: sparse (%s + Arnoldi), leading %d, steps: %d, "
      "applications of the monodromy: %ld, error estimate: %.2e (tolerance %.1e)%s\n\n",
      r.route == "implicit" ? "Radau IIA with KLU" : "commutator-free Magnus-4", r.count, r.steps,
      r.operator_applications, r.error_estimate, tolerance, r.converged() ? "" : "  NOT CONVERGED");
  std::printf("  %3s  %-36s %-18s %-40s %-10s %s\n", "#", "multiplier", "|multiplier|",
              "exponent (1/s)", "error", "converged");
  for (Eigen::Index i = 0; i < r.exponents.size(); ++i)
    std::printf("  %3ld  %-36s %-18.10g %-40s %-10.1e %s\n", static_cast<long>(i + 1),
                complex_text(r.multipliers[i], 12).c_str(), std::abs(r.multipliers[i]),
                complex_text(r.exponents[i], 14).c_str(), r.absolute_errors[i],
                r.converged_values[static_cast<std::size_t>(i)] ? "yes" : "no");
}

std::string leading_json(const SparseModel& model, const LeadingExponentResult& r,
                         double tolerance) {
  JsonWriter w;
  w.begin_object();
  write_model_keys(w, model);
  w.key("method").value(r.route == "implicit" ? "sparse-radau5-arnoldi" : "sparse-cf4-arnoldi");
  w.key("route").value(r.route);
  w.key("stiffness").value(r.stiffness);
  w.key("leading").value(r.count);
  w.key("steps").value(r.steps);
  w.key("operator_applications").value(static_cast<long long>(r.operator_applications));
  w.key("sparse_products").value(static_cast<long long>(r.sparse_products));
  w.key("linear_solves").value(static_cast<long long>(r.linear_solves));
  w.key("factorizations").value(static_cast<long long>(r.factorizations));
  w.key("error_estimate").value(r.error_estimate);
  w.key("absolute_error_estimate").value(r.absolute_error_estimate);
  w.key("tolerance").value(tolerance);
  w.key("converged").value(r.converged());
  w.key("converged_values");
  write_flag_list(w, r.converged_values);
  w.key("multipliers");
  write_complex_list(w, r.multipliers);
  w.key("log_multipliers");
  write_complex_list(w, r.log_multipliers);
  w.key("exponents");
  write_complex_list(w, r.exponents);
  w.key("absolute_errors");
  write_real_list(w, r.absolute_errors);
  w.key("residuals");
  write_real_list(w, r.residuals);
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

void print_hill_table(const SparseModel& model, const HillResult& r, double tolerance) {
  print_model_line(model);
  std::printf(
      "method: Hill (harmonic balance, %d harmonics, shift %.6g 1/s), %d %s, %d family "
      "members or artefacts rejected, error estimate: %.2e (tolerance %.1e)%s\n\n",
      r.harmonics, r.shift, r.count, r.leading ? "leading values" : "values nearest the shift",
      r.rejected, r.error_estimate, tolerance, r.converged() ? "" : "  NOT CONVERGED");
  std::printf("  %3s  %-36s %-18s %-40s %-10s %s\n", "#", "multiplier", "|multiplier|",
              "exponent (1/s)", "error", "tail energy");
  for (Eigen::Index i = 0; i < r.exponents.size(); ++i)
    std::printf("  %3ld  %-36s %-18.10g %-40s %-10.1e %.1e\n", static_cast<long>(i + 1),
                complex_text(r.multipliers[i], 12).c_str(), std::abs(r.multipliers[i]),
                complex_text(r.exponents[i], 14).c_str(), r.absolute_errors[i], r.tail_energy[i]);
}

std::string hill_json(const SparseModel& model, const HillResult& r, double tolerance) {
  JsonWriter w;
  w.begin_object();
  write_model_keys(w, model);
  w.key("method").value("hill");
  w.key("leading").value(r.count);
  w.key("harmonics").value(r.harmonics);
  w.key("shift").value(r.shift);
  w.key("rejected").value(r.rejected);
  w.key("error_estimate").value(r.error_estimate);
  w.key("tolerance").value(tolerance);
  w.key("converged").value(r.converged());
  w.key("multipliers");
  write_complex_list(w, r.multipliers);
  w.key("exponents");
  write_complex_list(w, r.exponents);
  w.key("absolute_errors");
  write_real_list(w, r.absolute_errors);
  w.key("tail_energy");
  write_real_list(w, r.tail_energy);
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

// The result as JSON or as a table on stdout, its warnings on stderr, and the exit code.
template <class Result, class AsJson, class AsTable>
int report(const Result& result, bool json, bool allow_unconverged, const AsJson& as_json,
           const AsTable& as_table) {
  if (json)
    std::cout << as_json();
  else
    as_table();
  for (const std::string& warning : result.warnings)
    std::cerr << "floquet: warning: " << warning << "\n";
  return unconverged_exit_code(result, allow_unconverged, "floquet", "the exponents");
}

}  // namespace

std::optional<SparseModel> large_sparse_model(const std::filesystem::path& path) {
  // The route is chosen from the size line of A's Matrix Market file alone; once chosen, the
  // sparse reader's errors are the ones reported (a dense reader would only say the matrix is
  // too large for it).
  const std::optional<long> n = matrix_market_dimension(path);
  if (!n || *n <= automatic_leading_dimension) return std::nullopt;
  return load_sparse_model(path);
}

int run_leading_exponents(const SparseModel& model, const LeadingRequest& request) {
  LeadingExponentOptions options;
  options.count = request.count;
  options.subspace = request.subspace;
  options.initial_steps = request.initial_steps;
  options.tolerance = request.tolerance;
  options.steps = request.steps;
  options.max_steps = request.max_steps;
  options.route = request.route;
  const auto start = std::chrono::steady_clock::now();
  options.progress = [&](const LeadingExponentProgress& p) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds < 1.0) return;
    std::fprintf(stderr,
                 "floquet: %d steps, %ld applications of the monodromy, %.1f s: error estimate "
                 "%.1e (tolerance %.1e)\n",
                 p.steps, p.operator_applications, seconds, p.error_estimate, options.tolerance);
  };
  const LeadingExponentResult result = leading_exponents(model.A, options);
  return report(
      result, request.json, request.allow_unconverged,
      [&] { return leading_json(model, result, options.tolerance); },
      [&] { print_table(model, result, options.tolerance); });
}

int run_hill_exponents(const SparseModel& model, const HillRequest& request) {
  HillOptions options;
  options.count = request.count > 0 ? request.count
                                    : static_cast<int>(std::min<Eigen::Index>(10, model.A.rows()));
  options.harmonics = request.harmonics;
  options.subspace = request.subspace;
  options.shift = request.shift;
  options.tolerance = request.tolerance;
  const HillResult result = hill_exponents(model.A, options);
  return report(
      result, request.json, request.allow_unconverged,
      [&] { return hill_json(model, result, options.tolerance); },
      [&] { print_hill_table(model, result, options.tolerance); });
}

}  // namespace floquet::cli
