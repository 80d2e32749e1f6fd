#include "aqua/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "aqua/vehicle_state.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace aqua {

bool ClosedLoopOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(duration) && duration >= 0.0, "duration", "must be >= 0 (s)")
      .require(std::isfinite(update_interval) && update_interval > 0.0, "update_interval",
               "must be > 0 (s)")
      .require(std::isfinite(period_weight_ratio) && period_weight_ratio > 0.0,
               "period_weight_ratio", "must be a finite number > 0");
  return check.ok();
}

namespace {

// The loop between the simulator and the controller: the controller's state, the paddle phase
// as the simulator continues it, and the log of updates.
class ControlLoop {
 public:
  ControlLoop(const VehicleParameters& parameters, const PaddleForceMap* map,
              const Controller& controller, const Maneuver& maneuver,
              const ClosedLoopOptions& options)
      : parameters_(parameters),
        map_(map),
        controller_(controller),
        maneuver_(maneuver),
        options_(options) {
    // (2.30) with a large period weight: the period stays at P0 (§4.1.4).
    parameters_.gait.weight_period = options.period_weight_ratio * parameters.gait.weight_amplitude;
    reference_gait_.period = parameters.gait.P0;
    reference_gait_.phase = gait_phase(parameters, 0);
  }

  // The commanded paddle motion from t on (schedule mode).
  Gait command(double t, const VehicleState& x) {
    ControlUpdate& u = control(t, x);
    const double speed = surge_speed(x);
    const ReverseSolution reverse = reverse_model(parameters_, *map_, u.force, speed);
    note_shortfall(reverse, u);
    u.gait = reverse.gait(parameters_);
    continue_phase(t, u.gait[0]);
    return u.gait;
  }

  // The force from t on (ideal-force mode; the paddle phase is a clock at P0).
  Vector6 force(double t, const VehicleState& x) {
    ControlUpdate& u = control(t, x);
    PaddleCommand clock = reference_gait_;
    continue_phase(t, clock);
    return u.force;
  }

  std::vector<ControlUpdate> take_updates() { return std::move(updates_); }
  int unrealised() const { return unrealised_; }
  const std::string& first_shortfall() const { return first_shortfall_; }

 private:
  ControllerInput input_at(double t, const VehicleState& x) const {
    ControllerInput in;
    in.t = t;
    in.eta = eta(x);
    in.nu = nu(x);
    const PaddleCommand& g = reference_gait_;
    in.paddle_phase =
        std::fmod(2.0 * floquet::pi * (t - phase_start_) / g.period + g.phase, 2.0 * floquet::pi);
    if (in.paddle_phase < 0.0) in.paddle_phase += 2.0 * floquet::pi;
    in.paddle_period = g.period;
    in.reference = maneuver_.reference(t);
    return in;
  }

  ControlUpdate& control(double t, const VehicleState& x) {
    ControlUpdate u;
    u.input = input_at(t, x);
    if (updates_.empty()) state_ = controller_.initial_state(u.input);
    const double dt = updates_.empty() ? 0.0 : t - updates_.back().input.t;
    u.force = controller_.update(u.input, dt, state_);
    u.diagnostics = controller_.diagnostics(state_);
    updates_.push_back(std::move(u));
    report_progress(t);
    return updates_.back();
  }

  // The reference paddle's phase from t on, as the simulator continues it (simulator.cpp):
  // its phase at t under the old command becomes the new command's phase.
  void continue_phase(double t, const PaddleCommand& next) {
    const PaddleCommand& old = reference_gait_;
    const double phase = 2.0 * floquet::pi * (t - phase_start_) / old.period + old.phase;
    reference_gait_ = next;
    reference_gait_.phase = std::fmod(phase, 2.0 * floquet::pi);
    phase_start_ = t;
  }

  // A force beyond the paddles' reach is produced as closely as they can (the map's least
  // squares); such updates are counted and the first is kept for the warning.
  // A yaw moment the allocation limited to keep the paddles' forward thrust is a shortfall too.
  void note_shortfall(const ReverseSolution& reverse, ControlUpdate& u) {
    const bool yaw_limited = reverse.allocation.yaw_scale < 1.0;
    if (reverse.status == floquet::Status::converged && !yaw_limited) return;
    u.realised = false;
    if (unrealised_++ > 0) return;
    first_shortfall_ = "first at t = " + floquet::format_number(u.input.t, 4) + " s: ";
    if (!reverse.warnings.empty())
      first_shortfall_ += reverse.warnings.front();
    else
      first_shortfall_ += "yaw moment limited to " +
                          floquet::format_number(100.0 * reverse.allocation.yaw_scale, 3) +
                          " % to keep every paddle's forward force";
  }

  void report_progress(double t) const {
    if (!options_.progress) return;
    const double second = std::round(t);
    if (second > 0.0 && std::abs(t - second) < 0.5 * options_.update_interval)
      options_.progress("t = " + floquet::format_number(second, 6) + " s");
  }

  VehicleParameters parameters_;
  const PaddleForceMap* map_;  // null in ideal-force mode
  const Controller& controller_;
  const Maneuver& maneuver_;
  const ClosedLoopOptions& options_;
  ControllerState state_;
  PaddleCommand reference_gait_;  // the front-left paddle's command in force
  double phase_start_ = 0.0;      // when it began
  std::vector<ControlUpdate> updates_;
  int unrealised_ = 0;
  std::string first_shortfall_;
};

}  // namespace

namespace {

ClosedLoopResult run_loop(const VehicleParameters& parameters, const PaddleForceMap* map,
                          const Controller& controller, const Maneuver& maneuver,
                          const ClosedLoopOptions& options) {
  floquet::require_valid(options);
  if (!maneuver.reference) throw floquet::InputError("", "maneuver", "has no reference");
  SimulationOptions simulation = options.simulation;
  simulation.duration = options.duration > 0.0 ? options.duration : maneuver.duration;
  simulation.current = maneuver.current;
  ControlLoop loop(parameters, map, controller, maneuver, options);
  ClosedLoopResult result;
  if (options.ideal_force) {
    const ForceSchedule schedule{options.update_interval,
                                 [&](double t, const VehicleState& x) { return loop.force(t, x); }};
    result.simulation = simulate(parameters, schedule, maneuver.initial, simulation);
  } else {
    const CommandSchedule schedule{options.update_interval, [&](double t, const VehicleState& x) {
                                     return loop.command(t, x);
                                   }};
    result.simulation = simulate(parameters, schedule, maneuver.initial, simulation);
  }
  result.controller = controller.name();
  result.maneuver = maneuver.name;
  result.diagnostic_names = controller.diagnostic_names();
  result.updates = loop.take_updates();
  if (loop.unrealised() > 0)
    result.warn("the paddles could not produce the commanded force at " +
                std::to_string(loop.unrealised()) + " of " + std::to_string(result.updates.size()) +
                " updates (they gave the closest force they could, or the allocation limited the "
                "yaw moment to keep every paddle thrusting forward), " +
                loop.first_shortfall());
  return result;
}

}  // namespace

ClosedLoopResult run_closed_loop(const VehicleParameters& parameters, const PaddleForceMap& map,
                                 const Controller& controller, const Maneuver& maneuver,
                                 const ClosedLoopOptions& options) {
  return run_loop(parameters, &map, controller, maneuver, options);
}

ClosedLoopResult run_closed_loop(const VehicleParameters& parameters, const Controller& controller,
                                 const Maneuver& maneuver, const ClosedLoopOptions& options) {
  if (!options.ideal_force)
    throw floquet::InputError("", "ideal_force",
                              "a closed loop through the paddles needs a thrust map");
  return run_loop(parameters, nullptr, controller, maneuver, options);
}

std::string ClosedLoopResult::brief_report() const {
  const double u_end = simulation.samples.empty() ? 0.0 : surge_speed(simulation.samples.back().x);
  const double t_end = simulation.samples.empty() ? 0.0 : simulation.samples.back().t;
  return status_report() + ": " + controller + " on " + maneuver + ", " +
         floquet::format_number(t_end, 4) + " s, " + std::to_string(updates.size()) +
         " updates, final u " + floquet::format_number(u_end, 4) + " m/s";
}

namespace {

void append_numbers(std::string& out, const double* v, int n) {
  char buffer[40];
  for (int k = 0; k < n; ++k) {
    std::snprintf(buffer, sizeof buffer, ",%.12g", v[k]);
    out += buffer;
  }
}

std::string closed_loop_header(const ClosedLoopResult& result) {
  std::string out =
      "t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,u_d,v_d,w_d,p_d,q_d,r_d,x_d,y_d,z_d,phi_d,theta_d,psi_d,"
      "f_X,f_Y,f_Z,f_K,f_M,f_N";
  for (const char* name : paddle_names)
    out.append(",A_").append(name).append(",P_").append(name).append(",lambda_").append(name);
  for (const std::string& name : result.diagnostic_names)
    out.append(",").append(name);
  return out + "\n";
}

}  // namespace

std::string closed_loop_csv(const ClosedLoopResult& result) {
  std::string out = closed_loop_header(result);
  std::size_t k = 0;  // the latest update at or before the sample
  char buffer[40];
  for (const TrajectorySample& s : result.simulation.samples) {
    while (k + 1 < result.updates.size() && result.updates[k + 1].input.t <= s.t + 1e-9)
      ++k;
    std::snprintf(buffer, sizeof buffer, "%.10g", s.t);
    out += buffer;
    append_numbers(out, s.x.data(), 12);
    if (result.updates.empty()) {
      out += '\n';
      continue;
    }
    const ControlUpdate& u = result.updates[k];
    append_numbers(out, u.input.reference.velocity.data(), 6);
    append_numbers(out, u.input.reference.position.data(), 6);
    append_numbers(out, u.force.data(), 6);
    for (const PaddleCommand& c : u.gait) {
      const double command[3] = {c.amplitude, c.period, c.offset};
      append_numbers(out, command, 3);
    }
    append_numbers(out, u.diagnostics.data(), static_cast<int>(u.diagnostics.size()));
    out += '\n';
  }
  return out;
}

}  // namespace aqua
