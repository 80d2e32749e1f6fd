#include "floquet/linalg/expm.hpp"

#include "floquet/linalg/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

namespace {

using floquet::linalg::expm;
using floquet::linalg::precise_expm;

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

Eigen::MatrixXd extended_precision_exponential(const Eigen::MatrixXd& A) {
  return LongMatrix(A.cast<long double>()).exp().cast<double>();
}

// exp(θ [[a, b], [−b, a]]) = e^{aθ} [[cos bθ, sin bθ], [−sin bθ, cos bθ]].
Eigen::MatrixXd rotation_exponential(double a, double b, double theta) {
  Eigen::MatrixXd E(2, 2);
  E << std::cos(b * theta), std::sin(b * theta), -std::sin(b * theta), std::cos(b * theta);
  return std::exp(a * theta) * E;
}

Eigen::MatrixXd nonnormal_test_matrix() {
  // V diag(λ) V⁻¹ with a non-orthogonal V: exact exponential V diag(e^λ) V⁻¹.
  Eigen::MatrixXd V(3, 3);
  V << 1, 2, 0, 0, 1, 3, 1, 0, 1;
  return V;
}

TEST(Expm, MatchesClosedFormForRotationBlock) {
  Eigen::MatrixXd A(2, 2);
  A << -0.3, 2.0, -2.0, -0.3;
  EXPECT_LT(relative_error(expm(1.7 * A), rotation_exponential(-0.3, 2.0, 1.7)), 1e-14);
}

TEST(Expm, MatchesEigenDecompositionForNonNormalMatrix) {
  const Eigen::MatrixXd V = nonnormal_test_matrix();
  const Eigen::Vector3d lambda(-2.0, 0.5, 1.5);
  const Eigen::MatrixXd A = V * lambda.asDiagonal() * V.inverse();
  const Eigen::MatrixXd exact = V * lambda.array().exp().matrix().asDiagonal() * V.inverse();
  EXPECT_LT(relative_error(expm(A), exact), 1e-13);
}

TEST(Expm, NilpotentJordanBlockIsFiniteSeries) {
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(3, 3);
  N(0, 1) = 1.0, N(1, 2) = 1.0;
  Eigen::MatrixXd exact = Eigen::MatrixXd::Identity(3, 3) + N;
  exact(0, 2) = 0.5;
  EXPECT_LT(relative_error(expm(N), exact), 1e-15);
}

// c (P + 0.05 R / ‖R‖₁) with P a permutation and R random: every ‖A^k‖₁^{1/k} is within 5 % of
// c, so the degree chosen from the powers' norms is the one c selects.
Eigen::MatrixXd near_permutation(Eigen::Index n, double c, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd R(n, n);
  for (Eigen::Index k = 0; k < R.size(); ++k)
    R.data()[k] = normal(rng);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    P((i * 3 + 1) % n, i) = 1.0;
  return c * (P + 0.05 * R / R.cwiseAbs().colwise().sum().maxCoeff());
}

TEST(Expm, EveryPadeDegreeAgreesWithAnIndependentImplementation) {
  // Sizes that select degrees 3, 5, 7, 9 and 13 (with and without scaling), at n = 7 (Eigen's
  // products and LU) and n = 40 (OpenBLAS's dgemm and LAPACK's dgesv, linalg/product.hpp);
  // Eigen's MatrixFunctions module is the independent reference.
  std::mt19937 rng(2024);
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  const std::vector<std::pair<double, int>> cases{{0.01, 3}, {0.2, 5},  {0.7, 7},
                                                  {1.6, 9},  {4.0, 13}, {40.0, 13}};
  for (const Eigen::Index n : {7, 40})
    for (const auto& [c, degree] : cases) {
      const Eigen::MatrixXd A = near_permutation(n, c, rng);
      const auto info =
          floquet::linalg::expm_into(A, result, workspace, floquet::linalg::ExpmApproximant::pade);
      EXPECT_EQ(info.pade_degree, degree) << "n " << n << ", c " << c;
      EXPECT_EQ(info.squarings > 0, A.cwiseAbs().colwise().sum().maxCoeff() > 5.371920351148152)
          << "n " << n << ", c " << c;
      const Eigen::MatrixXd reference = A.exp();
      EXPECT_LT(relative_error(result, reference), 1e-13) << "n " << n << ", c " << c;
    }
}

TEST(Expm, DegreeFromThePowersSavesProductsWithoutLosingAccuracy) {
  // Random dense matrices, whose powers shrink faster than ‖A‖₁^k, and a non-normal Jordan-like
  // block: a lower degree than ‖A‖₁ selects (Higham 2005's 7, 9, 13), with the error against an
  // extended-precision reference (long double, Eigen's MatrixFunctions) still a few ulps.
  std::mt19937 rng(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  const std::vector<std::pair<double, int>> cases{{0.42, 5}, {2.0, 7}, {5.0, 9}};
  std::vector<Eigen::MatrixXd> matrices;
  for (const Eigen::Index n : {7, 40, 200})
    for (const auto& [norm, below] : cases) {
      Eigen::MatrixXd A(n, n);
      for (Eigen::Index k = 0; k < A.size(); ++k)
        A.data()[k] = normal(rng);
      A *= norm / A.cwiseAbs().colwise().sum().maxCoeff();
      matrices.push_back(A);
    }
  Eigen::MatrixXd jordan(2, 2);
  jordan << -0.1, 3.0, 0.0, -0.1;  // ‖A‖₁ = 3.1 (degree 13), ‖A^k‖^{1/k} → 0.1
  matrices.push_back(jordan);
  int lower = 0;
  for (const Eigen::MatrixXd& A : matrices) {
    const double norm = A.cwiseAbs().colwise().sum().maxCoeff();
    const int by_norm = norm <= 0.254 ? 5 : norm <= 0.9504 ? 7 : norm <= 2.0978 ? 9 : 13;
    const auto info =
        floquet::linalg::expm_into(A, result, workspace, floquet::linalg::ExpmApproximant::pade);
    EXPECT_LE(info.pade_degree, by_norm) << "n " << A.rows() << ", norm " << norm;
    lower += info.pade_degree < by_norm;
    const Eigen::MatrixXd reference = extended_precision_exponential(A);
    EXPECT_LT(relative_error(result, reference), 2e-15 * std::sqrt(double(A.rows())))
        << "n " << A.rows() << ", norm " << norm << ", degree " << info.pade_degree;
  }
  EXPECT_EQ(lower, static_cast<int>(matrices.size()));  // each one a degree lower at least
}

TEST(Expm, EveryTaylorDegreeAgreesWithAnExtendedPrecisionReference) {
  // Norms between consecutive θ_m select each degree (every ‖A^k‖₁^{1/k} within 5 % of c), at
  // n = 7 (Eigen's products), 40 and 200 (OpenBLAS); the reference is the Padé algorithm in long
  // double. Beyond θ_30 = 3.54 the Padé approximant takes over: at 4 and 6 after the Taylor
  // choice formed A³, A⁴, A⁵ (the Padé algorithm reuses A⁴; at 6 it scales it, ‖A‖₁ > θ_13), at 40
  // (d₂ beyond 2θ_30) at once.
  std::mt19937 rng(2025);
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  const std::vector<std::pair<double, int>> cases{{0.005, 6}, {0.05, 9}, {0.2, 12}, {0.5, 16},
                                                  {1.1, 20},  {2.0, 25}, {3.0, 30}, {4.0, 0},
                                                  {6.0, 0},   {40.0, 0}};
  for (const Eigen::Index n : {7, 40, 200})
    for (const auto& [c, degree] : cases) {
      const Eigen::MatrixXd A = near_permutation(n, c, rng);
      const auto info = floquet::linalg::expm_into(A, result, workspace);
      EXPECT_EQ(info.taylor_degree, degree) << "n " << n << ", c " << c;
      EXPECT_EQ(info.pade_degree, degree == 0 ? 13 : 0) << "n " << n << ", c " << c;
      EXPECT_LT(relative_error(result, extended_precision_exponential(A)),
                4e-16 * std::sqrt(double(n)) * std::max(1.0, c))
          << "n " << n << ", c " << c << ", degree " << degree;
    }
}

TEST(Expm, TaylorDegreeFromThePowersOfRandomMatrices) {
  // Random dense matrices, whose powers shrink faster than ‖A‖₁^k: the Taylor degree is at most
  // the one ‖A‖₁ alone would select, and the error a few ulps.
  std::mt19937 rng(2026);
  std::normal_distribution<double> normal(0.0, 1.0);
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  const double theta[] = {9.0656564e-3, 8.9577602e-2, 0.29961589, 0.78028742,
                          1.4382525,    2.4285825,    3.5396663};
  const int degrees[] = {6, 9, 12, 16, 20, 25, 30};
  int lower = 0, count = 0;
  for (const Eigen::Index n : {7, 40, 200})
    for (const double norm : {0.42, 2.0, 3.4}) {
      Eigen::MatrixXd A(n, n);
      for (Eigen::Index k = 0; k < A.size(); ++k)
        A.data()[k] = normal(rng);
      A *= norm / A.cwiseAbs().colwise().sum().maxCoeff();
      int by_norm = 0;
      for (int k = 6; k >= 0; --k)
        if (norm <= theta[k]) by_norm = degrees[k];
      const auto info = floquet::linalg::expm_into(A, result, workspace);
      EXPECT_GT(info.taylor_degree, 0) << "n " << n << ", norm " << norm;
      EXPECT_LE(info.taylor_degree, by_norm) << "n " << n << ", norm " << norm;
      lower += info.taylor_degree < by_norm;
      ++count;
      EXPECT_LT(relative_error(result, extended_precision_exponential(A)),
                2e-15 * std::sqrt(double(n)))
          << "n " << n << ", norm " << norm << ", degree " << info.taylor_degree;
    }
  EXPECT_GE(lower, count - 3);  // the powers save a degree, except on the smallest matrices
  // A non-normal block: ‖A‖₁ = 3.1 would ask for degree 30, its powers (d_k → 0.1) for 16.
  Eigen::MatrixXd jordan(2, 2);
  jordan << -0.1, 3.0, 0.0, -0.1;
  const auto info = floquet::linalg::expm_into(jordan, result, workspace);
  EXPECT_EQ(info.taylor_degree, 16);
  EXPECT_LT(relative_error(result, extended_precision_exponential(jordan)), 2e-15);
}

TEST(Expm, TaylorSeriesStopsAtTheSizeLimitUnlessAsked) {
  // Above taylor_size_limit the automatic choice is Padé (its solve is then about as cheap as the
  // Taylor series' extra products); ExpmApproximant::taylor keeps the series, and both agree.
  const Eigen::Index n = floquet::linalg::taylor_size_limit + 1;
  std::mt19937 rng(11);
  const Eigen::MatrixXd A = near_permutation(n, 0.5, rng);
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd automatic, taylor;
  const auto a = floquet::linalg::expm_into(A, automatic, workspace);
  const auto t =
      floquet::linalg::expm_into(A, taylor, workspace, floquet::linalg::ExpmApproximant::taylor);
  EXPECT_EQ(a.taylor_degree, 0);
  EXPECT_EQ(a.pade_degree, 7);
  EXPECT_EQ(t.taylor_degree, 16);
  EXPECT_LT(relative_error(taylor, automatic), 1e-14);
}

// The fixed-size instantiation (N = 2, 3, 4) against the dynamic-size one and Eigen's
// MatrixFunctions, at norms that select every Padé degree.
template <int N>
void expect_fixed_size_agrees(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  floquet::linalg::ExpmWorkspace dynamic_workspace;
  floquet::linalg::FixedExpmWorkspace<N> fixed_workspace;
  for (double norm : {0.01, 0.2, 0.9, 2.0, 5.0, 40.0}) {
    Eigen::Matrix<double, N, N> A, fixed;
    for (Eigen::Index k = 0; k < A.size(); ++k)
      A.data()[k] = normal(rng);
    A *= norm / A.cwiseAbs().colwise().sum().maxCoeff();
    Eigen::MatrixXd dynamic;
    const auto a = floquet::linalg::expm_into(Eigen::MatrixXd(A), dynamic, dynamic_workspace,
                                              floquet::linalg::ExpmApproximant::pade);
    const auto b = floquet::linalg::expm_into(A, fixed, fixed_workspace);
    EXPECT_EQ(a.pade_degree, b.pade_degree) << "N " << N << ", norm " << norm;
    EXPECT_EQ(a.squarings, b.squarings) << "N " << N << ", norm " << norm;
    EXPECT_LT(relative_error(fixed, dynamic), 1e-14) << "N " << N << ", norm " << norm;
    const Eigen::MatrixXd reference = Eigen::MatrixXd(A).exp();
    EXPECT_LT(relative_error(fixed, reference), 1e-13) << "N " << N << ", norm " << norm;
  }
}

TEST(Expm, FixedSizeAgreesWithDynamicSize) {
  std::mt19937 rng(7);
  expect_fixed_size_agrees<2>(rng);
  expect_fixed_size_agrees<3>(rng);
  expect_fixed_size_agrees<4>(rng);
}

TEST(Expm, WorkspaceCanBeReusedAcrossSizes) {
  floquet::linalg::ExpmWorkspace workspace;
  Eigen::MatrixXd result;
  Eigen::MatrixXd A(2, 2);
  A << -0.3, 2.0, -2.0, -0.3;
  floquet::linalg::expm_into(A, result, workspace);
  EXPECT_LT(relative_error(result, rotation_exponential(-0.3, 2.0, 1.0)), 1e-14);
  const Eigen::MatrixXd V = nonnormal_test_matrix();
  const Eigen::Vector3d lambda(-2.0, 0.5, 1.5);
  floquet::linalg::expm_into(V * lambda.asDiagonal() * V.inverse(), result, workspace);
  EXPECT_LT(relative_error(result, V * lambda.array().exp().matrix().asDiagonal() * V.inverse()),
            1e-13);
  floquet::linalg::expm_into(A, result, workspace);
  EXPECT_LT(relative_error(result, rotation_exponential(-0.3, 2.0, 1.0)), 1e-14);
}

TEST(Expm, RejectsNonSquare) {
  EXPECT_THROW(expm(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

// ‖A‖₁ = 2e160: A² overflows before the scaling by 2^-s, and the Padé system is not finite. The
// answer is then a LinalgError at every size, not NaN (Eigen's LU below n = 16, LAPACK above).
TEST(Expm, APowerThatOverflowsIsALinalgErrorAtEverySize) {
  for (const int n : {3, 20}) {
    const Eigen::MatrixXd A = 1e160 * Eigen::MatrixXd::Identity(n, n);
    EXPECT_THROW(expm(A), floquet::linalg::LinalgError) << n;
  }
}

TEST(PreciseExpm, AgreesWithPadeToRounding) {
  const Eigen::MatrixXd V = nonnormal_test_matrix();
  const Eigen::Vector3d lambda(-2.0, 0.5, 1.5);
  const Eigen::MatrixXd A = V * lambda.asDiagonal() * V.inverse();
  const Eigen::MatrixXd exact =
      V * (0.8 * lambda).array().exp().matrix().asDiagonal() * V.inverse();
  const auto r = precise_expm(A, 0.8);
  EXPECT_EQ(
      r.halvings,
      20 + static_cast<int>(std::ceil(std::log2((A * 0.8).cwiseAbs().colwise().sum().maxCoeff()))));
  EXPECT_LT(relative_error(r.value(), exact), 1e-13);
}

TEST(PreciseExpm, IncrementStorageKeepsDigitsThatNaiveFormLoses) {
  // For a small matrix the increment T − I carries the information; the naive form
  // (I + T_a)^(2^N) evaluated by squaring the full matrix loses about 6 digits with N = 20.
  Eigen::MatrixXd A(3, 3);
  A << 0.1, 0.3, 0.0, -0.2, 0.05, 0.1, 0.0, 0.4, -0.3;
  const double tau = 1.0;
  const Eigen::MatrixXd exact = expm(A * tau);
  const auto r = precise_expm(A, tau, {20});
  const double increment_error = relative_error(r.value(), exact);

  const Eigen::MatrixXd X = A * std::ldexp(tau, -20);
  Eigen::MatrixXd T =
      Eigen::MatrixXd::Identity(3, 3) + X + X * X / 2.0 + X * X * X / 6.0 + X * X * X * X / 24.0;
  for (int i = 0; i < 20; ++i)
    T = T * T;
  const double naive_error = relative_error(T, exact);
  EXPECT_LT(increment_error, 1e-14);
  EXPECT_GT(naive_error, 100.0 * increment_error);
}

TEST(PreciseExpm, TaylorStartConvergesWithOrderFourPerHalving) {
  // With N halvings the Taylor truncation error per sub-step is O((τ/2^N)^5), 2^N sub-steps:
  // total O(2^{−4N}), i.e. a factor 16 per extra halving while truncation dominates.
  Eigen::MatrixXd A(2, 2);
  A << -0.5, 3.0, -3.0, -0.5;
  const Eigen::MatrixXd exact = rotation_exponential(-0.5, 3.0, 1.0);
  std::vector<double> errors;
  for (int n = 1; n <= 4; ++n)
    errors.push_back(relative_error(precise_expm(A, 1.0, {n}).value(), exact));
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_NEAR(order, 4.0, 0.3) << "halvings " << k << " -> " << k + 1;
  }
}

}  // namespace
