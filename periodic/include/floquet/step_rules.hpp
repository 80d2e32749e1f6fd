// Step rules: each turns one step [t0, t1] of x' = A(t) x into its transition matrix
// H ≈ Φ(t1, t0), from evaluations of A(t).
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"

namespace floquet {

enum class StepRule {
  magnus4  // 4th-order Magnus with 2-point Gauss nodes and one commutator (the default)
};

std::string to_string(StepRule rule);
// Parses a rule name as printed by to_string(); throws InputError naming the unknown rule.
StepRule parse_step_rule(std::string_view name);
// The global order of accuracy of a rule (error ∝ h^order).
int nominal_order(StepRule rule);

// The transition matrix of one step and the 1-norm of its logarithm where the rule knows it
// (cond(H) ≤ exp(2 · log_norm), used to group steps safely for the periodic Schur form).
struct StepTransition {
  Eigen::MatrixXd transition;
  double log_norm = 0.0;
};

// Applies the rule on [t0, t1] (s). A must be square.
StepTransition step_transition(StepRule rule, const PeriodicMatrix& A, double t0, double t1);

}  // namespace floquet
