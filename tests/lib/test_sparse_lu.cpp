// The KLU wrapper: solves against Eigen's dense LU, one analysis shared by matrices on a pattern,
// and its refusals (singular, off-pattern, non-finite).
#include "floquet/linalg/sparse_lu.hpp"

#include <gtest/gtest.h>

#include <random>

#include "floquet/linalg/errors.hpp"

namespace {

using floquet::linalg::LinalgError;
using floquet::linalg::SparseColumnMatrix;
using floquet::linalg::SparseLu;
using floquet::linalg::SparseLuAnalysis;

// A random sparse n×n matrix with a dominant diagonal (well conditioned) scaled by `diagonal`.
SparseColumnMatrix random_matrix(int n, unsigned seed, double diagonal = 4.0) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, diagonal + unit(random));
    entries.emplace_back(i, (i * 7 + 3) % n, unit(random));
    entries.emplace_back((i * 13 + 5) % n, i, unit(random));
  }
  SparseColumnMatrix M(n, n);
  M.setFromTriplets(entries.begin(), entries.end());
  M.makeCompressed();
  return M;
}

TEST(SparseLu, SolvesABlockAsTheDenseLuDoes) {
  const SparseColumnMatrix M = random_matrix(200, 3);
  const auto analysis = std::make_shared<const SparseLuAnalysis>(M);
  const SparseLu lu(analysis, M);
  Eigen::MatrixXd B = Eigen::MatrixXd::Random(200, 3);
  const Eigen::MatrixXd expected = Eigen::MatrixXd(M).partialPivLu().solve(B);
  lu.solve_in_place(B);
  EXPECT_LT((B - expected).norm() / expected.norm(), 1e-13);
  EXPECT_GE(lu.factor_entries(), static_cast<std::size_t>(M.nonZeros()));
  EXPECT_GT(lu.pivot_ratio(), 0.0);
}

TEST(SparseLu, OneAnalysisServesEveryMatrixOnThePattern) {
  const SparseColumnMatrix first = random_matrix(120, 5);
  SparseColumnMatrix second = first;
  Eigen::Map<Eigen::VectorXd>(second.valuePtr(), second.nonZeros()) *= -2.5;
  const auto analysis = std::make_shared<const SparseLuAnalysis>(first);
  const SparseLu a(analysis, first), b(analysis, second);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(120, 1), y = x;
  a.solve_in_place(x);
  b.solve_in_place(y);
  EXPECT_LT((x + 2.5 * y).norm(), 1e-12 * x.norm());  // M₂ = −2.5 M₁
}

TEST(SparseLu, SingularOffPatternAndNonFiniteMatricesAreRefused) {
  SparseColumnMatrix M = random_matrix(50, 7);
  const auto analysis = std::make_shared<const SparseLuAnalysis>(M);
  SparseColumnMatrix zero = M;
  Eigen::Map<Eigen::VectorXd>(zero.valuePtr(), zero.nonZeros()).setZero();
  EXPECT_THROW(SparseLu(analysis, zero), LinalgError);
  EXPECT_THROW(SparseLu(analysis, random_matrix(50, 8, 5.0).transpose()), LinalgError);
  SparseColumnMatrix bad = M;
  bad.valuePtr()[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SparseLu(analysis, bad), LinalgError);
  const SparseColumnMatrix rectangular(4, 5);
  EXPECT_THROW(SparseLuAnalysis{rectangular}, LinalgError);
  const SparseLu lu(analysis, M);
  Eigen::MatrixXd wrong(49, 1);
  EXPECT_THROW(lu.solve_in_place(wrong), LinalgError);
}

}  // namespace
