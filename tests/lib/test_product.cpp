#include "floquet/linalg/product.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

namespace {

using floquet::linalg::multiply_into;

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index k = 0; k < M.size(); ++k)
    M.data()[k] = normal(rng);
  return M;
}

// Both sides of the dgemm threshold (16³), square and rectangular, against Eigen's product
// evaluated independently; (m, k, n) of an m×k times k×n product.
TEST(MultiplyInto, AgreesWithEigenOnBothSidesOfTheThreshold) {
  std::mt19937 rng(11);
  const std::vector<std::array<Eigen::Index, 3>> shapes{
      {3, 3, 3}, {15, 15, 15}, {16, 16, 16}, {17, 17, 17}, {50, 50, 50}, {33, 20, 47}, {1, 200, 1}};
  for (const auto& [m, k, n] : shapes) {
    const Eigen::MatrixXd A = random_matrix(m, k, rng), B = random_matrix(k, n, rng);
    const Eigen::MatrixXd C0 = random_matrix(m, n, rng);
    const Eigen::MatrixXd exact = A * B;
    const double scale = exact.norm() + C0.norm();
    Eigen::MatrixXd C;
    multiply_into(A, B, C);
    EXPECT_LT((C - exact).norm(), 1e-14 * scale) << m << "x" << k << "x" << n;
    C = C0;
    multiply_into(A, B, C, -0.5, 1.0);
    EXPECT_LT((C - (C0 - 0.5 * exact)).norm(), 1e-14 * scale) << m << "x" << k << "x" << n;
    C = C0;
    multiply_into(A, B, C, 2.0, 3.0);
    EXPECT_LT((C - (3.0 * C0 + 2.0 * exact)).norm(), 1e-14 * scale) << m << "x" << k << "x" << n;
  }
}

// beta = 0: C's old contents are never read (BLAS semantics), even when they are NaN, and C is
// resized.
TEST(MultiplyInto, BetaZeroIgnoresAndResizesTheTarget) {
  std::mt19937 rng(5);
  for (Eigen::Index n : {4, 40}) {
    const Eigen::MatrixXd A = random_matrix(n, n, rng), B = random_matrix(n, n, rng);
    Eigen::MatrixXd C = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    multiply_into(A, B, C);
    EXPECT_TRUE(C.allFinite()) << n;
    Eigen::MatrixXd D(1, 1);
    multiply_into(A, B, D);
    EXPECT_EQ(D.rows(), n);
    EXPECT_EQ(D.cols(), n);
    EXPECT_LT((D - A * B).norm(), 1e-14 * (A * B).norm()) << n;
  }
}

TEST(MultiplyInto, RejectsMismatchedSizes) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(20, 30), B = Eigen::MatrixXd::Ones(20, 30);
  Eigen::MatrixXd C;
  EXPECT_THROW(multiply_into(A, B, C), std::invalid_argument);
  const Eigen::MatrixXd Bt = B.transpose();  // A Bt is 20×20
  C = Eigen::MatrixXd::Ones(30, 30);
  EXPECT_THROW(multiply_into(A, Bt, C, 1.0, 1.0), std::invalid_argument);
  C = Eigen::MatrixXd::Ones(20, 20);
  EXPECT_NO_THROW(multiply_into(A, Bt, C, 1.0, 1.0));
}

// The fixed-size overload (Eigen's product) for code written for any matrix type.
TEST(MultiplyInto, FixedSizeOverloadComputesTheSameProduct) {
  Eigen::Matrix3d A, B, C = Eigen::Matrix3d::Identity();
  A << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  B << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  multiply_into(A, B, C, 1.0, 2.0);
  const Eigen::Matrix3d expected = A * B + 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_EQ(C, expected);
}

}  // namespace
