// `floquet lyapunov`: the periodic solution of the observability or controllability Lyapunov
// equation of a model (floquet/periodic_lyapunov.hpp), as JSON.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "floquet/periodic_lyapunov.hpp"
#include "floquet/step_rules.hpp"
#include "json_values.hpp"
#include "model_settings.hpp"
#include "output_files.hpp"
#include "riccati_problem.hpp"

namespace floquet::cli {
namespace {

struct LyapunovArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string out;
  std::string form = "observability";
  int steps = 256;
  std::string method = "magnus6";
};

LyapunovForm parse_form(const std::string& text) {
  if (text == "observability") return LyapunovForm::observability;
  if (text == "controllability") return LyapunovForm::controllability;
  throw InputError("", "--form",
                   "must be 'observability' or 'controllability', got '" + text + "'");
}

// M(t)ᵀM(t) (transpose_first) or M(t)M(t)ᵀ, keeping M's breakpoints for the steps.
PeriodicMatrix gram(const PeriodicMatrix& M, bool transpose_first) {
  const Eigen::Index size = transpose_first ? M.cols() : M.rows();
  const std::vector<double> jumps(M.breakpoints().begin() + 1, M.breakpoints().end());
  return PeriodicMatrix::callable(
      M.period(), size, size,
      [M, transpose_first](double t) -> Eigen::MatrixXd {
        const Eigen::MatrixXd v = M(t);
        if (transpose_first) return v.transpose() * v;
        return v * v.transpose();
      },
      jumps);
}

struct Weight {
  PeriodicMatrix Q;
  std::string source;
};

// The cost block's Q; without one CᵀC (observability) or BBᵀ (controllability).
Weight lyapunov_weight(const Model& model, const std::string& file, LyapunovForm form) {
  if (model.cost) return {model.cost->Q, "cost block"};
  if (form == LyapunovForm::observability) {
    if (!model.C)
      throw InputError(file, "C",
                       "the observability form needs Q: give a cost: block or a C matrix");
    return {gram(*model.C, true), "C^T C"};
  }
  if (!model.B)
    throw InputError(file, "B",
                     "the controllability form needs Q: give a cost: block or a B matrix");
  return {gram(*model.B, false), "B B^T"};
}

std::string lyapunov_json(const Model& model, const Weight& weight,
                          const PeriodicLyapunovOptions& options, const PeriodicLyapunovResult& r) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("period").value(model.period);
  w.key("form").value(to_string(r.form));
  w.key("equation")
      .value(r.form == LyapunovForm::observability ? "X' + A^T X + X A + Q = 0"
                                                   : "X' = A X + X A^T + Q");
  w.key("Q").value(weight.source);
  w.key("steps").value(options.stepping.steps);
  w.key("method").value(to_string(options.stepping.rule));
  w.key("spectral_radius").value(r.spectral_radius);
  w.key("stein_residual").value(r.stein_residual);
  w.key("midpoint_residual").value(r.midpoint_residual);
  w.key("X").begin_object();
  w.key("t").begin_array();
  for (double t : r.times)
    w.value(t);
  w.end_array();
  w.key("samples").begin_array();
  for (const Eigen::MatrixXd& X : r.values)
    write_matrix(w, X);
  w.end_array();
  w.end_object();
  w.key("status").value(to_string(r.status));
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace

Action add_lyapunov_command(CLI::App& app) {
  auto args = std::make_shared<LyapunovArguments>();
  CLI::App* sub = app.add_subcommand(
      "lyapunov",
      "periodic Lyapunov equation: the P-periodic solution X(t) of X' + A^T X + X A + Q = 0 "
      "(observability) or X' = A X + X A^T + Q (controllability) of a stable model, as JSON");
  sub->add_option("MODEL", args->model, "model file (floquet-model/1)")->required();
  sub->add_option("--out", args->out, "output JSON file (written whole or not at all)")->required();
  sub->add_option("--form", args->form,
                  "observability (default; Q = the cost block's Q, else C^T C) or "
                  "controllability (Q = the cost block's Q, else B B^T)");
  add_stepping_options(*sub, args->steps, args->method);
  add_set_option(*sub, args->settings);
  return [args]() {
    const LyapunovForm form = parse_form(args->form);
    PeriodicLyapunovOptions options;
    options.stepping.steps = args->steps;
    options.stepping.rule = parse_step_rule(args->method);
    const Model model = load_model_with_settings(args->model, args->settings);
    const Weight weight = lyapunov_weight(model, args->model, form);
    const PeriodicLyapunovResult r = periodic_lyapunov(model.A, weight.Q, form, options);
    require_usable(r, "periodic Lyapunov");
    write_outputs({{args->out, lyapunov_json(model, weight, options, r), "--out"}});
    std::cout << "periodic Lyapunov (" << to_string(form) << ", Q = " << weight.source
              << "): " << r.brief_report() << "; written to " << args->out << "\n";
    for (const std::string& warning : r.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return 0;
  };
}

}  // namespace floquet::cli
