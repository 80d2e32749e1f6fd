// The monodromy action X ↦ Φ(P, 0) X of x' = A(t) x for a large sparse A, without forming Φ (n²
// memory) or any matrix exponential: each step is the fourth-order commutator-free Magnus rule
//   Φ(t + h, t) ≈ exp(h (a₂ A₁ + a₁ A₂)) · exp(h (a₁ A₁ + a₂ A₂)),
//   A_j = A(t + c_j h), c = 1/2 ∓ √3/6, a₁ = 1/4 + √3/6, a₂ = 1/4 − √3/6
// (Blanes & Moan 2006; the same Gauss nodes as Magnus-4, without its commutator), and every
// exponential is applied by linalg::expmv_in_place. Its generators are single sparse matrices on
// A's pattern, so one Taylor term costs one sparse product, where Magnus-4's commutator would cost
// four.
//
//   const floquet::SparsePeriodicMatrix A = ...;
//   const floquet::SparseMonodromy phi(A, 64);      // 64 steps over the period
//   Eigen::MatrixXd X = Eigen::MatrixXd::Identity(A.rows(), 2);
//   phi.apply(X);                                  // X ← Φ(P, 0) X
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "floquet/linalg/expmv.hpp"
#include "floquet/sparse_periodic_matrix.hpp"

namespace floquet {

// The work of one application.
struct SparseMonodromyWork {
  long products = 0;        // sparse-matrix × block products
  long solves = 0;          // sparse LU solves of a block (the implicit route)
  long factorizations = 0;  // sparse LU factorizations (the implicit route, when not kept)
  bool terms_exhausted = false;
};

// What the leading-value solvers need of a monodromy action: X ← Φ(P, 0) X on a block, and the
// order of its step rule for the step doubling's error estimate and extrapolation.
class MonodromyAction {
 public:
  virtual ~MonodromyAction() = default;
  virtual Eigen::Index dimension() const = 0;
  virtual int steps() const = 0;
  // The global order p of the rule and whether it is time-symmetric (its error then expands in
  // h^p, h^(p+2), …, else in h^p, h^(p+1), …).
  virtual int order() const = 0;
  virtual bool symmetric() const = 0;
  // X ← Φ(P, 0) X for a block X with n rows. Thread-safe.
  virtual SparseMonodromyWork apply(Eigen::Ref<Eigen::MatrixXd> X) const = 0;
};

class SparseMonodromy final : public MonodromyAction {
 public:
  // steps ≥ 1 equal steps over [0, P); each sparse product on up to `threads` threads (results
  // bit-identical for any count). A must outlive the object. Throws InputError for steps < 1,
  // threads < 1, or steps not a multiple of A's pieces (a constant piece is then stepped exactly:
  // the rule's two exponentials multiply to exp(hA)). Computes the shift and norm of every step's
  // two generators once (2·steps passes over A's values), so that each application only re-forms
  // the generators' values.
  SparseMonodromy(const SparsePeriodicMatrix& A, int steps, int threads = 1);

  Eigen::Index dimension() const override { return A_->rows(); }
  int steps() const override { return steps_; }
  int order() const override { return 4; }
  bool symmetric() const override { return true; }

  // X ← Φ(P, 0) X for a block X with n rows. Thread-safe: state lives in the call.
  SparseMonodromyWork apply(Eigen::Ref<Eigen::MatrixXd> X) const override;

 private:
  const SparsePeriodicMatrix* A_;
  int steps_;
  linalg::ExpmvOptions expmv_;
  std::vector<linalg::ShiftedNorm> norms_;  // two per step, in the order they are applied
};

}  // namespace floquet
