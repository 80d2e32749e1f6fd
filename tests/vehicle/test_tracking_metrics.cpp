// Tracking metrics on synthetic runs with known answers: first- and second-order step responses,
// a response that never settles, the settle window of the pitch pulses, recovery from a current.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "aqua/tracking_metrics.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"

namespace {

using aqua::ClosedLoopResult;
using aqua::Maneuver;
using std::numbers::pi;

// A run whose surge speed is u(t), sampled every 10 ms on [0, T], with one update per 50 ms
// carrying the paddle period `period`.
ClosedLoopResult run_of(const std::function<double(double)>& u, double T, double period = 0.5) {
  ClosedLoopResult run;
  const int n = static_cast<int>(std::lround(T / 0.01));
  for (int i = 0; i <= n; ++i) {
    aqua::TrajectorySample s;
    s.t = 0.01 * i;
    s.x[aqua::state_index::u] = u(s.t);
    run.simulation.samples.push_back(s);
    if (i % 5 == 0) {
      aqua::ControlUpdate update;
      update.input.t = s.t;
      update.input.paddle_period = period;
      run.updates.push_back(update);
    }
  }
  return run;
}

// A surge maneuver with a constant u_d = to, judged on the step from → to.
Maneuver surge_to(double from, double to) {
  Maneuver m;
  m.name = "synthetic";
  m.step_from = from;
  m.step_to = to;
  m.tracked = aqua::state_index::u;
  m.reference = [to](double) {
    aqua::Reference r;
    r.velocity[0] = to;
    return r;
  };
  return m;
}

// u = 1 − e^{−t/τ}: the 2 % band is reached at τ ln 50. Averaged over a centred window P the
// transient shrinks by sinh(a)/a, a = P/(2τ), so the averaged response settles at
// τ ln(50 sinh(a)/a).
TEST(TrackingMetrics, FirstOrderResponseSettlesAtTauLnFifty) {
  const double tau = 2.0, T = 30.0;
  const ClosedLoopResult run = run_of([&](double t) { return 1.0 - std::exp(-t / tau); }, T);
  const Maneuver m = surge_to(0.0, 1.0);
  const aqua::TrackingMetrics raw = aqua::tracking_metrics(run, m, 0.0);
  ASSERT_TRUE(raw.settling_time.has_value());
  EXPECT_NEAR(*raw.settling_time, tau * std::log(50.0), 1e-4);
  EXPECT_EQ(raw.overshoot, 0.0);
  EXPECT_NEAR(raw.final_error, -std::exp(-T / tau), 1e-12);
  // RMS of e^{−t/τ} over [0, T] (continuous): √(τ (1 − e^{−2T/τ}) / (2T)); the samples' mean
  // differs by the end-point weight, O(Δt / T).
  EXPECT_NEAR(raw.rms_error, std::sqrt(tau * (1.0 - std::exp(-2.0 * T / tau)) / (2.0 * T)), 1e-3);
  EXPECT_FALSE(raw.peak_deviation.has_value());
  EXPECT_FALSE(raw.recovery_time.has_value());

  const aqua::TrackingMetrics averaged = aqua::tracking_metrics(run, m);  // P from the updates
  const double a = 0.5 / (2.0 * tau);
  ASSERT_TRUE(averaged.settling_time.has_value());
  EXPECT_NEAR(*averaged.settling_time, tau * std::log(50.0 * std::sinh(a) / a), 1e-4);
}

// u = 1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t): overshoot 100 exp(−πζ/√(1−ζ²)) %.
TEST(TrackingMetrics, SecondOrderResponseOvershoot) {
  const double zeta = 0.3, w = 2.0, wd = w * std::sqrt(1.0 - zeta * zeta);
  const ClosedLoopResult run = run_of(
      [&](double t) {
        return 0.3 + 0.2 * (1.0 - std::exp(-zeta * w * t) *
                                      (std::cos(wd * t) +
                                       zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t)));
      },
      30.0);
  const aqua::TrackingMetrics r = aqua::tracking_metrics(run, surge_to(0.3, 0.5), 0.0);
  EXPECT_NEAR(r.overshoot, 100.0 * std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta)), 1e-3);
  ASSERT_TRUE(r.settling_time.has_value());
  // The envelope 0.2 e^{−ζωt}/√(1−ζ²) passes the band 0.004 at 6.36 s; the last crossing of an
  // oscillation lies within one half period before that.
  const double envelope = std::log(0.2 / (0.004 * std::sqrt(1.0 - zeta * zeta))) / (zeta * w);
  EXPECT_LT(*r.settling_time, envelope);
  EXPECT_GT(*r.settling_time, envelope - pi / wd);
}

TEST(TrackingMetrics, ResponseThatNeverSettlesHasNoSettlingTime) {
  const ClosedLoopResult run = run_of([](double t) { return 0.5 + 0.05 * std::sin(t); }, 30.0);
  EXPECT_FALSE(aqua::tracking_metrics(run, surge_to(0.3, 0.5)).settling_time.has_value());
  // No step: nothing to settle.
  EXPECT_FALSE(aqua::tracking_metrics(run, surge_to(0.5, 0.5)).settling_time.has_value());
  // Oscillation at the paddle period is averaged away: the response settles at once.
  const ClosedLoopResult ripple =
      run_of([](double t) { return 0.5 + 0.05 * std::sin(2.0 * pi * t / 0.5); }, 10.0);
  const aqua::TrackingMetrics r = aqua::tracking_metrics(ripple, surge_to(0.3, 0.5));
  ASSERT_TRUE(r.settling_time.has_value());
  EXPECT_EQ(*r.settling_time, 0.0);
  EXPECT_NEAR(r.rms_error, 0.0, 1e-4);
}

// A sine tracked exactly but for a ripple at the paddle period: the averaged error is zero, also
// at the end of the run, where the window is the last whole period (the reference moves within it).
TEST(TrackingMetrics, MovingReferenceTrackedUpToTheRippleHasNoError) {
  const auto wanted = [](double t) { return 0.5 * std::sin(2.0 * pi * t / 20.0); };
  ClosedLoopResult run =
      run_of([&](double t) { return wanted(t) + 0.05 * std::sin(2.0 * pi * t / 0.5 + 1.0); }, 30.0);
  Maneuver m = surge_to(0.0, 0.0);
  m.reference = [&](double t) {
    aqua::Reference r;
    r.velocity[0] = wanted(t);
    return r;
  };
  const aqua::TrackingMetrics r = aqua::tracking_metrics(run, m);
  EXPECT_NEAR(r.final_error, 0.0, 1e-9);
  // Left: the trapezoidal rule's error on the slow sine, O(Δt²) relative.
  EXPECT_NEAR(r.rms_error, 0.0, 1e-5);
  EXPECT_GT(aqua::tracking_metrics(run, m, 0.0).rms_error, 0.03);  // raw: the ripple, 0.05/√2
}

// A pitch pulse: settles inside [2, 7) and then leaves with the pulse's end; judged on the window.
TEST(TrackingMetrics, SettleWindowJudgesTheFirstPulseOnly) {
  const double tau = 0.8;
  const auto pitch = [&](double t) {
    const double during = -0.5 * (1.0 - std::exp(-(std::min(t, 7.0) - 2.0) / tau));
    return t < 2.0 ? 0.0 : t < 7.0 ? during : during * std::exp(-(t - 7.0) / tau);
  };
  ClosedLoopResult run = run_of([](double) { return 0.0; }, 25.0);
  for (aqua::TrajectorySample& s : run.simulation.samples)
    s.x[aqua::state_index::pitch] = pitch(s.t);
  Maneuver m = surge_to(0.0, -0.5);
  m.tracked = aqua::state_index::pitch;
  m.reference = [](double t) {
    aqua::Reference r;
    r.position[4] = t >= 2.0 && t < 7.0 ? -0.5 : 0.0;
    return r;
  };
  EXPECT_FALSE(aqua::tracking_metrics(run, m, 0.0).settling_time.has_value());
  m.settle_window_end = 7.0;
  const aqua::TrackingMetrics r = aqua::tracking_metrics(run, m, 0.0);
  ASSERT_TRUE(r.settling_time.has_value());
  EXPECT_NEAR(*r.settling_time, 2.0 + tau * std::log(50.0), 1e-3);
  EXPECT_EQ(r.overshoot, 0.0);
}

// Hold 0.455 m/s; a current from 5 to 10 s pulls u down by D = d (1 − e^{−5/τ₁}); afterwards it
// recovers as D e^{−(t−10)/τ}, back within 2 % of 0.455 m/s after τ ln(D / 0.0091).
TEST(TrackingMetrics, CurrentPeakDeviationAndRecovery) {
  const double d = 0.08, tau1 = 1.5, tau = 0.7, D = d * (1.0 - std::exp(-5.0 / tau1));
  const ClosedLoopResult run = run_of(
      [&](double t) {
        if (t < 5.0) return 0.455;
        if (t < 10.0) return 0.455 - d * (1.0 - std::exp(-(t - 5.0) / tau1));
        return 0.455 - D * std::exp(-(t - 10.0) / tau);
      },
      20.0);
  Maneuver m = surge_to(0.455, 0.455);
  m.current.speed = 0.2;
  m.current.start = 5.0;
  m.current.end = 10.0;
  const aqua::TrackingMetrics r = aqua::tracking_metrics(run, m, 0.0);
  EXPECT_FALSE(r.settling_time.has_value());
  ASSERT_TRUE(r.peak_deviation.has_value());
  EXPECT_NEAR(*r.peak_deviation, D, 1e-9);
  ASSERT_TRUE(r.recovery_time.has_value());
  EXPECT_NEAR(*r.recovery_time, tau * std::log(D / (0.02 * 0.455)), 1e-3);
}

TEST(TrackingMetrics, LargestForceAndWrappedHeadingError) {
  ClosedLoopResult run = run_of([](double) { return 0.5; }, 2.0);
  run.updates[3].force << 3.0, 4.0, 0.0, 9.0, 9.0, 9.0;  // moments do not count
  run.updates[5].force << -1.0, 0.0, 2.0, 0.0, 0.0, 0.0;
  run.simulation.samples[40].x[aqua::state_index::yaw] = 3.1;
  Maneuver m = surge_to(0.5, 0.5);
  m.reference = [](double t) {
    aqua::Reference r;
    r.velocity[0] = 0.5;
    r.position[5] = t > 0.395 && t < 0.405 ? -3.1 : 0.0;
    return r;
  };
  const aqua::TrackingMetrics r = aqua::tracking_metrics(run, m);
  EXPECT_DOUBLE_EQ(r.max_force, 5.0);
  EXPECT_NEAR(r.max_heading_error, 2.0 * pi - 6.2, 1e-12);
}

TEST(TrackingMetrics, RejectsAnEmptyRunAndABadPeriod) {
  EXPECT_THROW(aqua::tracking_metrics(ClosedLoopResult{}, surge_to(0, 1)), floquet::InputError);
  const ClosedLoopResult run = run_of([](double) { return 0.5; }, 1.0);
  EXPECT_THROW(aqua::tracking_metrics(run, surge_to(0, 1), -1.0), floquet::InputError);
}

}  // namespace
