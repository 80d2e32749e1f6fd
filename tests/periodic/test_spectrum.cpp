// Shared spectrum helpers (sorting, principal strip, distance and pairing modulo Ω), the truncated
// harmonic fit and the number formatting used in messages.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "floquet/format.hpp"
#include "floquet/harmonic_fit.hpp"
#include "floquet/spectrum.hpp"

namespace floquet {
namespace {

constexpr double two_pi = 6.283185307179586;
using C = std::complex<double>;

TEST(Spectrum, SortsByRealPartThenImaginaryPart) {
  Eigen::VectorXcd w(5);
  w << C(-1, 0), C(0.5, -2), C(0.5, 2), C(3, 0), C(-1, 1);
  sort_exponents(w);
  Eigen::VectorXcd expected(5);
  expected << C(3, 0), C(0.5, 2), C(0.5, -2), C(-1, 1), C(-1, 0);
  EXPECT_EQ(w, expected);
}

TEST(Spectrum, PrincipalStripIsHalfOpen) {
  const double P = 2.0, half = 3.141592653589793 / P;  // strip (−π/P, π/P]
  EXPECT_NEAR(principal_exponent(C(0.1, 7.0), P).imag(), 7.0 - 2 * two_pi / P, 1e-14);
  EXPECT_DOUBLE_EQ(principal_exponent(C(0.1, 7.0), P).real(), 0.1);
  EXPECT_NEAR(principal_exponent(C(0.0, half), P).imag(), half, 1e-15);
  EXPECT_NEAR(principal_exponent(C(0.0, -half), P).imag(), half, 1e-15);  // −π/P → +π/P
  EXPECT_NEAR(principal_exponent(C(0.0, -0.3), P).imag(), -0.3, 1e-15);
}

TEST(Spectrum, DistanceAndPairingCompareImaginaryPartsModuloOmega) {
  const double omega = 3.0;
  EXPECT_NEAR(exponent_distance(C(1, 0.2), C(1, 0.2 + 2 * omega), omega), 0.0, 1e-14);
  EXPECT_NEAR(exponent_distance(C(0, 0), C(3, 4), 100.0), 5.0, 1e-14);
  Eigen::VectorXcd reference(3), values(3);
  reference << C(-1, 0), C(-2, 1), C(-2, -1);
  // A permutation, one member shifted by Ω and one moved by 1e-3 in its real part.
  values << C(-2, -1 + omega), C(-1.001, 0), C(-2, 1);
  EXPECT_NEAR(largest_pairing_distance(reference, values, omega), 1e-3, 1e-12);
  // Greedy pairing: two values near the same reference entry cannot both use it.
  Eigen::VectorXcd near_one(2), two(2);
  two << C(0, 0), C(10, 0);
  near_one << C(0.1, 0), C(-0.1, 0);
  EXPECT_NEAR(largest_pairing_distance(two, near_one, 100.0), 10.1, 1e-12);
}

TEST(HarmonicFit, RecoversAndTruncatesAKnownSeries) {
  const double P = 1.5, w = two_pi / P;
  const Eigen::Matrix2d c0 = (Eigen::Matrix2d() << 1, 2, 3, 4).finished();
  const Eigen::Matrix2d c1 = (Eigen::Matrix2d() << 0.5, 0, 0, -0.5).finished();
  const Eigen::Matrix2d s3 = (Eigen::Matrix2d() << 0, 0.25, 0.125, 0).finished();
  auto exact = [&](double t) -> Eigen::MatrixXd {
    return c0 + c1 * std::cos(w * t) + s3 * std::sin(3 * w * t);
  };
  std::vector<Eigen::MatrixXd> samples;
  const int N = 16;
  for (int j = 0; j < N; ++j)
    samples.push_back(exact(P * j / N));
  std::vector<double> off_grid;
  for (int k = 0; k < 40; ++k)
    off_grid.push_back(0.0371 * k);

  const PeriodicMatrix full = truncated_harmonic_fit(P, samples, 3);
  EXPECT_LT(relative_fit_residual(full, exact, off_grid), 1e-14);
  EXPECT_EQ(full.highest_order(), 3);

  // Order 1 only: the fit is c0 + c1 cos(ωt), so the residual is the dropped s3 term's share.
  const PeriodicMatrix first = truncated_harmonic_fit(P, samples, 1);
  auto first_exact = [&](double t) -> Eigen::MatrixXd { return c0 + c1 * std::cos(w * t); };
  EXPECT_LT(relative_fit_residual(first, first_exact, off_grid), 1e-14);
  const double dropped = relative_fit_residual(first, exact, off_grid);
  EXPECT_GT(dropped, 0.01);
  EXPECT_LT(dropped, s3.norm() / c0.norm() * 1.01);
}

TEST(Format, SignificantDigitsAndComplexNumbers) {
  EXPECT_EQ(format_number(2.6123e-11), "2.61e-11");
  EXPECT_EQ(format_number(0.5, 6), "0.5");
  EXPECT_EQ(format_number(1e300), "1e+300");
  EXPECT_EQ(format_complex(C(-1.0, 2.0)), "-1+2i");
  EXPECT_EQ(format_complex(C(0.25, -0.5), 3), "0.25-0.5i");
  EXPECT_EQ(format_complex(C(3.0, 0.0)), "3");
}

}  // namespace
}  // namespace floquet
