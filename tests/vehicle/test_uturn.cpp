// The U-turn of the thesis's chapter 5: the path (5.1), the bounds (5.3), the reference of §5.2
// and the settling time of §5.4 on synthetic trajectories with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "aqua/uturn.hpp"
#include "aqua/uturn_optimizer.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"

namespace {

using aqua::UturnDesign;
constexpr double pi = std::numbers::pi;

TEST(Uturn, PathIsTwoQuarterCirclesAndAStraightOfLength51) {
  for (const auto& [D, R] : {std::pair{10.0, 1.0}, std::pair{1.0, 0.05}, std::pair{4.0, 2.0}}) {
    const double S = aqua::uturn_path_length(D, R);
    EXPECT_NEAR(S, D + (pi - 2.0) * R, 1e-15);
    // The corners of the three parts.
    const double quarter = 0.5 * pi * R;
    const aqua::UturnPathPoint a = aqua::uturn_path_point(D, R, quarter);
    EXPECT_NEAR(a.x, R, 1e-12);
    EXPECT_NEAR(a.y, R, 1e-12);
    EXPECT_NEAR(a.heading, 0.5 * pi, 1e-12);
    const aqua::UturnPathPoint end = aqua::uturn_path_point(D, R, S);
    EXPECT_NEAR(end.x, 0.0, 1e-12);
    EXPECT_NEAR(end.y, D, 1e-12);
    EXPECT_NEAR(end.heading, pi, 1e-12);
    // Arc length, tangent and curvature by differences along the path (through every joint).
    const int n = 20000;
    double length = 0.0;
    for (int k = 0; k < n; ++k) {
      const double s0 = -1.0 + (S + 2.0) * k / n, s1 = -1.0 + (S + 2.0) * (k + 1) / n;
      const aqua::UturnPathPoint p0 = aqua::uturn_path_point(D, R, s0),
                                 p1 = aqua::uturn_path_point(D, R, s1);
      length += std::hypot(p1.x - p0.x, p1.y - p0.y);
      const double mid = 0.5 * (p0.heading + p1.heading);
      if (std::abs(p1.heading - p0.heading) < 1e-9 || p0.curvature == p1.curvature) {
        EXPECT_NEAR(std::atan2(p1.y - p0.y, p1.x - p0.x), std::remainder(mid, 2 * pi), 1e-6);
        EXPECT_NEAR((p1.heading - p0.heading) / (s1 - s0), p0.curvature, 1e-6);
      }
    }
    EXPECT_NEAR(length, S + 2.0, 1e-6 * S) << D << " " << R;
  }
  // The semicircle, R = D/2: S = π R.
  EXPECT_NEAR(aqua::uturn_path_length(6.0, 3.0), 3.0 * pi, 1e-14);
  EXPECT_NEAR(aqua::uturn_minimum_time(6.0), 10.0, 1e-14);
}

TEST(Uturn, DesignOutsideTheBounds53IsAnInputErrorNamingTheVariable) {
  const std::vector<std::pair<UturnDesign, std::string>> cases = {
      {{10.0, 0.04, 0.5, 0.0}, "radius"}, {{10.0, 5.01, 0.5, 0.0}, "radius"},
      {{10.0, 1.0, 0.29, 0.0}, "speed"},  {{10.0, 1.0, 0.61, 0.0}, "speed"},
      {{10.0, 1.0, 0.5, -0.01}, "bank"},  {{10.0, 1.0, 0.5, 1.571}, "bank"},
      {{-1.0, 1.0, 0.5, 0.0}, "distance"}};
  for (const auto& [design, field] : cases) {
    std::string why;
    EXPECT_FALSE(design.is_valid(&why)) << field;
    EXPECT_NE(why.find(field), std::string::npos) << why;
    try {
      aqua::make_uturn_maneuver(design);
      ADD_FAILURE() << "no InputError for " << field;
    } catch (const floquet::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE((UturnDesign{10.0, 5.0, 0.6, 0.5 * pi}.is_valid(nullptr)));
  EXPECT_TRUE((UturnDesign{10.0, 0.05, 0.3, 0.0}.is_valid(nullptr)));
}

// The reference follows the path at u_d with ψ_d tangent and the bank of §5.2, and its body
// rates are the kinematics (2.3–2.5) of its own positions and angles.
TEST(Uturn, ReferenceFliesThePathWithConsistentKinematics) {
  const UturnDesign design{10.0, 1.0, 0.4, 0.6};
  const aqua::UturnManeuver u = aqua::make_uturn_maneuver(design);
  const aqua::Maneuver& m = u.maneuver;
  const aqua::UturnOptions o;
  EXPECT_NEAR(m.reference(0.0).position[0], -o.lead_in, 1e-12);
  EXPECT_NEAR(u.turn_start, o.lead_in / design.speed, 1e-6);
  EXPECT_NEAR(m.reference(m.duration).position[0], -(o.x_end + design.radius), 1e-3);
  EXPECT_NEAR(m.reference(m.duration).position[1], design.distance, 1e-9);
  double largest_bank = 0.0, top_speed = 0.0;
  for (double t = 0.01; t < m.duration - 0.01; t += 0.0731) {
    const aqua::Reference r = m.reference(t);
    const double h = 1e-3;
    // Skip the instants next to a jump of a rate (the joints of the path, the bank's corners):
    // there a central difference sees part of the jump.
    if ((m.reference(t + 2 * h).velocity - m.reference(t - 2 * h).velocity).cwiseAbs().maxCoeff() >
        1e-3)
      continue;
    const aqua::Vector6 rate =
        (m.reference(t + h).position - m.reference(t - h).position) / (2 * h);
    const double phi = r.position[3], psi = r.position[5], u_d = r.velocity[0];
    EXPECT_NEAR(rate[0], u_d * std::cos(psi), 2e-3) << t;
    EXPECT_NEAR(rate[1], u_d * std::sin(psi), 2e-3) << t;
    EXPECT_NEAR(rate[3], r.velocity[3], 2e-3) << t;  // φ̇ = p at θ = 0
    EXPECT_NEAR(rate[5], r.velocity[4] * std::sin(phi) + r.velocity[5] * std::cos(phi), 2e-3) << t;
    EXPECT_EQ(r.position[2], 0.0);
    EXPECT_EQ(r.position[4], 0.0);
    EXPECT_LE(std::abs(r.velocity[3]), o.bank_rate + 1e-12);
    largest_bank = std::max(largest_bank, phi);
    top_speed = std::max(top_speed, u_d);
  }
  EXPECT_NEAR(largest_bank, design.bank, 1e-9);
  EXPECT_NEAR(top_speed, o.straight_speed, 1e-3);  // raised on the straight (u_in 0.4 < 0.5)
  EXPECT_NEAR(m.reference(m.duration).position[3], 0.0, 1e-12);  // level again at the end
  EXPECT_NEAR(m.reference(0.5 * u.turn_start).velocity[0], design.speed, 1e-12);
}

// Synthetic flown turns: x(t) = 5 − t, so N₅ is at t5 = 10 s; the turn starts at 1 s.
std::vector<aqua::TrajectorySample> synthetic(double D, const std::function<double(double)>& e) {
  std::vector<aqua::TrajectorySample> samples;
  for (int k = 0; k <= 12000; ++k) {
    aqua::TrajectorySample s;
    s.t = 1e-3 * k;
    s.x[aqua::state_index::X] = 5.0 - s.t;
    s.x[aqua::state_index::Y] = D + e(s.t);
    samples.push_back(s);
  }
  return samples;
}

TEST(Uturn, SettlingTimeIsWhereTheRmsBackFromXMinus5ReachesTheLimit) {
  const double D = 2.0, limit = 0.015 * D, t5 = 10.0, start = 1.0;
  // A lateral error a before t1 and none after: RMS over [t, t5] = a √((t1 − t)/(t5 − t)), which
  // reaches the limit at t = (t1 − q t5)/(1 − q), q = (limit/a)².
  const double a = 0.5, t1 = 6.0, q = (limit / a) * (limit / a);
  const aqua::UturnSettling step =
      aqua::uturn_settling(synthetic(D, [&](double t) { return t < t1 ? -a : 0.0; }), D, start);
  ASSERT_TRUE(step.settling_time.has_value());
  EXPECT_NEAR(step.time_at_x_settled, t5, 1e-12);
  EXPECT_NEAR(*step.settling_time, (t1 - q * t5) / (1.0 - q) - start, 2e-3);
  // A ramp e = b (t1 − t) before t1: ∫ e² = b² (t1 − t)³ / 3, so the limit is reached where
  // b² (t1 − t)³ = 3 limit² (t5 − t); solved here by Newton's method on that cubic.
  const double b = 0.2;
  double t = t1 - 0.5;
  for (int i = 0; i < 50; ++i) {
    const double f = b * b * std::pow(t1 - t, 3) - 3 * limit * limit * (t5 - t);
    const double df = -3 * b * b * (t1 - t) * (t1 - t) + 3 * limit * limit;
    t -= f / df;
  }
  const aqua::UturnSettling ramp = aqua::uturn_settling(
      synthetic(D, [&](double s) { return s < t1 ? b * (t1 - s) : 0.0; }), D, start);
  ASSERT_TRUE(ramp.settling_time.has_value());
  EXPECT_NEAR(*ramp.settling_time, t - start, 1e-6);
  // No error at all: settled from the turn's start. Never at x = −5 m: no settling time.
  EXPECT_EQ(*aqua::uturn_settling(synthetic(D, [](double) { return 0.0; }), D, start).settling_time,
            0.0);
  std::vector<aqua::TrajectorySample> short_run = synthetic(D, [](double) { return 0.0; });
  short_run.resize(9000);  // ends at x = −4 m
  EXPECT_FALSE(aqua::uturn_settling(short_run, D, start).settling_time.has_value());
  EXPECT_FALSE(aqua::uturn_settling(short_run, D, start).reached);
  // Off the line at x = −5 m (an error of twice the limit that never decays): reached but not
  // settled, however short the window back from N₅.
  const aqua::UturnSettling off =
      aqua::uturn_settling(synthetic(D, [&](double) { return 2.0 * limit; }), D, start);
  EXPECT_TRUE(off.reached);
  EXPECT_FALSE(off.settling_time.has_value());
  EXPECT_NEAR(off.final_rms, 2.0 * limit, 1e-12);
  EXPECT_NEAR(off.hold_rms, 2.0 * limit, 1e-12);
}

// Crossing the far line at N₅: e = v (t5 − t) is within the limit at N₅, and the RMS back from
// N₅ reaches it after √3 limit / v seconds; that is settled only when it is at least
// minimum_hold (2 s) before N₅. The RMS over the last 2 s is 2 v / √3.
TEST(Uturn, CrossingTheLineAtXMinus5IsSettledOnlyIfItHeldMinimumHold) {
  const double D = 2.0, limit = 0.015 * D, t5 = 10.0, start = 1.0;
  for (const double v : {0.2, 0.02, 0.01}) {
    const aqua::UturnSettling crossing =
        aqua::uturn_settling(synthetic(D, [&](double t) { return v * (t5 - t); }), D, start);
    const double held = std::sqrt(3.0) * limit / v;
    EXPECT_TRUE(crossing.reached);
    EXPECT_NEAR(crossing.lateral_error, 0.0, 1e-12);
    EXPECT_NEAR(crossing.hold_rms, 2.0 * v / std::sqrt(3.0), 1e-9) << v;
    EXPECT_EQ(crossing.settling_time.has_value(), held >= 2.0) << v;
    if (crossing.settling_time) {
      EXPECT_NEAR(*crossing.settling_time, t5 - held - start, 1e-6) << v;
    } else {
      EXPECT_NEAR(aqua::uturn_cost(crossing), 1000.0 + crossing.hold_rms, 1e-12) << v;
    }
  }
  // minimum_hold 0 is the thesis's criterion: the steep crossing is settled 0.26 s before N₅.
  aqua::UturnSettlingOptions thesis;
  thesis.minimum_hold = 0.0;
  const aqua::UturnSettling steep = aqua::uturn_settling(
      synthetic(D, [&](double t) { return 0.2 * (t5 - t); }), D, start, thesis);
  ASSERT_TRUE(steep.settling_time.has_value());
  EXPECT_NEAR(*steep.settling_time, t5 - std::sqrt(3.0) * limit / 0.2 - start, 1e-6);
  aqua::UturnSettlingOptions negative;
  negative.minimum_hold = -1.0;
  EXPECT_THROW(aqua::uturn_settling(synthetic(D, [](double) { return 0.0; }), D, start, negative),
               floquet::InputError);
}

}  // namespace
