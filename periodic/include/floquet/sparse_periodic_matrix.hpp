// A large sparse periodic matrix A(t + P) = A(t) in harmonic form,
// A(t) = A₀ + Σ_k (C_k cos kΩt + S_k sin kΩt), Ω = 2π/P, or piecewise constant (A(t) = A_j on
// [jP/N, (j+1)P/N)), held on the union of the terms' patterns
// so that any linear combination Σ_i w_i A(t_i) is one pass over the values (no allocation, no
// pattern merge per step). Memory: (1 + 2K) values and one index per structural nonzero.
//
//   floquet::SparseRowMatrix A0 = ..., C1 = ..., S1 = ...;     // n×n each
//   const auto A = floquet::SparsePeriodicMatrix::harmonic(2.0, A0, {{1, C1, S1}});
//   floquet::SparseRowMatrix G;
//   const double times[] = {0.1, 0.3}, weights[] = {0.5, 0.5};
//   A.combination(times, weights, G);   // G = (A(0.1) + A(0.3)) / 2
#pragma once

#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "floquet/periodic_matrix.hpp"

namespace floquet {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct SparseHarmonic {
  int order = 1;        // positive, unique within a series
  SparseRowMatrix cos;  // same shape as the constant term; an empty 0×0 matrix means zero
  SparseRowMatrix sin;
};

// Bounds over the period from A's terms (Gershgorin on the symmetric parts, 1-norms of the skew
// parts): every eigenvalue λ of (A(t) + A(t)ᵀ)/2 lies in [lowest_symmetric, highest_symmetric]
// and ‖(A(t) − A(t)ᵀ)/2‖₂ ≤ skew_norm, for every t (Bendixson: Re λ(A(t)) lies in the first
// interval, |Im λ(A(t))| ≤ skew_norm).
struct SpectralBounds {
  double lowest_symmetric = 0.0, highest_symmetric = 0.0, skew_norm = 0.0;
};

class SparsePeriodicMatrix {
 public:
  SparsePeriodicMatrix() = default;

  // Throws InputError on a non-square or mismatched term, non-finite entries, a non-positive
  // period, or non-positive or repeated orders.
  static SparsePeriodicMatrix harmonic(double period, const SparseRowMatrix& constant,
                                       const std::vector<SparseHarmonic>& terms = {});

  // N ≥ 1 pieces: A(t) = samples[j] on [jP/N, (j+1)P/N). Throws InputError as harmonic() does.
  static SparsePeriodicMatrix piecewise_constant(double period,
                                                 const std::vector<SparseRowMatrix>& samples);

  // The sparse form of a dense periodic matrix with a harmonic series (the harmonic form and
  // trigonometric samples) or of piecewise-constant samples; exact zeros are dropped. Throws
  // InputError for a callable.
  static SparsePeriodicMatrix from_dense(const PeriodicMatrix& A);

  double period() const { return period_; }
  Eigen::Index rows() const { return pattern_.rows(); }
  Eigen::Index nonzeros() const { return pattern_.nonZeros(); }  // of the union pattern
  int highest_order() const { return orders_.empty() ? 0 : orders_.back(); }
  // The number of constant pieces (0 for the harmonic form): steps must not straddle their
  // boundaries, so a step count must be a multiple of it.
  int pieces() const { return static_cast<int>(pieces_.size()); }
  const std::vector<int>& orders() const { return orders_; }
  double mean_trace() const;  // trace of the period average (1/s)
  // Σ of the terms' 1-norms (the largest piece's 1-norm): an upper bound of sup_t ‖A(t)‖₁.
  double norm_bound() const;

  // out = Σ_i weights[i] · A(times[i]), on the union pattern (out keeps it across calls).
  void combination(std::span<const double> times, std::span<const double> weights,
                   SparseRowMatrix& out) const;
  // A(t) as a sparse matrix on the union pattern.
  SparseRowMatrix at(double t) const;
  SpectralBounds spectral_bounds() const;
  // The harmonic form's terms on the union pattern: A₀, and C_k, S_k of orders()[index]
  // (zero matrices of a piecewise-constant A but its mean as A₀).
  SparseRowMatrix constant_term() const;
  SparseRowMatrix cos_term(std::size_t index) const;
  SparseRowMatrix sin_term(std::size_t index) const;

 private:
  double period_ = 1.0;
  SparseRowMatrix pattern_;                 // the union pattern (values unused)
  Eigen::VectorXd constant_;                // A₀'s values on the pattern (pieces: their mean)
  std::vector<Eigen::VectorXd> pieces_;     // the piecewise-constant form, on the pattern
  std::vector<int> orders_;                 // ascending
  std::vector<Eigen::VectorXd> cos_, sin_;  // per order, on the pattern
};

}  // namespace floquet
