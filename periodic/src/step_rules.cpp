#include "floquet/step_rules.hpp"

#include <cmath>

#include "floquet/errors.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/status.hpp"
#include "kernel_boundary.hpp"
#include "step_rule_implementations.hpp"

namespace floquet {
namespace {

double one_norm(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff();
}

// H = exp(Ω); returns ‖Ω‖₁. Ω is overwritten only through the exponential's own scratch.
double exponential_of(const Eigen::MatrixXd& omega, double t0, double t1,
                      Eigen::MatrixXd& transition, StepWorkspace& w) {
  const double norm = one_norm(omega);
  if (!std::isfinite(norm))
    throw NumericalError("the Magnus exponent of the step [" + std::to_string(t0) + ", " +
                         std::to_string(t1) +
                         "] s is not finite (A(t) too large for double precision?)");
  detail::translate_kernel_errors([&] { linalg::expm_into(omega, transition, w.expm); });
  return norm;
}

// target += scale · (X Y − Y X)
void add_commutator(Eigen::MatrixXd& target, double scale, const Eigen::MatrixXd& X,
                    const Eigen::MatrixXd& Y) {
  target.noalias() += scale * (X * Y);
  target.noalias() -= scale * (Y * X);
}

// target = scale · (X Y − Y X)
void set_commutator(Eigen::MatrixXd& target, double scale, const Eigen::MatrixXd& X,
                    const Eigen::MatrixXd& Y) {
  target.noalias() = scale * (X * Y);
  target.noalias() -= scale * (Y * X);
}

// The rules whose step is exp(Ω) for an exponent Ω built from evaluations of A(t).
class ExponentialStepper : public Stepper {
 public:
  explicit ExponentialStepper(const PeriodicMatrix& A) : A_(A) {}
  using Stepper::step;
  double step(double t0, double t1, Eigen::MatrixXd& transition, StepWorkspace& w) const final {
    return exponential_of(exponent(t0, t1, w), t0, t1, transition, w);
  }

 protected:
  // Ω for the step [t0, t1], in one of the workspace's scratch matrices.
  virtual const Eigen::MatrixXd& exponent(double t0, double t1, StepWorkspace& w) const = 0;
  const PeriodicMatrix& A_;
};

// Ω = h A(t0 + h/2).
class MidpointStepper final : public ExponentialStepper {
 public:
  using ExponentialStepper::ExponentialStepper;

 protected:
  const Eigen::MatrixXd& exponent(double t0, double t1, StepWorkspace& w) const override {
    const double h = t1 - t0;
    Eigen::MatrixXd& omega = w.scratch[0];
    A_.evaluate(t0 + 0.5 * h, omega);
    omega *= h;
    return omega;
  }
};

// Ω4 = (h/2)(A1 + A2) + (√3/12) h² [A2, A1] at the Gauss nodes c = 1/2 ∓ √3/6.
class Magnus4Stepper final : public ExponentialStepper {
 public:
  using ExponentialStepper::ExponentialStepper;

 protected:
  const Eigen::MatrixXd& exponent(double t0, double t1, StepWorkspace& w) const override {
    const double h = t1 - t0;
    const double offset = std::sqrt(3.0) / 6.0;
    Eigen::MatrixXd &A1 = w.scratch[0], &A2 = w.scratch[1], &omega = w.scratch[2];
    A_.evaluate(t0 + (0.5 - offset) * h, A1);
    A_.evaluate(t0 + (0.5 + offset) * h, A2);
    omega = (0.5 * h) * (A1 + A2);
    add_commutator(omega, std::sqrt(3.0) / 12.0 * h * h, A2, A1);
    return omega;
  }
};

// Sixth-order Magnus with three Gauss nodes (Blanes, Casas & Ros 2000; Blanes et al., Phys. Rep.
// 470, 2009): α1 = h A2, α2 = (√15 h/3)(A3 − A1), α3 = (10h/3)(A3 − 2A2 + A1),
// C1 = [α1, α2], C2 = −(1/60)[α1, 2α3 + C1],
// Ω6 = α1 + α3/12 + (1/240)[−20α1 − α3 + C1, α2 + C2]. Three commutators (6 products).
class Magnus6Stepper final : public ExponentialStepper {
 public:
  using ExponentialStepper::ExponentialStepper;

 protected:
  const Eigen::MatrixXd& exponent(double t0, double t1, StepWorkspace& w) const override {
    const double h = t1 - t0;
    const double offset = std::sqrt(15.0) / 10.0;
    Eigen::MatrixXd &A1 = w.scratch[0], &A2 = w.scratch[1], &A3 = w.scratch[2];
    Eigen::MatrixXd &a1 = w.scratch[3], &a2 = w.scratch[4], &a3 = w.scratch[5];
    Eigen::MatrixXd &C1 = w.scratch[6], &X = w.scratch[7], &C2 = w.scratch[8];
    Eigen::MatrixXd &left = w.scratch[9], &right = w.scratch[10], &omega = w.scratch[11];
    A_.evaluate(t0 + (0.5 - offset) * h, A1);
    A_.evaluate(t0 + 0.5 * h, A2);
    A_.evaluate(t0 + (0.5 + offset) * h, A3);
    a1 = h * A2;
    a2 = (std::sqrt(15.0) * h / 3.0) * (A3 - A1);
    a3 = (10.0 * h / 3.0) * (A3 - 2.0 * A2 + A1);
    set_commutator(C1, 1.0, a1, a2);
    X = 2.0 * a3 + C1;
    set_commutator(C2, -1.0 / 60.0, a1, X);
    left = -20.0 * a1 - a3 + C1;
    right = a2 + C2;
    omega = a1 + a3 / 12.0;
    add_commutator(omega, 1.0 / 240.0, left, right);
    return omega;
  }
};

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
      return std::make_unique<MidpointStepper>(A);
    case StepRule::magnus4:
      return std::make_unique<Magnus4Stepper>(A);
    case StepRule::magnus6:
      return std::make_unique<Magnus6Stepper>(A);
    case StepRule::npass:
      return make_npass_stepper(A, options);
  }
  throw InputError("", "method", "unknown step rule");
}

}  // namespace floquet
