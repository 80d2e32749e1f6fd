#include "floquet/step_rules.hpp"

#include <cmath>

#include "floquet/errors.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/status.hpp"
#include "magnus_exponents.hpp"
#include "step_rule_implementations.hpp"

namespace floquet {
namespace {

// The exponential rules (midpoint, magnus4, magnus6) for A in any form: A(t) at the rule's nodes
// into the workspace, Ω by the shared formulas, H = exp(Ω).
class MagnusStepper final : public Stepper {
 public:
  MagnusStepper(StepRule rule, const PeriodicMatrix& A)
      : rule_(rule), offsets_(detail::magnus_node_offsets(rule)), A_(A) {}
  using Stepper::step;
  double step(double t0, double t1, Eigen::MatrixXd& transition, StepWorkspace& w) const override {
    const double h = t1 - t0;
    for (std::size_t i = 0; i < offsets_.size(); ++i)
      A_.evaluate(t0 + (0.5 + offsets_[i]) * h, w.scratch[i]);
    return detail::exponential_of(detail::magnus_exponent(rule_, h, w.scratch), t0, t1, transition,
                                  w.expm);
  }
  void size_workspace(StepWorkspace& w) const override {
    const Eigen::Index n = A_.rows();
    for (std::size_t i = 0; i < detail::magnus_scratch_used(rule_); ++i)
      w.scratch[i].resize(n, n);
    w.expm.resize(n);
  }

 private:
  StepRule rule_;
  std::vector<double> offsets_;
  const PeriodicMatrix& A_;
};

// The fixed-size path when it applies (harmonic series, n ≤ 4), else the dynamic-size one.
std::unique_ptr<Stepper> make_magnus_stepper(StepRule rule, const PeriodicMatrix& A) {
  if (std::unique_ptr<Stepper> fixed = make_fixed_size_magnus_stepper(rule, A)) return fixed;
  return std::make_unique<MagnusStepper>(rule, A);
}

}  // namespace

bool StepRuleOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(relative_tolerance > 0.0 && std::isfinite(relative_tolerance), "relative_tolerance",
               "must be a finite number > 0")
      .require(absolute_tolerance > 0.0 && std::isfinite(absolute_tolerance), "absolute_tolerance",
               "must be a finite number > 0")
      .ok();
}

StepTransition Stepper::step(double t0, double t1) const {
  StepWorkspace workspace;
  StepTransition result;
  result.log_norm = step(t0, t1, result.transition, workspace);
  return result;
}

std::string to_string(StepRule rule) {
  switch (rule) {
    case StepRule::pim:
      return "pim";
    case StepRule::pim_richardson:
      return "pim-richardson";
    case StepRule::midpoint:
      return "midpoint";
    case StepRule::magnus4:
      return "magnus4";
    case StepRule::magnus6:
      return "magnus6";
    case StepRule::npass:
      return "npass";
  }
  return "unknown";
}

const std::vector<StepRule>& all_step_rules() {
  static const std::vector<StepRule> rules{StepRule::pim,      StepRule::pim_richardson,
                                           StepRule::midpoint, StepRule::magnus4,
                                           StepRule::magnus6,  StepRule::npass};
  return rules;
}

StepRule parse_step_rule(std::string_view name) {
  std::string known;
  for (StepRule rule : all_step_rules()) {
    if (name == to_string(rule)) return rule;
    known += (known.empty() ? "" : ", ") + to_string(rule);
  }
  throw InputError("", "method",
                   "unknown step rule '" + std::string(name) + "' (known: " + known + ")");
}

int nominal_order(StepRule rule) {
  switch (rule) {
    case StepRule::pim:
      return 1;
    case StepRule::pim_richardson:
    case StepRule::midpoint:
      return 2;
    case StepRule::magnus4:
      return 4;
    case StepRule::magnus6:
      return 6;
    case StepRule::npass:
      return 0;
  }
  return 0;
}

std::unique_ptr<Stepper> make_stepper(StepRule rule, const PeriodicMatrix& A,
                                      const StepRuleOptions& options) {
  if (A.rows() != A.cols())
    throw InputError(
        "", "A",
        "must be square, got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()));
  switch (rule) {
    case StepRule::pim:
      return make_pim_stepper(A, false);
    case StepRule::pim_richardson:
      return make_pim_stepper(A, true);
    case StepRule::midpoint:
    case StepRule::magnus4:
    case StepRule::magnus6:
      return make_magnus_stepper(rule, A);
    case StepRule::npass:
      return make_npass_stepper(A, options);
  }
  throw InputError("", "method", "unknown step rule");
}

}  // namespace floquet
