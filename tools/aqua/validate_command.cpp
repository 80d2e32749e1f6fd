#include <cmath>
#include <cstdio>
#include <iostream>

#include "aqua/validation.hpp"
#include "commands.hpp"
#include "json_writer.hpp"

namespace aqua::cli {
namespace {

struct ValidateArguments {
  ModelOptions model;
  bool json = false;
};

int run(const ValidateArguments& a) {
  const VehicleParameters parameters = load(a.model);
  SinglePaddleOptions elements;
  elements.model.quadrature = PaddleQuadrature::elements;
  elements.motor = motor_model(a.model);
  SinglePaddleOptions fast = elements;
  fast.model.quadrature = PaddleQuadrature::gauss_legendre;
  const ThrustValidation te = thrust_validation(parameters, elements);
  const ThrustValidation tf = thrust_validation(parameters, fast);
  SimulationOptions options;
  options.paddle = paddle_options(a.model);
  options.motor = motor_model(a.model);
  const SpeedValidation sv = speed_validation(parameters, 30.0, options);
  double worst_fast = 0.0;
  for (std::size_t k = 0; k < te.cases.size(); ++k)
    worst_fast = std::max(worst_fast, std::abs(tf.cases[k].model / te.cases[k].model - 1.0));

  if (a.json) {
    floquet::cli::JsonWriter w;
    w.begin_object();
    w.key("thrust_rms_difference").value(te.rms_difference);
    w.key("thrust_max_difference").value(te.max_difference);
    w.key("fast_model_max_relative_difference").value(worst_fast);
    w.key("thrust_cases").begin_array();
    for (std::size_t k = 0; k < te.cases.size(); ++k) {
      const ThrustCase& c = te.cases[k];
      w.begin_object();
      w.key("period").value(c.period);
      w.key("amplitude").value(c.amplitude);
      w.key("law").value(c.law);
      w.key("model").value(c.model);
      w.key("fast_model").value(tf.cases[k].model);
      w.end_object();
    }
    w.end_array();
    w.key("speed_max_relative_error").value(sv.max_relative_error);
    w.key("speed_fit_slope").value(sv.slope);
    w.key("speed_fit_intercept").value(sv.intercept);
    w.key("speed_cases").begin_array();
    for (const SpeedCase& c : sv.cases) {
      w.begin_object();
      w.key("amplitude").value(c.amplitude);
      w.key("period").value(c.period);
      w.key("thesis").value(c.thesis);
      w.key("experiment").value(c.experiment);
      w.key("model").value(c.model);
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("Table 2-1: mean single-paddle thrust in stagnant water (%s motor)\n",
              a.model.motor == "pd" ? "PD-loop" : "ideal");
  std::printf("%6s %8s %12s %14s %14s %10s\n", "P (s)", "A (deg)", "eq 2.22 (N)", "100 strips (N)",
              "fast (N)", "achieved A");
  for (std::size_t k = 0; k < te.cases.size(); ++k) {
    const ThrustCase& c = te.cases[k];
    std::printf("%6.2f %8.1f %12.4f %14.4f %14.4f %9.1f%%\n", c.period, c.amplitude / degrees,
                c.law, c.model, tf.cases[k].model, 100.0 * c.achieved_amplitude / c.amplitude);
  }
  std::printf(
      "RMS difference from eq. 2.22: %.4f N (largest %.4f N); fast vs 100 strips: "
      "largest relative difference %.2e\n\n",
      te.rms_difference, te.max_difference, worst_fast);
  std::printf(
      "Table 2-2: steady forward speed, straight swimming from rest, 30 s (%s paddle model)\n",
      a.model.paddle_model.c_str());
  std::printf("%8s %6s %16s %16s %10s %8s\n", "A (deg)", "P (s)", "thesis sim (m/s)",
              "experiment (m/s)", "model", "error");
  for (const SpeedCase& c : sv.cases)
    std::printf("%8.0f %6.2f %16.2f %16.2f %10.4f %+7.1f%%\n", c.amplitude / degrees, c.period,
                c.thesis, c.experiment, c.model, 100.0 * (c.model / c.thesis - 1.0));
  std::printf("largest error against the thesis's simulation: %.1f %%\n",
              100.0 * sv.max_relative_error);
  std::printf(
      "fit u = %.4f sqrt(A/P) %+.4f m/s (A in rad); thesis eq. 2.24: u = 0.7345 "
      "sqrt(A/P) - 0.155\n",
      sv.slope, sv.intercept);
  return 0;
}

}  // namespace

Action add_validate_command(CLI::App& app) {
  auto arguments = std::make_shared<ValidateArguments>();
  CLI::App* command = app.add_subcommand(
      "validate", "the thesis's Tables 2-1 (thrust) and 2-2 (speeds) against the model");
  add_model_options(*command, arguments->model);
  command->add_flag("--json", arguments->json, "machine-readable output");
  return [arguments] { return run(*arguments); };
}

}  // namespace aqua::cli
