// The sparse route: sparse periodic matrices, the sparse Matrix Market reader and model loader,
// the matrix-free monodromy action (its order), and the leading exponents against exact values
// and against the dense route.
#include <gtest/gtest.h>

#include <fstream>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/leading_exponents.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/matrix_market.hpp"
#include "floquet/model_file.hpp"
#include "floquet/monodromy.hpp"
#include "floquet/sparse_model_file.hpp"
#include "floquet/sparse_monodromy.hpp"
#include "random_periodic_model.hpp"
#include "rotated_sparse_model.hpp"
#include "sparse_route_fixtures.hpp"
#include "test_support.hpp"

namespace {

using floquet::testing::small_harmonic_model;
using floquet::testing::ten_leading;

using floquet::SparsePeriodicMatrix;
using floquet::SparseRowMatrix;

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
  EXPECT_EQ(compared, 10);  // every shipped model, the piecewise-constant Meissner one included
}

// Each leading exponent within 1e-8 of the exact one, relative to its modulus.
void expect_exact_leading(const floquet::LeadingExponentResult& r, const Eigen::VectorXcd& exact) {
  ASSERT_GE(r.count, 10) << r.brief_report();
  for (Eigen::Index i = 0; i < 10; ++i) {
    const double error = std::abs(r.exponents[i] - exact[i]);
    EXPECT_LT(error, 1e-8 * std::abs(exact[i]))
        << i << ": " << r.exponents[i] << " vs " << exact[i];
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

// A rotated model of 300 states without separated leading pairs (its top is the crowded bulk):
// the sparse route's leading values are the dense route's.
TEST(LeadingExponents, AgreeWithTheDenseRouteOnACrowdedRotatedModel) {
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

namespace {

// Arnoldi cut off after one restart: the block subspace iteration finds the same values.
TEST(LeadingExponents, BlockSubspaceIterationTakesOverWhenArnoldiStops) {
  const auto model = floquet::testing::rotated_sparse_model(2000);
  floquet::LeadingExponentOptions options = ten_leading();
  options.max_restarts = 1;
  const floquet::LeadingExponentResult r = floquet::leading_exponents(model.A(), options);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.front().find("block subspace iteration was used"), std::string::npos)
      << r.warnings.front();
  expect_exact_leading(r, model.exponents);
  options.subspace_iterations = 0;  // no fallback: not converged, and said
  const floquet::LeadingExponentResult cut = floquet::leading_exponents(model.A(), options);
  EXPECT_FALSE(cut.converged());
}

TEST(SparsePeriodicMatrix, PiecewiseConstantPiecesAndTheirSteps) {
  Eigen::MatrixXd A1(2, 2), A2(2, 2);
  A1 << -1.0, 2.0, 0.0, -0.5;
  A2 << -0.2, 0.0, 1.0, -3.0;
  const auto dense =
      floquet::PeriodicMatrix::sampled(2.0, {A1, A2}, floquet::Interpolation::piecewise_constant);
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  EXPECT_EQ(A.pieces(), 2);
  EXPECT_EQ(Eigen::MatrixXd(A.at(0.3)), A1);
  EXPECT_EQ(Eigen::MatrixXd(A.at(1.7)), A2);
  EXPECT_EQ(Eigen::MatrixXd(A.at(-0.3)), A2);  // modulo the period
  EXPECT_NEAR(A.mean_trace(), dense.mean_trace(), 1e-15);
  // One step per piece is exact: Φ = e^{A2} e^{A1}.
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(2, 2);
  floquet::SparseMonodromy(A, 2).apply(Phi);
  const Eigen::MatrixXd exact = floquet::linalg::expm(A2) * floquet::linalg::expm(A1);
  EXPECT_LT((Phi - exact).norm(), 1e-14 * exact.norm());
  EXPECT_THROW(floquet::SparseMonodromy(A, 3), floquet::InputError);  // would straddle t = 1
}

}  // namespace

namespace {

// Forty damped Mathieu oscillators x'' + c x' + (a + 2q cos 2t) x = 0 side by side (n = 80, so
// Arnoldi runs, not the dense formation of Φ): strong time dependence, complex pairs. At a fixed,
// coarse step count the error against the dense route is measurable, and the estimate must
// cover it; a K that cuts a pair must bring it back completed.
floquet::PeriodicMatrix mathieu_blocks() {
  const int blocks = 40;
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(2 * blocks, 2 * blocks), C = A0;
  for (int b = 0; b < blocks; ++b) {
    const double a = 0.4 + 0.11 * b, q = 0.3 + 0.01 * b, c = 0.05 + 0.02 * b;
    A0(2 * b, 2 * b + 1) = 1.0;
    A0(2 * b + 1, 2 * b) = -a;
    A0(2 * b + 1, 2 * b + 1) = -c;
    C(2 * b + 1, 2 * b) = -2.0 * q;
  }
  return floquet::PeriodicMatrix::harmonic(floquet::pi, A0,
                                           {{1, C, Eigen::MatrixXd::Zero(2 * blocks, 2 * blocks)}});
}

TEST(LeadingExponents, EstimatesCoverTheErrorOfACoarseStepCountAndCutPairsAreCompleted) {
  const floquet::PeriodicMatrix dense = mathieu_blocks();
  const floquet::ExponentResult all = floquet::poincare_exponents(dense);
  const SparsePeriodicMatrix A = SparsePeriodicMatrix::from_dense(dense);
  floquet::LeadingExponentOptions options;
  // K such that the K-th value is the first of a conjugate pair, so that K cuts it.
  int cut_at = 1;
  while (cut_at < 20 && !(all.multipliers[cut_at - 1].imag() > 0.0))
    ++cut_at;
  ASSERT_LT(cut_at, 20);
  options.count = cut_at;
  options.steps = 8;  // coarse: the 8-step values, estimated against 16 steps
  const floquet::LeadingExponentResult coarse = floquet::leading_exponents(A, options);
  ASSERT_GE(coarse.count, cut_at);
  double largest_error = 0.0;
  for (Eigen::Index i = 0; i < coarse.count; ++i) {
    const double error = std::abs(coarse.exponents[i] - all.exponents[i]);
    largest_error = std::max(largest_error, error);
    // The estimate is the error's asymptotic value: within a factor 1.5 of it either way.
    EXPECT_LE(error, 1.5 * coarse.absolute_errors[i]) << i;
    EXPECT_LE(coarse.absolute_errors[i] - coarse.residuals[i] / A.period(), 1.5 * error) << i;
  }
  EXPECT_GT(largest_error, 1e-8);  // coarse enough to test the estimate
  EXPECT_FALSE(coarse.converged());
  // Automatic: converged, and the cut pair completed.
  options.steps = 0;
  const floquet::LeadingExponentResult r = floquet::leading_exponents(A, options);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  EXPECT_EQ(r.count, cut_at + 1) << r.multipliers.transpose() << " / "
                                 << all.multipliers.head(4).transpose();  // the pair completed
  for (Eigen::Index i = 0; i < r.count; ++i)
    EXPECT_LT(std::abs(r.exponents[i] - all.exponents[i]), 1e-9) << i;
}

TEST(LeadingExponents, MoreThanHalfOfALargeModelIsAnInputError) {
  const auto model = floquet::testing::rotated_sparse_model(200);
  floquet::LeadingExponentOptions options;
  options.count = 101;
  EXPECT_THROW(floquet::leading_exponents(model.A(), options), floquet::InputError);
}

TEST(SparseMatrixMarket, DimensionLimitTrailingTextAndTheSizeLineAlone) {
  floquet::testing::TemporaryFolder folder;
  const auto file = folder.path() / "m.mtx";
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n20000000 20000000 0\n";
  EXPECT_THROW(floquet::read_sparse_matrix_market(file), floquet::InputError);  // > 1e7 rows
  EXPECT_EQ(floquet::matrix_market_rows(file), 20000000);
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 2.5 junk\n";
  EXPECT_THROW(floquet::read_sparse_matrix_market(file), floquet::InputError);
  std::ofstream(file) << "%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 +-5\n";
  EXPECT_THROW(floquet::read_sparse_matrix_market(file), floquet::InputError);
  std::ofstream(file) << "%%MatrixMarket matrix array real general\n2 2\n1\n0\n0\n4\n";
  const SparseRowMatrix D = floquet::read_sparse_matrix_market(file);
  EXPECT_EQ(D.nonZeros(), 2);
  EXPECT_EQ(Eigen::MatrixXd(D), floquet::read_matrix_market(file));
  std::ofstream(file) << "%%MatrixMarket matrix coordinate pattern skew-symmetric\n2 2 1\n2 1\n";
  EXPECT_EQ(Eigen::MatrixXd(floquet::read_sparse_matrix_market(file)),
            floquet::read_matrix_market(file));
}

}  // namespace
