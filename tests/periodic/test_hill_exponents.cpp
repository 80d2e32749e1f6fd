// The Hill route: the exponents of the harmonic-balance eigenproblem against exact values (a
// rotated sparse system), the dense route on the shipped harmonic examples and on random sparse
// models, spectral convergence in H, and its refusals.
#include "floquet/hill_exponents.hpp"

#include <gtest/gtest.h>

#include <random>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/leading_exponents.hpp"
#include "floquet/model_file.hpp"
#include "floquet/sparse_model_file.hpp"
#include "rotated_sparse_model.hpp"
#include "test_support.hpp"

namespace {

using floquet::SparsePeriodicMatrix;
using floquet::SparseRowMatrix;

// The same exponent modulo iΩ (the Hill route returns the strip representative |Im| ≤ Ω/2, the
// exact list may name another member of the family).
double strip_distance(std::complex<double> a, std::complex<double> b, double period) {
  const double omega = 2.0 * floquet::pi / period;
  const std::complex<double> d = a - b;
  return std::abs(std::complex<double>(d.real(), std::remainder(d.imag(), omega)));
}

// x = R(t) z of 600 states, one harmonic: the ten leading exponents (the defaults' shift is the
// log-norm bound, right of every exponent) are exact to 1e-9.
TEST(HillExponents, TenLeadingOfARotatedSystemAreExact) {
  const auto model = floquet::testing::rotated_sparse_model(600, 2, 6, 8.0, 3);
  floquet::HillOptions options;
  options.count = 10;
  options.tolerance = 1e-10;
  const floquet::HillResult r = floquet::hill_exponents(model.A(), options);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  ASSERT_GE(r.count, 10) << r.brief_report();
  for (Eigen::Index i = 0; i < 10; ++i) {
    EXPECT_LT(strip_distance(r.exponents[i], model.exponents[i], model.period), 1e-9)
        << i << ": " << r.exponents[i] << " vs " << model.exponents[i];
    EXPECT_LE(std::abs(r.exponents[i].imag()), floquet::pi / model.period + 1e-12);
  }
}

// Every shipped model in harmonic form, against the dense route's exponents nearest the shift.
TEST(HillExponents, AgreeWithTheDenseRouteOnTheShippedHarmonicExamples) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(floquet::testing::examples_dir())) {
    const floquet::SparseModel sparse = floquet::load_sparse_model(entry.path());
    if (sparse.A.pieces() > 0) {  // Meissner's piecewise-constant A: refused, named
      EXPECT_THROW(floquet::hill_exponents(sparse.A), floquet::InputError);
      continue;
    }
    const floquet::Model model = floquet::load_model(entry.path());
    const floquet::ExponentResult dense = floquet::poincare_exponents(model.A);
    floquet::HillOptions options;
    options.count = static_cast<int>(std::min<Eigen::Index>(4, model.A.rows()));
    options.tolerance = 1e-8;
    const floquet::HillResult hill = floquet::hill_exponents(sparse.A, options);
    EXPECT_TRUE(hill.converged()) << entry.path() << ": " << hill.brief_report();
    ASSERT_EQ(hill.count, options.count) << entry.path() << ": " << hill.brief_report();
    const double scale = std::max(1.0 / model.period, dense.exponents.cwiseAbs().maxCoeff());
    // Each value matched to its own dense exponent, so repeated ones must come out repeated.
    std::vector<bool> used(static_cast<std::size_t>(dense.exponents.size()), false);
    for (Eigen::Index i = 0; i < hill.count; ++i) {
      double nearest = INFINITY;
      Eigen::Index match = -1;
      for (Eigen::Index j = 0; j < dense.exponents.size(); ++j) {
        const double d = strip_distance(hill.exponents[i], dense.exponents[j], model.period);
        if (!used[static_cast<std::size_t>(j)] && d < nearest) nearest = d, match = j;
      }
      ASSERT_GE(match, 0) << entry.path();
      used[static_cast<std::size_t>(match)] = true;
      EXPECT_LT(nearest, 1e-7 * scale)
          << entry.path() << " value " << i << ": " << hill.exponents[i];
    }
    // The leading one is the dense route's leading one.
    EXPECT_LT(std::abs(hill.exponents[0].real() - dense.exponents[0].real()), 1e-7 * scale)
        << entry.path();
    ++compared;
  }
  EXPECT_EQ(compared, 9);
}

// Smooth A: the truncation error falls faster than any power of 1/H. A strongly pumped damped
// Mathieu oscillator (x'' + 0.1 x' + (3 + 16 cos 2t) x = 0, P = π), against the dense route
// (error estimate 2e-14): 6 harmonics leave 3e-10, 8 leave 3e-14.
TEST(HillExponents, ConvergeSpectrallyInTheHarmonics) {
  Eigen::MatrixXd A0(2, 2), C(2, 2);
  A0 << 0, 1, -3, -0.1;
  C << 0, 0, -16, 0;
  const floquet::PeriodicMatrix dense_A =
      floquet::PeriodicMatrix::harmonic(floquet::pi, A0, {{1, C, Eigen::MatrixXd::Zero(2, 2)}});
  floquet::ExponentOptions precise;
  precise.tolerance = 1e-13;
  const floquet::ExponentResult dense = floquet::poincare_exponents(dense_A, precise);
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense_A);
  floquet::HillOptions options;
  options.count = 1;
  std::vector<double> errors;
  for (int H : {6, 8, 12}) {
    options.harmonics = H;
    const floquet::HillResult r = floquet::hill_exponents(A, options);
    ASSERT_EQ(r.count, 1) << r.brief_report();
    errors.push_back(std::abs(r.exponents[0] - dense.exponents[0]));
  }
  EXPECT_GT(errors[0], 1e-11);             // six harmonics do not resolve it
  EXPECT_LT(errors[1], 1e-3 * errors[0]);  // two more take off three digits and more
  EXPECT_LT(errors[2], 1e-12);             // then rounding
}

// With a shift the values nearest it, a conjugate pair cut by K completed: K = 3 near −0.1 of
// the rotated system are the pairs −0.1 ± 0.4i and −0.2 ± 0.8i (its bulk is farther away).
TEST(HillExponents, AShiftGivesTheValuesNearestIt) {
  const auto model = floquet::testing::rotated_sparse_model(200, 2, 6, 8.0, 17);
  floquet::HillOptions options;
  options.count = 3;
  options.shift = -0.1;
  const floquet::HillResult r = floquet::hill_exponents(model.A(), options);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  EXPECT_FALSE(r.leading);
  ASSERT_EQ(r.count, 4) << r.brief_report();
  const std::complex<double> expected[] = {{-0.1, 0.4}, {-0.1, -0.4}, {-0.2, 0.8}, {-0.2, -0.8}};
  for (int i = 0; i < 4; ++i)
    EXPECT_LT(std::abs(r.exponents[i] - expected[i]), 1e-9) << i << ": " << r.exponents[i];
}

// A seeded random sparse model: a stable diagonal, four entries per row in A₀ and in each of two
// harmonics' cosine and sine terms.
SparsePeriodicMatrix random_sparse_model(int n, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> column(0, n - 1);
  auto term = [&](double size, double diagonal) {
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < n; ++i) {
      if (diagonal != 0.0) entries.emplace_back(i, i, diagonal + 0.5 * unit(random));
      for (int k = 0; k < 4; ++k)
        entries.emplace_back(i, column(random), size * unit(random));
    }
    SparseRowMatrix M(n, n);
    M.setFromTriplets(entries.begin(), entries.end());
    return M;
  };
  const SparseRowMatrix A0 = term(0.6, -2.0);
  std::vector<floquet::SparseHarmonic> harmonics;
  for (int order : {1, 2})
    harmonics.push_back({order, term(0.4 / order, 0.0), term(0.4 / order, 0.0)});
  return SparsePeriodicMatrix::harmonic(1.0, A0, harmonics);
}

// Four routes to the same six leading exponents of random sparse models: the dense monodromy,
// the exponential and the implicit sparse routes, and the Hill route.
TEST(HillExponents, RandomSparseModelsAgreeWithEveryOtherRoute) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const SparsePeriodicMatrix A = random_sparse_model(64, seed);
    std::vector<floquet::Harmonic> terms;
    for (std::size_t i = 0; i < A.orders().size(); ++i)
      terms.push_back(
          {A.orders()[i], Eigen::MatrixXd(A.cos_term(i)), Eigen::MatrixXd(A.sin_term(i))});
    const floquet::ExponentResult dense = floquet::poincare_exponents(
        floquet::PeriodicMatrix::harmonic(1.0, Eigen::MatrixXd(A.constant_term()), terms));
    const double scale = std::max(1.0, std::abs(dense.exponents[0]));
    floquet::HillOptions hill_options;
    hill_options.count = 6;
    const floquet::HillResult hill = floquet::hill_exponents(A, hill_options);
    EXPECT_TRUE(hill.converged()) << seed << ": " << hill.brief_report();
    floquet::LeadingExponentOptions options;
    options.count = 6;
    for (floquet::SparseRoute route :
         {floquet::SparseRoute::exponential, floquet::SparseRoute::implicit}) {
      options.route = route;
      const floquet::LeadingExponentResult leading = floquet::leading_exponents(A, options);
      EXPECT_TRUE(leading.converged()) << seed << ": " << leading.brief_report();
      for (Eigen::Index i = 0; i < 6; ++i)
        EXPECT_LT(std::abs(leading.exponents[i] - dense.exponents[i]), 1e-9 * scale)
            << "seed " << seed << " " << leading.route << " " << i;
    }
    ASSERT_GE(hill.count, 6);
    for (Eigen::Index i = 0; i < 6; ++i)
      EXPECT_LT(strip_distance(hill.exponents[i], dense.exponents[i], 1.0), 1e-8 * scale)
          << "seed " << seed << " hill " << i << ": " << hill.exponents[i] << " vs "
          << dense.exponents[i];
  }
}

TEST(HillExponents, BadRequestsAreInputErrors) {
  const auto model = floquet::testing::rotated_sparse_model(40);
  floquet::HillOptions options;
  options.count = 0;
  EXPECT_THROW(floquet::hill_exponents(model.A(), options), floquet::InputError);
  options.count = 1;
  options.shift = INFINITY;
  EXPECT_THROW(floquet::hill_exponents(model.A(), options), floquet::InputError);
  options.shift = std::numeric_limits<double>::quiet_NaN();
  options.count = 400;  // more than a 40-state model's truncated matrix resolves at H = 1
  options.harmonics = 2;
  EXPECT_THROW(floquet::hill_exponents(model.A(), options), floquet::InputError);
}

}  // namespace
