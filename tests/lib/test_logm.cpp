#include "floquet/linalg/logm.hpp"

#include <gtest/gtest.h>

#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/expm.hpp"

namespace {

using floquet::linalg::expm;
using floquet::linalg::logm;

TEST(Logm, InvertsExpmForComplexEigenvalues) {
  Eigen::MatrixXd X(4, 4);
  X << -0.2, 1.5, 0.1, 0.0,  //
      -1.5, -0.2, 0.0, 0.3,  //
      0.0, 0.2, 0.4, 0.7,    //
      0.1, 0.0, -0.7, 0.4;
  const Eigen::MatrixXd L = logm(expm(X));
  EXPECT_LT((L - X).norm() / X.norm(), 1e-13);
}

TEST(Logm, KnownLogarithmOfRotation) {
  const double theta = 2.5;  // < π: the principal logarithm is θ J
  Eigen::MatrixXd R(2, 2);
  R << std::cos(theta), std::sin(theta), -std::sin(theta), std::cos(theta);
  Eigen::MatrixXd expected(2, 2);
  expected << 0, theta, -theta, 0;
  EXPECT_LT((logm(R) - expected).norm(), 1e-14);
}

TEST(Logm, RejectsNegativeRealEigenvalue) {
  Eigen::MatrixXd M(2, 2);
  M << -2.0, 0.0, 0.0, 1.0;
  EXPECT_THROW(logm(M), floquet::linalg::NoRealLogarithm);
}

TEST(Logm, RejectsSingular) {
  Eigen::MatrixXd M(2, 2);
  M << 1.0, 2.0, 2.0, 4.0;
  EXPECT_THROW(logm(M), floquet::linalg::NoRealLogarithm);
}

}  // namespace
