// Path following for the U-turn (uturn_guidance.hpp): the projection onto the path of (5.1), the
// line-of-sight reference and its limits, and flights on the ideal-force and the full vehicle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "aqua/closed_loop.hpp"
#include "aqua/uturn_guidance.hpp"
#include "aqua/uturn_optimizer.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"

namespace {

using aqua::UturnDesign;
constexpr double pi = std::numbers::pi;
constexpr double anywhere = -std::numeric_limits<double>::infinity();

TEST(UturnGuidance, ProjectionReturnsTheArcLengthOfPointsOffsetAlongTheNormal) {
  for (const auto& [D, R] : {std::pair{10.0, 1.0}, std::pair{4.0, 2.0}, std::pair{1.0, 0.05}}) {
    const double S = aqua::uturn_path_length(D, R);
    for (int k = 0; k <= 400; ++k) {
      const double s = -1.0 + (S + 2.0) * k / 400.0;
      const aqua::UturnPathPoint p = aqua::uturn_path_point(D, R, s);
      for (const double offset : {-0.4 * R, 0.0, 0.4 * R}) {  // inside the arcs' radius
        const double x = p.x - offset * std::sin(p.heading), y = p.y + offset * std::cos(p.heading);
        EXPECT_NEAR(aqua::uturn_path_projection(D, R, x, y, anywhere), s, 1e-9)
            << "D " << D << " R " << R << " s " << s << " offset " << offset;
      }
    }
    // Never behind s_min: a point of the first track line projects onto s_min or beyond.
    EXPECT_GE(aqua::uturn_path_projection(D, R, -1.0, 0.0, 0.5 * S), 0.5 * S);
  }
}

TEST(UturnGuidance, LineOfSightTurnsBackToThePathWithinTheLimits) {
  const UturnDesign design{.distance = 10.0, .radius = 2.0, .speed = 0.5};
  const aqua::UturnGuidanceOptions g;     // lookahead 1 m, 0.3 rad, 2 s, 0.2 rad/s
  const double s = 0.5 * pi * 2.0 + 3.0;  // on the straight x = R, heading π/2
  // 0.2 m right of the straight, heading along it: ψ_los − ψ = atan(0.2 / 1), within both limits.
  const aqua::Reference near = aqua::uturn_guided_reference(design, {}, g, s, 2.2, 5.0, 0.5 * pi);
  EXPECT_NEAR(near.position[5], 0.5 * pi + std::atan(0.2), 1e-12);
  EXPECT_NEAR(near.velocity[5], std::atan(0.2) / 2.0, 1e-12);
  EXPECT_NEAR(near.position[0], 2.0, 1e-12);
  EXPECT_NEAR(near.position[1], 5.0, 1e-12);
  EXPECT_NEAR(near.velocity[0], 0.5, 1e-12);
  // 5 m off: the heading error and the turn rate are both at their limits.
  const aqua::Reference far = aqua::uturn_guided_reference(design, {}, g, s, 7.0, 5.0, 0.5 * pi);
  EXPECT_NEAR(far.position[5], 0.5 * pi + 0.3, 1e-12);
  EXPECT_NEAR(far.velocity[5], 0.2, 1e-12);
  // On the first quarter circle, on the path and along it: the path's own rate u / R.
  const UturnDesign wide{.distance = 10.0, .radius = 5.0, .speed = 0.5};
  const aqua::UturnPathPoint p = aqua::uturn_path_point(10.0, 5.0, 2.0);
  const aqua::Reference arc = aqua::uturn_guided_reference(wide, {}, g, 2.0, p.x, p.y, p.heading);
  EXPECT_NEAR(arc.position[5], p.heading, 1e-12);
  EXPECT_NEAR(arc.velocity[5], 0.5 / 5.0, 1e-12);
  aqua::UturnGuidanceOptions bad;
  bad.lookahead = 0.0;
  const aqua::PidController pid(aqua::uturn_pid_gains());
  EXPECT_THROW(aqua::UturnGuidance(pid, design, {}, bad), floquet::InputError);
}

// The ideal-force vehicle has a sway force, so it follows the path closely: the semicircle of
// D = 10 m settles, identically on a second run.
TEST(UturnGuidance, IdealForceVehicleSettlesOnTheSemicircle) {
  const aqua::VehicleParameters p = aqua::default_parameters();
  const UturnDesign design{.distance = 10.0, .radius = 5.0, .speed = 0.5};
  const aqua::UturnManeuver m = aqua::make_uturn_maneuver(design);
  const aqua::PidController pid(aqua::uturn_pid_gains());
  const aqua::UturnGuidance guided(pid, design);
  aqua::ClosedLoopOptions o;
  o.ideal_force = true;
  o.duration = 1.3 * m.maneuver.duration;
  const auto settle = [&] {
    const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, guided, m.maneuver, o);
    return aqua::uturn_settling(r.simulation.samples, design.distance, m.turn_start);
  };
  const aqua::UturnSettling first = settle();
  ASSERT_TRUE(first.settling_time.has_value());
  EXPECT_GE(*first.settling_time, aqua::uturn_minimum_time(design.distance));
  EXPECT_LT(std::abs(first.lateral_error), 0.015 * design.distance);
  EXPECT_EQ(*settle().settling_time, *first.settling_time);
}

// Through the paddles: the D = 6 m semicircle settles with the vehicle level (its roll stays
// below 0.1 rad) and on the second track line at x = −5 m.
TEST(UturnGuidance, FullVehicleFliesTheSemicircleLevelAndSettles) {
  const aqua::VehicleParameters p = aqua::default_parameters();
  const aqua::PaddleForceMap map(p);
  const aqua::PidController pid(aqua::uturn_pid_gains());
  const UturnDesign design{.distance = 6.0, .radius = 3.0, .speed = 0.5};
  const aqua::UturnFlight f = aqua::fly_uturn(p, map, pid, design);
  ASSERT_TRUE(f.settling.settling_time.has_value());
  EXPECT_GE(*f.settling.settling_time, aqua::uturn_minimum_time(6.0));
  EXPECT_LT(std::abs(f.settling.lateral_error), 0.09);
  double roll = 0.0;
  for (const aqua::TrajectorySample& s : f.run.simulation.samples)
    roll = std::max(roll, std::abs(s.x[aqua::state_index::roll]));
  EXPECT_LT(roll, 0.1);
  EXPECT_EQ(aqua::uturn_cost(f.settling), *f.settling.settling_time);
}

}  // namespace
