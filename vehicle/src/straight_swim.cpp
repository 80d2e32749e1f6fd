#include "aqua/straight_swim.hpp"
#include "floquet/format.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "aqua/allocation.hpp"
#include "aqua/body.hpp"
#include "aqua/thrust_law.hpp"
#include "aqua/thrust_map.hpp"
#include "floquet/errors.hpp"
#include "floquet/harmonic_fit.hpp"

namespace aqua {

bool StraightSwimOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why)
      .require(std::isfinite(speed) && speed > 0.0, "speed", "must be a finite number > 0 (m/s)")
      .require(std::isfinite(speed_tolerance) && speed_tolerance > 0.0, "speed_tolerance",
               "must be a finite number > 0")
      .require(max_trim_iterations >= 1, "max_trim_iterations", "must be >= 1")
      .require(std::isfinite(period_weight_ratio) && period_weight_ratio > 0.0,
               "period_weight_ratio", "must be a finite number > 0")
      .require(profile_samples >= 8, "profile_samples", "must be >= 8")
      .nested(paddle, "paddle")
      .nested(steady_state, "steady_state")
      .ok();
}

std::string StraightSwim::brief_report() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "%s: mean u %.7f m/s (U %.4g) at A %.6g rad after %d secant "
                "iterations",
                floquet::to_string(status).c_str(), mean_speed, speed, amplitude, trim_iterations);
  return line;
}

bool restoring_forces_vanish(const VehicleParameters& parameters) {
  // Three attitudes that together excite every term of g(η) + b(η).
  const double attitudes[3][3] = {{0.3, 0.0, 0.0}, {0.0, 0.4, 0.0}, {0.2, -0.3, 0.5}};
  for (const auto& a : attitudes) {
    Vector6 eta;
    eta << 0.0, 0.0, 0.0, a[0], a[1], a[2];
    if (!restoring_forces(parameters, eta).isZero(0.0)) return false;
  }
  return true;
}

namespace {

// The reverse model's gait for a pure surge force F at speed U, with every period set to P0
// (the large W_P leaves them within O(W_A / W_P) of it; the orbit needs one common period). The
// reverse model inverts the forward model's own mean thrust (a ThrustMap, docs/aqua-model.md
// §4.2), so this gait swims close to U and the trim below only corrects the remainder.
Gait surge_gait(const VehicleParameters& weighted, const ThrustMap& map, double force,
                double speed) {
  Vector6 f = Vector6::Zero();
  f[0] = force;
  const ReverseSolution r = reverse_model(weighted, map, f, speed);
  for (int i = 0; i < paddle_count; ++i)
    if (r.paddles[i].status == PaddleMotionStatus::fallback)
      throw floquet::InputError("", "speed",
                                "the paddles cannot produce the surge force " +
                                    floquet::format_number(force, 6) + " N at P0 (paddle " +
                                    paddle_names[i] + ": " + r.paddles[i].reason + ")");
  Gait gait = r.gait(weighted);
  for (PaddleCommand& c : gait)
    c.period = weighted.gait.P0;
  return gait;
}

// The gait with every amplitude set to A (the straight swim's gait is symmetric: one amplitude).
Gait with_amplitude(Gait gait, double amplitude) {
  for (PaddleCommand& c : gait)
    c.amplitude = amplitude;
  return gait;
}

// The 18-state vehicle in VehicleState order for the shooting; η is drift (all of it when the
// restoring forces vanish, otherwise X, Y, Z, ψ).
floquet::NonlinearSystem shooting_system(std::shared_ptr<const VehicleDynamics> dynamics,
                                         const VehicleCommands& commands, double period,
                                         bool angles_drift) {
  floquet::NonlinearSystem s;
  s.period = period;
  s.states = vehicle_state_size;
  s.rhs = [dynamics, commands](const Eigen::VectorXd& x, const Eigen::VectorXd&, double t) {
    VehicleState state, rate;
    for (int k = 0; k < vehicle_state_size; ++k)
      state[k] = x[k];
    dynamics->rates(commands, state, rate, t);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(rate.data(), vehicle_state_size));
  };
  s.drift.assign(vehicle_state_size, false);
  for (int k : {0, 1, 2, 5})
    s.drift[k] = true;
  s.drift[3] = s.drift[4] = angles_drift;
  return s;
}

struct OrbitSamples {
  std::vector<Eigen::VectorXd> states;  // at t_j = j P / N
  std::vector<Eigen::VectorXd> midpoints;
  Eigen::VectorXd end;  // x(P)
};

OrbitSamples sample_orbit(const floquet::NonlinearSystem& s, const Eigen::VectorXd& x0, int n,
                          const floquet::SteadyStateOptions& o) {
  OrbitSamples out;
  Eigen::VectorXd x = x0;
  for (int j = 0; j < n; ++j) {
    const double t = s.period * j / n, h = s.period / n;
    out.states.push_back(x);
    out.midpoints.push_back(floquet::integrate_state(s, x, t, t + 0.5 * h, o));
    x = floquet::integrate_state(s, out.midpoints.back(), t + 0.5 * h, t + h, o);
  }
  out.end = x;
  return out;
}

Eigen::MatrixXd angles_of(const Eigen::VectorXd& x) {
  Eigen::MatrixXd a(9, 1);
  a.col(0) << x[3], x[4], x[5], x.tail(paddle_count);
  return a;
}

}  // namespace

namespace {

// One trim point: the 18-state orbit for the common amplitude A and its mean surge speed.
struct TrimPoint {
  double amplitude = 0.0, mean_speed = 0.0;
  Gait gait{};
  floquet::NonlinearSystem system;
  floquet::SteadyState steady;
};

class Trimmer {
 public:
  Trimmer(const VehicleParameters& parameters, const StraightSwimOptions& options)
      : parameters_(parameters),
        weighted_(parameters),
        options_(options),
        angles_drift_(restoring_forces_vanish(parameters)),
        map_(parameters) {
    weighted_.gait.weight_period = options.period_weight_ratio * parameters.gait.weight_amplitude;
    drag_gait_ = surge_gait(weighted_, map_, -parameters.body.Xu2 * options.speed * options.speed,
                            options.speed);
  }
  const Gait& drag_gait() const { return drag_gait_; }
  bool angles_drift() const { return angles_drift_; }
  const ThrustMap& map() const { return map_; }

  TrimPoint solve(double amplitude, const TrimPoint* warm) const {
    TrimPoint point;
    point.amplitude = amplitude;
    point.gait = with_amplitude(drag_gait_, amplitude);
    auto dynamics = std::make_shared<VehicleDynamics>(parameters_, options_.paddle, options_.motor);
    const VehicleCommands commands = dynamics->commands(point.gait, 0.0);
    point.system = shooting_system(dynamics, commands, parameters_.gait.P0, angles_drift_);
    floquet::SteadyStateOptions o = options_.steady_state;
    Eigen::VectorXd guess = Eigen::VectorXd::Zero(vehicle_state_size);
    if (warm) {
      guess = warm->steady.initial_state;
      o.warmup_periods = 0;  // the previous orbit is close: no warm-up drift of the yaw mode
    } else {
      guess[6] = options_.speed;
      for (int i = 0; i < paddle_count; ++i)
        guess[12 + i] = commands.commanded_angle(i, 0.0);
    }
    if (options_.progress)
      o.progress = [this, amplitude](const std::string& line) {
        options_.progress("trim A " + floquet::format_number(amplitude, 6) + " rad: " + line);
      };
    point.steady = floquet::periodic_steady_state(point.system, guess, o);
    point.mean_speed = mean_surge_speed(point);
    if (options_.progress)
      options_.progress("trim: A " + floquet::format_number(amplitude, 6) + " rad gives mean u " +
                        std::to_string(point.mean_speed) + " m/s");
    return point;
  }

 private:
  // The periodic trapezoidal rule (spectrally accurate for the smooth periodic u(t)).
  double mean_surge_speed(const TrimPoint& point) const {
    const int n = options_.profile_samples;
    Eigen::VectorXd x = point.steady.initial_state;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      sum += x[6];
      x = floquet::integrate_state(point.system, x, point.system.period * j / n,
                                   point.system.period * (j + 1) / n, options_.steady_state);
    }
    return sum / n;
  }

  const VehicleParameters& parameters_;
  VehicleParameters weighted_;
  const StraightSwimOptions& options_;
  Gait drag_gait_{};
  bool angles_drift_;
  ThrustMap map_;  // the forward model's mean thrust, which the reverse model inverts
};

// The orbit's samples, centred attitude (mean φ, θ = 0 when they are integrators: shifting them
// changes nothing else then), the angle profile and its residual.
void describe_orbit(const Trimmer& trimmer, const TrimPoint& point,
                    const StraightSwimOptions& options, StraightSwim& out) {
  const int n = options.profile_samples;
  Eigen::VectorXd x0 = point.steady.initial_state;
  OrbitSamples orbit = sample_orbit(point.system, x0, n, options.steady_state);
  if (trimmer.angles_drift()) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::VectorXd& x : orbit.states)
      mean += x.segment<2>(3) / n;
    x0.segment<2>(3) -= mean;
    orbit = sample_orbit(point.system, x0, n, options.steady_state);
  }
  std::vector<Eigen::MatrixXd> angles;
  for (const Eigen::VectorXd& x : orbit.states) {
    angles.push_back(angles_of(x));
    out.mean_velocity += x.segment<6>(6) / n;
  }
  out.angle_profile = floquet::truncated_harmonic_fit(point.system.period, angles, n / 2);
  for (int j = 0; j < n; ++j) {
    const double t = point.system.period * (j + 0.5) / n;
    out.profile_residual =
        std::max(out.profile_residual,
                 (angles_of(orbit.midpoints[j]) - out.angle_profile(t)).cwiseAbs().maxCoeff());
  }
  out.pitch_drift = std::abs(orbit.end[4] - x0[4]);
  for (int k = 0; k < vehicle_state_size; ++k)
    out.initial_state[k] = x0[k];
}

}  // namespace

StraightSwim trim_straight_swim(const VehicleParameters& parameters,
                                const StraightSwimOptions& options) {
  floquet::require_valid(options);
  validate(parameters);
  const Trimmer trimmer(parameters, options);
  const double U = options.speed;
  StraightSwim out;
  out.speed = U;
  out.period = parameters.gait.P0;
  out.drag_force = -parameters.body.Xu2 * U * U;
  // A safeguarded secant on g(A) = ū(A) − U (ū grows with A): the first step scales A like
  // U / ū (thrust ~ A², drag ~ u²); a step that leaves the bracket known so far is replaced by
  // bisection (A stays in (0, amplitude_max]).
  // The largest amplitude tried: just inside the limit (check_gait rejects the limit's rounding).
  const double largest = 0.999 * parameters.limits.amplitude_max;
  TrimPoint b = trimmer.solve(std::min(trimmer.drag_gait()[0].amplitude, largest), nullptr);
  out.trim_iterations = 1;
  double low = 0.0, high = parameters.limits.amplitude_max;
  std::optional<TrimPoint> a;
  while (std::abs(b.mean_speed - U) > options.speed_tolerance &&
         out.trim_iterations < options.max_trim_iterations) {
    (b.mean_speed < U ? low : high) = b.amplitude;
    double next = a ? b.amplitude - (b.mean_speed - U) * (b.amplitude - a->amplitude) /
                                        (b.mean_speed - a->mean_speed)
                    : b.amplitude * U / b.mean_speed;
    if (b.mean_speed < U && b.amplitude >= largest)
      throw floquet::InputError("", "speed",
                                "the straight swim does not reach " + std::to_string(U) +
                                    " m/s at P0 within the amplitude limit (" +
                                    std::to_string(b.mean_speed) + " m/s at the limit)");
    if (!std::isfinite(next) || next <= low || next >= high) next = 0.5 * (low + high);
    next = std::min(next, largest);
    TrimPoint c = trimmer.solve(next, &b);
    a = std::move(b);
    b = std::move(c);
    ++out.trim_iterations;
  }
  // The surge force the reverse model's thrust map assigns to the trimmed gait (the paddles'
  // axial speed as in the reverse model: the wake-scaled surge along the thrust line).
  out.surge_force = 0.0;
  for (int i = 0; i < paddle_count; ++i) {
    const double along = std::sin(b.gait[i].offset);
    const double axial = (1.0 - parameters.paddle.wake_fraction) * U * along;
    out.surge_force += trimmer.map().mean_thrust(b.amplitude, b.gait[i].period, axial) * along;
  }
  out.amplitude = b.amplitude;
  out.drag_amplitude = trimmer.drag_gait()[0].amplitude;
  out.mean_speed = b.mean_speed;
  out.gait = b.gait;
  out.shooting_residual = b.steady.residual;
  if (std::abs(b.mean_speed - U) > options.speed_tolerance)
    out.warn("trim: mean u " + std::to_string(b.mean_speed) + " m/s misses U by more than " +
                 std::to_string(options.speed_tolerance) + " m/s after " +
                 std::to_string(out.trim_iterations) + " iterations",
             floquet::Status::not_converged);
  describe_orbit(trimmer, b, options, out);
  if (out.pitch_drift > 1e-6)
    out.warn("the orbit pitches by " + std::to_string(out.pitch_drift) +
             " rad per period (mean q is not zero): the attitude profile is not periodic");
  return out;
}

}  // namespace aqua
