// Placement in stages (floquet/staged_placement.hpp): more modes than inputs.
#include "floquet/staged_placement.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "floquet/errors.hpp"
#include "floquet/floquet_factors.hpp"
#include "periodic_rotation.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;
constexpr double pi = std::numbers::pi;
constexpr double P = 2.0;
constexpr double a = -0.4;  // the velocity mode of z' = [a 0; 1 0] z + [1; 0] u

// x = R(t) z with z' = A_z z + B_z u (one axis: velocity and position): x' = (R'Rᵀ + R A_z Rᵀ) x +
// R B_z u, exponents {a, 0}. The single input reaches both modes, but the zero mode's placement
// alone is what place_exponents gives with one input.
struct RotatedAxis {
  floquet::testing::PeriodicRotation R{Eigen::MatrixXd::Identity(2, 2), {2.0 * pi / P}};
  PeriodicMatrix A, B;
  RotatedAxis() {
    const floquet::testing::PeriodicRotation r = R;
    const Eigen::Matrix2d Az = (Eigen::Matrix2d() << a, 0.0, 1.0, 0.0).finished();
    const Eigen::Vector2d Bz(1.0, 0.0);
    A = PeriodicMatrix::callable(P, 2, 2, [r, Az](double t) {
      const Eigen::MatrixXd q = r.value(t, false), dq = r.value(t, true);
      return Eigen::MatrixXd(dq * q.transpose() + q * Az * q.transpose());
    });
    B = PeriodicMatrix::callable(
        P, 2, 1, [r, Bz](double t) { return Eigen::MatrixXd(r.value(t, false) * Bz); });
  }
};

int zero_mode(const PeriodicMatrix& A) {
  const FloquetFactors f = compute_floquet_factors(A);
  for (int k = 0; k < static_cast<int>(f.blocks().size()); ++k)
    if (std::abs(f.blocks()[k].exponent) < 1e-8) return k;
  return -1;
}

// The first stage: the zero mode to −1 (one input, one mode).
PlacementResult zero_mode_to_minus_one(const RotatedAxis& axis) {
  PlacementRequest request;
  request.exponents = {-1.0};
  request.modes = {zero_mode(axis.A)};
  return place_exponents(axis.A, axis.B, request);
}

// Zero mode to −1 first, then the velocity mode (a) to −2: a single-input full placement, whose
// gain is unique: in z, s² − (a + k₁) s − k₂ = (s + 1)(s + 2), K_z = (−3 − a, −2), so the table
// must be K_z R(t_j)ᵀ.
TEST(StagedPlacement, SecondStageCompletesTheUniqueSingleInputPlacement) {
  const RotatedAxis axis;
  const PlacementResult first = zero_mode_to_minus_one(axis);
  PlacementStage stage;
  stage.from = {a};
  stage.exponents = {-2.0};
  const PlacementResult both = place_more_exponents(axis.A, axis.B, first, stage);

  EXPECT_TRUE(both.converged()) << both.brief_report();
  EXPECT_EQ(both.gains.size(), first.gains.size());
  const Eigen::RowVector2d Kz(-3.0 - a, -2.0);
  for (std::size_t j = 0; j < both.gains.size(); ++j) {
    const double t = both.grid_times[j];
    const Eigen::MatrixXd expected = Kz * axis.R.value(t, false).transpose();
    EXPECT_LT((both.gains[j] - expected).norm(), 1e-7) << "t = " << t;
  }
  EXPECT_LT((both.gain(0.3) - Kz * axis.R.value(0.3, false).transpose()).norm(), 1e-7);
  // The harmonic fit stays a harmonic series (the sum of the stages' fits) and fits the gain.
  ASSERT_TRUE(both.gain_fit.has_harmonic_series());
  EXPECT_LT((both.gain_fit(0.3) - both.gain(0.3)).norm(), 1e-6);
  // The whole closed loop: −1 kept from the first stage, −2 from the second.
  ASSERT_EQ(both.achieved.size(), 2);
  EXPECT_LT(
      floquet::testing::largest_exponent_distance(both.achieved, Eigen::Vector2cd(-2.0, -1.0), P),
      1e-8);
  EXPECT_LT(both.largest_deviation, 1e-8);
}

TEST(StagedPlacement, StagesThatDoNotFitAreInputErrors) {
  const RotatedAxis axis;
  const PlacementResult first = zero_mode_to_minus_one(axis);
  const auto field_of = [&](const PlacementStage& stage) -> std::string {
    try {
      place_more_exponents(axis.A, axis.B, first, stage);
    } catch (const InputError& e) {
      return e.field();
    }
    return "no error";
  };
  PlacementStage far;
  far.from = {-7.0};  // no such mode (the closed loop has −1 and a)
  far.exponents = {-2.0};
  EXPECT_EQ(field_of(far), "stage.from[0]");
  PlacementStage two = far;
  two.from = {a, -1.0};
  two.exponents = {-2.0, -3.0};  // two targets, one input
  EXPECT_EQ(field_of(two), "stage.exponents");
  PlacementStage bad_input = far;
  bad_input.from = {a};
  bad_input.inputs = {1};
  EXPECT_EQ(field_of(bad_input), "stage.inputs[0]");
  PlacementStage counts = far;
  counts.from = {};
  EXPECT_EQ(field_of(counts), "stage.from");
}

}  // namespace
