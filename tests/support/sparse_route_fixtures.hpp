// Shared by the sparse routes' tests: a small dense model with two harmonics (the reference for
// the steps' order) and the options of the ten-leading-values tests.
#pragma once

#include <Eigen/Dense>

#include "floquet/leading_exponents.hpp"
#include "floquet/periodic_matrix.hpp"

namespace floquet::testing {

inline PeriodicMatrix small_harmonic_model() {
  Eigen::MatrixXd A0(3, 3), C(3, 3), S(3, 3);
  A0 << -0.4, 1.0, 0.0, -1.0, -0.3, 0.5, 0.2, 0.0, -0.8;
  C << 0.3, 0.0, 0.1, 0.0, -0.2, 0.0, 0.4, 0.1, 0.0;
  S << 0.0, 0.5, 0.0, -0.1, 0.0, 0.2, 0.0, 0.0, 0.3;
  return PeriodicMatrix::harmonic(2.0, A0, {{1, C, S}, {2, 0.5 * S, 0.5 * C}});
}

inline LeadingExponentOptions ten_leading() {
  LeadingExponentOptions options;
  options.count = 10;
  options.tolerance = 1e-10;
  return options;
}

}  // namespace floquet::testing
