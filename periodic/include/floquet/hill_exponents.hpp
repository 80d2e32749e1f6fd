// Poincaré exponents by the Hill (harmonic-balance) method, an independent cross-check of the
// monodromy routes: no time stepping at all. A solution x(t) = e^{ωt} p(t) with p periodic,
// p(t) = a₀ + Σ_{k=1..H} (a_k cos kΩt + b_k sin kΩt), turns x' = A(t) x into the eigenproblem
//   L c = ω c,   L = [A(t) · − d/dt] on the 2H + 1 real harmonics (Galerkin truncation),
// a sparse real matrix of n(2H + 1) rows whose blocks couple harmonics k and k ± m through A's
// order-m terms. Every exponent appears as a family ω + ijΩ (j = −H … H); the eigenvalues nearest a
// real shift σ are found by shift-invert Arnoldi (Spectra's GenEigsRealShiftSolver, the
// shifted L factored by KLU; below 600 rows every eigenpair densely). Of each family the one
// member in the strip −Ω/2 < Im ω ≤ Ω/2 is kept (repeated exponents keep their multiplicity; a
// negative real multiplier's two edge members ω ± iΩ/2 count once); the others are counted as
// rejected, as are truncation artefacts (eigenvectors with more than 1e-3 of their energy in the
// top quarter of the harmonics). H starts high enough for A's fastest possible oscillation (its
// skew part's bound) to be resolved and is doubled until two truncations (H/2 and H) agree.
//
//   floquet::HillOptions options;
//   options.count = 4;                                  // the 4 leading exponents
//   const floquet::HillResult r = floquet::hill_exponents(A, options);
//   std::puts(r.brief_report().c_str());   // "converged: 4 leading exponents (shift 2.3 1/s), ..."
#pragma once

#include <limits>
#include <string>

#include <Eigen/Dense>

#include "floquet/sparse_periodic_matrix.hpp"
#include "floquet/status.hpp"

namespace floquet {

struct HillOptions {
  int count = 10;  // K ≥ 1 exponents; a conjugate pair cut by K is completed
  // NaN (default): the K exponents of largest real part, the leading ones. The shift is then an
  // upper bound of every Re ω (the log-norm bound max_i [A₀ᵢᵢ + ½Σ_{j≠i}|A₀ᵢⱼ + A₀ⱼᵢ|] +
  // Σ_k max_i Σ_j (|sym C_k|ᵢⱼ + |sym S_k|ᵢⱼ), plus 1/P), and more eigenvalues nearest it are
  // computed until every exponent above the K-th is certainly among them: one of real part r has
  // its strip member within √((σ − r)² + (Ω/2)²) of σ.
  // A number σ (1/s): the K exponents nearest σ (e.g. near the stability boundary, σ = 0).
  double shift = std::numeric_limits<double>::quiet_NaN();
  // H; 0: automatic, doubled from max(8, 4·highest order, ⌈(4/3)(skew bound/Ω + highest order)⌉)
  int harmonics = 0;
  int max_harmonics = 512;
  double tolerance = 1e-8;  // relative, as LeadingExponentResult::error_estimate
  int subspace = 0;         // Arnoldi's Krylov dimension; 0: max(2·candidates + 1, 20)
  int max_restarts = 1000;
  bool is_valid(std::string* why) const;
};

struct HillResult : Outcome {
  double period = 0.0;
  Eigen::Index dimension = 0;  // n
  int count = 0;
  int harmonics = 0;    // H of the values returned
  double shift = 0.0;   // σ used
  bool leading = true;  // the K of largest real part (no shift given), else the K nearest σ
  Eigen::VectorXcd exponents, multipliers;  // decreasing real part, positive imaginary first
  // Per value (1/s): |ω(H) − ω(H/2)| + the Ritz residual ‖L v − ω v‖ / ‖v‖.
  Eigen::VectorXd absolute_errors;
  // Per value: the eigenvector's share of energy in harmonics above H/2 (small: resolved).
  Eigen::VectorXd tail_energy;
  int rejected = 0;  // eigenvalues dropped: truncation artefacts and other members of a family
  double error_estimate = 0.0;  // max absolute error / max(max|ω|, 1/P)
  // "converged: 4 exponents nearest 0.3 1/s, 16 harmonics (n(2H+1) = 99), error estimate 1e-12"
  std::string brief_report() const;
};

// Throws InputError for invalid options, a piecewise-constant A (its harmonics decay like 1/k:
// use a monodromy route) or count too large for the truncated matrix; NumericalError when the
// shifted Hill matrix is singular (σ an eigenvalue) or Arnoldi fails.
HillResult hill_exponents(const SparsePeriodicMatrix& A, const HillOptions& options = {});

}  // namespace floquet
