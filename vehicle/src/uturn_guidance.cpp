// Path following for the U-turn (uturn_guidance.hpp): nearest-point projection on the path of
// (5.1), a line-of-sight heading and the §5.2 speed and bank profiles at the projected point.
#include "aqua/uturn_guidance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/status.hpp"
#include "reference_table.hpp"

namespace aqua {

bool UturnGuidanceOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(lookahead) && lookahead > 0.0, "lookahead", "must be > 0 m");
  check.require(std::isfinite(backtrack) && backtrack >= 0.0, "backtrack", "must be >= 0 m");
  check.require(std::isfinite(max_heading_error) && max_heading_error > 0.0, "max_heading_error",
                "must be > 0 rad");
  check.require(std::isfinite(turn_time_constant) && turn_time_constant > 0.0, "turn_time_constant",
                "must be > 0 s");
  check.require(std::isfinite(max_turn_rate) && max_turn_rate > 0.0, "max_turn_rate",
                "must be > 0 rad/s");
  check.require(std::isfinite(speed_integral_rate) && speed_integral_rate >= 0.0,
                "speed_integral_rate", "must be >= 0 1/s");
  check.require(std::isfinite(max_speed_boost) && max_speed_boost >= 0.0, "max_speed_boost",
                "must be >= 0 m/s");
  return check.ok();
}

double uturn_path_projection(double distance, double radius, double x, double y, double s_min) {
  const double quarter = 0.5 * floquet::pi * radius, straight = distance - 2.0 * radius;
  const double half_pi = 0.5 * floquet::pi;
  // The nearest point of each piece, as an arc length (each piece's own closed form).
  const std::array<double, 5> candidates = {
      std::min(x, 0.0),                                                               // line 1
      radius * std::clamp(std::atan2(x, radius - y), 0.0, half_pi),                   // arc 1
      quarter + std::clamp(y - radius, 0.0, straight),                                // straight
      quarter + straight +                                                            // arc 2
          radius * std::clamp(std::atan2(y - (distance - radius), x), 0.0, half_pi),  //
      2.0 * quarter + straight + std::max(-x, 0.0)};                                  // line 2
  double best = s_min, best_distance = std::numeric_limits<double>::infinity();
  for (const double c : candidates) {
    const double s = std::max(c, s_min);
    const UturnPathPoint p = uturn_path_point(distance, radius, s);
    const double d = std::hypot(x - p.x, y - p.y);
    if (d < best_distance) best = s, best_distance = d;
  }
  return best;
}

namespace {

// §5.2's bank profile as a function of arc length, at the time the reference would take at
// u_in: up at bank_rate from the first turn's start to φ_in, held to the second turn's end, and
// down at bank_rate. Returns φ_d and its rate at the speed u.
std::pair<double, double> bank_at_arc_length(const UturnDesign& d, const UturnOptions& o, double s,
                                             double u) {
  const double S = uturn_path_length(d.distance, d.radius), rate = o.bank_rate * u / d.speed;
  if (d.bank <= 0.0 || s <= 0.0) return {0.0, 0.0};
  if (s <= S) {
    const double up = o.bank_rate * s / d.speed;
    return up < d.bank ? std::pair{up, rate} : std::pair{d.bank, 0.0};
  }
  const double peak = std::min(d.bank, o.bank_rate * S / d.speed);
  const double down = peak - o.bank_rate * (s - S) / d.speed;
  return down > 0.0 ? std::pair{down, -rate} : std::pair{0.0, 0.0};
}

}  // namespace

Reference uturn_guided_reference(const UturnDesign& design, const UturnOptions& options,
                                 const UturnGuidanceOptions& guidance, double s, double x, double y,
                                 double heading) {
  const UturnPathPoint p = uturn_path_point(design.distance, design.radius, s);
  // e > 0: the vehicle is left of the path's direction; the line of sight turns it right.
  const double e = -(x - p.x) * std::sin(p.heading) + (y - p.y) * std::cos(p.heading);
  const double line_of_sight = p.heading - std::atan(e / guidance.lookahead);
  const double error = std::remainder(line_of_sight - heading, 2.0 * floquet::pi);
  const double psi_d =
      heading + std::clamp(error, -guidance.max_heading_error, guidance.max_heading_error);
  const double u = uturn_reference_speed(design, options, s);
  // The path's own turn rate u κ plus the error's, within what the paddles can turn.
  const double turn_rate = std::clamp(u * p.curvature + error / guidance.turn_time_constant,
                                      -guidance.max_turn_rate, guidance.max_turn_rate);
  const auto [phi, phi_rate] = bank_at_arc_length(design, options, s, u);
  Reference r;
  r.position << p.x, p.y, 0.0, phi, 0.0, psi_d;
  r.velocity[0] = u;
  r.velocity.tail<3>() = detail::body_rates({phi, 0.0, psi_d}, {phi_rate, 0.0, turn_rate});
  return r;
}

PidGains uturn_pid_gains() {
  PidGains g = aqua_model_gains();
  for (const int i : {0, 1})
    g.Kp[i] = g.KI[i] = 0.0;
  g.Kd[5] *= 15.0, g.Kp[5] *= 15.0, g.KI[5] = 0.0;
  return g;
}

UturnGuidance::UturnGuidance(const Controller& inner, const UturnDesign& design,
                             const UturnOptions& options, const UturnGuidanceOptions& guidance)
    : inner_(inner), design_(design), options_(options), guidance_(guidance) {
  std::string why;
  if (!design.is_valid(&why)) throw floquet::InputError("", "uturn design", why);
  if (!options.is_valid(&why)) throw floquet::InputError("", "uturn options", why);
  if (!guidance.is_valid(&why)) throw floquet::InputError("", "uturn guidance", why);
}

ControllerInput UturnGuidance::guided(const ControllerInput& input, double& s) const {
  const double x = input.eta[0], y = input.eta[1];
  s = uturn_path_projection(design_.distance, design_.radius, x, y, s - guidance_.backtrack);
  ControllerInput out = input;
  out.reference = uturn_guided_reference(design_, options_, guidance_, s, x, y, input.eta[5]);
  return out;
}

double UturnGuidance::advance_speed_integral(double integral, double error, double dt) const {
  if (!(guidance_.speed_integral_rate > 0.0)) return 0.0;
  // Held where the boost reaches its limit, so that it cannot wind up beyond it.
  const double limit = guidance_.max_speed_boost / guidance_.speed_integral_rate;
  return std::clamp(integral + dt * error, -limit, limit);
}

ControllerState UturnGuidance::initial_state(const ControllerInput& first) const {
  double s = -std::numeric_limits<double>::infinity();
  const ControllerState inner = inner_.initial_state(guided(first, s));
  ControllerState state;
  state.values.resize(inner.values.size() + 2);
  state.values << inner.values, s, 0.0;
  return state;
}

Vector6 UturnGuidance::update(const ControllerInput& input, double dt,
                              ControllerState& state) const {
  const Eigen::Index n = state.values.size() - 2;
  double s = state.values[n];
  ControllerState inner{state.values.head(n)};
  ControllerInput in = guided(input, s);
  const double integral =
      advance_speed_integral(state.values[n + 1], in.reference.velocity[0] - input.nu[0], dt);
  in.reference.velocity[0] += guidance_.speed_integral_rate * integral;
  const Vector6 f = inner_.update(in, dt, inner);
  state.values << inner.values, s, integral;
  return f;
}

std::vector<std::string> UturnGuidance::diagnostic_names() const {
  std::vector<std::string> names = inner_.diagnostic_names();
  names.push_back("path_s");
  names.push_back("speed_integral");
  return names;
}

std::vector<double> UturnGuidance::diagnostics(const ControllerState& state) const {
  const Eigen::Index n = state.values.size() - 2;
  std::vector<double> values = inner_.diagnostics(ControllerState{state.values.head(n)});
  values.push_back(state.values[n]);
  values.push_back(state.values[n + 1]);
  return values;
}

}  // namespace aqua
