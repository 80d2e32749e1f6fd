// The forward model's mean force vector F(A, λ, U) (PaddleForceMap) and the reverse model that
// inverts it: checked against the steady states it tabulates and against the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aqua/allocation.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/simulator.hpp"
#include "floquet/errors.hpp"

namespace {

using std::numbers::pi;

const aqua::PaddleForceMap& shared_map() {
  static const aqua::PaddleForceMap map{aqua::VehicleParameters{}};
  return map;
}

TEST(PaddleForceMap, MatchesTheSteadyStatesBetweenNodes) {
  const aqua::VehicleParameters p;
  double worst = 0.0;
  for (double A : {0.33, 0.71, 1.23})
    for (double lambda : {0.3, 1.45, 1.62, 2.9, 4.4})
      for (double U : {0.12, 0.47, 0.83}) {
        const Eigen::Vector2d direct =
            aqua::single_paddle_steady_state(p, A, p.gait.P0, lambda, {U, 0.0},
                                             aqua::ThrustMapOptions::default_paddle())
                .mean_force;
        worst = std::max(worst, (shared_map().mean_force(A, lambda, U) - direct).norm());
      }
  EXPECT_LT(worst, 0.02);  // N; measured 8.3e-3 (forces up to ~1.5 N)
}

TEST(PaddleForceMap, CrossFlowGivesANormalForceTheAxialFlowModelHasNot) {
  const aqua::VehicleParameters p;
  const double lambda = 75.0 * pi / 180.0;
  const Eigen::Vector2d t(std::sin(lambda), std::cos(lambda)),
      n(std::cos(lambda), -std::sin(lambda));
  aqua::SinglePaddleOptions o = aqua::ThrustMapOptions::default_paddle();
  const Eigen::Vector2d full =
      aqua::single_paddle_steady_state(p, 0.4, 0.5, lambda, {0.5, 0.0}, o).mean_force;
  o.model.hip_flow = aqua::HipFlow::axial;
  const Eigen::Vector2d axial =
      aqua::single_paddle_steady_state(p, 0.4, 0.5, lambda, {0.5, 0.0}, o).mean_force;
  EXPECT_GT(std::abs(full.dot(n)), 5.0 * std::abs(full.dot(t)));  // a fin at 15° incidence
  EXPECT_LT(std::abs(axial.dot(n)), 1e-7);  // no cross-flow, no lift (to the shooting tolerance)
  // … and along t̂ the axial model is the thrust of the towed paddle at the axial speed.
  const double towed = aqua::single_paddle_thrust(p, 0.4, 0.5, 0.5 * std::sin(lambda),
                                                  aqua::ThrustMapOptions::default_paddle())
                           .mean_thrust;
  EXPECT_NEAR(axial.dot(t), towed, 1e-7);
}

TEST(PaddleForceMap, SolveReturnsAnAmplitudeAndOffsetThatGiveTheForce) {
  const aqua::PaddleForceMap& map = shared_map();
  int total_iterations = 0, solves = 0;
  for (double U : {0.0, 0.3, 0.5})
    for (double A : {0.3, 0.5, 0.8})
      for (double dl : {-0.05, 0.0, 0.03}) {
        const Eigen::Vector2d f = map.mean_force(A, 0.5 * pi + dl, U);
        const aqua::PaddleForceSolution s = map.solve(f, U);
        EXPECT_TRUE(s.reached) << "U " << U << " A " << A << " dl " << dl;
        EXPECT_LT((map.mean_force(s.amplitude, s.offset, U) - f).norm(), 1e-3);
        // Levenberg–Marquardt with the interpolant's exact Jacobian converges to its 1e-9 N
        // tolerance on a force in reach (stopping at the 60-iteration cap would leave more).
        EXPECT_LT(s.residual, 1e-9) << "U " << U << " A " << A << " dl " << dl;
        total_iterations += s.iterations, ++solves;
        EXPECT_LE(s.amplitude, map.peak_amplitude(U) + 1e-12);
      }
  // Converging like Gauss–Newton: measured 5.7 iterations on average with the exact Jacobian; a
  // Jacobian 1.5 times too large in λ takes 14.
  EXPECT_LT(static_cast<double>(total_iterations) / solves, 8.0);
  EXPECT_THROW(map.solve({std::nan(""), 0.0}, 0.5), floquet::InputError);
}

// A request too small for any sweep above the smallest leaves every solution at that sweep; the
// cruise offset is the one to keep then, at any speed (a zero request at rest chose λ = 166°, so
// that the next update swung the paddles through 76°). A small request that the cruise offset
// misses by more than the solver's tolerance, such as (−1e-4, 2e-4) N at rest, still turns the
// paddle to the offset that meets it.
TEST(PaddleForceMap, ARequestBelowTheSmallestSweepKeepsTheCruiseOffset) {
  const aqua::PaddleForceMap& map = shared_map();
  const double A_min = aqua::PaddleForceMapOptions{}.amplitude_min;
  for (double U : {-0.15, 0.0, 0.1, 0.3, 0.5})
    for (const Eigen::Vector2d& request : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1e-4, 0.0)}) {
      const aqua::PaddleForceSolution s = map.solve(request, U);
      EXPECT_TRUE(s.reached) << "U " << U << " f " << request.transpose();
      EXPECT_EQ(s.amplitude, A_min) << "U " << U << " f " << request.transpose();
      // The refinement balances the small normal force: 5e-4 rad off at rest, 1e-8 under way.
      EXPECT_NEAR(s.offset, 0.5 * pi, 1e-3) << "U " << U << " f " << request.transpose();
    }
  // A small backward request at rest tilts the paddle a little (0.13 rad) rather than turning it.
  EXPECT_NEAR(map.solve({-1e-4, 0.0}, 0.0).offset, 0.5 * pi, 0.2);
  // A request just above what the smallest sweep gives still starts from the cruise offset.
  const aqua::PaddleForceSolution above = map.solve({1e-3, 0.0}, 0.0);
  EXPECT_GT(above.amplitude, A_min);
  EXPECT_NEAR(above.offset, 0.5 * pi, 1e-3);
}

// Towing tank (velocity held at 0.5 m/s): every command the paddles can give (F_y goes to yaw by
// 2.26) is realised by the simulator as the period-mean force, within 3 % + 0.01 — except the
// pitch moment when heave is also commanded: the fins' own moments about their hips, which the
// allocation (2.25) does not model, add ~0.1 N m per N of heave (measured: −0.253 N m for −0.2).
TEST(PaddleForceMap, ReverseModelCommandsAreRealisedInEveryDegreeOfFreedom) {
  const aqua::VehicleParameters p;
  const double cases[][6] = {{1, 0, 0.3, 0, 0, 0},
                             {1, 0, 0, 0.3, 0, 0},
                             {1, 0, 0, 0, 0.3, 0},
                             {1, 0, 0, 0, 0, 0.1},
                             {0.5, 0, -0.5, 0.2, -0.2, 0.05}};
  for (const auto& c : cases) {
    const aqua::Vector6 f = Eigen::Map<const aqua::Vector6>(c);
    const aqua::ReverseSolution reverse = aqua::reverse_model(p, shared_map(), f, 0.5);
    ASSERT_EQ(reverse.status, floquet::Status::converged) << reverse.brief_report();
    aqua::SimulationOptions o;
    o.duration = 6.0;
    o.hold_velocity = true;
    aqua::InitialConditions start;
    start.nu[0] = 0.5;
    const aqua::SimulationResult r = aqua::simulate(p, reverse.gait(p), start, o);
    const aqua::Vector6 realised = r.summary.mean_force;
    const double tolerance = 0.03 * f.norm() + 0.01 + 0.12 * std::abs(f[2]);
    EXPECT_LT((realised - f).norm(), tolerance)
        << "commanded " << f.transpose() << "\nrealised  " << realised.transpose();
  }
}

}  // namespace
