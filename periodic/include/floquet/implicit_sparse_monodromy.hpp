// The monodromy action X ↦ Φ(P, 0) X of a stiff large sparse x' = A(t) x by implicit steps: the
// three-stage Radau IIA collocation rule (order 5, L-stable, stiffly accurate; Hairer & Wanner,
// "Solving Ordinary Differential Equations II", §IV.5). A step solves for the stage values
//   Y_i = x + h Σ_j a_ij A(t + c_j h) Y_j,  i = 1, 2, 3,   and takes x ← Y_3,
// one sparse 3n × 3n system per step, factored by KLU (linalg::SparseLu) with one symbolic
// analysis for every step (the pattern is the same). Its stability function R(z) tends to 0 as
// z → −∞, so a stiff mode's multiplier comes out small instead of near 1 (Gauss–Legendre
// collocation, A-stable but not L-stable, would give |R| → 1 and fill the leading multipliers
// with stiff modes).
//
// The factors are kept between applications when they fit `kept_factor_bytes`: Arnoldi applies
// Φ dozens of times, and re-factoring every step each time would cost more than the solves.
//
//   const floquet::ImplicitSparseMonodromy phi(A, 32);   // 32 steps over the period
//   Eigen::MatrixXd X = Eigen::MatrixXd::Identity(A.rows(), 2);
//   phi.apply(X);                                       // X ← Φ(P, 0) X
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "floquet/linalg/sparse_lu.hpp"
#include "floquet/sparse_monodromy.hpp"
#include "floquet/sparse_periodic_matrix.hpp"

namespace floquet {

struct ImplicitMonodromyOptions {
  // The factors of every step are kept when 1.25 × the steps × the first step's factor memory
  // (linalg::SparseLu::bytes) fit this; else each application factors every step again, one after
  // the other, with the same result. The step doubling holds two step counts at once, so the
  // route's peak is about twice this.
  std::size_t kept_factor_bytes = std::size_t{1} << 29;
  // The kept factors are computed on this many threads (each is independent; the same result).
  int threads = 1;
};

class ImplicitSparseMonodromy final : public MonodromyAction {
 public:
  // steps ≥ 1 equal steps over [0, P), a multiple of A's pieces. A must outlive the object.
  // Throws InputError for bad steps, NumericalError when a step's system is singular (h too
  // large against an eigenvalue of A near 1/(h·γ), γ an eigenvalue of the rule's matrix).
  ImplicitSparseMonodromy(const SparsePeriodicMatrix& A, int steps,
                          const ImplicitMonodromyOptions& options = {});

  Eigen::Index dimension() const override { return A_->rows(); }
  int steps() const override { return steps_; }
  int order() const override { return 5; }
  bool symmetric() const override { return false; }
  SparseMonodromyWork apply(Eigen::Ref<Eigen::MatrixXd> X) const override;

  bool factors_kept() const { return !factors_.empty(); }
  std::size_t factor_entries_per_step() const { return factor_entries_; }

 private:
  // Step k's stage matrix I − h (a ⊗ I) diag(A(t + c_j h)) on the fixed pattern.
  void stage_matrix(int k, linalg::SparseColumnMatrix& M) const;
  std::unique_ptr<linalg::SparseLu> factor(int k) const;

  const SparsePeriodicMatrix* A_;
  int steps_;
  double h_;
  linalg::SparseColumnMatrix pattern_;  // 3n × 3n
  // Per structural entry of the stage matrix: its block (i, j) as 3i + j, the index of A's value
  // it scales (−1: none) and whether it is on the diagonal.
  std::vector<int> block_, source_;
  std::vector<char> diagonal_;
  std::shared_ptr<const linalg::SparseLuAnalysis> analysis_;
  std::size_t factor_entries_ = 0;
  std::vector<std::unique_ptr<linalg::SparseLu>> factors_;  // per step, when kept
};

}  // namespace floquet
