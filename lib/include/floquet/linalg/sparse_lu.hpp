// Sparse LU factorizations of many matrices that share one pattern, on SuiteSparse's KLU (Davis &
// Palamadai Natarajan, "Algorithm 907: KLU", ACM TOMS 37, 2010): the fill-reducing ordering (BTF
// + AMD) is computed once for the pattern (SparseLuAnalysis) and each matrix on it is factored
// numerically with partial pivoting (SparseLu). KLU needs no BLAS, so a program that uses it
// still starts without loading one.
//
//   floquet::linalg::SparseColumnMatrix M = ...;           // n×n, compressed
//   auto analysis = std::make_shared<const floquet::linalg::SparseLuAnalysis>(M);
//   floquet::linalg::SparseLu lu(analysis, M);             // throws LinalgError if singular
//   Eigen::MatrixXd B = Eigen::MatrixXd::Ones(M.rows(), 2);
//   lu.solve_in_place(B);                                  // B ← M⁻¹ B
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace floquet::linalg {

// KLU's compressed-column form with int indices.
using SparseColumnMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The symbolic analysis of a square pattern (its values are not read). Throws LinalgError for a
// non-square or uncompressed matrix or when KLU refuses it (out of memory, too large).
class SparseLuAnalysis {
 public:
  explicit SparseLuAnalysis(const SparseColumnMatrix& pattern);
  ~SparseLuAnalysis();
  SparseLuAnalysis(const SparseLuAnalysis&) = delete;
  SparseLuAnalysis& operator=(const SparseLuAnalysis&) = delete;

  Eigen::Index rows() const { return rows_; }
  Eigen::Index nonzeros() const { return nonzeros_; }
  // Whether M has exactly the analysed pattern (compared by its index arrays).
  bool matches(const SparseColumnMatrix& M) const;

 private:
  friend class SparseLu;
  Eigen::Index rows_ = 0, nonzeros_ = 0;
  Eigen::VectorXi outer_, inner_;  // the pattern, kept to check the matrices factored on it
  void* symbolic_ = nullptr;       // klu_symbolic
};

// One numeric factorization. Thread-safe: a solve locks the factor's workspace.
class SparseLu {
 public:
  // Throws LinalgError when M is not on the analysis's pattern, is numerically singular (a zero
  // pivot) or is not finite.
  SparseLu(std::shared_ptr<const SparseLuAnalysis> analysis, const SparseColumnMatrix& M);
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  // B ← M⁻¹ B for a block of right-hand sides (n rows, column-major).
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const;
  // Entries of the L and U factors of the diagonal blocks and of the blocks off them (KLU's
  // block triangular form).
  std::size_t factor_entries() const { return factor_entries_; }
  // The factorization's memory: L and U in KLU's 16-byte units, the off-block entries (a value
  // and an index), the per-row permutations, pointers, pivots and scale factors (about 40 bytes
  // a row) and the solve's workspace.
  std::size_t bytes() const { return bytes_; }
  // min |u_ii| / max |u_ii| over U's diagonal (KLU's klu_rcond): a cheap warning sign of a
  // nearly singular matrix, not a condition number.
  double pivot_ratio() const { return pivot_ratio_; }

 private:
  std::shared_ptr<const SparseLuAnalysis> analysis_;
  void* numeric_ = nullptr;  // klu_numeric
  std::size_t factor_entries_ = 0, bytes_ = 0;
  double pivot_ratio_ = 0.0;
  mutable std::mutex solving_;
};

}  // namespace floquet::linalg
