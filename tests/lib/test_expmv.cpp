#include "floquet/linalg/expmv.hpp"

#include <gtest/gtest.h>

#include <random>

#include "floquet/linalg/expm.hpp"

namespace {

using floquet::linalg::expmv_in_place;
using floquet::linalg::ExpmvWorkspace;
using floquet::linalg::SparseRowMatrix;

// A random sparse n×n matrix with a negative diagonal (a discretized-diffusion-like spectrum)
// and `per_row` off-diagonal entries of size ≤ 1 per row.
SparseRowMatrix random_sparse(int n, int per_row, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> column(0, n - 1);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, -3.0 + unit(random));
    for (int k = 0; k < per_row; ++k)
      entries.emplace_back(i, column(random), unit(random));
  }
  SparseRowMatrix G(n, n);
  G.setFromTriplets(entries.begin(), entries.end());
  return G;
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

TEST(Expmv, MatchesTheDenseExponentialOnABlockFromSmallToLargeNorms) {
  const SparseRowMatrix G = random_sparse(80, 4, 3);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(80, 3);
  ExpmvWorkspace work;
  for (double t : {1e-3, 0.1, 1.0, 10.0}) {
    Eigen::MatrixXd Y = X;
    const auto info = expmv_in_place(G, t, Y, work);
    const Eigen::MatrixXd exact = floquet::linalg::expm(t * Eigen::MatrixXd(G)) * X;
    EXPECT_LT(relative_error(Y, exact), 1e-13) << "t = " << t;
    EXPECT_FALSE(info.terms_exhausted);
  }
}

TEST(Expmv, SubstepsGrowWithTheShiftedNormAndTheWorkStaysNearTheTaylorCount) {
  const SparseRowMatrix G = random_sparse(50, 3, 5);
  double shift = 0.0;
  const double norm = floquet::linalg::shifted_norm1(G, &shift);
  EXPECT_NEAR(shift, Eigen::MatrixXd(G).trace() / 50.0, 1e-14);
  ExpmvWorkspace work;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Ones(50, 1);
  const auto info = expmv_in_place(G, 19.9 / norm, Y, work);
  EXPECT_EQ(info.substeps, 10);  // ‖tB‖ = 19.9, at most two per sub-step
  // Terms of a scaled norm 2 to 2^-53: about 25 per sub-step at most.
  EXPECT_LE(info.products, 10 * 30);
  EXPECT_GE(info.products, 10 * 10);
}

TEST(Expmv, NegativeTimeInvertsAndTheIdentityBlockGivesTheExponential) {
  const SparseRowMatrix G = random_sparse(30, 2, 11);
  ExpmvWorkspace work;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Identity(30, 30);
  expmv_in_place(G, 0.7, Y, work);
  EXPECT_LT(relative_error(Y, floquet::linalg::expm(0.7 * Eigen::MatrixXd(G))), 1e-13);
  expmv_in_place(G, -0.7, Y, work);
  EXPECT_LT((Y - Eigen::MatrixXd::Identity(30, 30)).norm(), 1e-12);
}

TEST(Expmv, ThreadsSplitTheRowsAndGiveBitIdenticalResults) {
  const SparseRowMatrix G = random_sparse(3000, 6, 17);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(3000, 2);
  floquet::linalg::ExpmvOptions options;
  options.parallel_nonzeros = 0;  // split even this small product
  ExpmvWorkspace work;
  Eigen::MatrixXd one = X;
  expmv_in_place(G, 0.5, one, work, options);
  for (int threads : {2, 3}) {
    options.threads = threads;
    Eigen::MatrixXd split = X;
    expmv_in_place(G, 0.5, split, work, options);
    EXPECT_EQ((split - one).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
  }
}

}  // namespace
