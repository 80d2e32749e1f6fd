#include "floquet/linalg/eigen.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace floquet::linalg;

Eigen::MatrixXd test_matrix() {
  Eigen::MatrixXd A(4, 4);
  A << 1, 2, 0, 0.5,  //
      -3, 1, 0.2, 0,  //
      0, 0, -2, 1,    //
      0.1, 0, 0, -1;
  return A;
}

TEST(EigenDecomposition, ResidualIsRounding) {
  const Eigen::MatrixXd A = test_matrix();
  const EigenDecomposition e = eigen_decomposition(A);
  const Eigen::MatrixXcd residual =
      A.cast<std::complex<double>>() * e.vectors - e.vectors * e.values.asDiagonal();
  EXPECT_LT(residual.norm(), 1e-13 * A.norm());
  EXPECT_GE(e.vector_condition, 1.0);
  EXPECT_LT(e.vector_condition, 1e3);
}

TEST(EigenDecomposition, KnownEigenvaluesOfCompanionMatrix) {
  // x³ − 6x² + 11x − 6 = (x−1)(x−2)(x−3).
  Eigen::MatrixXd C(3, 3);
  C << 6, -11, 6, 1, 0, 0, 0, 1, 0;
  Eigen::VectorXcd values = eigenvalues(C);
  std::vector<double> re;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(values[i].imag(), 0.0, 1e-12);
    re.push_back(values[i].real());
  }
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], 1.0, 1e-12);
  EXPECT_NEAR(re[1], 2.0, 1e-12);
  EXPECT_NEAR(re[2], 3.0, 1e-12);
}

TEST(EigenDecomposition, DefectiveMatrixHasHugeVectorCondition) {
  Eigen::MatrixXd J(2, 2);
  J << 1.0, 1.0, 0.0, 1.0;
  EXPECT_GT(eigen_decomposition(J).vector_condition, 1e7);
}

TEST(RealSchur, ReconstructsAndIsQuasiTriangular) {
  const Eigen::MatrixXd A = test_matrix();
  const RealSchur s = real_schur(A);
  EXPECT_LT((s.Z * s.T * s.Z.transpose() - A).norm(), 1e-13 * A.norm());
  EXPECT_LT((s.Z.transpose() * s.Z - Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-14);
  for (int j = 0; j < 4; ++j)
    for (int i = j + 2; i < 4; ++i)
      EXPECT_EQ(s.T(i, j), 0.0);
}

TEST(EigenDecomposition, RejectsNonFinite) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(eigenvalues(A), std::invalid_argument);
}

}  // namespace
