#include "aqua/single_paddle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "aqua/thrust_law.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace aqua {

namespace {

using State = std::array<double, 1>;
namespace odeint = boost::numeric::odeint;

struct Rig {
  const PaddleModel& model;
  double offset, amplitude, omega;
  PaddleFlow flow;

  double commanded_angle(double t) const { return offset + 0.5 * amplitude * std::sin(omega * t); }
  double commanded_rate(double t) const { return 0.5 * amplitude * omega * std::cos(omega * t); }
  MotorSolution motor(double angle, double t) const {
    return model.solve_motor(offset, angle, commanded_angle(t), commanded_rate(t), flow);
  }
};

}  // namespace

bool SinglePaddleOptions::is_valid(std::string* why) const {
  return floquet::OptionsCheck(why)
      .nested(model)
      .require(samples_per_period >= 8, "samples_per_period", "must be at least 8")
      .require(shooting_tolerance > 0.0, "shooting_tolerance", "must be > 0 (rad)")
      .require(relative_tolerance > 0.0 && relative_tolerance < 1.0 && absolute_tolerance > 0.0,
               "relative_tolerance", "the integrator tolerances must be in (0, 1)")
      .ok();
}

std::string SinglePaddleThrust::brief_report() const {
  return status_report() + ": mean thrust " + floquet::format_number(mean_thrust) + " N after " +
         std::to_string(shooting_iterations) + " shooting iterations";
}

SinglePaddleThrust single_paddle_thrust(const VehicleParameters& parameters, double amplitude,
                                        double period, double speed,
                                        const SinglePaddleOptions& options) {
  if (!std::isfinite(speed)) throw floquet::InputError("", "speed", "must be finite (m/s)");
  const double offset = floquet::pi / 2;  // any offset: the rig is symmetric about it
  return single_paddle_steady_state(parameters, amplitude, period, offset,
                                    {speed * std::sin(offset), speed * std::cos(offset)}, options);
}

SinglePaddleThrust single_paddle_steady_state(const VehicleParameters& parameters, double amplitude,
                                              double period, double offset,
                                              const Eigen::Vector2d& hip_velocity,
                                              const SinglePaddleOptions& options) {
  if (!(std::isfinite(amplitude) && amplitude > 0.0))
    throw floquet::InputError("", "amplitude", "must be a positive full sweep (rad)");
  if (!(std::isfinite(period) && period > 0.0))
    throw floquet::InputError("", "period", "must be > 0 (s)");
  if (!std::isfinite(offset)) throw floquet::InputError("", "offset", "must be finite (rad)");
  if (!hip_velocity.allFinite())
    throw floquet::InputError("", "hip_velocity", "must be finite (m/s)");
  floquet::require_valid(options);

  const PaddleModel model(parameters.paddle, parameters.rho, options.model);
  Rig rig{model, offset, amplitude, 2.0 * floquet::pi / period, {}};
  rig.flow.inflow = model.inflow_velocity(period);
  rig.flow.hip_velocity = hip_velocity;

  SinglePaddleThrust out;
  out.mass_flow_rate = mass_flow_rate(parameters.paddle, parameters.rho, amplitude, period);
  const int n = options.samples_per_period;
  std::vector<double> times(n + 1);
  for (int k = 0; k <= n; ++k)
    times[k] = period * k / n;
  std::vector<double> angles(n + 1, offset);

  if (options.motor == MotorModel::pd_loop) {
    const auto rhs = [&](const State& x, State& dx, double t) { dx[0] = rig.motor(x[0], t).rate; };
    const auto one_period = [&](double theta0, bool record) {
      State x{theta0};
      auto stepper =
          odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                    odeint::runge_kutta_dopri5<State>());
      int k = 0;
      odeint::integrate_times(stepper, rhs, x, times.begin(), times.end(), period / 64,
                              [&](const State& s, double) {
                                if (record) angles[k] = s[0];
                                ++k;
                              });
      return x[0];
    };
    // Secant shooting on θ(P; θ₀) − θ₀: the loop is a contraction, so the map is nearly linear.
    double a = offset, fa = one_period(a, false) - a;
    double b = a + fa, fb = one_period(b, false) - b;
    int iteration = 2;
    while (std::abs(fb) > options.shooting_tolerance) {
      if (iteration > 40 || fb == fa)
        throw floquet::NumericalError(
            "single paddle: periodic steady state not found (|θ(P) − θ(0)| = " +
            floquet::format_number(std::abs(fb), 6) + " rad)");
      const double c = b - fb * (b - a) / (fb - fa);
      a = b, fa = fb;
      b = c, fb = one_period(b, false) - b;
      ++iteration;
    }
    out.shooting_iterations = iteration;
    one_period(b, true);
  } else {
    for (int k = 0; k <= n; ++k)
      angles[k] = rig.commanded_angle(times[k]);
  }

  out.time.assign(times.begin(), times.end() - 1);
  out.thrust.resize(n);
  out.angle.resize(n);
  double thrust_sum = 0.0, side_sum = 0.0;
  out.max_thrust = -1e300, out.min_thrust = 1e300;
  for (int k = 0; k < n; ++k) {
    PaddleLoad load;
    double torque = 0.0;
    if (options.motor == MotorModel::pd_loop) {
      const MotorSolution s = rig.motor(angles[k], times[k]);
      load = s.load;
      torque = s.torque;
    } else {
      load = model.load(offset, angles[k], rig.commanded_rate(times[k]), rig.flow);
      torque = -load.hip_moment;
    }
    out.thrust[k] = load.thrust;
    out.angle[k] = angles[k] - offset;
    thrust_sum += load.thrust;
    side_sum += load.side_force;
    out.mean_force += load.force;
    out.max_thrust = std::max(out.max_thrust, load.thrust);
    out.min_thrust = std::min(out.min_thrust, load.thrust);
    out.max_motor_torque = std::max(out.max_motor_torque, std::abs(torque));
    out.max_tip_deflection = std::max(out.max_tip_deflection, load.tip_deflection);
  }
  out.mean_thrust = thrust_sum / n;
  out.mean_side_force = side_sum / n;
  out.mean_force /= n;
  const auto [lo, hi] = std::minmax_element(out.angle.begin(), out.angle.end());
  out.achieved_amplitude = *hi - *lo;
  return out;
}

}  // namespace aqua
