#include "floquet/linalg/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using floquet::linalg::gauss_legendre;

TEST(GaussLegendre, IsExactToDegreeTwoNMinusOne) {
  for (int n : {1, 2, 5, 8}) {
    std::vector<double> x, w;
    gauss_legendre(n, 0.0, 0.18, x, w);
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      double sum = 0.0;
      for (int k = 0; k < n; ++k)
        sum += w[k] * std::pow(x[k], degree);
      const double exact = std::pow(0.18, degree + 1) / (degree + 1);
      EXPECT_NEAR(sum, exact, 1e-15 * std::max(1.0, exact)) << "n " << n << " degree " << degree;
    }
  }
}

TEST(GaussLegendre, FivePointNodesOnTheUnitInterval) {
  // The classical closed forms: 1/2 ∓ √(5 ± 2√(10/7))/6, weights (322 ∓ 13√70)/1800 and 64/225.
  std::vector<double> x, w;
  gauss_legendre(5, 0.0, 1.0, x, w);
  ASSERT_EQ(x.size(), 5u);
  const double outer = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 6.0;
  const double inner = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 6.0;
  const double expected_x[5] = {0.5 - outer, 0.5 - inner, 0.5, 0.5 + inner, 0.5 + outer};
  const double w_outer = (322.0 - 13.0 * std::sqrt(70.0)) / 1800.0;
  const double w_inner = (322.0 + 13.0 * std::sqrt(70.0)) / 1800.0;
  const double expected_w[5] = {w_outer, w_inner, 64.0 / 225.0, w_inner, w_outer};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(x[k], expected_x[k], 4e-16) << k;
    EXPECT_NEAR(w[k], expected_w[k], 4e-16) << k;
  }
}

TEST(GaussLegendre, RejectsFewerThanOneNode) {
  std::vector<double> x, w;
  EXPECT_THROW(gauss_legendre(0, 0.0, 1.0, x, w), std::invalid_argument);
}

}  // namespace
