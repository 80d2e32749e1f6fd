// Linearization of a nonlinear periodic system x' = f(x, u, t), f(·, ·, t + P) = f(·, ·, t), about
// its periodic steady state x*(t) under nominal inputs u*(t): the linear time-periodic model
// δx' = A(t) δx + B(t) δu as harmonic series (central differences along the orbit, a harmonic fit,
// an aliasing check).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"
#include "floquet/status.hpp"

namespace floquet {

struct NonlinearSystem {
  double period = 1.0;      // P (s)
  Eigen::Index states = 0;  // n
  Eigen::Index inputs = 0;  // m (may be 0)
  // f(x, u, t); must return n values.
  std::function<Eigen::VectorXd(const Eigen::VectorXd& x, const Eigen::VectorXd& u, double t)> rhs;
  // u*(t); empty: zero inputs.
  std::function<Eigen::VectorXd(double t)> nominal_input;
  // States excluded from the shooting (pure integrators such as positions or heading): their
  // initial values stay at the guess and their periodicity is not required. Empty: none.
  std::vector<bool> drift;
};

struct SteadyStateOptions {
  int warmup_periods = 3;  // plain integration before the shooting
  int max_newton_iterations = 30;
  double tolerance = 1e-11;  // on ‖x(P) − x(0)‖∞ / max(1, ‖x(0)‖∞) of the shot states
  double relative_tolerance = 1e-12;  // of the RKF 7(8) integrator
  double absolute_tolerance = 1e-14;
  std::function<void(const std::string&)> progress;  // one line per stage; empty: silent

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct SteadyState : Outcome {
  Eigen::VectorXd initial_state;  // x*(0)
  double residual = 0.0;          // the tolerance's measure at the returned state
  int newton_iterations = 0;
  Eigen::MatrixXd monodromy;  // ∂x(P)/∂x(0) at x*(0) (finite differences), all states
  // status: converged (a shooting that does not converge throws NumericalError)

  // "converged: periodicity defect 3e-13 after 4 Newton iterations"
  std::string brief_report() const;
};

// The periodic steady state by warm-up integration followed by damped Newton shooting on
// x(P) − x(0) = 0. Throws InputError for inconsistent sizes, NumericalError naming the stage when
// f returns non-finite values or the shooting does not converge.
SteadyState periodic_steady_state(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                                  const SteadyStateOptions& options = {});

// x(t) from x(0) = x0 under the nominal inputs (RKF 7(8), the tolerances of `options`).
Eigen::VectorXd integrate_state(const NonlinearSystem& system, const Eigen::VectorXd& x0, double t0,
                                double t1, const SteadyStateOptions& options = {});

enum class JacobianMethod {
  central,               // central differences with a small per-state step; the default
  averaged_perturbation  // the thesis's averaged-perturbation procedure (eqs. 2.35–2.36): a
                         // finite one-sided perturbation of perturbation_fraction times the
                         // state's mean magnitude on the orbit (at least perturbation_floor), the
                         // rate responses divided by it at each phase
};

struct LinearizationOptions {
  JacobianMethod method = JacobianMethod::central;
  // averaged_perturbation only (thesis eqs. 2.35–2.36):
  double perturbation_fraction = 0.1;  // the thesis's 10 % of the nominal value
  double perturbation_floor = 0.01;    // perturbation for states whose nominal value is near 0 (SI)
  int phases = 24;                     // N Jacobians at t_i = i P / N
  int harmonics = 4;                   // highest order K kept in the fit (N ≥ 2K + 1 resolves it)
  SteadyStateOptions steady_state;
  // Central-difference step for state j: step_scale · max(|x*_j(t_i)|, 1) (ε^{1/3} ≈ 6e-6).
  double step_scale = 6e-6;
  // Called with a one-line description at each stage (warm-up, every Newton iteration, the
  // Jacobians, the aliasing check); empty: silent. The library itself never prints.
  std::function<void(const std::string&)> progress;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct Linearization : Outcome {
  SteadyState steady_state;
  std::vector<double> phase_times;         // t_i
  std::vector<Eigen::VectorXd> orbit;      // x*(t_i)
  std::vector<Eigen::MatrixXd> A_samples;  // ∂f/∂x at (x*(t_i), u*(t_i), t_i)
  std::vector<Eigen::MatrixXd> B_samples;  // ∂f/∂u (n × m; empty when m = 0)
  PeriodicMatrix A, B;                     // harmonic fits up to K (B only when m > 0)
  Eigen::MatrixXd A_mean;                  // Ā
  Eigen::MatrixXd A_rms;                   // RMS of the oscillating part of each entry
  double A_fit_residual = 0.0;  // max_i ‖A_i − A(t_i)‖ / max(‖Ā‖, 1) at the sample phases
  double B_fit_residual = 0.0;
  // Largest change of the kept coefficients when the phases are doubled, relative to
  // max(‖Ā‖, 1): content above N/2 aliases into them when this is not small.
  double aliasing_change = 0.0;
  // warnings: too few phases for the harmonics, and aliasing (aliasing_change > 1e-6).

  // "converged: 12 states, 24 phases, 4 harmonics, fit residual 1e-3, aliasing change 2e-9"
  std::string brief_report() const;
};

Linearization linearize(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                        const LinearizationOptions& options = {});

}  // namespace floquet
