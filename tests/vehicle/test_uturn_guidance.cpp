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

// An inner controller that returns the surge speed reference it was given as its force, so that
// a test reads what the guidance passed on.
class SpeedReferenceEcho final : public aqua::Controller {
 public:
  std::string name() const override { return "echo"; }
  aqua::ControllerState initial_state(const aqua::ControllerInput&) const override { return {}; }
  aqua::Vector6 update(const aqua::ControllerInput& input, double,
                       aqua::ControllerState&) const override {
    return aqua::Vector6::Unit(0) * input.reference.velocity[0];
  }
};

// u_d + rate ∫(u_d − u): 0.1 m/s short on the first track line (u_d = u_in = 0.5 m/s) for 20
// updates of 0.05 s raises the reference by 0.3 · 0.1 · 0.05 per update, linearly, until it is
// held at max_speed_boost; too fast, it comes down at once (no wind-up past the limit).
TEST(UturnGuidance, SpeedIntegralRaisesTheSpeedReferenceWithinItsLimit) {
  const UturnDesign design{.distance = 10.0, .radius = 2.0, .speed = 0.5};
  aqua::UturnGuidanceOptions g;
  g.speed_integral_rate = 0.3;
  g.max_speed_boost = 0.02;
  const SpeedReferenceEcho echo;
  const aqua::UturnGuidance guided(echo, design, {}, g);
  aqua::ControllerInput in;
  in.eta[0] = -1.5;  // on the first track line, heading along it
  in.nu[0] = 0.4;
  aqua::ControllerState state = guided.initial_state(in);
  const double dt = 0.05, step = 0.3 * 0.1 * dt;
  for (int k = 0; k < 20; ++k) {
    in.t = k * dt;
    const double expected = 0.5 + std::min(k * step, 0.02);
    EXPECT_NEAR(guided.update(in, k == 0 ? 0.0 : dt, state)[0], expected, 1e-12) << "update " << k;
    EXPECT_NEAR(guided.diagnostics(state).back(), std::min(k * 0.1 * dt, 0.02 / 0.3), 1e-12);
  }
  in.nu[0] = 0.6;
  EXPECT_NEAR(guided.update(in, dt, state)[0], 0.52 - step, 1e-12);
  aqua::UturnGuidanceOptions bad;
  bad.speed_integral_rate = -0.1;
  EXPECT_THROW(aqua::UturnGuidance(echo, design, {}, bad), floquet::InputError);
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
// below 0.1 rad) and on the second track line at x = −5 m, at the design's speed (the speed
// integral's work: without it the PID's K_d alone holds 0.437 m/s there against the drag).
TEST(UturnGuidance, FullVehicleFliesTheSemicircleLevelAndSettles) {
  const aqua::VehicleParameters p = aqua::default_parameters();
  const aqua::PaddleForceMap map(p);
  const aqua::PidController pid(aqua::uturn_pid_gains());
  const UturnDesign design{.distance = 6.0, .radius = 3.0, .speed = 0.5};
  const aqua::UturnFlight f = aqua::fly_uturn(p, map, pid, design);
  ASSERT_TRUE(f.settling.settling_time.has_value());
  EXPECT_GE(*f.settling.settling_time, aqua::uturn_minimum_time(6.0));
  EXPECT_LT(std::abs(f.settling.lateral_error), 0.09);
  double roll = 0.0, speed_at_n5 = 0.0;
  for (const aqua::TrajectorySample& s : f.run.simulation.samples) {
    roll = std::max(roll, std::abs(s.x[aqua::state_index::roll]));
    if (s.t <= f.settling.time_at_x_settled) speed_at_n5 = s.x[aqua::state_index::u];
  }
  EXPECT_EQ(f.max_roll, roll);
  EXPECT_GT(roll, 0.0);
  EXPECT_LT(roll, 0.1);
  EXPECT_FALSE(f.rolled_over);
  EXPECT_NEAR(speed_at_n5, 0.5, 0.01);
  EXPECT_EQ(aqua::uturn_cost(f.settling), *f.settling.settling_time);
  EXPECT_EQ(aqua::uturn_cost(f, {}), *f.settling.settling_time);
  // The same flight under a roll limit below its roll: rolled over, a penalty by the excess.
  aqua::UturnFlightOptions strict;
  strict.roll_limit = 0.5 * roll;
  const aqua::UturnFlight g = aqua::fly_uturn(p, map, pid, design, strict);
  EXPECT_TRUE(g.rolled_over);
  EXPECT_EQ(g.settling.settling_time, f.settling.settling_time);
  EXPECT_DOUBLE_EQ(aqua::uturn_cost(g, strict), 1000.0 + 0.5 * roll);
}

}  // namespace
