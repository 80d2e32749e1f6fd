// The sparse route: sparse periodic matrices, the sparse Matrix Market reader and model loader,
// the matrix-free monodromy action (its order), and the leading exponents against exact values
// and against the dense route.
#include <gtest/gtest.h>

#include <fstream>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/leading_exponents.hpp"
#include "floquet/matrix_market.hpp"
#include "floquet/model_file.hpp"
#include "floquet/monodromy.hpp"
#include "floquet/sparse_model_file.hpp"
#include "floquet/sparse_monodromy.hpp"
#include "random_periodic_model.hpp"
#include "rotated_sparse_model.hpp"
#include "test_support.hpp"

namespace {

using floquet::SparsePeriodicMatrix;
using floquet::SparseRowMatrix;

floquet::PeriodicMatrix small_harmonic_model() {
  Eigen::MatrixXd A0(3, 3), C(3, 3), S(3, 3);
  A0 << -0.4, 1.0, 0.0, -1.0, -0.3, 0.5, 0.2, 0.0, -0.8;
  C << 0.3, 0.0, 0.1, 0.0, -0.2, 0.0, 0.4, 0.1, 0.0;
  S << 0.0, 0.5, 0.0, -0.1, 0.0, 0.2, 0.0, 0.0, 0.3;
  return floquet::PeriodicMatrix::harmonic(2.0, A0, {{1, C, S}, {2, 0.5 * S, 0.5 * C}});
}

TEST(SparsePeriodicMatrix, CombinationIsTheWeightedSumOfTheDenseValues) {
  const floquet::PeriodicMatrix dense = small_harmonic_model();
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  EXPECT_EQ(A.rows(), 3);
  EXPECT_EQ(A.highest_order(), 2);
  EXPECT_NEAR(A.mean_trace(), dense.mean_trace(), 1e-15);
  SparseRowMatrix G;
  const double times[] = {0.3, 1.7}, weights[] = {0.25, -1.5};
  A.combination(times, weights, G);
  const Eigen::MatrixXd expected = 0.25 * dense(0.3) - 1.5 * dense(1.7);
  EXPECT_LT((Eigen::MatrixXd(G) - expected).norm(), 1e-14);
  EXPECT_LT((Eigen::MatrixXd(A.at(0.9)) - dense(0.9)).norm(), 1e-14);
  EXPECT_GE(A.norm_bound(), dense.norm_bound() - 1e-12);
}

TEST(SparsePeriodicMatrix, RejectsBadTermsWithTheField) {
  SparseRowMatrix A0(2, 2), wrong(3, 3);
  A0.insert(0, 0) = 1.0;
  try {
    SparsePeriodicMatrix::harmonic(1.0, A0, {{1, wrong, {}}});
    FAIL() << "no error";
  } catch (const floquet::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("A.harmonics[0].cos"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SparsePeriodicMatrix::harmonic(0.0, A0), floquet::InputError);
  EXPECT_THROW(SparsePeriodicMatrix::harmonic(1.0, A0, {{1, A0, {}}, {1, A0, {}}}),
               floquet::InputError);
}

// Φ from its action on I against the dense monodromy; the error falls as h⁴.
TEST(SparseMonodromy, MatchesTheDenseMonodromyAtFourthOrder) {
  const floquet::PeriodicMatrix dense = small_harmonic_model();
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  floquet::SteppingOptions fine;
  fine.steps = 512;
  const Eigen::MatrixXd exact = floquet::monodromy(dense, fine);
  std::vector<double> errors;
  for (int steps : {8, 16, 32}) {
    Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(3, 3);
    floquet::SparseMonodromy(A, steps).apply(Phi);
    errors.push_back((Phi - exact).norm() / exact.norm());
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double ratio = errors[k - 1] / errors[k];
    EXPECT_GT(ratio, 12.0) << "steps halved " << k;  // 16 for order 4
    EXPECT_LT(ratio, 22.0) << "steps halved " << k;
  }
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(3, 3);
  floquet::SparseMonodromy(A, 256).apply(Phi);
  EXPECT_LT((Phi - exact).norm() / exact.norm(), 1e-10);
}

// The rule is time-symmetric, so its error expands in even powers of h: one Richardson step
// (1/15 of the last difference) leaves O(h⁶), the error falling ~64 times per halving.
TEST(SparseMonodromy, RichardsonExtrapolationOfTwoLevelsIsSixthOrder) {
  const floquet::PeriodicMatrix dense = small_harmonic_model();
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  floquet::SteppingOptions fine;
  fine.steps = 1024;
  const Eigen::MatrixXd exact = floquet::monodromy(dense, fine);
  std::vector<double> errors;
  Eigen::MatrixXd previous;
  for (int steps : {8, 16, 32, 64}) {
    Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(3, 3);
    floquet::SparseMonodromy(A, steps).apply(Phi);
    if (previous.size()) errors.push_back((Phi + (Phi - previous) / 15.0 - exact).norm());
    previous = Phi;
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    EXPECT_GT(errors[k - 1] / errors[k], 48.0) << k;
    EXPECT_LT(errors[k - 1] / errors[k], 90.0) << k;
  }
}

TEST(SparseMatrixMarket, AgreesWithTheDenseReaderAndNamesTheLineOfABadEntry) {
  floquet::testing::TemporaryFolder folder;
  const auto file = folder.path() / "m.mtx";
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real symmetric\n% comment\n3 3 4\n"
                         "1 1 2.5\n3 1 -1e-3\n2 2 4\n3 1 1\n";
  const SparseRowMatrix S = floquet::read_sparse_matrix_market(file);
  EXPECT_EQ(S.nonZeros(), 4);  // (1,1), (2,2), (3,1) summed, (1,3) mirrored
  EXPECT_EQ(Eigen::MatrixXd(S), floquet::read_matrix_market(file));
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n2 x 1\n";
  try {
    floquet::read_sparse_matrix_market(file);
    FAIL() << "no error";
  } catch (const floquet::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad entry '2 x 1'"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1\n";
  EXPECT_THROW(floquet::read_sparse_matrix_market(file), floquet::InputError);
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n100000 100000 "
                         "900000000\n";
  EXPECT_THROW(floquet::read_sparse_matrix_market(file), floquet::InputError);
}

// The sparse route on every shipped example with a harmonic series: the leading exponents equal
// the dense route's.
TEST(LeadingExponents, AgreeWithTheDenseRouteOnTheShippedExamples) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(floquet::testing::examples_dir())) {
    const floquet::Model model = floquet::load_model(entry.path());
    if (!model.A.has_harmonic_series()) continue;  // the piecewise-constant Meissner equation
    const floquet::SparseModel sparse = floquet::load_sparse_model(entry.path());
    ASSERT_EQ(sparse.A.rows(), model.A.rows()) << entry.path();
    const floquet::ExponentResult dense = floquet::poincare_exponents(model.A);
    floquet::LeadingExponentOptions options;
    options.count = static_cast<int>(std::min<Eigen::Index>(4, model.A.rows()));
    options.tolerance = 1e-9;
    const floquet::LeadingExponentResult leading = floquet::leading_exponents(sparse.A, options);
    // Colaneri's second multiplier, e^{-48π} ≈ 3e-66 beside 1, is below what the monodromy's
    // action resolves: dropped with a warning, the first still right.
    const bool stiff = entry.path().filename() == "colaneri-stiff.yaml";
    EXPECT_EQ(leading.count, stiff ? 1 : options.count) << entry.path();
    EXPECT_EQ(leading.converged(), !stiff) << entry.path() << ": " << leading.brief_report();
    const double scale = std::max(1.0 / model.period, std::abs(dense.exponents[0]));
    for (Eigen::Index i = 0; i < leading.count; ++i)
      EXPECT_LT(std::abs(leading.exponents[i] - dense.exponents[i]), 1e-8 * scale)
          << entry.path() << " exponent " << i << ": " << leading.exponents[i] << " vs "
          << dense.exponents[i];
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

floquet::LeadingExponentOptions ten_leading() {
  floquet::LeadingExponentOptions options;
  options.count = 10;
  options.tolerance = 1e-10;
  return options;
}

// Each leading exponent within 1e-8 of the exact one, relative to its modulus.
void expect_exact_leading(const floquet::LeadingExponentResult& r, const Eigen::VectorXcd& exact) {
  ASSERT_GE(r.count, 10) << r.brief_report();
  for (Eigen::Index i = 0; i < 10; ++i) {
    const double error = std::abs(r.exponents[i] - exact[i]);
    EXPECT_LT(error, 1e-8 * std::abs(exact[i]))
        << i << ": " << r.exponents[i] << " vs " << exact[i];
    EXPECT_LT(error, 10.0 * r.absolute_errors[i] + 1e-12) << "estimate too small at " << i;
    EXPECT_TRUE(r.converged_values[static_cast<std::size_t>(i)]);
  }
}

TEST(LeadingExponents, TenLeadingOfARotatedSparseSystemOfTwoThousandStatesAreExact) {
  const auto model = floquet::testing::rotated_sparse_model(2000);
  const floquet::LeadingExponentResult r = floquet::leading_exponents(model.A(), ten_leading());
  EXPECT_TRUE(r.converged()) << r.brief_report();
  expect_exact_leading(r, model.exponents);
  EXPECT_LT(r.residuals.maxCoeff(), 1e-10);
}

TEST(LeadingExponents, TwentyThousandStatesFromMatrixMarketFiles) {
  const auto model = floquet::testing::rotated_sparse_model(20000, 3);
  floquet::testing::TemporaryFolder folder;
  const floquet::SparseModel loaded =
      floquet::load_sparse_model(floquet::testing::save_rotated_sparse_model(model, folder.path()));
  ASSERT_EQ(loaded.A.rows(), 20000);
  ASSERT_EQ(loaded.A.nonzeros(), model.A().nonzeros());
  const floquet::LeadingExponentResult r = floquet::leading_exponents(loaded.A, ten_leading());
  EXPECT_TRUE(r.converged()) << r.brief_report();
  expect_exact_leading(r, model.exponents);
}

// A random dense-pattern-free model of 300 states: the sparse route's leading values are the dense
// route's.
TEST(LeadingExponents, AgreeWithTheDenseRouteOnARandomSparseModel) {
  const auto model = floquet::testing::rotated_sparse_model(300, 3, 0, 4.0, 21);
  const SparsePeriodicMatrix A = model.A();
  const floquet::PeriodicMatrix dense = floquet::PeriodicMatrix::harmonic(
      model.period, Eigen::MatrixXd(model.constant),
      {{1, Eigen::MatrixXd(model.cos), Eigen::MatrixXd(model.sin)}});
  const floquet::ExponentResult all = floquet::poincare_exponents(dense);
  const floquet::LeadingExponentResult r = floquet::leading_exponents(A, ten_leading());
  EXPECT_TRUE(r.converged()) << r.brief_report();
  for (Eigen::Index i = 0; i < r.count; ++i)
    EXPECT_LT(std::abs(r.exponents[i] - all.exponents[i]), 1e-8 * std::abs(all.exponents[i])) << i;
}

TEST(LeadingExponents, InvalidOptionsAreInputErrors) {
  const auto model = floquet::testing::rotated_sparse_model(200);
  floquet::LeadingExponentOptions options;
  options.count = 0;
  EXPECT_THROW(floquet::leading_exponents(model.A(), options), floquet::InputError);
  options.count = 4;
  options.tolerance = std::nan("");
  EXPECT_THROW(floquet::leading_exponents(model.A(), options), floquet::InputError);
}

}  // namespace
