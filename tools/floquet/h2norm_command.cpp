// `floquet h2norm`: the H2 norm of the stable periodic system x' = A x + B u, y = C x
// (floquet/periodic_lyapunov.hpp, periodic_h2_norm), printed or as one JSON object.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "floquet/periodic_lyapunov.hpp"
#include "floquet/step_rules.hpp"
#include "json_values.hpp"
#include "model_settings.hpp"
#include "riccati_problem.hpp"

namespace floquet::cli {
namespace {

struct H2NormArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  bool json = false;
  int steps = 256;
  std::string method = "magnus6";
};

std::string h2norm_json(const Model& model, const PeriodicLyapunovOptions& options,
                        const H2NormResult& r) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("period").value(model.period);
  w.key("h2_norm").value(r.norm);
  w.key("h2_norm_squared").value(r.norm_squared);
  w.key("steps").value(options.stepping.steps);
  w.key("method").value(to_string(options.stepping.rule));
  w.key("spectral_radius").value(r.gramian.spectral_radius);
  w.key("stein_residual").value(r.gramian.stein_residual);
  w.key("midpoint_residual").value(r.gramian.midpoint_residual);
  w.key("status").value(to_string(r.status));
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace

Action add_h2norm_command(CLI::App& app) {
  auto args = std::make_shared<H2NormArguments>();
  CLI::App* sub = app.add_subcommand(
      "h2norm",
      "H2 norm of the stable periodic system x' = A x + B u, y = C x: ((1/P) int_0^P "
      "trace(B^T X B) dt)^(1/2), X the observability Gramian (X' + A^T X + X A + C^T C = 0)");
  sub->add_option("MODEL", args->model, "model file with A, B and C (floquet-model/1)")->required();
  sub->add_flag("--json", args->json, "print one JSON object instead of the line");
  add_stepping_options(*sub, args->steps, args->method);
  add_set_option(*sub, args->settings);
  return [args]() {
    PeriodicLyapunovOptions options;
    options.stepping.steps = args->steps;
    options.stepping.rule = parse_step_rule(args->method);
    const Model model = load_model_with_settings(args->model, args->settings);
    if (!model.B) throw InputError(args->model, "B", "the H2 norm needs a B matrix (inputs)");
    if (!model.C) throw InputError(args->model, "C", "the H2 norm needs a C matrix (outputs)");
    const H2NormResult r = periodic_h2_norm(model.A, *model.B, *model.C, options);
    require_usable(r, "H2 norm");
    if (args->json)
      std::cout << h2norm_json(model, options, r);
    else
      std::printf("H2 norm: %.12g (%s)\n", r.norm, r.gramian.brief_report().c_str());
    for (const std::string& warning : r.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return 0;
  };
}

}  // namespace floquet::cli
