#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include "aqua/thrust_law.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "json_writer.hpp"

namespace aqua::cli {
namespace {

struct ThrustArguments {
  ModelOptions model;
  double amplitude_deg = std::numeric_limits<double>::quiet_NaN();
  double period = std::numeric_limits<double>::quiet_NaN();
  double speed = 0.0;
  bool json = false;
};

int run(const ThrustArguments& a) {
  using floquet::InputError;
  const VehicleParameters parameters = load(a.model);
  const PaddleLimits& l = parameters.limits;
  const double amplitude = a.amplitude_deg * degrees;
  if (!std::isfinite(amplitude) || amplitude <= 0.0 || amplitude > l.amplitude_max)
    throw InputError("", "--amplitude-deg",
                     "must be in (0, " + floquet::format_number(l.amplitude_max / degrees, 6) +
                         "] degrees (full sweep)");
  if (!std::isfinite(a.period) || a.period < l.period_min || a.period > l.period_max)
    throw InputError("", "--period",
                     "must be within [" + floquet::format_number(l.period_min, 6) + ", " +
                         floquet::format_number(l.period_max, 6) + "] s");
  if (!std::isfinite(a.speed) || std::abs(a.speed) > 5.0)
    throw InputError("", "--speed", "must be finite and within +-5 m/s");
  SinglePaddleOptions options;
  options.model = paddle_options(a.model);
  options.motor = motor_model(a.model);
  const SinglePaddleThrust t =
      single_paddle_thrust(parameters, amplitude, a.period, a.speed, options);
  const double law =
      a.speed == 0.0
          ? thrust_law(parameters.paddle, parameters.rho, amplitude, a.period)
          : thrust_law_at_speed(parameters.paddle, parameters.rho, amplitude, a.period, a.speed);
  const bool in_range =
      t.mass_flow_rate >= thrust_fit_mass_flow_min && t.mass_flow_rate <= thrust_fit_mass_flow_max;
  if (a.json) {
    floquet::cli::JsonWriter w;
    w.begin_object();
    w.key("amplitude").value(amplitude);
    w.key("period").value(a.period);
    w.key("speed").value(a.speed);
    w.key("mean_thrust").value(t.mean_thrust);
    w.key("law_thrust").value(law);
    w.key("min_thrust").value(t.min_thrust);
    w.key("max_thrust").value(t.max_thrust);
    w.key("mean_side_force").value(t.mean_side_force);
    w.key("achieved_amplitude").value(t.achieved_amplitude);
    w.key("max_motor_torque").value(t.max_motor_torque);
    w.key("max_tip_deflection").value(t.max_tip_deflection);
    w.key("mass_flow_rate").value(t.mass_flow_rate);
    w.key("in_fit_range").value(in_range);
    w.key("time").inline_array(t.time.data(), t.time.size());
    w.key("thrust").inline_array(t.thrust.data(), t.thrust.size());
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("single paddle, A = %.4g deg, P = %.4g s, %s (%s model, %s motor)\n", a.amplitude_deg,
              a.period,
              a.speed == 0.0 ? "stagnant water"
                             : ("towed at " + floquet::format_number(a.speed, 6) + " m/s").c_str(),
              a.model.paddle_model.c_str(), a.model.motor == "pd" ? "PD-loop" : "ideal");
  std::printf("mean thrust: %.6f N   (eq. %s: %.6f N)\n", t.mean_thrust,
              a.speed == 0.0 ? "2.22" : "2.29 corrected", law);
  std::printf("instantaneous thrust: %.6f .. %.6f N over a period\n", t.min_thrust, t.max_thrust);
  std::printf(
      "achieved amplitude: %.4f deg (%.1f %% of the command); largest motor torque %.4f N m\n",
      t.achieved_amplitude / degrees, 100.0 * t.achieved_amplitude / amplitude, t.max_motor_torque);
  std::printf("mass flow rho A_f v_in: %.4f kg/s (%s the 0.75-2.35 kg/s range of fit 2.21)\n",
              t.mass_flow_rate, in_range ? "inside" : "OUTSIDE");
  std::printf("largest tip deflection: %.4f deg\n", t.max_tip_deflection / degrees);
  return 0;
}

}  // namespace

Action add_thrust_command(CLI::App& app) {
  auto arguments = std::make_shared<ThrustArguments>();
  CLI::App* command = app.add_subcommand("thrust", "mean and instantaneous single-paddle thrust");
  ThrustArguments& a = *arguments;
  add_model_options(*command, a.model);
  command->add_option("--amplitude-deg", a.amplitude_deg, "full sweep A (degrees)")->required();
  command->add_option("--period", a.period, "period P (s)")->required();
  command->add_option("--speed", a.speed, "water speed along the thrust line (m/s; 0: stagnant)");
  command->add_flag("--json", a.json, "machine-readable output");
  return [arguments] { return run(*arguments); };
}

}  // namespace aqua::cli
