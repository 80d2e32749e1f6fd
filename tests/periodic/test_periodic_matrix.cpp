#include "floquet/periodic_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "floquet/errors.hpp"

namespace {

using namespace floquet;
constexpr double pi = std::numbers::pi;

Eigen::MatrixXd mat2(double a, double b, double c, double d) {
  Eigen::MatrixXd m(2, 2);
  m << a, b, c, d;
  return m;
}

// A band-limited test function of order ≤ 2 with period P.
Eigen::MatrixXd band_limited(double t, double P) {
  const double w = 2.0 * pi / P;
  return mat2(1.0 + 0.5 * std::cos(w * t), -0.3 * std::sin(2.0 * w * t),
              0.2 + std::sin(w * t) * std::cos(w * t),
              -1.0 + 0.7 * std::cos(2.0 * w * t) - 0.1 * std::sin(w * t));
}

TEST(PeriodicMatrix, HarmonicEvaluationAndPeriodicity) {
  const double P = 2.0;
  const auto A = PeriodicMatrix::harmonic(
      P, mat2(1, 2, 3, 4),
      {{1, mat2(0.5, 0, 0, 0), mat2(0, 0.25, 0, 0)}, {3, mat2(0, 0, 1, 0), mat2(0, 0, 0, -1)}});
  const double w = pi;
  for (double t : {0.0, 0.37, 1.9, -0.6, 7.3}) {
    const Eigen::MatrixXd expected = mat2(1 + 0.5 * std::cos(w * t), 2 + 0.25 * std::sin(w * t),
                                          3 + std::cos(3 * w * t), 4 - std::sin(3 * w * t));
    EXPECT_LT((A(t) - expected).norm(), 1e-14) << "t = " << t;
  }
  EXPECT_EQ(A.highest_order(), 3);
  EXPECT_EQ(A.mean(), mat2(1, 2, 3, 4));
  EXPECT_DOUBLE_EQ(A.mean_trace(), 5.0);
}

// The series is summed three harmonics per pass; every entry must still be the left-to-right
// sum mean + c₁C₁ + s₁S₁ + c₂C₂ + … to the bit, for any number of harmonics (1 to 7: a first pass
// of one or three, full passes of three, a tail of one or two).
TEST(PeriodicMatrix, HarmonicSeriesIsSummedTermByTermForAnyCount) {
  const double P = 1.7;
  for (int count = 0; count <= 7; ++count) {
    std::vector<Harmonic> terms;
    for (int k = 1; k <= count; ++k)
      terms.push_back({k, Eigen::MatrixXd::Random(6, 6) / k, Eigen::MatrixXd::Random(6, 6) / k});
    const Eigen::MatrixXd mean = Eigen::MatrixXd::Random(6, 6);
    const auto A = PeriodicMatrix::harmonic(P, mean, terms);
    for (const double t : {0.0, 0.41, 1.33}) {
      Eigen::MatrixXd expected = mean;
      const double phase = 2.0 * pi / P * t;
      for (const Harmonic& h : terms) {
        expected += std::cos(h.order * phase) * h.cos;
        expected += std::sin(h.order * phase) * h.sin;
      }
      EXPECT_EQ(A(t), expected) << count << " harmonics, t = " << t;
    }
  }
}

TEST(PeriodicMatrix, TrigonometricSamplesInterpolateExactly) {
  for (int N : {5, 6, 8}) {
    SCOPED_TRACE(N);
    const double P = 1.5;
    std::vector<Eigen::MatrixXd> samples;
    for (int j = 0; j < N; ++j)
      samples.push_back(band_limited(P * j / N, P));
    const auto A = PeriodicMatrix::sampled(P, samples, Interpolation::trigonometric);
    ASSERT_TRUE(A.has_harmonic_series());
    for (int j = 0; j < N; ++j)
      EXPECT_LT((A(P * j / N) - samples[j]).norm(), 1e-14);
    // Order-2 content is resolved exactly by N ≥ 5 samples anywhere in the period.
    for (double t : {0.1, 0.77, 1.31})
      EXPECT_LT((A(t) - band_limited(t, P)).norm(), 1e-14) << t;
    EXPECT_NEAR(A.mean_trace(), 0.0, 1e-15);
  }
}

TEST(PeriodicMatrix, EvenSampleCountSplitsTheNyquistTerm) {
  // N = 4 samples of cos(2Ωt) (the Nyquist frequency): the real interpolant is cos(2Ωt) itself.
  const double P = 1.0;
  std::vector<Eigen::MatrixXd> samples;
  for (int j = 0; j < 4; ++j)
    samples.push_back(Eigen::MatrixXd::Constant(1, 1, std::cos(2 * 2 * pi * j / 4.0)));
  const auto A = PeriodicMatrix::sampled(P, samples);
  for (double t : {0.0, 0.1, 0.3, 0.55})
    EXPECT_NEAR(A(t)(0, 0), std::cos(4 * pi * t), 1e-14);
}

TEST(PeriodicMatrix, PiecewiseConstantSamplesAndBreakpoints) {
  const double P = 3.0;
  const auto A = PeriodicMatrix::sampled(P, {mat2(1, 0, 0, 1), mat2(2, 0, 0, 2), mat2(3, 0, 0, 3)},
                                         Interpolation::piecewise_constant);
  EXPECT_FALSE(A.has_harmonic_series());
  EXPECT_EQ(A.breakpoints(), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(A(0.0)(0, 0), 1.0);
  EXPECT_EQ(A(0.999)(0, 0), 1.0);
  EXPECT_EQ(A(1.0)(0, 0), 2.0);
  EXPECT_EQ(A(2.5)(0, 0), 3.0);
  EXPECT_EQ(A(3.2)(0, 0), 1.0);
  EXPECT_EQ(A(-0.5)(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(A.mean_trace(), 4.0);
  EXPECT_DOUBLE_EQ(A.norm_bound(), 3.0);
}

TEST(PeriodicMatrix, CallableMeanByQuadrature) {
  const double P = 2.0;
  const auto A = PeriodicMatrix::callable(P, 2, 2, [P](double t) { return band_limited(t, P); });
  EXPECT_LT((A.mean() - mat2(1.0, 0.0, 0.2, -1.0)).norm(), 1e-14);
  EXPECT_LT((A(0.4) - band_limited(0.4, P)).norm(), 0.0 + 1e-15);
  // Breakpoints are reduced into [0, P) and sorted.
  const auto B = PeriodicMatrix::callable(
      P, 1, 1, [](double t) { return Eigen::MatrixXd::Constant(1, 1, t < 0.5 ? 1.0 : 3.0); },
      {2.5});
  EXPECT_EQ(B.breakpoints(), (std::vector<double>{0.0, 0.5}));
  EXPECT_NEAR(B.mean()(0, 0), (0.5 * 1.0 + 1.5 * 3.0) / 2.0, 1e-14);
}

TEST(PeriodicMatrix, CallableShapeAndFinitenessAreChecked) {
  EXPECT_THROW(PeriodicMatrix::callable(1.0, 2, 2,
                                        [](double t) {
                                          return t < 0.9 ? Eigen::MatrixXd::Zero(2, 2)
                                                         : Eigen::MatrixXd::Zero(3, 3);
                                        },
                                        {0.9}),
               InputError);
  EXPECT_THROW(PeriodicMatrix::callable(
                   1.0, 1, 1, [](double) { return Eigen::MatrixXd::Constant(1, 1, std::nan("")); }),
               NumericalError);
}

TEST(PeriodicMatrix, RejectsBadConstruction) {
  EXPECT_THROW(PeriodicMatrix::constant(0.0, mat2(1, 0, 0, 1)), InputError);
  EXPECT_THROW(PeriodicMatrix::constant(-1.0, mat2(1, 0, 0, 1)), InputError);
  EXPECT_THROW(PeriodicMatrix::constant(std::nan(""), mat2(1, 0, 0, 1)), InputError);
  EXPECT_THROW(PeriodicMatrix::harmonic(1.0, mat2(1, 0, 0, 1), {{0, mat2(0, 0, 0, 0), {}}}),
               InputError);
  EXPECT_THROW(PeriodicMatrix::harmonic(1.0, mat2(1, 0, 0, 1),
                                        {{1, mat2(0, 0, 0, 0), {}}, {1, {}, mat2(0, 0, 0, 0)}}),
               InputError);
  EXPECT_THROW(
      PeriodicMatrix::harmonic(1.0, mat2(1, 0, 0, 1), {{1, Eigen::MatrixXd::Zero(3, 3), {}}}),
      InputError);
  EXPECT_THROW(PeriodicMatrix::sampled(1.0, {}), InputError);
  EXPECT_THROW(PeriodicMatrix::sampled(1.0, {mat2(1, 0, 0, 1), Eigen::MatrixXd::Zero(3, 3)}),
               InputError);
  Eigen::MatrixXd inf = mat2(1, 0, 0, 1);
  inf(0, 1) = INFINITY;
  EXPECT_THROW(PeriodicMatrix::constant(1.0, inf), InputError);
}

}  // namespace
