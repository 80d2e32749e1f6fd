// Step rules: each turns one step [t0, t1] of x' = A(t) x into its transition matrix
// H ≈ Φ(t1, t0). Rules are prepared once per periodic matrix (and step grid) and then applied to
// every step, possibly from several threads.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "floquet/linalg/expm.hpp"
#include "floquet/periodic_matrix.hpp"

namespace floquet {

enum class StepRule {
  pim,             // Cai–Gu–Zhong precise integration (harmonic A only), order 1
  pim_richardson,  // 2·(two half PIM steps) − (one PIM step) per step, order 2
  midpoint,        // exponential midpoint exp(h A(t + h/2)), order 2
  magnus4,         // 4th-order Magnus, 2 Gauss nodes, one commutator
  magnus6,         // 6th-order Magnus, 3 Gauss nodes (Blanes–Casas–Ros); the default
  npass  // adaptive Runge–Kutta–Fehlberg 7(8) per column of Φ (the classical baseline)
};

std::string to_string(StepRule rule);
// Parses a rule name as printed by to_string(); throws InputError naming the unknown rule.
StepRule parse_step_rule(std::string_view name);
// All rules, in the order above.
const std::vector<StepRule>& all_step_rules();
// The global order of accuracy in h (error ∝ h^order); 0 for npass, whose accuracy is set by its
// tolerances rather than by the step size.
int nominal_order(StepRule rule);

// The transition matrix of one step and an estimate of the 1-norm of its logarithm
// (cond(H) ≤ exp(2 · log_norm)); exact for the Magnus and midpoint rules, h·sup‖A‖₁ for the others.
struct StepTransition {
  Eigen::MatrixXd transition;
  double log_norm = 0.0;
};

struct StepRuleOptions {
  // npass only: tolerances of the adaptive integrator (relative, and absolute on the entries of
  // Φ, whose columns start as unit vectors).
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-14;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// Scratch storage for one thread's steps, reused from step to step so that stepping allocates
// nothing beyond the transition matrices themselves.
struct StepWorkspace {
  std::array<Eigen::MatrixXd, 12> scratch;
  linalg::ExpmWorkspace expm;
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Precomputation for the steps of `grid` (PIM: exp(A0 h) and the particular-solution matrices
  // for each distinct h). Called once before step(); not thread-safe.
  virtual void prepare(const std::vector<double>& grid) { (void)grid; }
  // Writes H ≈ Φ(t1, t0) for a step of the prepared grid into `transition` and returns the
  // log-norm estimate of StepTransition. Thread-safe after prepare(), one workspace per thread.
  // Throws NumericalError when the step cannot be formed (non-finite values).
  virtual double step(double t0, double t1, Eigen::MatrixXd& transition,
                      StepWorkspace& workspace) const = 0;
  // The same, allocating its own storage.
  StepTransition step(double t0, double t1) const;
  // Sizes the parts of `workspace` that step() uses, so that a caller can have their memory
  // allocated by the thread it chooses (the stepping loops: the calling thread, before the
  // workers start). Optional: step() sizes what it needs itself. Default: nothing.
  virtual void size_workspace(StepWorkspace& workspace) const { (void)workspace; }
};

// A stepper for A (square), which must outlive it. Throws InputError if the rule cannot be applied
// to A's form (pim needs a harmonic series: the harmonic form or trigonometric samples).
std::unique_ptr<Stepper> make_stepper(StepRule rule, const PeriodicMatrix& A,
                                      const StepRuleOptions& options = {});

}  // namespace floquet
