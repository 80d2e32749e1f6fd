#include "aqua/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "aqua/thrust_law.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace aqua {

Eigen::Matrix<double, 6, 12> allocation_matrix(const VehicleParameters& parameters) {
  Eigen::Matrix<double, 6, 12> A = Eigen::Matrix<double, 6, 12>::Zero();
  for (int i = 0; i < paddle_count; ++i) {
    const Eigen::Vector3d& r = parameters.hips[i];
    // Force (f_x, 0, f_z) at r: moment r × F = (y f_z, z f_x − x f_z, −y f_x).
    A(0, i) = 1.0;
    A(2, 6 + i) = 1.0;
    A(3, 6 + i) = r[1];
    A(4, i) = r[2];
    A(4, 6 + i) = -r[0];
    A(5, i) = -r[1];
  }
  return A;
}

namespace {

// The largest s in [0, 1] with base_x + s yaw_x >= floor_i on every paddle, where the floor is
// share F_x / 6, or the paddle's base force when the command without the yaw moment already asks
// for less (a pitch moment with hips off the x–y plane): the yaw moment then may not lower it
// further. F_x <= 0 (braking, idle): 1, the thesis's allocation.
double yaw_scale_keeping_thrust(const PaddleForces& base, const PaddleForces& yaw_part,
                                double surge_force, double share) {
  if (!(share > 0.0) || !(surge_force > 0.0)) return 1.0;
  double scale = 1.0;
  for (int i = 0; i < paddle_count; ++i) {
    const double floor = std::min(share * surge_force / paddle_count, base[i]);
    const double end = base[i] + yaw_part[i];
    if (end < floor) scale = std::min(scale, (base[i] - floor) / (base[i] - end));
  }
  return std::max(scale, 0.0);
}

}  // namespace

ForceAllocation allocate_forces(const VehicleParameters& parameters, const Vector6& force) {
  if (!force.allFinite()) throw floquet::InputError("", "force", "must be finite");
  ForceAllocation out;
  out.command = force;
  out.command[1] = 0.0;
  out.command[5] = force[5] + parameters.gait.k_yaw_from_Fy * force[1];
  const Eigen::Matrix<double, 6, 12> A = allocation_matrix(parameters);
  // Minimum-norm solution through the pseudo-inverse (A has rank 5: its F_y row is zero). It is
  // linear in the command, so it is the solution without the yaw moment plus the yaw moment's
  // own part, which is scaled down when it would take a paddle's forward force below its floor.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  Vector6 without_yaw = out.command;
  without_yaw[5] = 0.0;
  const PaddleForces base = cod.solve(without_yaw);
  const PaddleForces yaw_part = cod.solve(Vector6::Unit(5) * out.command[5]);
  out.yaw_scale =
      yaw_scale_keeping_thrust(base, yaw_part, out.command[0], parameters.gait.min_thrust_share);
  out.paddle_forces = base + out.yaw_scale * yaw_part;
  out.achieved = A * out.paddle_forces;
  out.residual = (out.achieved - out.command).norm() / std::max(1.0, out.command.norm());
  return out;
}

const char* to_string(PaddleMotionStatus status) {
  switch (status) {
    case PaddleMotionStatus::optimal:
      return "optimal";
    case PaddleMotionStatus::at_limit:
      return "at_limit";
    case PaddleMotionStatus::idle:
      return "idle";
    case PaddleMotionStatus::fallback:
      return "fallback";
  }
  return "unknown";
}

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

}  // namespace

PaddleMotion solve_paddle_motion(const VehicleParameters& parameters, double thrust,
                                 double axial_speed) {
  if (!std::isfinite(thrust) || thrust < 0.0)
    throw floquet::InputError("", "thrust", "must be finite and >= 0 (N)");
  if (!std::isfinite(axial_speed)) throw floquet::InputError("", "speed", "must be finite (m/s)");
  const PaddleParameters& p = parameters.paddle;
  const GaitParameters& g = parameters.gait;
  const PaddleLimits& l = parameters.limits;
  PaddleMotion m;
  m.thrust = thrust;
  m.axial_speed = axial_speed;
  if (thrust <= 1e-12) {
    m.status = PaddleMotionStatus::idle;
    m.amplitude = 0.0;
    m.period = g.P0;
    return m;
  }
  // (2.29): T = a A/P − b u A + K2, so on the constraint A(P) = (T − K2) P / (a − b u P), which
  // increases with P. a − b u P must stay positive (the thrust law gives no thrust beyond).
  const double rho = parameters.rho;
  const double a = p.K1 * rho * p.length * p.length * (p.w1 + 2.0 * p.w2) / 3.0;
  const double b = p.K1 * rho * p.length * (p.w1 + p.w2) / 4.0;
  const double u = axial_speed;
  const double demand = thrust - p.K2;
  const auto fallback = [&](const std::string& why) {
    m.status = PaddleMotionStatus::fallback;
    m.reason = why;
    m.amplitude = g.A0;
    m.period = g.P0;
    m.mass_flow_rate = mass_flow_rate(p, rho, m.amplitude, m.period);
    return m;
  };
  if (!(demand > 0.0)) return fallback("the thrust law's offset K2 is not negative");
  double lo = l.period_min, hi = l.period_max;
  if (b * u > 0.0) hi = std::min(hi, (1.0 - 1e-12) * a / (b * u));
  // A(P) <= A_max  ⇔  P <= A_max a / (T − K2 + A_max b u).
  const double amplitude_bound = l.amplitude_max * a / (demand + l.amplitude_max * b * u);
  if (amplitude_bound > 0.0) hi = std::min(hi, amplitude_bound);
  if (!(hi >= lo))
    return fallback(format(
        "%.4g N is more than the paddle can produce within the amplitude and period limits at "
        "%.4g m/s",
        thrust, u));

  const auto amplitude = [&](double P) { return demand * P / (a - b * u * P); };
  const auto cost = [&](double P) {
    const double dA = amplitude(P) - g.A0, dP = P - g.P0;
    return g.weight_amplitude * dA * dA + g.weight_period * dP * dP;
  };
  const auto slope = [&](double P) {
    const double q = a - b * u * P;
    return 2.0 * g.weight_amplitude * (amplitude(P) - g.A0) * demand * a / (q * q) +
           2.0 * g.weight_period * (P - g.P0);
  };
  // Stationary points by a scan for sign changes of the cost's derivative and bisection; the
  // minimum over them and the interval's ends.
  std::vector<std::pair<double, bool>> candidates{{lo, false}, {hi, false}};
  const int n = 400;
  double previous_P = lo, previous = slope(lo);
  for (int k = 1; k <= n; ++k) {
    const double P = lo + (hi - lo) * k / n;
    const double s = slope(P);
    if ((previous < 0.0 && s >= 0.0) || (previous > 0.0 && s <= 0.0)) {
      double x0 = previous_P, x1 = P, s0 = previous;
      for (int iteration = 0; iteration < 200 && x1 - x0 > 1e-15 * (1.0 + x1); ++iteration) {
        const double mid = 0.5 * (x0 + x1);
        const double sm = slope(mid);
        if ((s0 < 0.0) == (sm < 0.0)) {
          x0 = mid, s0 = sm;
        } else {
          x1 = mid;
        }
      }
      candidates.emplace_back(0.5 * (x0 + x1), true);
    }
    previous_P = P, previous = s;
  }
  double best = candidates[0].first;
  bool interior = false;
  for (const auto& [P, stationary] : candidates)
    if (cost(P) < cost(best) || (cost(P) == cost(best) && stationary))
      best = P, interior = stationary;
  m.period = best;
  m.amplitude = amplitude(best);
  m.status = interior ? PaddleMotionStatus::optimal : PaddleMotionStatus::at_limit;
  m.mass_flow_rate = mass_flow_rate(p, rho, m.amplitude, m.period);
  m.in_fit_range =
      m.mass_flow_rate >= thrust_fit_mass_flow_min && m.mass_flow_rate <= thrust_fit_mass_flow_max;
  return m;
}

Gait ReverseSolution::gait(const VehicleParameters& parameters) const {
  Gait out;
  for (int i = 0; i < paddle_count; ++i) {
    out[i].amplitude = paddles[i].amplitude;
    out[i].period = paddles[i].period;
    out[i].offset = paddles[i].offset;
    out[i].phase = gait_phase(parameters, i);
  }
  return out;
}

namespace {

// Allocation, offsets (2.27) and one paddle solve per paddle; `solve(thrust, offset)`.
template <class Solve>
ReverseSolution reverse_with(const VehicleParameters& parameters, const Vector6& force,
                             double surge_speed, const Solve& solve) {
  if (!std::isfinite(surge_speed)) throw floquet::InputError("", "speed", "must be finite (m/s)");
  ReverseSolution out;
  out.allocation = allocate_forces(parameters, force);
  for (int i = 0; i < paddle_count; ++i) {
    const double fx = out.allocation.paddle_forces[i];
    const double fz = out.allocation.paddle_forces[6 + i];
    const double thrust = std::hypot(fx, fz);
    // (2.27) with atan2 (erratum 7); an idle paddle keeps the forward offset.
    const double offset = thrust > 1e-12 ? std::atan2(fx, fz) : 0.5 * floquet::pi;
    out.paddles[i] = solve(thrust, offset);
    out.paddles[i].offset = offset;
    if (out.paddles[i].status == PaddleMotionStatus::fallback)
      out.warn(std::string("paddle ") + paddle_names[i] + ": " + out.paddles[i].reason +
                   " (A0, P0 used)",
               floquet::Status::not_converged);
  }
  return out;
}

}  // namespace

ReverseSolution reverse_model(const VehicleParameters& parameters, const Vector6& force,
                              double surge_speed) {
  return reverse_with(parameters, force, surge_speed, [&](double thrust, double offset) {
    return solve_paddle_motion(parameters, thrust, surge_speed * std::sin(offset));
  });
}

ReverseSolution reverse_model(const VehicleParameters& parameters, const ThrustMap& map,
                              const Vector6& force, double surge_speed) {
  const double seen = 1.0 - parameters.paddle.wake_fraction;
  return reverse_with(parameters, force, surge_speed, [&](double thrust, double offset) {
    return solve_paddle_motion(parameters, map, thrust, seen * surge_speed * std::sin(offset));
  });
}

ReverseSolution reverse_model(const VehicleParameters& parameters, const PaddleForceMap& map,
                              const Vector6& force, double surge_speed) {
  if (!std::isfinite(surge_speed)) throw floquet::InputError("", "speed", "must be finite (m/s)");
  ReverseSolution out;
  out.allocation = allocate_forces(parameters, force);
  for (int i = 0; i < paddle_count; ++i) {
    const Eigen::Vector2d f(out.allocation.paddle_forces[i], out.allocation.paddle_forces[6 + i]);
    const PaddleForceSolution s = map.solve(f, surge_speed);
    PaddleMotion& m = out.paddles[i];
    m.thrust = f.norm();
    m.offset = s.offset;
    m.axial_speed = surge_speed * std::sin(s.offset);
    m.amplitude = s.amplitude;
    m.period = map.period();
    m.mass_flow_rate = mass_flow_rate(parameters.paddle, parameters.rho, m.amplitude, m.period);
    m.in_fit_range = true;
    m.status = s.reached ? PaddleMotionStatus::optimal : PaddleMotionStatus::at_limit;
    if (!s.reached) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer,
                    "%.4g N requested, %.4g N is the closest the paddle produces at %.4g m/s",
                    f.norm(), s.achieved.norm(), surge_speed);
      m.reason = buffer;
      out.warn(std::string("paddle ") + paddle_names[i] + ": " + m.reason,
               floquet::Status::not_converged);
    }
  }
  return out;
}

std::string ReverseSolution::brief_report() const {
  int optimal = 0;
  for (const PaddleMotion& m : paddles)
    optimal += m.status == PaddleMotionStatus::optimal;
  return status_report() + ": allocation residual " + floquet::format_number(allocation.residual) +
         ", " + std::to_string(optimal) + " paddles optimal";
}

namespace {

// The paddle solve on the forward model's own mean thrust (a ThrustMap): (2.30) minimised along
// the constraint curve A(P) that the map defines.
constexpr double infeasible = std::numeric_limits<double>::infinity();

// Cost (2.30) at P on the constraint, infinite where the paddle cannot produce the thrust.
struct ConstrainedCost {
  const VehicleParameters& parameters;
  const ThrustMap& map;
  double thrust, speed;

  double operator()(double P, double* amplitude = nullptr) const {
    const PaddleLimits& l = parameters.limits;
    if (P < l.period_min || P > l.period_max) return infeasible;
    const std::optional<double> A = map.amplitude_for(thrust, P, speed);
    if (!A || *A > l.amplitude_max) return infeasible;
    if (amplitude != nullptr) *amplitude = *A;
    const GaitParameters& g = parameters.gait;
    const double dA = *A - g.A0, dP = P - g.P0;
    return g.weight_amplitude * dA * dA + g.weight_period * dP * dP;
  }
};

}  // namespace

PaddleMotion solve_paddle_motion(const VehicleParameters& parameters, const ThrustMap& map,
                                 double thrust, double axial_speed) {
  if (!std::isfinite(thrust) || thrust < 0.0)
    throw floquet::InputError("", "thrust", "must be finite and >= 0 (N)");
  if (!std::isfinite(axial_speed)) throw floquet::InputError("", "speed", "must be finite (m/s)");
  const PaddleLimits& l = parameters.limits;
  const GaitParameters& g = parameters.gait;
  PaddleMotion m;
  m.thrust = thrust;
  m.axial_speed = axial_speed;
  m.in_fit_range = map.covers(axial_speed);
  m.period = g.P0;
  if (thrust <= 1e-12) {
    m.status = PaddleMotionStatus::idle;
    return m;
  }
  const ConstrainedCost cost{parameters, map, thrust, axial_speed};
  // Scan, then golden section between the best scan point's neighbours. The cost is smooth on
  // the feasible set, which is an interval of P (the thrust falls with P at fixed A).
  const int n = 32;
  const auto node = [&](int k) { return l.period_min + (l.period_max - l.period_min) * k / n; };
  int best = -1;
  double best_cost = infeasible;
  for (int k = 0; k <= n; ++k) {
    const double c = cost(node(k));
    if (c < best_cost) best = k, best_cost = c;
  }
  if (best < 0) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer,
                  "%.4g N is more than the paddle can produce within the amplitude and period "
                  "limits at %.4g m/s",
                  thrust, axial_speed);
    m.status = PaddleMotionStatus::fallback;
    m.reason = buffer;
    m.amplitude = g.A0;
    m.mass_flow_rate = mass_flow_rate(parameters.paddle, parameters.rho, m.amplitude, m.period);
    return m;
  }
  double a = node(std::max(best - 1, 0)), b = node(std::min(best + 1, n));
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a), fc = cost(c), fd = cost(d);
  while (b - a > 1e-8) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - ratio * (b - a), fc = cost(c);
    } else {
      a = c, c = d, fc = fd, d = a + ratio * (b - a), fd = cost(d);
    }
  }
  double P = 0.5 * (a + b), A = 0.0;
  if (cost(P, &A) > best_cost) P = node(best), cost(P, &A);
  m.period = P;
  m.amplitude = A;
  // On a limit when a step of 1e-7 s either way leaves the feasible set.
  const bool at_limit = !std::isfinite(cost(P - 1e-7)) || !std::isfinite(cost(P + 1e-7));
  m.status = at_limit ? PaddleMotionStatus::at_limit : PaddleMotionStatus::optimal;
  m.mass_flow_rate = mass_flow_rate(parameters.paddle, parameters.rho, m.amplitude, m.period);
  return m;
}

}  // namespace aqua
