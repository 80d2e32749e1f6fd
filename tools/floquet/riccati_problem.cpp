#include "riccati_problem.hpp"
#include "cli_conventions.hpp"

#include "floquet/errors.hpp"
#include "floquet/step_rules.hpp"

namespace floquet::cli {

RiccatiSetup riccati_setup(const Model& model, const std::string& file, int steps,
                           const std::string& method) {
  if (!model.B) throw InputError(file, "B", "the model has no B matrix: LQR needs inputs");
  RiccatiSetup setup;
  const Eigen::Index n = model.A.rows(), m = model.B->cols();
  setup.problem.A = model.A;
  setup.problem.B = *model.B;
  if (model.cost) {
    setup.problem.Q = model.cost->Q;
    setup.problem.R = *model.cost->R;  // the reader requires R when the model has B
    setup.cost_source = "cost block";
  } else {
    setup.problem.Q = PeriodicMatrix::constant(model.period, Eigen::MatrixXd::Identity(n, n));
    setup.problem.R = PeriodicMatrix::constant(model.period, Eigen::MatrixXd::Identity(m, m));
    setup.cost_source = "identity (no cost block)";
    setup.warnings.push_back("the model has no cost: block; using Q = I (" + std::to_string(n) +
                             "x" + std::to_string(n) + ") and R = I (" + std::to_string(m) + "x" +
                             std::to_string(m) + ")");
  }
  setup.options.stepping.steps = steps;
  setup.options.stepping.rule = parse_step_rule(method);
  return setup;
}

void add_stepping_options(CLI::App& command, int& steps, std::string& method) {
  command.add_option("--steps", steps, "steps over one period (uniform grid)")
      ->check(floquet::cli::positive_number)
      ->capture_default_str();
  command.add_option("--method", method, "step rule (as for 'floquet exponents')")
      ->capture_default_str();
}

void require_usable(const Outcome& result, const std::string& what) {
  if (result.is_usable()) return;
  std::string reasons;
  for (const std::string& w : result.warnings)
    reasons += (reasons.empty() ? "" : "; ") + w;
  throw NumericalError(what + ": " + (reasons.empty() ? "numerical issue" : reasons));
}

}  // namespace floquet::cli
