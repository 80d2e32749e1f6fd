// The thesis's closed-form paddle thrust laws (§2.4.1, §2.5.3): inflow (2.20), mass flow through
// the inlet area (2.19), the linear fit (2.21)/(2.22) and its correction for the axial speed
// (2.29, with the errata of docs/aqua-model.md §6.5). A is the full swept angle in radians.
#pragma once

#include "aqua/params.hpp"

namespace aqua {

// Self-induced inflow speed v_in of (2.20) (m/s) for period P (s) (inflow factor not applied:
// the law is the thesis's fit).
double law_inflow_velocity(const PaddleParameters& paddle, double period);

// Inlet area A_f of (2.19) (m²) for amplitude A (rad).
double inlet_area(const PaddleParameters& paddle, double amplitude);

// ρ A_f v_in (kg/s); (2.21) is fitted for 0.75–2.35 kg/s.
double mass_flow_rate(const PaddleParameters& paddle, double rho, double amplitude, double period);
inline constexpr double thrust_fit_mass_flow_min = 0.75;  // kg/s
inline constexpr double thrust_fit_mass_flow_max = 2.35;  // kg/s

// Mean thrust in stagnant water, (2.22): K1 ρ l² (w1 + 2 w2) A / (3 P) + K2 (N).
double thrust_law(const PaddleParameters& paddle, double rho, double amplitude, double period);

// Mean thrust at axial speed u (m/s, the hip's velocity along the thrust line), corrected (2.29):
// K1 ρ A_f (v_in − u) + K2 (N).
double thrust_law_at_speed(const PaddleParameters& paddle, double rho, double amplitude,
                           double period, double speed);

}  // namespace aqua
