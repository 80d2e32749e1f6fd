#include "floquet/step_rules.hpp"

#include <cmath>

#include "floquet/errors.hpp"
#include "floquet/linalg/expm.hpp"

namespace floquet {
namespace {

double one_norm(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff();
}

// Ω4 = (h/2)(A1 + A2) + (√3/12) h² [A2, A1] at the Gauss nodes c = 1/2 ∓ √3/6.
StepTransition magnus4(const PeriodicMatrix& A, double t0, double t1) {
  const double h = t1 - t0;
  const double offset = std::sqrt(3.0) / 6.0;
  const Eigen::MatrixXd A1 = A(t0 + (0.5 - offset) * h);
  const Eigen::MatrixXd A2 = A(t0 + (0.5 + offset) * h);
  Eigen::MatrixXd omega = (0.5 * h) * (A1 + A2);
  const double c = std::sqrt(3.0) / 12.0 * h * h;
  omega.noalias() += c * (A2 * A1);
  omega.noalias() -= c * (A1 * A2);
  StepTransition step;
  step.log_norm = one_norm(omega);
  step.transition = linalg::expm(omega);
  return step;
}

}  // namespace

std::string to_string(StepRule rule) {
  switch (rule) {
    case StepRule::magnus4:
      return "magnus4";
  }
  return "unknown";
}

StepRule parse_step_rule(std::string_view name) {
  if (name == "magnus4") return StepRule::magnus4;
  throw InputError("", "method", "unknown step rule '" + std::string(name) + "' (known: magnus4)");
}

int nominal_order(StepRule rule) {
  switch (rule) {
    case StepRule::magnus4:
      return 4;
  }
  return 0;
}

StepTransition step_transition(StepRule rule, const PeriodicMatrix& A, double t0, double t1) {
  switch (rule) {
    case StepRule::magnus4:
      return magnus4(A, t0, t1);
  }
  throw InputError("", "method", "unknown step rule");
}

}  // namespace floquet
