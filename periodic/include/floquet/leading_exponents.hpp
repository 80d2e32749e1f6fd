// The K Floquet multipliers of largest modulus (the K least stable Poincaré exponents) of a large
// sparse x' = A(t) x, from the action of the monodromy matrix alone: implicitly restarted Arnoldi
// (Spectra's GenEigsSolver, with locking of converged Ritz values; block subspace iteration as
// the fallback) on X ↦ Φ(P, 0) X, the step count doubled until two levels agree. The action is
// the exponential route (SparseMonodromy: commutator-free Magnus-4 with expmv) or, for stiff
// models, the implicit route (ImplicitSparseMonodromy: Radau IIA with KLU), chosen from the
// dissipative stiffness. Memory O(nnz·K + n·m), m the
// Krylov dimension; Φ is never formed.
//
//   const floquet::SparseModel model = floquet::load_sparse_model("big.yaml");
//   floquet::LeadingExponentOptions options;
//   options.count = 10;
//   const floquet::LeadingExponentResult r = floquet::leading_exponents(model.A, options);
//   std::puts(r.brief_report().c_str());   // "converged: 10 leading exponents, 64 steps, ..."
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/sparse_periodic_matrix.hpp"
#include "floquet/status.hpp"

namespace floquet {

// What a level of the step doubling reports to a progress callback.
struct LeadingExponentProgress {
  int steps = 0;                   // of the finer level just finished (from the second level on)
  long operator_applications = 0;  // Φ·v so far, all levels
  double error_estimate = 0.0;     // relative, against the level before
};

enum class SparseRoute {
  automatic,    // implicit when the stiffness (LeadingExponentResult::stiffness) exceeds
                // implicit_stiffness
  exponential,  // SparseMonodromy
  implicit,     // ImplicitSparseMonodromy
};

struct LeadingExponentOptions {
  int count = 10;  // K ≥ 1; a conjugate pair cut by K is completed (K + 1 values are returned)
  // The Krylov dimension m (Spectra's ncv); 0 chooses max(2K + 3, K + 13), at most n.
  int subspace = 0;
  // Relative, as ExponentResult::error_estimate: the largest per-value estimate (see
  // LeadingExponentResult::absolute_errors) divided by max(max_i |ω_i|, 1/P), over the K values.
  double tolerance = 1e-10;
  // Arnoldi's stopping test on each Ritz value (Spectra's tol): ‖r‖ ≤ this · |μ|.
  double ritz_tolerance = 1e-12;
  // 0: automatic doubling from initial_steps, the result extrapolated from the last two levels
  // (Richardson); N: the values of N steps, 2N for the estimate.
  int steps = 0;
  int initial_steps = 0;  // 0: four per period of the highest harmonic (the pieces' count)
  int max_steps = 1 << 14;
  int max_restarts = 500;  // per level
  // When Arnoldi has not converged after max_restarts: at most this many iterations of block
  // subspace iteration on the Krylov-dimension block (0: no fallback), with a warning.
  int subspace_iterations = 2000;
  // Threads of the sparse products (and of the implicit route's factorizations); 0: all cores.
  // Results are bit-identical for any count.
  int threads = 0;
  SparseRoute route = SparseRoute::automatic;
  // The exponential route spends about P·‖A‖₁ / 2 sparse products per vector and period (its
  // sub-steps keep h‖A‖₁ ≤ 2); when strongly damped modes make that large (stiffness above
  // this), the implicit route's factorizations cost less.
  double implicit_stiffness = 1e4;
  // The implicit route keeps every step's factors when they fit this many bytes (two step counts
  // are alive at once, so about twice this at the peak).
  std::size_t kept_factor_bytes = std::size_t{1} << 29;
  std::function<void(const LeadingExponentProgress&)> progress;  // after each level, if set

  bool is_valid(std::string* why) const;
};

struct LeadingExponentResult : Outcome {
  double period = 0.0;
  Eigen::Index dimension = 0;
  int count = 0;  // values returned
  // Sorted by decreasing real part of the exponent (pairs: positive imaginary part first).
  Eigen::VectorXcd multipliers, log_multipliers, exponents;
  // ‖Φ x_i − μ_i x_i‖ / (|μ_i| ‖x_i‖) at the finer step count, and the per-value error estimate
  // (1/s): the residual divided by P plus the step-doubling difference |ω_i(N) − ω_i(2N)|,
  // divided by 15 in automatic mode for an extrapolated value (the error of the 2N values, which
  // the extrapolated ones are well within: the exponential rule's error expands in h⁴, h⁶, …; on
  // the implicit route, whose error expands in h⁵, h⁶, …, the values are extrapolated with 1/31
  // but estimated with the same 1/15, the next term being only one power higher), times 16/15
  // with fixed steps (the N-step values' error in the asymptotic range).
  Eigen::VectorXd residuals, absolute_errors;
  std::vector<bool> converged_values;  // absolute_errors[i] ≤ tolerance · scale
  int steps = 0;
  long operator_applications = 0;  // Φ applied to one vector, all levels and the residuals
  long sparse_products = 0;        // sparse-matrix × vector products
  std::string route;               // "exponential" or "implicit"
  // P times a bound of the fastest decay, −min_t λ_min((A + Aᵀ)/2) (Gershgorin on the terms),
  // the dissipative stiffness; oscillation does not count (the implicit steps would damp it).
  double stiffness = 0.0;
  long linear_solves = 0;       // sparse LU block solves (implicit route)
  long factorizations = 0;      // sparse LU factorizations (implicit route)
  double error_estimate = 0.0;  // max_i absolute_errors[i] / scale
  double absolute_error_estimate = 0.0;

  // "converged: 10 leading exponents, 128 steps, 412 applications of the monodromy, ..."
  std::string brief_report() const;
};

// Throws InputError for invalid options or count > n/2 when n ≥ 64 (use the dense route there);
// NumericalError when a multiplier leaves the double range or the model is too stiff for the
// explicit steps.
LeadingExponentResult leading_exponents(const SparsePeriodicMatrix& A,
                                        const LeadingExponentOptions& options = {});

}  // namespace floquet
