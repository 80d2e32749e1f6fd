#include "aqua/gait.hpp"
#include "floquet/format.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"

namespace aqua {

double gait_phase(const VehicleParameters& parameters, int paddle) {
  return is_middle_paddle(paddle) ? parameters.gait.delta_middle : parameters.gait.delta_corners;
}

Gait symmetric_gait(const VehicleParameters& parameters, double amplitude, double period,
                    const std::array<double, paddle_count>& offsets) {
  Gait gait;
  for (int i = 0; i < paddle_count; ++i) {
    gait[i].amplitude = amplitude;
    gait[i].period = period;
    gait[i].offset = offsets[i];
    gait[i].phase = gait_phase(parameters, i);
  }
  return gait;
}

namespace {
std::string degrees(double radians) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g rad (%.4g deg)", radians,
                radians * 180.0 / floquet::pi);
  return buffer;
}
}  // namespace

void check_gait(const VehicleParameters& parameters, const Gait& gait) {
  const PaddleLimits& l = parameters.limits;
  for (int i = 0; i < paddle_count; ++i) {
    const PaddleCommand& c = gait[i];
    const std::string who = std::string("paddle ") + paddle_names[i];
    if (!std::isfinite(c.amplitude) || c.amplitude < 0.0 || c.amplitude > l.amplitude_max)
      throw floquet::InputError(
          "", who + " amplitude",
          "must be within [0, " + degrees(l.amplitude_max) + "], got " + degrees(c.amplitude));
    if (!std::isfinite(c.period) || c.period < l.period_min || c.period > l.period_max)
      throw floquet::InputError("", who + " period",
                                "must be within [" + floquet::format_number(l.period_min, 6) +
                                    ", " + floquet::format_number(l.period_max, 6) + "] s, got " +
                                    floquet::format_number(c.period, 6) + " s");
    if (!std::isfinite(c.offset) || std::abs(c.offset) > 2.0 * floquet::pi)
      throw floquet::InputError("", who + " offset",
                                "must be finite and within +-360 deg, got " + degrees(c.offset));
    if (!std::isfinite(c.phase)) throw floquet::InputError("", who + " phase", "must be finite");
  }
}

}  // namespace aqua
