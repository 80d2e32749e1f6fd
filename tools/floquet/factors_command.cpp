#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/floquet_factors.hpp"
#include "floquet/model_file.hpp"
#include "json_values.hpp"
#include "model_settings.hpp"
#include "output_files.hpp"
#include "unconverged.hpp"

namespace floquet::cli {
namespace {

struct FactorsArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string out;
  int grid = 64;
  int harmonics = 8;
  int steps = 0;
  double tolerance = 1e-12;
  std::string method = "magnus6";
  bool allow_unconverged = false;
};

std::string factors_json(const Model& model, const FloquetFactors& f) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("n").value(static_cast<long long>(f.J().rows()));
  w.key("period").value(f.period());
  w.key("steps").value(f.steps());
  w.key("periodicity").value(to_string(f.periodicity()));
  w.key("signature").begin_array();
  for (Eigen::Index i = 0; i < f.signature().size(); ++i)
    w.value(f.signature()[i]);
  w.end_array();
  w.key("exponents");
  write_complex_list(w, f.exponents());
  w.key("J");
  write_matrix(w, f.J());
  w.key("blocks").begin_array();
  for (const ModalBlock& b : f.blocks()) {
    w.begin_object();
    w.key("start").value(b.start);
    w.key("size").value(b.size);
    w.key("exponent").value(b.exponent);
    w.end_object();
  }
  w.end_array();
  w.key("F0");
  write_matrix(w, f.F0());
  w.key("eigenvector_condition").value(f.eigenvector_condition());
  w.key("closure_residual").value(f.closure_residual());
  w.key("grid").begin_object();
  w.key("t").begin_array();
  for (double t : f.grid_times())
    w.value(t);
  w.end_array();
  w.key("F").begin_array();
  for (const Eigen::MatrixXd& F : f.grid_values())
    write_matrix(w, F);
  w.end_array();
  w.end_object();
  w.key("Finv_harmonics").begin_object();
  w.key("period").value(f.fit_period());
  w.key("residual").value(f.inverse_fit_residual());
  write_harmonic_terms(w, f.inverse_fit());
  w.end_object();
  w.key("fallback_logarithm").value(!f.is_modal());
  w.key("warnings");
  write_string_list(w, f.warnings);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace

Action add_factors_command(CLI::App& app) {
  auto args = std::make_shared<FactorsArguments>();
  CLI::App* sub = app.add_subcommand(
      "factors",
      "real Floquet factors Phi(t,0) = F(t) e^{Jt} F(0)^-1 of the model's A(t), as JSON");
  sub->add_option("MODEL", args->model, "model file (floquet-model/1, YAML or JSON)")->required();
  sub->add_option("--out", args->out, "output JSON file (written whole or not at all)")->required();
  sub->add_option("--grid", args->grid, "points of the F(t_k) grid over one period")
      ->check(floquet::cli::positive_number);
  sub->add_option("--harmonics", args->harmonics, "highest order of the F^-1(t) harmonic fit")
      ->check(floquet::cli::non_negative_number);
  sub->add_option("--steps", args->steps, "steps over one period; 0 = automatic from --tol")
      ->check(floquet::cli::non_negative_number);
  sub->add_option("--tol", args->tolerance, "relative tolerance of the automatic step count")
      ->check(floquet::cli::positive_number);
  sub->add_option("--method", args->method, "step rule (as for 'floquet exponents')");
  add_set_option(*sub, args->settings);
  add_allow_unconverged_flag(*sub, args->allow_unconverged);
  return [args]() {
    const Model model = load_model_with_settings(args->model, args->settings);
    FloquetFactorOptions options;
    options.rule = parse_step_rule(args->method);
    options.grid = args->grid;
    options.harmonics = args->harmonics;
    options.steps = args->steps;
    options.tolerance = args->tolerance;
    const FloquetFactors factors = compute_floquet_factors(model.A, options);
    // Factors that miss their tolerance are not written unless --allow-unconverged accepts them.
    const bool accepted = factors.converged() || args->allow_unconverged;
    if (accepted) write_outputs({{args->out, factors_json(model, factors), "--out"}});
    std::cout << "factors of " << (model.name.empty() ? args->model : model.name)
              << ": periodicity " << to_string(factors.periodicity()) << ", " << factors.steps()
              << " steps, F^-1 fit residual " << factors.inverse_fit_residual()
              << (accepted ? ", written to " + args->out : std::string(", not written")) << "\n";
    for (const std::string& warning : factors.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return unconverged_exit_code(factors, args->allow_unconverged, "floquet",
                                 "the Floquet factors");
  };
}

}  // namespace floquet::cli
