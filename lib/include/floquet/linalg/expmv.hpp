// The action of a sparse matrix exponential on a block of vectors, Y = exp(t G) X, without forming
// exp(t G): the truncated Taylor series with scaling of Al-Mohy & Higham ("Computing the action of
// the matrix exponential", SIAM J. Sci. Comput. 33, 2011), shifted by μ = trace(G)/n.
//
//   Eigen::SparseMatrix<double, Eigen::RowMajor> G = ...;   // n×n
//   Eigen::MatrixXd X = Eigen::MatrixXd::Random(G.rows(), 3);
//   floquet::linalg::ExpmvWorkspace work;
//   const floquet::linalg::ExpmvInfo info = floquet::linalg::expmv_in_place(G, 0.1, X, work);
//   // X now holds exp(0.1 G) X; info.products sparse products were spent.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace floquet::linalg {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct ExpmvOptions {
  // The series of each sub-step stops when its last two terms are below tolerance · ‖partial
  // sum‖ (max-abs norms over the block), Al-Mohy & Higham's early termination.
  double tolerance = 0x1p-53;
  // Sub-steps are chosen so that ‖t (G − μI)‖₁ / s ≤ max_scaled_norm. Larger values take fewer
  // sub-steps of more terms; 2 keeps the cancellation within e² ≈ 7 of the unit roundoff for
  // matrices whose shifted field of values is in the left half-plane.
  double max_scaled_norm = 2.0;
  int max_terms = 60;  // per sub-step; the series of a scaled norm ≤ 2 converges in ~25
  // More sub-steps than this (a very stiff or very long t G) throw LinalgError instead of
  // running for hours.
  long max_substeps = 1L << 20;
  // Threads of each sparse product (rows split in contiguous ranges; each row's sum is formed
  // in the same order whatever the split, so results are bit-identical for any count). Products
  // of fewer than parallel_nonzeros structural nonzeros × columns run on the calling thread: each
  // split product starts its helper threads, which costs more than it saves on small products
  // (rotated test system, 2 threads against 1: n = 1e5 with 1e6 nonzeros 26.5 s against 33.1 s;
  // n = 2e4 with 2e5 nonzeros 5.7 s against 5.3 s).
  int threads = 1;
  long parallel_nonzeros = 500000;
};

struct ExpmvInfo {
  int substeps = 0;
  int products = 0;              // sparse-matrix × block products
  bool terms_exhausted = false;  // some sub-step reached max_terms before the tolerance
};

// Scratch storage; reusing one across calls of the same block shape allocates nothing.
struct ExpmvWorkspace {
  Eigen::MatrixXd term, next, sum;
};

// The shift μ = trace(G)/n and ‖G − μI‖₁ of a generator, computed once where it is reused.
struct ShiftedNorm {
  double shift = 0.0;
  double norm1 = 0.0;
};

// ‖G − μI‖₁ with μ = trace(G)/n, the norm the sub-step count is chosen from.
double shifted_norm1(const SparseRowMatrix& G, double* shift = nullptr);
ShiftedNorm shifted_norm(const SparseRowMatrix& G);

// X ← exp(t G) X for a square G and a block X with G.rows() rows. Throws LinalgError when the
// sub-step count would exceed options.max_substeps.
ExpmvInfo expmv_in_place(const SparseRowMatrix& G, double t, Eigen::Ref<Eigen::MatrixXd> X,
                         ExpmvWorkspace& work, const ExpmvOptions& options = {});
// The same with shifted_norm(G) given by a caller that applies the same G many times.
ExpmvInfo expmv_in_place(const SparseRowMatrix& G, const ShiftedNorm& norm, double t,
                         Eigen::Ref<Eigen::MatrixXd> X, ExpmvWorkspace& work,
                         const ExpmvOptions& options = {});

}  // namespace floquet::linalg
