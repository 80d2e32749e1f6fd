// The U-turn of the thesis's chapter 5 (uturn.hpp): path (5.1), reference (§5.2), bounds (5.3),
// settling time (§5.4, 5.2 as an RMS over time) and T_min (5.5).
#include "aqua/uturn.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "aqua/vehicle_state.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/status.hpp"
#include "reference_table.hpp"

namespace aqua {

bool UturnDesign::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(distance) && distance > 0.1 && distance <= 1000.0, "distance",
                "must be in (0.1, 1000] m");
  check.require(std::isfinite(radius) && radius >= 0.05 && radius <= 0.5 * distance, "radius",
                "must be in [0.05, D/2] m (5.3)");
  check.require(std::isfinite(speed) && speed >= 0.3 && speed <= 0.6, "speed",
                "must be in [0.3, 0.6] m/s (5.3)");
  check.require(std::isfinite(bank) && bank >= 0.0 && bank <= 0.5 * floquet::pi, "bank",
                "must be in [0, pi/2] rad (5.3)");
  return check.ok();
}

bool UturnOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(lead_in) && lead_in >= 0.0 && lead_in < 5.0, "lead_in",
                "must be in [0, 5) m (the settling is judged at x = -5 m)");
  check.require(std::isfinite(x_end) && x_end >= 5.0 && x_end <= 1000.0, "x_end",
                "must be in [5, 1000] m");
  check.require(std::isfinite(straight_speed) && straight_speed > 0.0 && straight_speed <= 1.0,
                "straight_speed", "must be in (0, 1] m/s");
  check.require(std::isfinite(bank_rate) && bank_rate > 0.0, "bank_rate", "must be > 0 rad/s");
  return check.ok();
}

bool UturnSettlingOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(fraction) && fraction > 0.0, "fraction", "must be > 0 (of D)");
  check.require(std::isfinite(x_settled), "x_settled", "must be finite (m)");
  check.require(std::isfinite(minimum_hold) && minimum_hold >= 0.0, "minimum_hold",
                "must be >= 0 s");
  return check.ok();
}

double uturn_path_length(double distance, double radius) {
  return distance + (floquet::pi - 2.0) * radius;
}

double uturn_minimum_time(double distance) {
  return distance / 0.6;
}

UturnPathPoint uturn_path_point(double distance, double radius, double s) {
  const double quarter = 0.5 * floquet::pi * radius, straight = distance - 2.0 * radius;
  UturnPathPoint p;
  if (s < 0.0) {  // the first track line
    p.x = s;
  } else if (s < quarter) {  // about (0, R), from heading 0 to π/2
    const double a = s / radius;
    p = {radius * std::sin(a), radius * (1.0 - std::cos(a)), a, 1.0 / radius};
  } else if (s < quarter + straight) {
    p = {radius, radius + (s - quarter), 0.5 * floquet::pi, 0.0};
  } else if (s < 2.0 * quarter + straight) {  // about (0, D − R), from π/2 to π
    const double a = (s - quarter - straight) / radius;
    p = {radius * std::cos(a), distance - radius + radius * std::sin(a), 0.5 * floquet::pi + a,
         1.0 / radius};
  } else {  // the second track line
    p = {-(s - 2.0 * quarter - straight), distance, floquet::pi, 0.0};
  }
  return p;
}

double uturn_reference_speed(const UturnDesign& d, const UturnOptions& o, double s) {
  const double quarter = 0.5 * floquet::pi * d.radius, straight = d.distance - 2.0 * d.radius;
  const double top = std::max(d.speed, o.straight_speed);
  if (straight <= 0.0 || s <= quarter || s >= quarter + straight) return d.speed;
  const double into = s - quarter, left = quarter + straight - s, ramp = 0.25 * straight;
  return d.speed + (top - d.speed) * std::min({1.0, into / ramp, left / ramp});
}

namespace {

// s(t) on a uniform grid, by the classical Runge–Kutta method on ds/dt = u_d(s), from
// s(0) = −lead_in to beyond s_end.
struct ArcLengthTable {
  double step = 1e-3;
  std::vector<double> s;
  double at(double t) const {
    const double k = std::clamp(t / step, 0.0, static_cast<double>(s.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(k), s.size() - 2);
    return s[i] + (k - static_cast<double>(i)) * (s[i + 1] - s[i]);
  }
};

ArcLengthTable arc_length_table(const UturnDesign& d, const UturnOptions& o, double s_end) {
  ArcLengthTable table;
  const auto rate = [&](double s) { return uturn_reference_speed(d, o, s); };
  double s = -o.lead_in;
  table.s.push_back(s);
  while (s < s_end || table.s.size() < 2) {
    const double h = table.step, k1 = rate(s), k2 = rate(s + 0.5 * h * k1),
                 k3 = rate(s + 0.5 * h * k2), k4 = rate(s + h * k3);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    table.s.push_back(s);
  }
  return table;
}

// The first time the table reaches arc length s (linear between grid points).
double time_at(const ArcLengthTable& table, double s) {
  const auto it = std::lower_bound(table.s.begin(), table.s.end(), s);
  if (it == table.s.begin()) return 0.0;
  const std::size_t i = static_cast<std::size_t>(it - table.s.begin());
  const double f = (s - table.s[i - 1]) / (table.s[i] - table.s[i - 1]);
  return table.step * (static_cast<double>(i - 1) + f);
}

// φ_d(t): up at bank_rate from t_in to φ_in, held, and down at bank_rate from t_out; φ̇_d.
std::pair<double, double> bank_at(const UturnDesign& d, const UturnOptions& o, double t_in,
                                  double t_out, double t) {
  if (d.bank <= 0.0 || t <= t_in) return {0.0, 0.0};
  const double up = std::min(d.bank, o.bank_rate * (t - t_in));
  if (t <= t_out) return {up, up < d.bank ? o.bank_rate : 0.0};
  const double peak = std::min(d.bank, o.bank_rate * (t_out - t_in));
  const double down = peak - o.bank_rate * (t - t_out);
  return down > 0.0 ? std::pair{down, -o.bank_rate} : std::pair{0.0, 0.0};
}

}  // namespace

UturnManeuver make_uturn_maneuver(const UturnDesign& design, const UturnOptions& options) {
  std::string why;
  if (!design.is_valid(&why)) throw floquet::InputError("", "uturn design", why);
  if (!options.is_valid(&why)) throw floquet::InputError("", "uturn options", why);
  const double S = uturn_path_length(design.distance, design.radius);
  const double s_end = S + options.x_end + design.radius;
  const auto table =
      std::make_shared<const ArcLengthTable>(arc_length_table(design, options, s_end));
  const double t_in = time_at(*table, 0.0), t_out = time_at(*table, S);
  const double duration = time_at(*table, s_end);

  // ν_d(t) and η_d(t) from the path at s(t); v̇_d by central differences of ν_d (the grid's
  // interpolation makes ν_d piecewise linear, so a difference over a few cells is its slope).
  const auto velocity = [=](double t) {
    const double s = table->at(t), u = uturn_reference_speed(design, options, s);
    const UturnPathPoint p = uturn_path_point(design.distance, design.radius, s);
    const auto [phi, phi_rate] = bank_at(design, options, t_in, t_out, t);
    Vector6 v = Vector6::Zero();
    v[0] = u;
    v.tail<3>() = detail::body_rates({phi, 0.0, p.heading}, {phi_rate, 0.0, u * p.curvature});
    return v;
  };
  detail::ReferenceDefinition d;
  d.duration = duration;
  d.velocity = velocity;
  d.acceleration = [velocity](double t) {
    const double h = 2e-3;
    return Vector6((velocity(t + h) - velocity(std::max(0.0, t - h))) /
                   (t + h - std::max(0.0, t - h)));
  };
  d.position = [=](double t) {
    const UturnPathPoint p = uturn_path_point(design.distance, design.radius, table->at(t));
    Vector6 s = Vector6::Zero();
    s << p.x, p.y, 0.0, bank_at(design, options, t_in, t_out, t).first, 0.0, p.heading;
    return s;
  };
  d.prescribed = {true, true, true, true, true, true};

  UturnManeuver out;
  Maneuver& m = out.maneuver;
  m.name = "uturn";
  m.description = "U-turn, D " + std::to_string(design.distance) + " m, R " +
                  std::to_string(design.radius) + " m, u " + std::to_string(design.speed) +
                  " m/s, bank " + std::to_string(design.bank) + " rad (thesis ch. 5)";
  m.duration = duration;
  m.reference = detail::tabulate_reference(d);
  const Reference start = m.reference(0.0);
  m.initial.eta = start.position;
  m.initial.nu = start.velocity;
  m.tracked = state_index::u;
  out.turn_start = t_in;
  return out;
}

namespace {

// ∫ (y − D)² dt over [t_a, t_b] of the samples' linear interpolant, exact per interval.
double squared_error_integral(double e0, double e1, double dt) {
  return dt * (e0 * e0 + e0 * e1 + e1 * e1) / 3.0;
}

// The RMS of the linear interpolant of error(k) over [from, t(n5)].
template <class Error>
double trailing_rms(const std::vector<TrajectorySample>& samples, std::size_t n5, double from,
                    const Error& error) {
  const double t5 = samples[n5].t;
  if (t5 - from <= 0.0) return std::abs(error(n5));
  double integral = 0.0;
  for (std::size_t k = n5; k > 0 && samples[k].t > from; --k) {
    const double ta = samples[k - 1].t, tb = samples[k].t;
    double ea = error(k - 1);
    const double start = std::max(ta, from);
    if (start > ta) ea += (start - ta) / (tb - ta) * (error(k) - ea);
    integral += squared_error_integral(ea, error(k), tb - start);
  }
  return std::sqrt(integral / (t5 - from));
}

}  // namespace

UturnSettling uturn_settling(const std::vector<TrajectorySample>& samples, double distance,
                             double turn_start, const UturnSettlingOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw floquet::InputError("", "uturn settling", why);
  UturnSettling out;
  std::size_t n5 = samples.size();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const VehicleState& x = samples[k].x;
    if (samples[k].t >= turn_start && x[state_index::X] <= options.x_settled &&
        x[state_index::Y] > 0.5 * distance) {
      n5 = k;
      break;
    }
  }
  if (n5 == samples.size()) return out;
  out.reached = true;
  out.time_at_x_settled = samples[n5].t;
  const double limit = options.fraction * distance, t5 = samples[n5].t;
  const auto error = [&](std::size_t k) { return samples[k].x[state_index::Y] - distance; };
  out.lateral_error = error(n5);
  const bool settled_at_n5 = std::abs(error(n5)) <= limit;
  // Back from N₅: the integral I(t) of e² over [t, t5]; the RMS √(I/(t5 − t)) reaches the limit
  // where I(t) = limit² (t5 − t). Within an interval e is linear, so that is a cubic in t; it is
  // solved by bisection on the exact integral.
  double integral = 0.0;
  std::optional<double> settled;
  for (std::size_t k = n5; k > 0 && samples[k - 1].t >= turn_start; --k) {
    const double ta = samples[k - 1].t, tb = samples[k].t, ea = error(k - 1), eb = error(k);
    const auto over = [&](double t) {  // I(t) − limit² (t5 − t), t in [ta, tb]
      const double f = (t - ta) / (tb - ta), et = ea + f * (eb - ea);
      return integral + squared_error_integral(et, eb, tb - t) - limit * limit * (t5 - t);
    };
    if (over(ta) > 0.0 && over(tb) <= 0.0) {
      double lo = ta, hi = tb;  // over(lo) > 0 >= over(hi)
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (over(mid) > 0.0 ? lo : hi) = mid;
      }
      settled = hi;
      break;
    }
    integral += squared_error_integral(ea, eb, tb - ta);
  }
  double whole = 0.0;
  for (std::size_t k = n5; k > 0 && samples[k - 1].t >= turn_start; --k)
    whole += squared_error_integral(error(k - 1), error(k), samples[k].t - samples[k - 1].t);
  out.final_rms = std::sqrt(whole / std::max(t5 - turn_start, 1e-300));
  out.hold_rms = trailing_rms(samples, n5, std::max(t5 - options.minimum_hold, turn_start), error);
  // Never above the limit back to the turn's start: settled from the start.
  const double since = settled ? *settled : turn_start;
  if (settled_at_n5 && t5 - since >= options.minimum_hold) out.settling_time = since - turn_start;
  return out;
}

}  // namespace aqua
