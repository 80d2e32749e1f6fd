#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "aqua/allocation.hpp"
#include "aqua/simulator.hpp"
#include "aqua/validation.hpp"
#include "floquet/errors.hpp"

namespace {

using std::numbers::pi;

std::array<double, 6> all(double value) {
  std::array<double, 6> a;
  a.fill(value);
  return a;
}

aqua::SimulationResult swim(const std::array<double, 6>& offsets, double duration,
                            double amplitude = 0.4) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = duration;
  o.output_interval = 0.05;
  return aqua::simulate(p, aqua::symmetric_gait(p, amplitude, 0.5, offsets), {}, o);
}

// Acceptance: a left/right symmetric gait gives no roll, yaw or sway.
TEST(AquaSimulator, SymmetricGaitStaysInTheVerticalPlane) {
  for (double offset : {pi / 2, 1.2}) {
    const aqua::SimulationResult r = swim(all(offset), 30.0);
    double worst = 0.0;
    for (const aqua::TrajectorySample& s : r.samples)
      worst =
          std::max({worst, std::abs(s.x[aqua::state_index::roll]),
                    std::abs(s.x[aqua::state_index::yaw]), std::abs(s.x[aqua::state_index::v])});
    EXPECT_LT(worst, 1e-9);
    if (offset == pi / 2) {
      EXPECT_GT(r.samples.back().x[aqua::state_index::X], 5.0);  // it did swim forward
    }
  }
}

// Acceptance: offsets in opposite directions front/back pitch, left/right roll, common heaves.
TEST(AquaSimulator, OffsetsSteerWithTheExpectedSigns) {
  const double d = 20.0 * pi / 180;
  // Front paddles thrust up (λ > 90°), back paddles down: nose up, θ > 0.
  const aqua::SimulationResult pitch =
      swim({pi / 2 + d, pi / 2 + d, pi / 2, pi / 2, pi / 2 - d, pi / 2 - d}, 3.0);
  EXPECT_GT(pitch.samples.back().x[aqua::state_index::pitch], 5.0 * pi / 180);
  EXPECT_LT(std::abs(pitch.samples.back().x[aqua::state_index::roll]), 1e-9);
  // Left paddles up, right paddles down: starboard down, φ > 0.
  const aqua::SimulationResult roll =
      swim({pi / 2 + d, pi / 2 - d, pi / 2 + d, pi / 2 - d, pi / 2 + d, pi / 2 - d}, 3.0);
  EXPECT_GT(roll.samples.back().x[aqua::state_index::roll], 5.0 * pi / 180);
  // All paddles tilted to thrust partly down (λ < 90°): the vehicle dives, Z and w grow.
  const aqua::SimulationResult heave = swim(all(pi / 2 - d), 5.0);
  EXPECT_GT(heave.samples.back().x[aqua::state_index::Z], 0.01);
  EXPECT_GT(heave.summary.mean_velocity[2], 0.0);
  EXPECT_LT(std::abs(heave.samples.back().x[aqua::state_index::roll]), 1e-9);
}

// Acceptance: without paddle motion the vehicle slows down monotonically; with pure quadratic
// drag u(t) = u₀ / (1 + k u₀ t), k = −X_u²/(m − X_u̇).
TEST(AquaSimulator, NoPaddleMotionDeceleratesLikeQuadraticDrag) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 20.0;
  o.output_interval = 0.1;
  aqua::InitialConditions initial;
  initial.nu[0] = 0.6;
  const aqua::SimulationResult r =
      aqua::simulate(p, aqua::symmetric_gait(p, 0.0, 0.5, all(pi / 2)), initial, o);
  const double k = -p.body.Xu2 / (p.body.mass - p.body.Xu_dot);
  double previous = 1e9, worst = 0.0;
  for (const aqua::TrajectorySample& s : r.samples) {
    EXPECT_LT(aqua::surge_speed(s.x), previous);
    EXPECT_GT(aqua::surge_speed(s.x), 0.0);
    previous = aqua::surge_speed(s.x);
    worst = std::max(worst, std::abs(aqua::surge_speed(s.x) - 0.6 / (1.0 + k * 0.6 * s.t)));
  }
  EXPECT_LT(worst, 1e-6);
}

// Acceptance: Table 2-2 steady speeds within ±5 % of the thesis's simulated column.
TEST(AquaSimulator, Table22SteadySpeeds) {
  const aqua::SpeedValidation v = aqua::speed_validation(aqua::default_parameters());
  std::printf("  A (deg)  P (s)  thesis  model   error\n");
  for (const aqua::SpeedCase& c : v.cases) {
    std::printf("  %7.0f  %5.2f  %6.2f  %6.4f  %+5.1f%%\n", c.amplitude * 180 / pi, c.period,
                c.thesis, c.model, 100 * (c.model / c.thesis - 1));
    EXPECT_NEAR(c.model / c.thesis, 1.0, 0.05);
    EXPECT_LT(c.speed_drift, 0.01 * c.model);
  }
  std::printf("  fit u = %.4f sqrt(A/P) %+.4f (thesis 0.7345, -0.155)\n", v.slope, v.intercept);
  EXPECT_NEAR(v.slope, 0.7345, 0.15);
}

TEST(AquaSimulator, DeterministicAndFastAgreesWithHundredStrips) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 4.0;
  const aqua::Gait gait = aqua::symmetric_gait(p, 0.4, 0.5, all(pi / 2));
  const aqua::SimulationResult a = aqua::simulate(p, gait, {}, o);
  const aqua::SimulationResult b = aqua::simulate(p, gait, {}, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    EXPECT_EQ(a.samples[k].x, b.samples[k].x);
  EXPECT_EQ(aqua::trajectory_csv(a), aqua::trajectory_csv(b));
  aqua::SimulationOptions e = o;
  e.paddle.quadrature = aqua::PaddleQuadrature::elements;
  const aqua::SimulationResult c = aqua::simulate(p, gait, {}, e);
  EXPECT_NEAR(c.samples.back().x[aqua::state_index::X] / a.samples.back().x[aqua::state_index::X],
              1.0, 1e-3);
}

TEST(AquaSimulator, TrajectoryCsvHeaderAndRows) {
  const aqua::SimulationResult r = swim(all(pi / 2), 1.0);
  const std::string csv = aqua::trajectory_csv(r);
  EXPECT_EQ(csv.rfind("t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,", 0), 0u);
  EXPECT_NE(csv.find(",Fx,Fy,Fz,Mx,My,Mz\n"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21);  // header + t = 0, 0.05, …, 1
  EXPECT_NEAR(r.samples.back().t, 1.0, 1e-12);
}

// A steady current: the vehicle without paddle motion drifts with the water, and only while the
// current flows.
TEST(AquaSimulator, CurrentCarriesTheVehicleDuringItsWindow) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 40.0;
  o.output_interval = 0.5;
  o.current.speed = 0.2;
  o.current.direction = pi / 4;
  o.current.start = 5.0;
  o.current.end = 30.0;
  const aqua::SimulationResult r =
      aqua::simulate(p, aqua::symmetric_gait(p, 0.0, 0.5, all(pi / 2)), {}, o);
  const aqua::TrajectorySample& before = r.samples[9];   // t = 4.5 s
  const aqua::TrajectorySample& during = r.samples[59];  // t = 29.5 s
  EXPECT_EQ(before.x[aqua::state_index::X], 0.0);
  EXPECT_GT(during.x[aqua::state_index::X], 0.5);
  EXPECT_GT(during.x[aqua::state_index::Y], 0.5);  // carried along 45° (the hull turns meanwhile)
  // Speed over ground picked up from the current, lost after it stops. (Which way the hull
  // points is set by the Munk moment against the hull lift, so only the speed is checked.)
  const auto speed = [](const aqua::VehicleState& x) {
    return std::hypot(x[aqua::state_index::u], x[aqua::state_index::v]);
  };
  EXPECT_GT(speed(during.x), 0.1);
  EXPECT_LT(speed(r.samples.back().x), speed(during.x));
}

TEST(AquaSimulator, ForceCommandThroughTheReverseModel) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 20.0;
  o.output_interval = 0.1;
  aqua::CommandSchedule schedule;
  schedule.interval = 0.5;
  aqua::Vector6 force;
  force << 1.5, 0, 0, 0, 0, 0;
  schedule.update = [&](double, const aqua::VehicleState& x) {
    return aqua::reverse_model(p, force, aqua::surge_speed(x)).gait(p);
  };
  const aqua::SimulationResult r = aqua::simulate(p, schedule, {}, o);
  EXPECT_GT(r.summary.mean_speed, 0.3);
  EXPECT_EQ(r.commands.size(), 40u);
  // Left and right paddles get the same commands (to rounding). Yaw is only marginally stable
  // (the hull lift against the Munk moment; docs/aqua-model.md §5.1 gives the exponents), so the
  // commands are compared, not the heading.
  for (const auto& [t, gait] : r.commands)
    for (int i = 0; i < 6; i += 2) {
      EXPECT_NEAR(gait[i].amplitude, gait[i + 1].amplitude, 1e-12);
      EXPECT_NEAR(gait[i].period, gait[i + 1].period, 1e-12);
      EXPECT_NEAR(gait[i].offset, gait[i + 1].offset, 1e-12);
    }
}

TEST(AquaSimulator, BadRequestsAreInputErrors) {
  const aqua::VehicleParameters p;
  const aqua::Gait gait = aqua::symmetric_gait(p, 0.4, 0.5, all(pi / 2));
  aqua::SimulationOptions o;
  o.duration = -1.0;
  EXPECT_THROW(aqua::simulate(p, gait, {}, o), floquet::InputError);
  o.duration = 1.0;
  EXPECT_THROW(aqua::simulate(p, aqua::symmetric_gait(p, 3.0, 0.5, all(pi / 2)), {}, o),
               floquet::InputError);  // amplitude beyond 120°
  EXPECT_THROW(aqua::simulate(p, aqua::symmetric_gait(p, 0.4, 0.05, all(pi / 2)), {}, o),
               floquet::InputError);  // period below the limit
  aqua::InitialConditions bad;
  bad.nu[2] = std::nan("");
  EXPECT_THROW(aqua::simulate(p, gait, bad, o), floquet::InputError);
}

// Command updates are counted, not accumulated: every one of 30 000 updates of a 3000 s run at a
// 0.1 s interval happens, at exactly k · 0.1 s (t += 0.1 drifts by more than 1e-9 past about
// 2300 s, and updates were once skipped from there on).
TEST(AquaSimulator, LongRunsMakeEveryCommandUpdateAtItsInstant) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 3000.0;
  o.output_interval = 10.0;
  aqua::ForceSchedule schedule;
  schedule.interval = 0.1;
  std::vector<double> times;
  schedule.force = [&](double t, const aqua::VehicleState&) {
    times.push_back(t);
    return aqua::Vector6::Zero().eval();
  };
  aqua::simulate(p, schedule, {}, o);
  ASSERT_EQ(times.size(), 30000u);
  for (std::size_t k = 0; k < times.size(); ++k)
    ASSERT_EQ(times[k], static_cast<double>(k) * 0.1) << "update " << k;
}

// mean_force is the mean over the summary grid (64 evenly spaced samples per period over whole
// periods), whatever the output spacing: a run with outputs every 0.37 s (not a divisor of the
// 0.5 s period) gives the mean that a run with outputs on that very grid computes by hand. It was
// once the mean of the output samples in the window, which sample the force's oscillation
// unevenly.
TEST(AquaSimulator, MeanForceIsTakenOnTheSummaryGrid) {
  const aqua::VehicleParameters p;
  const aqua::Gait gait = aqua::symmetric_gait(p, 40.0 * pi / 180.0, 0.5, all(pi / 2));
  aqua::SimulationOptions o;
  o.duration = 4.0;
  o.output_interval = 0.37;
  const aqua::SimulationResult coarse = aqua::simulate(p, gait, {}, o);
  o.output_interval = 0.5 / 64;
  const aqua::SimulationResult fine = aqua::simulate(p, gait, {}, o);
  aqua::Vector6 by_hand = aqua::Vector6::Zero();
  int n = 0;
  for (const aqua::TrajectorySample& s : fine.samples)
    if (s.t >= fine.summary.window_start - 1e-9 && s.t < fine.summary.window_end - 1e-9)
      by_hand += s.force, ++n;
  ASSERT_EQ(n, fine.summary.periods * 64);
  by_hand /= n;
  EXPECT_LT((coarse.summary.mean_force - by_hand).norm(), 1e-6 * (1.0 + by_hand.norm()))
      << coarse.summary.mean_force.transpose() << " vs " << by_hand.transpose();
}

TEST(AquaSimulator, ProgressIsReportedAtEveryOutputSampleUpToTheDuration) {
  const aqua::VehicleParameters p;
  aqua::SimulationOptions o;
  o.duration = 1.0;
  o.output_interval = 0.25;
  std::vector<double> reported;
  o.progress = [&](double t, double duration) {
    EXPECT_EQ(duration, 1.0);
    reported.push_back(t);
  };
  aqua::simulate(p, aqua::symmetric_gait(p, 0.5, 0.5, all(pi / 2)), {}, o);
  EXPECT_EQ(reported, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
}

}  // namespace
