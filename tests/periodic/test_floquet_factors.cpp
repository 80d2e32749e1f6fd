#include "floquet/floquet_factors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/model_file.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;
using floquet::testing::examples_dir;
constexpr double pi = std::numbers::pi;

// Φ(t, 0) independent of the factors: for piecewise-constant A the exact product of segment
// exponentials, otherwise the adaptive RKF 7(8) integrator at tight tolerance.
Eigen::MatrixXd reference_transition(const PeriodicMatrix& A, double t) {
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  if (A.form() == PeriodicMatrix::Form::sampled &&
      A.interpolation() == Interpolation::piecewise_constant) {
    const std::size_t N = A.samples().size();
    const double width = A.period() / static_cast<double>(N);
    for (std::size_t j = 0; j * width < t; ++j) {
      const double length = std::min(width, t - j * width);
      phi = linalg::expm(A.samples()[j % N] * length) * phi;
    }
    return phi;
  }
  StepRuleOptions tight;
  tight.relative_tolerance = 1e-13;
  tight.absolute_tolerance = 1e-15;
  const auto stepper = make_stepper(StepRule::npass, A, tight);
  for (double start = 0.0; start < t; start += A.period())
    phi = stepper->step(start, std::min(t, start + A.period())).transition * phi;
  return phi;
}

// max over t in [0, 2P) of ‖Φ(t,0) − F(t) e^{Jt} F(0)⁻¹‖ / ‖Φ(t,0)‖.
double factorization_error(const PeriodicMatrix& A, const FloquetFactors& f) {
  double worst = 0.0;
  const Eigen::MatrixXd F0_inverse = f.F0().inverse();
  for (int i = 0; i < 14; ++i) {
    const double t = A.period() * (0.0731 + 0.1427 * i);  // irregular points in [0, 2P)
    const Eigen::MatrixXd phi = reference_transition(A, t);
    const Eigen::MatrixXd factored = f.F(t) * linalg::expm(f.J() * t) * F0_inverse;
    worst = std::max(worst, (phi - factored).norm() / phi.norm());
  }
  return worst;
}

// How far G is from the factor at t rebuilt from the independent transition matrix,
// F_ref(t) = Φ(t,0) F(0) e^{−Jt}: ‖G − F_ref(t)‖ / (‖Φ(t,0)‖ ‖F(0)‖ ‖e^{−Jt}‖). The denominator
// is what the reference's own relative error in Φ is multiplied by on its way into F_ref, so the
// ratio is comparable across models, including those whose exponents are far apart (there
// ‖e^{−Jt}‖ ‖Φ(t,0)‖ ≫ ‖F(t)‖ and no integration of Φ resolves F_ref(t) to full relative accuracy).
double deviation_from_reference_factor(const PeriodicMatrix& A, const FloquetFactors& f, double t,
                                       const Eigen::MatrixXd& G) {
  const Eigen::MatrixXd phi = reference_transition(A, t);
  const Eigen::MatrixXd decay = linalg::expm(-f.J() * t);
  const Eigen::MatrixXd reference = phi * f.F0() * decay;
  return (G - reference).norm() / (phi.norm() * f.F0().norm() * decay.norm());
}

// Largest distance of an exponent of a from the nearest of b, imaginary parts modulo Ω,
// relative to max(max|b|, 1/P).
double exponent_gap(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b, double P) {
  double scale = 1.0 / P;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    scale = std::max(scale, std::abs(b[i]));
  return floquet::testing::largest_exponent_distance(a, b, P) / scale;
}

void expect_valid_factors(const PeriodicMatrix& A, FactorPeriodicity expected) {
  const FloquetFactors f = compute_floquet_factors(A);
  EXPECT_EQ(f.periodicity(), expected);
  EXPECT_LT(factorization_error(A, f), 1e-10);
  EXPECT_LT(f.closure_residual(), 1e-10);
  const double P = A.period();
  const Eigen::MatrixXd D = f.signature().asDiagonal();
  for (int i = 0; i < 7; ++i) {
    const double t = P * (0.0613 + 0.1379 * i);  // irregular points in [0, P), off the step grid
    SCOPED_TRACE("t = " + std::to_string(t));
    // F(t) itself against Φ(t,0) F(0) e^{−Jt}, Φ independent of the factors.
    EXPECT_LT(deviation_from_reference_factor(A, f, t, f.F(t)), 1e-10);
    // Periodicity F(t + P) = F(t) D: F(t) (one period earlier) against the factor rebuilt from an
    // independent Φ(t + P, 0), i.e. D, J and F(0) against the true monodromy.
    EXPECT_LT(deviation_from_reference_factor(A, f, t + P, f.F(t) * D), 1e-10);
  }
  // The exponents of J are the Poincaré exponents.
  EXPECT_LT(exponent_gap(f.exponents(), poincare_exponents(A).exponents, A.period()), 1e-10);
  EXPECT_TRUE(f.is_modal());
}

TEST(FloquetFactors, FactorizeTheExampleModels) {
  const std::vector<std::pair<const char*, FactorPeriodicity>> cases{
      {"damped-mathieu.yaml", FactorPeriodicity::periodic},
      {"markus-yamabe.yaml", FactorPeriodicity::periodic},
      {"mathieu-stable.yaml", FactorPeriodicity::periodic},
      {"mathieu-unstable.yaml", FactorPeriodicity::antiperiodic},
      {"meissner.yaml", FactorPeriodicity::antiperiodic},
      {"synthetic-12-state.yaml", FactorPeriodicity::periodic}};
  for (const auto& [file, periodicity] : cases) {
    SCOPED_TRACE(file);
    expect_valid_factors(load_model(examples_dir() / file).A, periodicity);
  }
}

TEST(FloquetFactors, ZhouHagiwaraNegativeMultipliersGiveRealAntiperiodicFactors) {
  // A(t) = [[−1 − sin²2t, 2 − 0.5 sin 4t], [−2 − 0.5 sin 4t, −1 − cos²2t]], P = π/2:
  // multipliers −e^{−π/2} and −e^{−π}, i.e. exponents −1 and −2 with imaginary part π/P = 2.
  const double P = pi / 2.0;
  Eigen::MatrixXd A0(2, 2), C(2, 2), S(2, 2);
  A0 << -1.5, 2.0, -2.0, -1.5;
  C << 0.5, 0.0, 0.0, -0.5;
  S << 0.0, -0.5, -0.5, 0.0;
  const auto A = PeriodicMatrix::harmonic(P, A0, {{1, C, S}});
  expect_valid_factors(A, FactorPeriodicity::antiperiodic);
  const FloquetFactors f = compute_floquet_factors(A);
  const Eigen::VectorXcd mu = f.exponents();
  EXPECT_NEAR(mu[0].real(), -1.0, 1e-10);
  EXPECT_NEAR(mu[1].real(), -2.0, 1e-10);
  EXPECT_DOUBLE_EQ(mu[0].imag(), pi / P);
  EXPECT_EQ(f.signature(), Eigen::Vector2d(-1.0, -1.0));
  // F(P) = −F(0), with F(P) rebuilt from the independent Φ(P, 0): M F(0) = −F(0) e^{JP}.
  EXPECT_LT(deviation_from_reference_factor(A, f, P, -f.F0()), 1e-10);
}

TEST(FloquetFactors, EqualNegativeMultipliersPairIntoAPeriodicBlock) {
  // Eigenvalues −0.1 ± iπ/P: the monodromy is −e^{−0.1P} I, one real 2×2 block with Im = π/P.
  const double P = 2.0;
  Eigen::MatrixXd A0(2, 2);
  A0 << -0.1, pi / P, -pi / P, -0.1;
  const auto A = PeriodicMatrix::constant(P, A0);
  expect_valid_factors(A, FactorPeriodicity::periodic);
  const FloquetFactors f = compute_floquet_factors(A);
  ASSERT_EQ(f.blocks().size(), 1u);
  EXPECT_EQ(f.blocks()[0].size, 2);
  EXPECT_NEAR(f.blocks()[0].exponent.imag(), pi / P, 1e-14);
}

TEST(FloquetFactors, MixedSignsAreTwicePeriodic) {
  // Mathieu in its first instability tongue (both multipliers negative) beside a decaying state.
  const Model mathieu = load_model(examples_dir() / "mathieu-unstable.yaml");
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(3, 3), C = Eigen::MatrixXd::Zero(3, 3);
  A0.topLeftCorner(2, 2) = mathieu.A.constant_term();
  A0(2, 2) = -0.5;
  A0(2, 0) = 0.3;  // coupling into the third state
  C.topLeftCorner(2, 2) = mathieu.A.harmonics()[0].cos;
  const auto A =
      PeriodicMatrix::harmonic(mathieu.period, A0, {{1, C, Eigen::MatrixXd::Zero(3, 3)}});
  expect_valid_factors(A, FactorPeriodicity::double_period);
}

TEST(FloquetFactors, DefectiveMonodromyFallsBackToTheLogarithm) {
  Eigen::MatrixXd jordan(2, 2);
  jordan << -0.5, 1.0, 0.0, -0.5;
  const auto A = PeriodicMatrix::constant(1.0, jordan);
  const FloquetFactors f = compute_floquet_factors(A);
  EXPECT_FALSE(f.is_modal());
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("nearly defective"), std::string::npos);
  EXPECT_LT((f.J() - jordan).norm(), 1e-10);
  EXPECT_LT(factorization_error(A, f), 1e-10);
  EXPECT_EQ(f.F0(), Eigen::MatrixXd::Identity(2, 2));
}

TEST(FloquetFactors, InverseFitReproducesTheInverseToItsReportedResidual) {
  for (const char* file :
       {"damped-mathieu.yaml", "synthetic-12-state.yaml", "mathieu-unstable.yaml"}) {
    SCOPED_TRACE(file);
    const Model m = load_model(examples_dir() / file);
    for (int harmonics : {1, 3, 12}) {
      FloquetFactorOptions options;
      options.harmonics = harmonics;
      const FloquetFactors f = compute_floquet_factors(m.A, options);
      double largest = 0.0, deviation = 0.0;
      for (int i = 0; i < 9; ++i) {
        const double t = f.fit_period() * (0.0317 + 0.1093 * i);  // not on the sample grid
        const Eigen::MatrixXd exact = f.F(t).inverse();
        largest = std::max(largest, exact.norm());
        deviation = std::max(deviation, (exact - f.inverse_fit()(t)).norm());
      }
      EXPECT_LE(deviation / largest, 1.5 * f.inverse_fit_residual() + 1e-13) << "K = " << harmonics;
      EXPECT_LE(f.inverse_fit().highest_order(), harmonics);
    }
  }
}

TEST(FloquetFactors, GridHasTheRequestedPoints) {
  const Model m = load_model(examples_dir() / "damped-mathieu.yaml");
  FloquetFactorOptions options;
  options.grid = 10;
  const FloquetFactors f = compute_floquet_factors(m.A, options);
  ASSERT_EQ(f.grid_times().size(), 10u);
  EXPECT_EQ(f.steps() % 10, 0);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(f.grid_times()[k], m.period * k / 10.0, 1e-14);
    // The stored F(t_k) against Φ(t_k, 0) F(0) e^{−J t_k} from an independent integration (k = 0
    // is F(0) itself).
    EXPECT_LT(deviation_from_reference_factor(m.A, f, f.grid_times()[k], f.grid_values()[k]), 1e-10)
        << "k = " << k;
  }
}

TEST(FloquetFactors, RejectsBadOptions) {
  const auto A = PeriodicMatrix::constant(1.0, -Eigen::MatrixXd::Identity(2, 2));
  FloquetFactorOptions bad;
  bad.grid = -1;
  EXPECT_THROW(compute_floquet_factors(A, bad), InputError);
  bad.grid = 0;
  bad.harmonics = -2;
  EXPECT_THROW(compute_floquet_factors(A, bad), InputError);
  EXPECT_THROW(compute_floquet_factors(PeriodicMatrix::constant(1.0, Eigen::MatrixXd::Zero(2, 3))),
               InputError);
}

}  // namespace
