#include "aqua/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/status.hpp"

namespace aqua {

namespace odeint = boost::numeric::odeint;

namespace {

using floquet::pi;

void check_initial(const InitialConditions& initial) {
  using floquet::InputError;
  if (!initial.eta.allFinite() || !initial.nu.allFinite())
    throw InputError("", "initial state", "must be finite");
  if (std::abs(initial.eta[4]) >= pi / 2)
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

// The averaging window: the whole periods of the second half (or of the whole run when the half
// holds none). Returns the number of summary samples.
int set_summary_window(MotionSummary& summary, double T, double P, int per_period) {
  int periods = static_cast<int>(std::floor(0.5 * T / P + 1e-9));
  if (periods == 0) periods = static_cast<int>(std::floor(T / P + 1e-9));
  summary.period = P;
  summary.periods = periods;
  summary.window_end = T;
  summary.window_start = periods > 0 ? T - periods * P : 0.0;
  return periods > 0 ? periods * per_period : 0;
}

// Observation times: the output grid and the summary grid, merged (sorted, coincident times
// joined).
std::vector<Event> observation_events(double T, double output_interval,
                                      const MotionSummary& summary, int summary_count,
                                      int per_period) {
  std::vector<Event> events;
  const long long outputs = static_cast<long long>(std::floor(T / output_interval + 1e-9));
  for (long long k = 0; k <= outputs; ++k)
    events.push_back({k * output_interval, static_cast<int>(k), -1});
  if (std::abs(outputs * output_interval - T) > 1e-9 * T)
    events.push_back({T, static_cast<int>(outputs + 1), -1});
  for (int j = 0; j < summary_count; ++j)
    events.push_back({summary.window_start + j * (summary.period / per_period), -1, j});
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
  return merged;
}

// A breakpoint of the integration: a current window edge (update < 0) or command update number
// `update` at t = update · interval, counted as an integer so that no update is ever lost to
// accumulated rounding (t += interval drifts by 1e-9 after some thousand seconds).
struct Break {
  double t = 0.0;
  long long update = -1;
};

std::vector<Break> integration_breaks(double T, const Current& current, double update_interval) {
  std::vector<Break> breaks{{0.0, -1}, {T, -1}};
  if (current.speed != 0.0) {
    if (current.start > 0.0 && current.start < T) breaks.push_back({current.start, -1});
    if (current.end > 0.0 && current.end < T) breaks.push_back({current.end, -1});
  }
  if (update_interval > 0.0)
    for (long long k = 1; static_cast<double>(k) * update_interval < T - 1e-12; ++k)
      breaks.push_back({static_cast<double>(k) * update_interval, k});
  // Updates first among equal times, so that a current edge on an update instant merges into the
  // update (else the commands would be updated twice, once on each side of a rounding-sized
  // segment).
  std::sort(breaks.begin(), breaks.end(), [](const Break& a, const Break& b) {
    return a.t != b.t ? a.t < b.t : a.update > b.update;
  });
  std::vector<Break> merged;
  for (const Break& b : breaks) {
    if (!merged.empty() && b.t - merged.back().t < 1e-9) {
      if (merged.back().update < 0 && b.update >= 0) merged.back() = b;
      continue;
    }
    merged.push_back(b);
  }
  return merged;
}

// Means, amplitudes and drift over the window from the summary samples (or, for a run shorter
// than one period, plain averages of the output samples), and the window's mean force.
void summarize(const std::vector<VehicleState>& states, const std::vector<Vector6>& forces,
               int per_period, SimulationResult& result) {
  MotionSummary& summary = result.summary;
  const int count = static_cast<int>(states.size());
  if (count > 0) {
    Vector6 lo = Vector6::Constant(1e300), hi = Vector6::Constant(-1e300);
    Eigen::Vector3d alo = Eigen::Vector3d::Constant(1e300), ahi = -alo;
    double first = 0.0, last = 0.0;
    for (int j = 0; j < count; ++j) {
      const VehicleState& s = states[j];
      summary.mean_velocity += nu(s);
      lo = lo.cwiseMin(nu(s));
      hi = hi.cwiseMax(nu(s));
      alo = alo.cwiseMin(euler_angles(s));
      ahi = ahi.cwiseMax(euler_angles(s));
      if (j < per_period) first += surge_speed(s);
      if (j >= count - per_period) last += surge_speed(s);
    }
    summary.mean_velocity /= count;
    summary.velocity_amplitude = 0.5 * (hi - lo);
    summary.angle_amplitude = 0.5 * (ahi - alo);
    summary.mean_speed = summary.mean_velocity[0];
    summary.speed_drift = std::abs(last - first) / per_period;
  } else {
    for (const TrajectorySample& s : result.samples)
      summary.mean_speed += surge_speed(s.x);
    summary.mean_speed /= static_cast<double>(result.samples.size());
  }
  if (!forces.empty()) {
    for (const Vector6& f : forces)
      summary.mean_force += f;
    summary.mean_force /= static_cast<double>(forces.size());
    return;
  }
  int in_window = 0;
  for (const TrajectorySample& s : result.samples)
    if (s.t >= summary.window_start - 1e-12) summary.mean_force += s.force, ++in_window;
  if (in_window > 0) summary.mean_force /= in_window;
}

// One simulation: the dynamics (with its gait and counters), the observation plan and the
// result being filled, advanced segment by segment between breakpoints.
class SimulationRun {
 public:
  // One of `fixed`, `schedule`, `ideal` is given.
  SimulationRun(const VehicleParameters& parameters, const Gait* fixed,
                const CommandSchedule* schedule, const ForceSchedule* ideal,
                const InitialConditions& initial, const SimulationOptions& options)
      : options_(options),
        schedule_(schedule),
        ideal_(ideal),
        dynamics_(parameters, options.paddle, options.motor, options.current) {
    eta(x_) = initial.eta;
    nu(x_) = initial.nu;
    Gait gait = fixed != nullptr ? *fixed : Gait{};  // Gait{}: idle paddles at the forward offset
    if (schedule_ != nullptr) gait = schedule_->update(0.0, x_);
    commands_ = dynamics_.commands(gait, 0.0);
    for (int i = 0; i < paddle_count; ++i)
      paddle_angle(x_, i) = commands_.commanded_angle(i, 0.0);
    if (ideal_ != nullptr && ideal_->interval > 0.0) held_force_ = ideal_->force(0.0, x_);
    result_.commands.emplace_back(0.0, gait);
    period_ = base_period(parameters, gait);
    plan_observations();
  }

  SimulationResult run() {
    const double interval = schedule_ != nullptr ? schedule_->interval
                            : ideal_ != nullptr  ? ideal_->interval
                                                 : 0.0;
    const std::vector<Break> breaks =
        integration_breaks(options_.duration, options_.current, interval);
    if (!events_.empty() && events_[0].t <= 0.0) observe(events_[next_event_++], x_);
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      if (b > 0 && breaks[b].update > 0) update_commands(breaks[b].t);
      integrate_segment(breaks[b].t, breaks[b + 1].t);
    }
    result_.evaluations = evaluations_;
    summarize(summary_states_, summary_forces_, options_.summary_samples_per_period, result_);
    return std::move(result_);
  }

 private:
  void plan_observations() {
    const double T = options_.duration;
    const int per_period = options_.summary_samples_per_period;
    const int summary_count = set_summary_window(result_.summary, T, period_, per_period);
    events_ =
        observation_events(T, options_.output_interval, result_.summary, summary_count, per_period);
    int output_rows = 0;
    for (const Event& e : events_)
      output_rows = std::max(output_rows, e.output + 1);
    result_.samples.resize(output_rows);
    summary_states_.resize(summary_count);
    // The mean force is taken on the summary grid (whole periods, evenly spaced), like every other
    // steady-state mean: the output samples need not cover whole periods evenly. It costs a model
    // evaluation per summary sample.
    summary_forces_.resize(summary_count);
  }

  void observe(const Event& e, const VehicleState& state) {
    const bool summary_force = e.summary >= 0 && !summary_forces_.empty();
    if (e.output < 0 && !summary_force) {
      if (e.summary >= 0) summary_states_[e.summary] = state;
      return;
    }
    Vector6 force;
    if (ideal_ != nullptr) {
      force = applied_force(state, e.t);
    } else {
      const VehicleEvaluation ev = dynamics_.evaluate(commands_, state, e.t);
      ++evaluations_;
      force = ev.force;
      for (const PaddleLoad& load : ev.loads)
        result_.summary.max_tip_deflection =
            std::max(result_.summary.max_tip_deflection, load.tip_deflection);
    }
    if (e.output >= 0) {
      TrajectorySample& s = result_.samples[e.output];
      s.t = e.t;
      s.x = state;
      s.force = force;
      if (options_.progress) options_.progress(e.t, options_.duration);
    }
    if (e.summary >= 0) summary_states_[e.summary] = state;
    if (summary_force) summary_forces_[e.summary] = force;
  }

  // Ideal-force mode: the schedule's force now, or the one held since the last update.
  Vector6 applied_force(const VehicleState& x, double t) const {
    return ideal_->interval > 0.0 ? held_force_ : ideal_->force(t, x);
  }

  // The state derivative the integrator sees (ν frozen in towing-tank mode).
  void rates(const VehicleState& x, VehicleState& dxdt, double t) {
    ++evaluations_;
    if (ideal_ != nullptr)
      dynamics_.ideal_force_rates(commands_, x, t, applied_force(x, t), dxdt);
    else
      dynamics_.rates(commands_, x, dxdt, t);
    if (options_.hold_velocity) nu(dxdt).setZero();
  }

  // At command update k (t0 = k · interval): the schedule's new gait, its phases continued from
  // the old gait (or, in ideal-force mode, the next held force).
  void update_commands(double t0) {
    if (ideal_ != nullptr && ideal_->interval > 0.0) {
      held_force_ = ideal_->force(t0, x_);
      return;
    }
    if (schedule_ == nullptr) return;
    Gait next = schedule_->update(t0, x_);
    for (int i = 0; i < paddle_count; ++i) {
      const PaddleCommand& old = commands_.gait[i];
      const double phase = 2.0 * pi * (t0 - commands_.start) / old.period + old.phase;
      next[i].phase = std::fmod(phase, 2.0 * pi);
    }
    const std::optional<bool> current_on = commands_.current_on;
    commands_ = dynamics_.commands(next, t0);
    commands_.current_on = current_on;
    result_.commands.emplace_back(t0, next);
  }

  // Dense-output Dormand–Prince over [t0, t1], observing the events inside it.
  void integrate_segment(double t0, double t1) {
    const double T = options_.duration;
    commands_.current_on = options_.current.active(0.5 * (t0 + t1));
    std::vector<double> times{t0};
    std::vector<const Event*> at{nullptr};
    while (next_event_ < events_.size() &&
           events_[next_event_].t <= t1 + 1e-12 * std::max(1.0, T)) {
      if (events_[next_event_].t > t0) {
        times.push_back(events_[next_event_].t);
        at.push_back(&events_[next_event_]);
      }
      ++next_event_;
    }
    if (times.back() < t1) {
      times.push_back(t1);
      at.push_back(nullptr);
    }
    auto stepper =
        odeint::make_dense_output(options_.absolute_tolerance, options_.relative_tolerance,
                                  odeint::runge_kutta_dopri5<VehicleState>());
    std::size_t index = 0;
    const double first_step = std::min(t1 - t0, period_ / 50.0);
    result_.steps += static_cast<long long>(odeint::integrate_times(
        stepper, [this](const VehicleState& x, VehicleState& dxdt, double t) { rates(x, dxdt, t); },
        x_, times.begin(), times.end(), first_step,
        [&](const VehicleState& state, double) {
          if (at[index] != nullptr) observe(*at[index], state);
          ++index;
        }));
  }

  const SimulationOptions& options_;
  const CommandSchedule* schedule_;
  const ForceSchedule* ideal_;
  Vector6 held_force_ = Vector6::Zero();
  const VehicleDynamics dynamics_;  // validates the parameters and options
  VehicleCommands commands_;        // the inputs in force
  long long evaluations_ = 0;       // model evaluations (integrator and observations)
  VehicleState x_{};
  double period_ = 0.0;
  std::vector<Event> events_;
  std::size_t next_event_ = 0;
  std::vector<VehicleState> summary_states_;
  std::vector<Vector6> summary_forces_;
  SimulationResult result_;
};

SimulationResult run(const VehicleParameters& parameters, const Gait* fixed,
                     const CommandSchedule* schedule, const ForceSchedule* ideal,
                     const InitialConditions& initial, const SimulationOptions& options) {
  floquet::require_valid(options);
  check_initial(initial);
  if (schedule != nullptr &&
      (!(std::isfinite(schedule->interval) && schedule->interval > 0.0) || !schedule->update))
    throw floquet::InputError("", "command schedule", "needs an interval > 0 and an update");
  if (ideal != nullptr &&
      (!(std::isfinite(ideal->interval) && ideal->interval >= 0.0) || !ideal->force))
    throw floquet::InputError("", "force schedule", "needs an interval >= 0 and a force");
  return SimulationRun(parameters, fixed, schedule, ideal, initial, options).run();
}

}  // namespace

bool SimulationOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why)
      .require(std::isfinite(duration) && duration > 0.0, "duration",
               "must be > 0 (s), got " + floquet::format_number(duration, 6))
      .require(!(duration > 1e6), "duration", "must be at most 1e6 s")
      .require(std::isfinite(output_interval) && output_interval > 0.0, "output interval",
               "must be > 0 (s)")
      .require(!(duration / output_interval > 5e7), "output interval",
               "too small for the duration (over 5e7 samples)")
      .require(relative_tolerance > 0.0 && relative_tolerance < 1.0 && absolute_tolerance > 0.0 &&
                   absolute_tolerance < 1.0,
               "tolerance", "must be in (0, 1)")
      .require(summary_samples_per_period >= 8 && summary_samples_per_period <= 100000,
               "summary samples per period", "must be between 8 and 100000")
      .nested(paddle)
      .ok();
}

SimulationResult simulate(const VehicleParameters& parameters, const Gait& gait,
                          const InitialConditions& initial, const SimulationOptions& options) {
  return run(parameters, &gait, nullptr, nullptr, initial, options);
}

SimulationResult simulate(const VehicleParameters& parameters, const CommandSchedule& schedule,
                          const InitialConditions& initial, const SimulationOptions& options) {
  return run(parameters, nullptr, &schedule, nullptr, initial, options);
}

SimulationResult simulate(const VehicleParameters& parameters, const ForceSchedule& force,
                          const InitialConditions& initial, const SimulationOptions& options) {
  return run(parameters, nullptr, nullptr, &force, initial, options);
}

std::string SimulationResult::brief_report() const {
  return status_report() + ": " + std::to_string(samples.size()) + " samples, mean speed " +
         floquet::format_number(summary.mean_speed) + " m/s over " +
         std::to_string(summary.periods) + " periods, " + std::to_string(steps) + " steps";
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
