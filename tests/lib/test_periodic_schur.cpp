#include "floquet/linalg/periodic_schur.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "floquet/linalg/eigen.hpp"

namespace {

using floquet::linalg::LogEigenvalue;
using floquet::linalg::periodic_schur;
using floquet::linalg::PeriodicSchurOptions;

Eigen::MatrixXd random_matrix(std::mt19937& rng, int n, double diagonal_shift) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      M(i, j) = normal(rng);
  M.diagonal().array() += diagonal_shift;
  return M;
}

std::vector<std::complex<double>> sorted_logs(const std::vector<LogEigenvalue>& values) {
  std::vector<std::complex<double>> logs;
  for (const auto& v : values)
    logs.push_back(v.log());
  std::sort(logs.begin(), logs.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return logs;
}

TEST(PeriodicSchur, MatchesEigenvaluesOfFormedProductWhenWellConditioned) {
  std::mt19937 rng(12345);
  const int n = 5, p = 7;
  std::vector<Eigen::MatrixXd> factors;
  Eigen::MatrixXd product = Eigen::MatrixXd::Identity(n, n);
  for (int k = 0; k < p; ++k) {
    factors.push_back(random_matrix(rng, n, 3.0) / 3.0);
    product = factors.back() * product;
  }
  const auto result = periodic_schur(factors);
  ASSERT_EQ(result.eigenvalues.size(), static_cast<std::size_t>(n));
  const Eigen::VectorXcd expected = floquet::linalg::eigenvalues(product);
  std::vector<std::complex<double>> exact(expected.data(), expected.data() + n);
  for (const auto& e : result.eigenvalues) {
    const std::complex<double> value = e.value();
    const auto nearest = std::min_element(exact.begin(), exact.end(), [&](auto a, auto b) {
      return std::abs(a - value) < std::abs(b - value);
    });
    EXPECT_LT(std::abs(*nearest - value), 1e-11 * std::abs(value));
    exact.erase(nearest);
  }
}

// Factors A_k = S_{k+1} D_k S_k⁻¹ with S_p = S_0: the product is S_0 (Π D_k) S_0⁻¹, so its
// eigenvalues are known exactly even when they span thousands of orders of magnitude.
struct CyclicProduct {
  std::vector<Eigen::MatrixXd> factors;
  std::vector<std::complex<double>> exact_logs;  // sorted by decreasing real part
};

CyclicProduct cyclic_product(int p, double seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  const int n = 5;
  std::vector<Eigen::MatrixXd> S;
  for (int k = 0; k < p; ++k)
    S.push_back(random_matrix(rng, n, 4.0));
  S.push_back(S.front());
  const double rates[3] = {2.0, 0.1, -3.0};  // log-modulus per factor of the real eigenvalues
  const double pair_rate = -0.7, pair_angle = 0.3;
  CyclicProduct c;
  for (int k = 0; k < p; ++k) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
    D(0, 0) = std::exp(rates[0]);
    D(1, 1) = -std::exp(rates[1]);  // negative: the product's sign alternates with p
    D(2, 2) = std::exp(rates[2]);
    const double r = std::exp(pair_rate);
    D(3, 3) = r * std::cos(pair_angle), D(3, 4) = r * std::sin(pair_angle);
    D(4, 3) = -r * std::sin(pair_angle), D(4, 4) = r * std::cos(pair_angle);
    c.factors.push_back(S[k + 1] * D * S[k].inverse());
  }
  const double pi = std::numbers::pi;
  const double angle = std::remainder(p * pair_angle, 2.0 * pi);
  c.exact_logs = {{p * rates[0], 0.0},
                  {p * rates[1], p % 2 ? pi : 0.0},
                  {p * pair_rate, std::abs(angle)},
                  {p * pair_rate, -std::abs(angle)},
                  {p * rates[2], 0.0}};
  return c;
}

TEST(PeriodicSchur, ResolvesEigenvaluesBeyondTheDoubleRange) {
  // p = 401: moduli e^{802}, e^{40}, e^{−281}, e^{−1203}; the formed product overflows.
  const CyclicProduct c = cyclic_product(401, 7);
  const auto logs = sorted_logs(periodic_schur(c.factors).eigenvalues);
  ASSERT_EQ(logs.size(), c.exact_logs.size());
  for (std::size_t i = 0; i < logs.size(); ++i) {
    EXPECT_NEAR(logs[i].real(), c.exact_logs[i].real(), 1e-11 * std::abs(c.exact_logs[i].real()))
        << "eigenvalue " << i;
    EXPECT_NEAR(logs[i].imag(), c.exact_logs[i].imag(), 1e-9) << "eigenvalue " << i;
  }
}

TEST(PeriodicSchur, EvenCountOfNegativeFactorsGivesPositiveEigenvalue) {
  const CyclicProduct c = cyclic_product(40, 3);
  const auto logs = sorted_logs(periodic_schur(c.factors).eigenvalues);
  EXPECT_NEAR(logs[1].real(), 4.0, 1e-12);
  EXPECT_EQ(logs[1].imag(), 0.0);
}

TEST(PeriodicSchur, SchurFactorsSatisfyTheirDefinition) {
  const CyclicProduct c = cyclic_product(6, 11);
  PeriodicSchurOptions options;
  options.compute_schur_factors = true;
  const auto r = periodic_schur(c.factors, options);
  const int p = static_cast<int>(c.factors.size());
  ASSERT_EQ(static_cast<int>(r.T.size()), p);
  for (int j = 0; j < p; ++j) {
    const Eigen::MatrixXd& Aj = c.factors[p - 1 - j];  // SLICOT order
    const Eigen::MatrixXd& Zj = r.Z[j];
    const Eigen::MatrixXd& Znext = r.Z[(j + 1) % p];
    EXPECT_LT((Zj.transpose() * Aj * Znext - r.T[j]).norm(), 1e-12 * Aj.norm()) << "factor " << j;
    EXPECT_LT((Zj.transpose() * Zj - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-13);
    for (int col = 0; col < 5; ++col)
      for (int row = col + (j == 0 ? 2 : 1); row < 5; ++row)
        EXPECT_EQ(r.T[j](row, col), 0.0);
  }
}

TEST(PeriodicSchur, StaysBackwardStableForLongStronglyGrowingProducts) {
  // The regime where SLICOT's MB03WD loses backward stability (residual 5e-2 observed for this
  // exact case: n = 3, p = 40, growth e^{±1} per factor); the periodic QZ keeps it at rounding.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 3, p = 40;
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      S(i, j) += 0.3 * normal(rng);
  const Eigen::Vector3d d(std::exp(1.0), 1.0, std::exp(-1.0));
  const Eigen::MatrixXd A = S * d.asDiagonal() * S.inverse();
  PeriodicSchurOptions options;
  options.compute_schur_factors = true;
  const auto r = periodic_schur(std::vector<Eigen::MatrixXd>(p, A), options);
  double worst = 0.0;
  for (int j = 0; j < p; ++j)
    worst = std::max(worst, (r.Z[j].transpose() * A * r.Z[(j + 1) % p] - r.T[j]).norm() / A.norm());
  EXPECT_LT(worst, 1e-14);
  const auto logs = sorted_logs(r.eigenvalues);
  EXPECT_NEAR(logs[0].real(), 40.0, 1e-12);
  EXPECT_NEAR(logs[1].real(), 0.0, 1e-12);
  EXPECT_NEAR(logs[2].real(), -40.0, 1e-12);
}

TEST(PeriodicSchur, SingleFactorIsOrdinaryEigenproblem) {
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, -4.0, 0.0;  // eigenvalues ±2i
  const auto r = periodic_schur({A});
  ASSERT_EQ(r.eigenvalues.size(), 2u);
  EXPECT_NEAR(r.eigenvalues[0].log_modulus, std::log(2.0), 1e-14);
  EXPECT_NEAR(std::abs(r.eigenvalues[0].argument), std::numbers::pi / 2, 1e-14);
}

TEST(PeriodicSchur, RejectsBadInput) {
  EXPECT_THROW(periodic_schur({}), std::invalid_argument);
  EXPECT_THROW(periodic_schur({Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(3, 3)}),
               std::invalid_argument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(2, 2);
  bad(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(periodic_schur({bad}), std::invalid_argument);
}

}  // namespace
