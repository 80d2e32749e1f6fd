#include "aqua/thrust_law.hpp"

namespace aqua {

double law_inflow_velocity(const PaddleParameters& p, double period) {
  return 4.0 * p.length * (p.w1 + 2.0 * p.w2) / (3.0 * period * (p.w1 + p.w2));
}

double inlet_area(const PaddleParameters& p, double amplitude) {
  return 0.5 * (p.w1 + p.w2) * 0.5 * p.length * amplitude;
}

double mass_flow_rate(const PaddleParameters& p, double rho, double amplitude, double period) {
  return rho * inlet_area(p, amplitude) * law_inflow_velocity(p, period);
}

double thrust_law(const PaddleParameters& p, double rho, double amplitude, double period) {
  return p.K1 * mass_flow_rate(p, rho, amplitude, period) + p.K2;
}

double thrust_law_at_speed(const PaddleParameters& p, double rho, double amplitude, double period,
                           double speed) {
  return p.K1 * rho * inlet_area(p, amplitude) * (law_inflow_velocity(p, period) - speed) + p.K2;
}

}  // namespace aqua
