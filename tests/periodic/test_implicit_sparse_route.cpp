// The implicit sparse route: Radau IIA steps with KLU (their order, L-stability, threads), and
// the leading exponents of a stiff model, chosen automatically, against exact values.
#include <gtest/gtest.h>

#include <chrono>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/implicit_sparse_monodromy.hpp"
#include "floquet/leading_exponents.hpp"
#include "floquet/model_file.hpp"
#include "floquet/monodromy.hpp"
#include "floquet/sparse_model_file.hpp"
#include "rotated_sparse_model.hpp"
#include "sparse_route_fixtures.hpp"
#include "test_support.hpp"

namespace {

using floquet::testing::small_harmonic_model;
using floquet::testing::ten_leading;

using floquet::ImplicitSparseMonodromy;
using floquet::SparsePeriodicMatrix;
using floquet::SparseRowMatrix;

// Radau IIA with three stages has order 5 at the step ends: the error falls ~32 times per halving.
TEST(ImplicitSparseMonodromy, MatchesTheDenseMonodromyAtFifthOrder) {
  const floquet::PeriodicMatrix dense = small_harmonic_model();
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  floquet::SteppingOptions fine;
  fine.steps = 1024;
  const Eigen::MatrixXd exact = floquet::monodromy(dense, fine);
  std::vector<double> errors;
  for (int steps : {8, 16, 32}) {
    Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(3, 3);
    const floquet::SparseMonodromyWork work = ImplicitSparseMonodromy(A, steps).apply(Phi);
    EXPECT_EQ(work.solves, steps);
    EXPECT_EQ(work.factorizations, 0);  // kept from the constructor
    errors.push_back((Phi - exact).norm() / exact.norm());
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double ratio = errors[k - 1] / errors[k];
    EXPECT_GT(ratio, 25.0) << "steps halved " << k;  // 32 for order 5
    EXPECT_LT(ratio, 40.0) << "steps halved " << k;
  }
}

// x' = −λ x with λ h = 1e8: the exact multiplier is 0 and Radau IIA's R(z) ~ 1/z gives ~1e-8 per
// step, where an A-stable but not L-stable rule (Gauss–Legendre, R(−∞) = 1) would give about 1.
TEST(ImplicitSparseMonodromy, StiffModesDecayInsteadOfStayingNearOne) {
  SparseRowMatrix stiff(2, 2);
  stiff.insert(0, 0) = -1e9;
  stiff.insert(1, 1) = -1.0;
  stiff.makeCompressed();
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::harmonic(1.0, stiff);
  Eigen::MatrixXd X = Eigen::MatrixXd::Identity(2, 2);
  ImplicitSparseMonodromy(A, 10).apply(X);
  EXPECT_LT(std::abs(X(0, 0)), 1e-50);
  EXPECT_NEAR(X(1, 1), std::exp(-1.0), 1e-9);
}

TEST(ImplicitSparseMonodromy, FactorsOnThreadsAreBitIdentical) {
  const auto model = floquet::testing::rotated_sparse_model(400, 2, 3, 50.0, 11);
  const SparsePeriodicMatrix A = model.A();
  Eigen::MatrixXd one = Eigen::MatrixXd::Random(400, 2), two = one, refactored = one;
  floquet::ImplicitMonodromyOptions threaded;
  threaded.threads = 2;
  ImplicitSparseMonodromy(A, 16).apply(one);
  ImplicitSparseMonodromy(A, 16, threaded).apply(two);
  EXPECT_EQ(one, two);
  floquet::ImplicitMonodromyOptions unkept;
  unkept.kept_factor_bytes = 0;  // factored again in every application
  const ImplicitSparseMonodromy fresh(A, 16, unkept);
  EXPECT_FALSE(fresh.factors_kept());
  const floquet::SparseMonodromyWork work = fresh.apply(refactored);
  EXPECT_EQ(work.factorizations, 16);
  EXPECT_EQ(one, refactored);
}

TEST(ImplicitSparseMonodromy, BadStepCountsAreInputErrors) {
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(small_harmonic_model());
  EXPECT_THROW(ImplicitSparseMonodromy(A, 0), floquet::InputError);
  floquet::ImplicitMonodromyOptions none;
  none.threads = 0;
  EXPECT_THROW(ImplicitSparseMonodromy(A, 4, none), floquet::InputError);
  SparseRowMatrix a(1, 1), b(1, 1);
  a.insert(0, 0) = -1.0;
  b.insert(0, 0) = -2.0;
  const SparsePeriodicMatrix pieces = SparsePeriodicMatrix::piecewise_constant(1.0, {a, b});
  EXPECT_THROW(ImplicitSparseMonodromy(pieces, 3), floquet::InputError);  // straddles a jump
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(1, 1);
  ImplicitSparseMonodromy(pieces, 64).apply(x);
  EXPECT_NEAR(x(0, 0), std::exp(-1.5), 1e-12);
}

// The rotated exact system with its bulk reaching −1e6 (P·‖A‖₁ ≈ 2e6): too stiff for the
// exponential route (a million sub-steps per period per vector), so the implicit one is chosen,
// and the ten leading exponents are exact to 1e-8 relative.
TEST(LeadingExponents, StiffModelTakesTheImplicitRouteAndIsExact) {
  const auto model = floquet::testing::rotated_sparse_model(2000, 2, 6, 1e6, 5);
  const floquet::LeadingExponentResult r = floquet::leading_exponents(model.A(), ten_leading());
  EXPECT_EQ(r.route, "implicit");
  EXPECT_GT(r.stiffness, 5e5);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  ASSERT_GE(r.count, 10) << r.brief_report();
  for (Eigen::Index i = 0; i < 10; ++i) {
    EXPECT_LT(std::abs(r.exponents[i] - model.exponents[i]), 1e-8 * std::abs(model.exponents[i]))
        << i << ": " << r.exponents[i] << " vs " << model.exponents[i];
    EXPECT_TRUE(r.converged_values[static_cast<std::size_t>(i)]);
  }
  EXPECT_GT(r.linear_solves, 0);
  EXPECT_EQ(r.sparse_products, 0);
}

// Both routes on a mildly stiff model give the same leading values; each estimate covers the
// difference to the exact ones.
TEST(LeadingExponents, TheRoutesAgreeAndTheirEstimatesHold) {
  const auto model = floquet::testing::rotated_sparse_model(600, 2, 5, 30.0, 9);
  floquet::LeadingExponentOptions options = ten_leading();
  for (floquet::SparseRoute route :
       {floquet::SparseRoute::exponential, floquet::SparseRoute::implicit}) {
    options.route = route;
    const floquet::LeadingExponentResult r = floquet::leading_exponents(model.A(), options);
    EXPECT_TRUE(r.converged()) << r.brief_report();
    ASSERT_GE(r.count, 10);
    for (Eigen::Index i = 0; i < 10; ++i) {
      const double error = std::abs(r.exponents[i] - model.exponents[i]);
      EXPECT_LT(error, 1e-9 * std::abs(model.exponents[i])) << r.route << " " << i;
      EXPECT_LE(error, r.absolute_errors[i] + 1e-13) << r.route << " " << i;
    }
  }
  options.route = floquet::SparseRoute::implicit;
  options.steps = 16;  // a coarse fixed count: the estimate still covers the error
  const floquet::LeadingExponentResult coarse = floquet::leading_exponents(model.A(), options);
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(coarse.count, 10); ++i)
    EXPECT_LE(std::abs(coarse.exponents[i] - model.exponents[i]), coarse.absolute_errors[i]) << i;
}

TEST(LeadingExponents, TheImplicitRouteAgreesWithTheDenseRouteOnTheShippedExamples) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(floquet::testing::examples_dir())) {
    const floquet::Model model = floquet::load_model(entry.path());
    const floquet::SparseModel sparse = floquet::load_sparse_model(entry.path());
    const floquet::ExponentResult dense = floquet::poincare_exponents(model.A);
    floquet::LeadingExponentOptions options;
    options.count = static_cast<int>(std::min<Eigen::Index>(4, model.A.rows()));
    options.tolerance = 1e-9;
    options.route = floquet::SparseRoute::implicit;
    const floquet::LeadingExponentResult leading = floquet::leading_exponents(sparse.A, options);
    EXPECT_EQ(leading.route, "implicit");
    const double scale = std::max(1.0 / model.period, std::abs(dense.exponents[0]));
    // Colaneri's second multiplier e^{-48π} is below the action's resolution (dropped, as on
    // the exponential route); every value returned is the dense route's.
    for (Eigen::Index i = 0; i < leading.count; ++i)
      EXPECT_LT(std::abs(leading.exponents[i] - dense.exponents[i]), 1e-8 * scale)
          << entry.path() << " exponent " << i << ": " << leading.exponents[i] << " vs "
          << dense.exponents[i];
    EXPECT_GE(leading.count, 1) << entry.path();
    ++compared;
  }
  EXPECT_EQ(compared, 10);
}

}  // namespace
