#include "floquet/pole_placement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "model_equality.hpp"
#include "random_periodic_model.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;
using floquet::testing::examples_dir;
constexpr double pi = std::numbers::pi;

// Closed-loop exponents of A + B K_x by an independent computation (magnus4, fixed steps, other
// than the library's own magnus6 check).
Eigen::VectorXcd independent_closed_loop(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                         const PeriodicMatrix& K, int steps) {
  const auto closed = PeriodicMatrix::callable(A.period(), A.rows(), A.cols(), [&](double t) {
    return Eigen::MatrixXd(A(t) + B(t) * K(t));
  });
  ExponentOptions options;
  options.stepping.rule = StepRule::magnus4;
  options.stepping.steps = steps;
  return poincare_exponents(closed, options).exponents;
}

double largest_gap(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b, double P) {
  return floquet::testing::largest_exponent_distance(a, b, P);
}

// x'' + 0.1 x' + (1 − 0.4 cos 2t) x = u, period π: in the first instability tongue (negative real
// multipliers, antiperiodic factors), one input.
struct DampedMathieu {
  PeriodicMatrix A, B;
};
DampedMathieu damped_mathieu_with_one_input() {
  Eigen::MatrixXd A0(2, 2), C(2, 2), B0(2, 1);
  A0 << 0.0, 1.0, -1.0, -0.1;
  C << 0.0, 0.0, 0.4, 0.0;
  B0 << 0.0, 1.0;
  return {PeriodicMatrix::harmonic(pi, A0, {{1, C, Eigen::MatrixXd::Zero(2, 2)}}),
          PeriodicMatrix::constant(pi, B0)};
}

TEST(PolePlacement, TimeInvariantModelMatchesTheExactResult) {
  Eigen::MatrixXd A0(2, 2), B0(2, 1);
  A0 << 0.0, 1.0, 2.0, -1.0;  // eigenvalues 1 and −2
  B0 << 0.0, 1.0;
  const auto A = PeriodicMatrix::constant(1.0, A0), B = PeriodicMatrix::constant(1.0, B0);
  PlacementRequest request;
  request.exponents = {-3.0};
  const PlacementResult r = place_exponents(A, B, request);
  ASSERT_EQ(r.controlled_modes, std::vector<int>{0});  // the unstable mode, automatically
  const Eigen::MatrixXd K = r.gain(0.37);
  EXPECT_LT((r.gain(0.0) - K).norm(), 1e-10 * K.norm());  // constant for an LTI model
  Eigen::VectorXcd closed = linalg::eigenvalues(A0 + B0 * K);
  EXPECT_LT(largest_gap(closed, Eigen::Vector2cd(-3.0, -2.0), 1.0), 1e-10);
  EXPECT_LT(r.largest_deviation, 1e-10);
}

TEST(PolePlacement, DampedMathieuWithOneInput) {
  // Move the unstable exponent of the damped Mathieu equation to −0.5.
  const double P = pi;
  const auto [A, B] = damped_mathieu_with_one_input();
  EXPECT_EQ(poincare_exponents(A).stability, Stability::unstable);
  PlacementRequest request;
  request.exponents = {-0.5};
  const PlacementResult r = place_exponents(A, B, request);
  EXPECT_LT(r.largest_deviation, 1e-8);
  const Eigen::VectorXcd independent = independent_closed_loop(A, B, r.gain, 2000);
  EXPECT_LT(largest_gap(independent, r.expected, P), 1e-8);
  // The ignored mode keeps its open-loop exponent; the placed one is −0.5 (+ iπ/P: antiperiodic).
  const ExponentResult open = poincare_exponents(A);
  EXPECT_NEAR(r.expected[0].real(), open.exponents[1].real(), 1e-10);
  EXPECT_NEAR(r.expected[1].real(), -0.5, 1e-14);
  EXPECT_NEAR(r.expected[1].imag(), 1.0, 1e-14);
  EXPECT_GT(r.conditioning, 1e-3);
}

// Given the factors of A (as a caller that chose the modes from them does), the placement is the
// same, to the bit, as the one that computes them; factors of another system are an InputError.
TEST(PolePlacement, PrecomputedFactorsGiveTheSameDesign) {
  const auto [A, B] = damped_mathieu_with_one_input();
  PlacementRequest request;
  request.exponents = {-0.5};
  const PlacementResult computed = place_exponents(A, B, request);
  const auto factors = std::make_shared<const FloquetFactors>(compute_floquet_factors(A));
  const PlacementResult given = place_exponents(A, B, request, factors);
  EXPECT_EQ(given.controlled_modes, computed.controlled_modes);
  EXPECT_EQ(given.achieved, computed.achieved);
  ASSERT_EQ(given.gains.size(), computed.gains.size());
  for (std::size_t k = 0; k < given.gains.size(); ++k)
    EXPECT_EQ(given.gains[k], computed.gains[k]) << k;
  const auto other = std::make_shared<const FloquetFactors>(compute_floquet_factors(
      PeriodicMatrix::constant(pi, Eigen::MatrixXd::Identity(3, 3) * -1.0)));
  EXPECT_THROW(place_exponents(A, B, request, other), InputError);
  EXPECT_THROW(place_exponents(A, B, request, nullptr), InputError);
}

TEST(PolePlacement, TwelveStateSyntheticModelWithSixInputs) {
  const Model m = load_model(examples_dir() / "synthetic-12-state.yaml");
  ASSERT_TRUE(m.B.has_value());
  auto check = [&](const PlacementRequest& request) {
    const PlacementResult r = place_exponents(m.A, *m.B, request);
    EXPECT_LT(r.largest_deviation, 1e-8);
    const Eigen::VectorXcd independent = independent_closed_loop(m.A, *m.B, r.gain, 1024);
    EXPECT_LT(largest_gap(independent, r.expected, m.period), 1e-8);
    EXPECT_LT(r.gain_fit_residual, 1e-6);
    return r;
  };
  // Automatic: the four position integrators and the two slowest real modes (the pitch pair would
  // exceed six states). Moving them all makes the closed loop asymptotically stable.
  PlacementRequest automatic;
  automatic.exponents = {-1.0, -1.5, -2.0, -2.5, -3.0, -3.5};
  const PlacementResult r = check(automatic);
  EXPECT_EQ(r.controlled_modes, (std::vector<int>{0, 1, 2, 3, 4, 6}));
  for (Eigen::Index i = 0; i < r.achieved.size(); ++i)
    EXPECT_LT(r.achieved[i].real(), -0.8);
  // With a complex pair among the controlled modes (block 5 is the pitch pair).
  PlacementRequest with_pair;
  with_pair.modes = {0, 1, 4, 5, 6};
  with_pair.exponents = {-1.0, -1.5, {-2.0, 1.0}, {-2.0, -1.0}, -2.5, -3.0};
  check(with_pair);
}

TEST(PolePlacement, ComplexPairsArePlacedAsRealBlocks) {
  // An undamped oscillator with two inputs: place the pair at −1 ± 2i.
  Eigen::MatrixXd A0(2, 2);
  A0 << 0.0, 1.0, -4.0, 0.0;
  const auto A = PeriodicMatrix::constant(2.0, A0);
  const auto B = PeriodicMatrix::constant(2.0, Eigen::MatrixXd::Identity(2, 2));
  PlacementRequest request;
  request.exponents = {{-1.0, 2.0}, {-1.0, -2.0}};
  const PlacementResult r = place_exponents(A, B, request);
  EXPECT_LT(largest_gap(linalg::eigenvalues(A0 + r.gain(0.0)), r.expected, 1e9), 1e-10);
  EXPECT_LT(r.largest_deviation, 1e-10);
}

TEST(PolePlacement, ImpossibleRequestsAreInputErrors) {
  Eigen::MatrixXd A0(2, 2), B0(2, 1);
  A0 << 0.0, 1.0, 2.0, -1.0;
  B0 << 0.0, 1.0;
  const auto A = PeriodicMatrix::constant(1.0, A0), B = PeriodicMatrix::constant(1.0, B0);
  PlacementRequest too_many;
  too_many.exponents = {-1.0, -2.0};
  EXPECT_THROW(place_exponents(A, B, too_many), InputError);
  PlacementRequest lonely;
  lonely.exponents = {{-1.0, 1.0}};
  EXPECT_THROW(place_exponents(A, B, lonely), InputError);
  PlacementRequest unknown_mode;
  unknown_mode.exponents = {-1.0};
  unknown_mode.modes = {7};
  EXPECT_THROW(place_exponents(A, B, unknown_mode), InputError);
  PlacementRequest fine;
  fine.exponents = {-1.0};
  EXPECT_THROW(place_exponents(A, PeriodicMatrix::constant(1.0, Eigen::MatrixXd::Ones(3, 1)), fine),
               InputError);
}

TEST(PolePlacement, SingularInputMatrixNamesThePhase) {
  // B(t) = [0, cos 2t]ᵀ vanishes at t = π/4: G_c is singular there.
  Eigen::MatrixXd A0(2, 2), C(2, 2), Bc(2, 1);
  A0 << 0.0, 1.0, -1.0, -0.1;
  C << 0.0, 0.0, 0.4, 0.0;
  Bc << 0.0, 1.0;
  const auto A = PeriodicMatrix::harmonic(pi, A0, {{1, C, Eigen::MatrixXd::Zero(2, 2)}});
  const auto B = PeriodicMatrix::harmonic(pi, Eigen::MatrixXd::Zero(2, 1),
                                          {{1, Bc, Eigen::MatrixXd::Zero(2, 1)}});
  PlacementRequest request;
  request.exponents = {-0.5};
  try {
    place_exponents(A, B, request);
    FAIL() << "no error for a singular G_c";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("singular near t = 0.785"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("phase"), std::string::npos);
  }
}

// The case: a random 6-state, 2-input model whose G_c is poorly conditioned (min/max
// 2e-4). The exact gain places the exponents (the internal check), but a 64-phase table, rebuilt
// as a consumer rebuilds it, misses them; the automatic choice doubles until it does not.
TEST(PolePlacement, AutomaticTableMeetsTheRequestWhereSixtyFourPhasesMiss) {
  const Model m =
      load_model(floquet::testing::test_data_dir() / "placement" / "random-6x2-seed226.yaml");
  const floquet::testing::RandomPeriodicModel generated =
      floquet::testing::random_periodic_model(226, 6, 2, 0.3);
  floquet::testing::expect_same(m.A, generated.A);  // the file is the documented model
  floquet::testing::expect_same(*m.B, generated.B);
  PlacementRequest request;
  request.exponents = {-1.0, -2.0};
  const PlacementResult r = place_exponents(m.A, *m.B, request);
  EXPECT_GT(r.conditioning, 1e-4);
  EXPECT_LT(r.conditioning, 3e-4);
  EXPECT_LT(r.largest_deviation, 1e-8);  // the exact gain is right
  // A 64-phase table of that exact gain is not.
  std::vector<Eigen::MatrixXd> sixty_four;
  for (int j = 0; j < 64; ++j)
    sixty_four.push_back(r.gain(m.period * j / 64));
  const GainTableCheck coarse = check_gain_table(m.A, *m.B, sixty_four, r.expected);
  EXPECT_GT(coarse.largest_relative_deviation, 1e-6);
  EXPECT_EQ(coarse.status, Status::not_converged);
  // The automatic table is.
  EXPECT_TRUE(r.automatic_grid);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  EXPECT_GT(r.gains.size(), 64u);
  EXPECT_LE(r.table_check.largest_relative_deviation, 1e-6);
  EXPECT_EQ(r.table_check.phases, static_cast<int>(r.gains.size()));
  EXPECT_EQ(r.grid_times.size(), r.gains.size());
  const std::size_t j = r.gains.size() / 3;  // the table's samples are the exact gain
  EXPECT_LT((r.gains[j] - r.gain(r.grid_times[j])).norm(), 1e-12 * r.gains[j].norm());
  // The automatic mode choice skipped the unstable complex pair (mode 1, one input left after
  // mode 0) and placed the stable mode 3 instead: said, not silent.
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("the least stable mode 1"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("mode 3 (exponent -1.214) was placed instead"), std::string::npos)
      << r.warnings[0];
  // The harmonic fit of order 8 cannot follow the peak of K_x: said, not silent.
  EXPECT_GT(r.gain_fit_residual, 1e-3);
  EXPECT_NE(r.warnings[1].find("harmonic fit of K_x(t)"), std::string::npos);
}

TEST(PolePlacement, AutomaticTableStopsAtTheCapWithAWarning) {
  const floquet::testing::RandomPeriodicModel g =
      floquet::testing::random_periodic_model(226, 6, 2, 0.3);
  PlacementRequest request;
  request.exponents = {-1.0, -2.0};
  PlacementOptions capped;
  capped.max_grid = 128;
  const PlacementResult r = place_exponents(g.A, g.B, request, capped);
  EXPECT_EQ(r.gains.size(), 128u);
  EXPECT_TRUE(r.automatic_grid);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_GT(r.table_check.largest_relative_deviation, 1e-6);
  auto mentions = [&r](const std::string& text) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(mentions("128-phase gain table misses the expected exponents"));
  EXPECT_TRUE(mentions("stopped at max_grid = 128"));
}

TEST(PolePlacement, SmoothGainNeedsOnlyTheFirstTable) {
  // The damped Mathieu model of DampedMathieuWithOneInput, but actuated in both states: G_c is
  // well conditioned, K_x smooth (harmonics falling by ~100 per order), 64 phases suffice. (With
  // the one input of that test, G_c dips to 0.005 of its largest value and K_x peaks at 1200
  // times its mean: the automatic table then needs 256 phases.)
  Eigen::MatrixXd A0(2, 2), C(2, 2), B0 = Eigen::MatrixXd::Identity(2, 2);
  A0 << 0.0, 1.0, -1.0, -0.1;
  C << 0.0, 0.0, 0.4, 0.0;
  const auto A = PeriodicMatrix::harmonic(pi, A0, {{1, C, Eigen::MatrixXd::Zero(2, 2)}});
  const auto B = PeriodicMatrix::constant(pi, B0);
  PlacementRequest request;
  request.exponents = {-0.5, -1.0};
  const PlacementResult r = place_exponents(A, B, request);
  EXPECT_TRUE(r.converged()) << r.brief_report();
  EXPECT_EQ(r.gains.size(), 64u);
  EXPECT_LT(r.table_check.largest_relative_deviation, 1e-8);
  EXPECT_TRUE(r.warnings.empty());
  PlacementOptions invalid;
  invalid.grid = -1;
  EXPECT_THROW(place_exponents(A, B, request, invalid), InputError);
}

}  // namespace

namespace {

// One input, the least stable mode a complex pair (0.1 ± i, unstable): it cannot be placed with
// one input, so the automatic choice moves the stable real mode (−2) and says so, naming both.
TEST(PolePlacement, OneInputAndAComplexLeastStablePairWarnsWhatWasChosen) {
  using namespace floquet;
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(3, 3), B0(3, 1);
  A0 << 0.1, 1.0, 0.0, -1.0, 0.1, 0.0, 0.0, 0.0, -2.0;
  B0 << 1.0, 1.0, 1.0;
  const auto A = PeriodicMatrix::constant(1.0, A0), B = PeriodicMatrix::constant(1.0, B0);
  PlacementRequest request;
  request.exponents = {-3.0};
  const PlacementResult r = place_exponents(A, B, request);
  ASSERT_EQ(r.controlled_modes, std::vector<int>{1});
  ASSERT_FALSE(r.warnings.empty());
  const std::string& w = r.warnings.front();
  EXPECT_NE(
      w.find(
          "the least stable mode 0 (exponent 0.1+1i, a complex pair) needs 2 inputs but 1 is left"),
      std::string::npos)
      << w;
  EXPECT_NE(w.find("mode 1 (exponent -2) was placed instead"), std::string::npos) << w;
  EXPECT_NE(w.find("floquet lqr"), std::string::npos) << w;
  // Asked for explicitly, the same placement carries no such warning.
  request.modes = {1};
  for (const std::string& other : place_exponents(A, B, request).warnings)
    EXPECT_EQ(other.find("least stable"), std::string::npos) << other;
}

}  // namespace
