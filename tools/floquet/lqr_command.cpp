// `floquet lqr`: the periodic LQR gain of a model (floquet/periodic_riccati.hpp) as a gain table
// in the format of `floquet place` (CSV + JSON sidecar), verified as shipped: the table's
// trigonometric interpolant closes the loop with the Riccati closed-loop exponents.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/gain_table.hpp"
#include "floquet/model_file.hpp"
#include "floquet/periodic_riccati.hpp"
#include "gain_table_files.hpp"
#include "json_values.hpp"
#include "model_settings.hpp"
#include "output_files.hpp"
#include "placement_arguments.hpp"
#include "riccati_problem.hpp"

namespace floquet::cli {
namespace {

struct LqrArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string out;
  std::string phases = "auto";
  int steps = 512;
  std::string method = "magnus6";
};

// The shipped table: its phases, K at them, and the closed loop rebuilt from it.
struct LqrTable {
  bool automatic = false;
  std::vector<double> times;
  std::vector<Eigen::MatrixXd> gains;
  GainTableCheck check;
};

constexpr int first_automatic_phases = 64, last_automatic_phases = 4096;

// The given phase count (> 0), or the first of 64, 128, …, 4096 whose table's trigonometric
// interpolant gives closed-loop exponents within 1e-6 (relative) of the Riccati closed loop.
LqrTable choose_table(const RiccatiProblem& problem, const LqrResult& lqr, int given) {
  LqrTable table;
  table.automatic = given == 0;
  const double P = problem.A.period();
  for (int phases = table.automatic ? first_automatic_phases : given;; phases *= 2) {
    table.times.clear();
    table.gains.clear();
    for (int k = 0; k < phases; ++k) {
      table.times.push_back(P * k / phases);
      table.gains.push_back(lqr.gain(table.times.back()));
    }
    table.check = check_gain_table(problem.A, problem.B, table.gains, lqr.closed_loop.exponents);
    if (!table.automatic || table.check.converged() || phases >= last_automatic_phases) break;
  }
  return table;
}

// X(t_k) on the Riccati grid; between the samples X is their trigonometric interpolant.
void write_solution_samples(JsonWriter& w, const RiccatiResult& r) {
  w.key("X").begin_object();
  w.key("interpolation").value("trigonometric");
  w.key("t").begin_array();
  for (double t : r.grid)
    w.value(t);
  w.end_array();
  w.key("samples").begin_array();
  for (const Eigen::MatrixXd& X : r.X)
    write_matrix(w, X);
  w.end_array();
  w.end_object();
}

std::string lqr_sidecar_json(const Model& model, const RiccatiSetup& setup, const LqrResult& lqr,
                             const LqrTable& table, const std::vector<std::string>& warnings) {
  const RiccatiResult& r = lqr.riccati;
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("period").value(model.period);
  w.key("control_law")
      .value("u = K(t) x, K = -R^-1 B^T X (positive feedback: the closed loop is A + B K)");
  w.key("cost").value(setup.cost_source);
  w.key("riccati_steps").value(static_cast<int>(r.grid.size()));
  w.key("riccati_sweeps").value(r.sweeps);
  w.key("riccati_sweep_change").value(r.sweep_change);
  w.key("riccati_residual").value(r.residual);
  w.key("hamiltonian_log_moduli").begin_array();
  for (Eigen::Index i = 0; i < r.hamiltonian_log_moduli.size(); ++i)
    w.value(r.hamiltonian_log_moduli(i));
  w.end_array();
  w.key("closed_loop");
  write_complex_list(w, lqr.closed_loop.exponents);
  w.key("closed_loop_error_estimate").value(lqr.closed_loop.error_estimate);
  w.key("expected");  // what the table must reproduce (read by tests/tools/check_gain_table.py)
  write_complex_list(w, lqr.closed_loop.exponents);
  write_table_check(w, table.check, table.check.phases, table.automatic);
  write_solution_samples(w, r);
  w.key("status").value(to_string(lqr.status));
  w.key("warnings");
  write_string_list(w, warnings);
  w.end_object();
  return w.str() + "\n";
}

void print_summary(const LqrResult& lqr, const LqrTable& table, const std::string& csv,
                   const std::string& json) {
  std::printf("periodic LQR: %s\n", lqr.riccati.brief_report().c_str());
  std::printf("closed-loop exponents (1/s):");
  for (Eigen::Index i = 0; i < lqr.closed_loop.exponents.size(); ++i)
    std::printf(" %s", format_complex(lqr.closed_loop.exponents(i), 11).c_str());
  std::printf(
      "\ngain table: %s (%d phases, %s; rebuilt by trigonometric interpolation: relative "
      "deviation %.2e), sidecar: %s\n",
      csv.c_str(), table.check.phases, table.automatic ? "automatic" : "given",
      table.check.largest_relative_deviation, json.c_str());
}

}  // namespace

Action add_lqr_command(CLI::App& app) {
  auto args = std::make_shared<LqrArguments>();
  CLI::App* sub = app.add_subcommand(
      "lqr",
      "periodic LQR: the gain table K(t) = -R^-1 B^T X(t) of the stabilizing periodic "
      "Riccati solution X (cost from the model's cost: block; without one Q = I, R = I, "
      "with a warning)");
  sub->add_option("MODEL", args->model, "model file with A, B and a cost: block (floquet-model/1)")
      ->required();
  sub->add_option("--out", args->out,
                  "gain table (CSV); the JSON sidecar (closed loop, Riccati residual, X samples) "
                  "is written next to it with .json")
      ->required();
  sub->add_option("--phases", args->phases,
                  "phase points of the gain table: auto (default; the first of 64, 128, ..., "
                  "4096 whose trigonometric interpolant meets the closed loop to 1e-6 relative) "
                  "or a count N");
  add_stepping_options(*sub, args->steps, args->method);
  add_set_option(*sub, args->settings);
  return [args]() {
    const int phases = parse_phases(args->phases);
    const Model model = load_model_with_settings(args->model, args->settings);
    const RiccatiSetup setup = riccati_setup(model, args->model, args->steps, args->method);
    const LqrResult lqr = periodic_lqr(setup.problem, setup.options);
    require_usable(lqr, "periodic LQR");
    const LqrTable table = choose_table(setup.problem, lqr, phases);
    std::vector<std::string> warnings = setup.warnings;
    warnings.insert(warnings.end(), lqr.warnings.begin(), lqr.warnings.end());
    warnings.insert(warnings.end(), table.check.warnings.begin(), table.check.warnings.end());
    if (table.automatic && !table.check.converged())
      warnings.push_back(
          "the automatic gain table stopped at 4096 phases without meeting the "
          "tolerance");

    std::filesystem::path json = args->out;
    json.replace_extension(".json");
    if (json == args->out) json += ".json";
    write_outputs(
        {{args->out, gain_table_csv(model, table.times, table.gains), "--out"},
         {json.string(), lqr_sidecar_json(model, setup, lqr, table, warnings), "--out (sidecar)"}});
    print_summary(lqr, table, args->out, json.string());
    for (const std::string& warning : warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return 0;
  };
}

}  // namespace floquet::cli
