#include "aqua/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "floquet/errors.hpp"

namespace aqua {

namespace odeint = boost::numeric::odeint;

namespace {

void check_options(const SimulationOptions& o, const InitialConditions& initial) {
  using floquet::InputError;
  if (!(std::isfinite(o.duration) && o.duration > 0.0))
    throw InputError("", "duration", "must be > 0 (s), got " + std::to_string(o.duration));
  if (o.duration > 1e6) throw InputError("", "duration", "must be at most 1e6 s");
  if (!(std::isfinite(o.output_interval) && o.output_interval > 0.0))
    throw InputError("", "output interval", "must be > 0 (s)");
  if (o.duration / o.output_interval > 5e7)
    throw InputError("", "output interval", "too small for the duration (over 5e7 samples)");
  if (!(o.relative_tolerance > 0.0 && o.relative_tolerance < 1.0) ||
      !(o.absolute_tolerance > 0.0 && o.absolute_tolerance < 1.0))
    throw InputError("", "tolerance", "must be in (0, 1)");
  if (o.summary_samples_per_period < 8 || o.summary_samples_per_period > 100000)
    throw InputError("", "summary samples per period", "must be between 8 and 100000");
  if (!initial.eta.allFinite() || !initial.nu.allFinite())
    throw InputError("", "initial state", "must be finite");
  if (std::abs(initial.eta[4]) >= std::numbers::pi / 2)
    throw InputError("", "initial pitch", "must be within (-90, 90) degrees (Euler kinematics)");
}

// One time at which the trajectory is observed.
struct Event {
  double t;
  int output = -1;   // index into samples, or −1
  int summary = -1;  // index into the summary grid, or −1
};

double base_period(const VehicleParameters& parameters, const Gait& gait) {
  double period = 0.0;
  for (const PaddleCommand& c : gait)
    if (c.amplitude > 0.0) period = std::max(period, c.period);
  return period > 0.0 ? period : parameters.gait.P0;
}

SimulationResult run(const VehicleParameters& parameters, const Gait* fixed,
                     const CommandSchedule* schedule, const InitialConditions& initial,
                     const SimulationOptions& options) {
  check_options(options, initial);
  if (schedule != nullptr &&
      (!(std::isfinite(schedule->interval) && schedule->interval > 0.0) || !schedule->update))
    throw floquet::InputError("", "command schedule", "needs an interval > 0 and an update");
  VehicleDynamics dynamics(parameters, options.paddle, options.motor,
                           options.current);  // validates

  VehicleState x{};
  for (int k = 0; k < 6; ++k)
    x[k] = initial.eta[k], x[6 + k] = initial.nu[k];
  Gait gait = fixed != nullptr ? *fixed : Gait{};
  if (schedule != nullptr) gait = schedule->update(0.0, x);
  dynamics.set_gait(gait, 0.0);
  for (int i = 0; i < paddle_count; ++i)
    x[12 + i] = dynamics.commanded_angle(i, 0.0);

  SimulationResult result;
  result.commands.emplace_back(0.0, gait);
  const double T = options.duration;
  const double P = base_period(parameters, gait);
  int periods = static_cast<int>(std::floor(0.5 * T / P + 1e-9));
  if (periods == 0) periods = static_cast<int>(std::floor(T / P + 1e-9));
  const int per_period = options.summary_samples_per_period;
  MotionSummary& summary = result.summary;
  summary.period = P;
  summary.periods = periods;
  summary.window_end = T;
  summary.window_start = periods > 0 ? T - periods * P : 0.0;

  // Observation times: the output grid and the summary grid, merged.
  std::vector<Event> events;
  const long long outputs = static_cast<long long>(std::floor(T / options.output_interval + 1e-9));
  for (long long k = 0; k <= outputs; ++k)
    events.push_back({k * options.output_interval, static_cast<int>(k), -1});
  if (std::abs(outputs * options.output_interval - T) > 1e-9 * T)
    events.push_back({T, static_cast<int>(outputs + 1), -1});
  const int summary_count = periods > 0 ? periods * per_period : 0;
  for (int j = 0; j < summary_count; ++j)
    events.push_back({summary.window_start + j * (P / per_period), -1, j});
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.t < b.t; });
  std::vector<Event> merged;
  for (const Event& e : events) {
    if (!merged.empty() && std::abs(merged.back().t - e.t) <= 1e-12 * std::max(1.0, T)) {
      if (e.output >= 0) merged.back().output = e.output;
      if (e.summary >= 0) merged.back().summary = e.summary;
    } else {
      merged.push_back(e);
    }
  }
  int output_rows = 0;
  for (const Event& e : merged)
    output_rows = std::max(output_rows, e.output + 1);
  result.samples.resize(output_rows);
  std::vector<VehicleState> summary_states(summary_count);

  // Breakpoints: current window edges and command updates.
  std::vector<double> breaks{0.0, T};
  const Current& current = options.current;
  if (current.speed != 0.0) {
    if (current.start > 0.0 && current.start < T) breaks.push_back(current.start);
    if (current.end > 0.0 && current.end < T) breaks.push_back(current.end);
  }
  if (schedule != nullptr)
    for (double t = schedule->interval; t < T - 1e-12; t += schedule->interval)
      breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  const auto observe = [&](const Event& e, const VehicleState& state) {
    if (e.output >= 0) {
      TrajectorySample& s = result.samples[e.output];
      s.t = e.t;
      s.x = state;
      const VehicleEvaluation ev = dynamics.evaluate(state, e.t);
      s.force = ev.force;
      for (const PaddleLoad& load : ev.loads)
        summary.max_tip_deflection = std::max(summary.max_tip_deflection, load.tip_deflection);
    }
    if (e.summary >= 0) summary_states[e.summary] = state;
  };

  std::size_t next_event = 0;
  if (!merged.empty() && merged[0].t <= 0.0) observe(merged[next_event++], x);
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double t0 = breaks[b], t1 = breaks[b + 1];
    if (b > 0 && schedule != nullptr) {
      const double k = std::round(t0 / schedule->interval);
      if (std::abs(k * schedule->interval - t0) < 1e-9) {
        Gait next = schedule->update(t0, x);
        for (int i = 0; i < paddle_count; ++i) {
          const PaddleCommand& old = dynamics.gait()[i];
          const double phase =
              2.0 * std::numbers::pi * (t0 - dynamics.gait_start()) / old.period + old.phase;
          next[i].phase = std::fmod(phase, 2.0 * std::numbers::pi);
        }
        dynamics.set_gait(next, t0);
        result.commands.emplace_back(t0, next);
      }
    }
    dynamics.override_current(current.active(0.5 * (t0 + t1)));
    std::vector<double> times{t0};
    std::vector<const Event*> at{nullptr};
    while (next_event < merged.size() && merged[next_event].t <= t1 + 1e-12 * std::max(1.0, T)) {
      if (merged[next_event].t > t0) {
        times.push_back(merged[next_event].t);
        at.push_back(&merged[next_event]);
      }
      ++next_event;
    }
    if (times.back() < t1) {
      times.push_back(t1);
      at.push_back(nullptr);
    }
    auto stepper = odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                             odeint::runge_kutta_dopri5<VehicleState>());
    std::size_t index = 0;
    const double first_step = std::min(t1 - t0, P / 50.0);
    result.steps += static_cast<long long>(
        odeint::integrate_times(stepper, std::ref(dynamics), x, times.begin(), times.end(),
                                first_step, [&](const VehicleState& state, double) {
                                  if (at[index] != nullptr) observe(*at[index], state);
                                  ++index;
                                }));
  }
  result.evaluations = dynamics.evaluations();

  if (summary_count > 0) {
    Vector6 lo = Vector6::Constant(1e300), hi = Vector6::Constant(-1e300);
    Eigen::Vector3d alo = Eigen::Vector3d::Constant(1e300), ahi = -alo;
    double first = 0.0, last = 0.0;
    for (int j = 0; j < summary_count; ++j) {
      const VehicleState& s = summary_states[j];
      for (int k = 0; k < 6; ++k) {
        summary.mean_velocity[k] += s[6 + k];
        lo[k] = std::min(lo[k], s[6 + k]);
        hi[k] = std::max(hi[k], s[6 + k]);
      }
      for (int k = 0; k < 3; ++k) {
        alo[k] = std::min(alo[k], s[3 + k]);
        ahi[k] = std::max(ahi[k], s[3 + k]);
      }
      if (j < per_period) first += s[6];
      if (j >= summary_count - per_period) last += s[6];
    }
    summary.mean_velocity /= summary_count;
    summary.velocity_amplitude = 0.5 * (hi - lo);
    summary.angle_amplitude = 0.5 * (ahi - alo);
    summary.mean_speed = summary.mean_velocity[0];
    summary.speed_drift = std::abs(last - first) / per_period;
  } else {
    // Shorter than one period: plain averages of the output samples.
    for (const TrajectorySample& s : result.samples)
      summary.mean_speed += s.x[6];
    summary.mean_speed /= static_cast<double>(result.samples.size());
  }
  int in_window = 0;
  for (const TrajectorySample& s : result.samples)
    if (s.t >= summary.window_start - 1e-12) summary.mean_force += s.force, ++in_window;
  if (in_window > 0) summary.mean_force /= in_window;
  return result;
}

}  // namespace

SimulationResult simulate(const VehicleParameters& parameters, const Gait& gait,
                          const InitialConditions& initial, const SimulationOptions& options) {
  return run(parameters, &gait, nullptr, initial, options);
}

SimulationResult simulate(const VehicleParameters& parameters, const CommandSchedule& schedule,
                          const InitialConditions& initial, const SimulationOptions& options) {
  return run(parameters, nullptr, &schedule, initial, options);
}

std::string trajectory_csv(const SimulationResult& result) {
  std::string out = "t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r";
  for (const char* name : paddle_names)
    out.append(",angle_").append(name);
  out += ",Fx,Fy,Fz,Mx,My,Mz\n";
  char buffer[40];
  for (const TrajectorySample& s : result.samples) {
    std::snprintf(buffer, sizeof buffer, "%.10g", s.t);
    out += buffer;
    for (double v : s.x) {
      std::snprintf(buffer, sizeof buffer, ",%.12g", v);
      out += buffer;
    }
    for (int k = 0; k < 6; ++k) {
      std::snprintf(buffer, sizeof buffer, ",%.12g", s.force[k]);
      out += buffer;
    }
    out += '\n';
  }
  return out;
}

}  // namespace aqua
