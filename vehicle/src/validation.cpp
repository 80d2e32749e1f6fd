#include "aqua/validation.hpp"

#include <algorithm>
#include <cmath>

#include "aqua/thrust_law.hpp"
#include "floquet/constants.hpp"

namespace aqua {

std::vector<std::pair<double, double>> table_2_1_grid() {
  const std::vector<std::pair<double, std::vector<double>>> table = {
      {0.4, {7.3, 9.1, 10.4, 12.3}},
      {0.6, {14.8, 20.3}},
      {0.8, {25.3, 32.2, 38.6, 44.2}},
      {1.0, {31.3, 40.6, 47.6, 55.9}}};
  std::vector<std::pair<double, double>> grid;
  for (const auto& [period, degrees] : table)
    for (double a : degrees)
      grid.emplace_back(period, a * floquet::pi / 180.0);
  return grid;
}

ThrustValidation thrust_validation(const VehicleParameters& parameters,
                                   const SinglePaddleOptions& options) {
  ThrustValidation out;
  double squares = 0.0;
  for (const auto& [period, amplitude] : table_2_1_grid()) {
    const SinglePaddleThrust t = single_paddle_thrust(parameters, amplitude, period, 0.0, options);
    ThrustCase c{period, amplitude,
                 thrust_law(parameters.paddle, parameters.rho, amplitude, period), t.mean_thrust,
                 t.achieved_amplitude};
    const double d = c.model - c.law;
    squares += d * d;
    out.max_difference = std::max(out.max_difference, std::abs(d));
    out.cases.push_back(c);
  }
  out.rms_difference = std::sqrt(squares / static_cast<double>(out.cases.size()));
  return out;
}

SpeedValidation speed_validation(const VehicleParameters& parameters, double duration,
                                 const SimulationOptions& options) {
  // Table 2-2: amplitude (deg), period (s), simulated and measured speed (m/s).
  const double table[6][4] = {{25, 0.4, 0.60, 0.58}, {21, 0.4, 0.55, 0.54}, {21, 0.3, 0.66, 0.65},
                              {18, 0.3, 0.62, 0.61}, {22, 0.3, 0.67, 0.67}, {20, 0.2, 0.82, 0.80}};
  SpeedValidation out;
  std::array<double, paddle_count> offsets;
  offsets.fill(floquet::pi / 2);
  SimulationOptions o = options;
  o.duration = duration;
  o.output_interval = std::max(o.output_interval, 0.1);
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (const auto& row : table) {
    SpeedCase c;
    c.amplitude = row[0] * floquet::pi / 180.0;
    c.period = row[1];
    c.thesis = row[2];
    c.experiment = row[3];
    const SimulationResult r =
        simulate(parameters, symmetric_gait(parameters, c.amplitude, c.period, offsets), {}, o);
    c.model = r.summary.mean_speed;
    c.speed_drift = r.summary.speed_drift;
    out.max_relative_error = std::max(out.max_relative_error, std::abs(c.model / c.thesis - 1.0));
    const double x = std::sqrt(c.amplitude / c.period);
    sx += x, sy += c.model, sxx += x * x, sxy += x * c.model;
    out.cases.push_back(c);
  }
  const double n = static_cast<double>(out.cases.size());
  out.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  out.intercept = (sy - out.slope * sx) / n;
  return out;
}

}  // namespace aqua
