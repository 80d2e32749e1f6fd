// The named maneuvers of the thesis's §4.2 and §4.3.4. The thesis's Figures 4-6 to 4-8 (the
// trajectories) are not legible in our copy, so the shapes are ours, fitted to the thesis's words
// (docs/controllers.md §Maneuvers gives each formula and its reason).
#include "aqua/maneuvers.hpp"

#include <cmath>
#include <utility>

#include "aqua/vehicle_state.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "reference_table.hpp"

namespace aqua {
namespace {

// A scalar signal with its first two derivatives (classical derivatives: a jump contributes none).
struct Signal {
  std::function<double(double)> value, rate, acceleration;
};

Signal constant(double c) {
  return {[c](double) { return c; }, [](double) { return 0.0; }, [](double) { return 0.0; }};
}

Signal sine(double amplitude, double period) {
  const double w = 2.0 * floquet::pi / period;
  return {[=](double t) { return amplitude * std::sin(w * t); },
          [=](double t) { return amplitude * w * std::cos(w * t); },
          [=](double t) { return -amplitude * w * w * std::sin(w * t); }};
}

// The desired swim: a surge speed and a motion about one attitude axis (the others level).
struct SwimProfile {
  Signal surge = constant(0.0);
  int attitude_axis = -1;  // 0 roll, 1 pitch, -1 level
  Signal attitude = constant(0.0);
};

Eigen::Vector3d attitude_at(const SwimProfile& p, double t,
                            const std::function<double(double)>& f) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  if (p.attitude_axis >= 0) a[p.attitude_axis] = f(t);
  return a;
}

// The time derivative of body_rates along the motion (product rule on the closed form).
Eigen::Vector3d body_rate_derivatives(const Eigen::Vector3d& a, const Eigen::Vector3d& d,
                                      const Eigen::Vector3d& dd) {
  const double sf = std::sin(a[0]), cf = std::cos(a[0]), st = std::sin(a[1]), ct = std::cos(a[1]);
  return {dd[0] - dd[2] * st - d[2] * d[1] * ct,
          dd[1] * cf - d[1] * d[0] * sf + dd[2] * sf * ct - d[2] * d[1] * sf * st +
              d[2] * d[0] * cf * ct,
          -dd[1] * sf - d[1] * d[0] * cf + dd[2] * cf * ct - d[2] * d[1] * cf * st -
              d[2] * d[0] * sf * ct};
}

// v_d = (u_d, 0, 0, J₂⁻¹ η̇₂d), its derivative, and the prescribed attitude; x_d, y_d, z_d are
// integrated along the attitude, s_d(0) = 0.
std::function<Reference(double)> swim_reference(const SwimProfile& p, double duration) {
  detail::ReferenceDefinition d;
  d.duration = duration;
  d.velocity = [p](double t) {
    Vector6 v = Vector6::Zero();
    v[0] = p.surge.value(t);
    v.tail<3>() =
        detail::body_rates(attitude_at(p, t, p.attitude.value), attitude_at(p, t, p.attitude.rate));
    return v;
  };
  d.acceleration = [p](double t) {
    Vector6 a = Vector6::Zero();
    a[0] = p.surge.rate(t);
    a.tail<3>() = body_rate_derivatives(attitude_at(p, t, p.attitude.value),
                                        attitude_at(p, t, p.attitude.rate),
                                        attitude_at(p, t, p.attitude.acceleration));
    return a;
  };
  d.position = [p](double t) {
    Vector6 s = Vector6::Zero();
    s.tail<3>() = attitude_at(p, t, p.attitude.value);
    return s;
  };
  d.prescribed = {false, false, false, true, true, true};
  return detail::tabulate_reference(d);
}

Maneuver swim_maneuver(std::string name, std::string description, double duration,
                       double initial_speed, const SwimProfile& profile) {
  Maneuver m;
  m.name = std::move(name);
  m.description = std::move(description);
  m.duration = duration;
  m.initial.nu[0] = initial_speed;
  m.reference = swim_reference(profile, duration);
  m.tracked = profile.attitude_axis == 0   ? state_index::roll
              : profile.attitude_axis == 1 ? state_index::pitch
                                           : state_index::u;
  return m;
}

// Fig. 4-9: "a step from 0.3 m/s to 0.5 m/s".
Maneuver surge_step() {
  Maneuver m = swim_maneuver("surge-step", "surge step 0.3 -> 0.5 m/s at t = 0 (thesis Fig. 4-9)",
                             30.0, 0.3, {constant(0.5)});
  m.step_from = 0.3;
  m.step_to = 0.5;
  return m;
}

// Fig. 4-10: "a parabolic acceleration followed by a steady velocity", from rest.
Maneuver surge_parabolic() {
  SwimProfile p;
  p.surge.value = [](double t) {
    return t < 10.0 ? 0.5 * (1.0 - std::pow(1.0 - t / 10.0, 2)) : 0.5;
  };
  p.surge.rate = [](double t) { return t < 10.0 ? 0.1 * (1.0 - t / 10.0) : 0.0; };
  p.surge.acceleration = [](double t) { return t < 10.0 ? -0.01 : 0.0; };
  Maneuver m = swim_maneuver(
      "surge-parabolic",
      "surge from rest, parabolic acceleration to 0.5 m/s at 10 s, then steady (thesis Fig. 4-10)",
      30.0, 0.0, p);
  m.step_to = 0.5;
  return m;
}

// Fig. 4-11: from rest, "accelerates and decelerates ... a sine and square root function".
Maneuver surge_sine() {
  const double w = 2.0 * floquet::pi / 10.0;
  const auto raw = [w](double t) {
    return 0.1 * (std::sqrt(t + 0.25) - 0.5) + 0.1 * std::sin(w * t);
  };
  SwimProfile p;
  p.surge.value = [raw](double t) { return std::max(raw(t), 0.0); };
  p.surge.rate = [raw, w](double t) {
    return raw(t) < 0.0 ? 0.0 : 0.05 / std::sqrt(t + 0.25) + 0.1 * w * std::cos(w * t);
  };
  p.surge.acceleration = [](double) { return 0.0; };  // not used: v̇_d needs the rate only
  return swim_maneuver("surge-sine",
                       "surge from rest, 0.1 (sqrt(t + 0.25) - 0.5) + 0.1 sin(2 pi t / 10) m/s "
                       "(thesis Fig. 4-11)",
                       30.0, 0.0, p);
}

// Fig. 4-13: two ramps, up at +0.1 rad/s from 2 s to 0.5 rad, held, down from 12 s.
Maneuver roll_ramps() {
  SwimProfile p{constant(0.5), 0, {}};
  p.attitude.value = [](double t) {
    return t < 2.0    ? 0.0
           : t < 7.0  ? 0.1 * (t - 2.0)
           : t < 12.0 ? 0.5
           : t < 17.0 ? 0.5 - 0.1 * (t - 12.0)
                      : 0.0;
  };
  p.attitude.rate = [](double t) {
    return t >= 2.0 && t < 7.0 ? 0.1 : t >= 12.0 && t < 17.0 ? -0.1 : 0.0;
  };
  p.attitude.acceleration = [](double) { return 0.0; };
  return swim_maneuver("roll-ramps",
                       "roll ramps 0 -> 0.5 rad (2-7 s), hold, 0.5 -> 0 rad (12-17 s) at 0.5 m/s "
                       "(thesis Fig. 4-13)",
                       25.0, 0.5, p);
}

// Fig. 4-14: "a sinusoidal trajectory".
Maneuver roll_sine() {
  return swim_maneuver("roll-sine", "roll 0.5 sin(2 pi t / 20) rad at 0.5 m/s (thesis Fig. 4-14)",
                       30.0, 0.5, {constant(0.5), 0, sine(0.5, 20.0)});
}

// Fig. 4-15: "a step roll where the vehicle has to make a sharp change in roll angle".
Maneuver roll_step() {
  SwimProfile p{constant(0.5), 0, constant(0.0)};
  p.attitude.value = [](double t) { return t < 2.0 ? 0.0 : 0.5; };
  Maneuver m = swim_maneuver(
      "roll-step", "roll step 0 -> 0.5 rad at 2 s, 0.5 m/s (thesis Fig. 4-15)", 20.0, 0.5, p);
  m.step_to = 0.5;
  return m;
}

// Fig. 4-16: pitch pulses, "θ_d = −28.6°, 5 s"; judged on the first pulse.
Maneuver pitch_pulses() {
  SwimProfile p{constant(0.5), 1, constant(0.0)};
  p.attitude.value = [](double t) {
    return (t >= 2.0 && t < 7.0) || (t >= 12.0 && t < 17.0) ? -0.5 : 0.0;
  };
  Maneuver m = swim_maneuver(
      "pitch-pulses", "pitch pulses of -0.5 rad on 2-7 s and 12-17 s, 0.5 m/s (thesis Fig. 4-16)",
      25.0, 0.5, p);
  m.step_to = -0.5;
  m.settle_window_end = 7.0;
  return m;
}

// Fig. 4-17: a sine, "frequency higher than for the roll trajectories".
Maneuver pitch_sine() {
  return swim_maneuver("pitch-sine", "pitch 0.3 sin(2 pi t / 8) rad at 0.5 m/s (thesis Fig. 4-17)",
                       24.0, 0.5, {constant(0.5), 1, sine(0.3, 8.0)});
}

// §4.3.4: keep u = 0.455 m/s through a 0.2 m/s current towards 45° from 5 to 10 s. 30 s, so that
// a recovery after the current can be measured (the Floquet loop is back in the band 12.2 s
// after it ends; a 20 s run ended before any controller was).
Maneuver surge_current() {
  Maneuver m = swim_maneuver("surge-current",
                             "hold 0.455 m/s through a 0.2 m/s current towards 45 deg, 5-10 s "
                             "(thesis §4.3.4, Fig. 4-18)",
                             30.0, 0.455, {constant(0.455)});
  m.step_from = m.step_to = 0.455;
  m.current.speed = 0.2;
  m.current.direction = floquet::pi / 4.0;
  m.current.start = 5.0;
  m.current.end = 10.0;
  return m;
}

}  // namespace

std::vector<std::string> maneuver_names() {
  return {"surge-step", "surge-parabolic", "surge-sine", "roll-ramps",   "roll-sine",
          "roll-step",  "pitch-pulses",    "pitch-sine", "surge-current"};
}

Maneuver make_maneuver(const std::string& name, const VehicleParameters& /*parameters*/) {
  using Factory = Maneuver (*)();
  static constexpr std::pair<const char*, Factory> factories[] = {
      {"surge-step", surge_step},      {"surge-parabolic", surge_parabolic},
      {"surge-sine", surge_sine},      {"roll-ramps", roll_ramps},
      {"roll-sine", roll_sine},        {"roll-step", roll_step},
      {"pitch-pulses", pitch_pulses},  {"pitch-sine", pitch_sine},
      {"surge-current", surge_current}};
  for (const auto& [known, factory] : factories)
    if (name == known) return factory();
  std::string list;
  for (const std::string& n : maneuver_names())
    list += (list.empty() ? "" : ", ") + n;
  throw floquet::InputError("", "--maneuver",
                            "unknown maneuver '" + name + "' (known: " + list + ")");
}

}  // namespace aqua
