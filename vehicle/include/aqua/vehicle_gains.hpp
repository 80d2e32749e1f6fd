// The Floquet gain table of the straight swim (thesis §3.5.3, 3.53–3.54, and §4.1.4): modal pole
// placement (floquet/pole_placement.hpp) on the linear model of vehicle_linearization.hpp, by
// default on the thesis's choice of modes, η1–η6 of Table 4-1: the six integrator modes (zero
// exponents: X, Y, Z, φ, θ, ψ), all moved to −1 1/s ("critically damped", §4.1.4).
//
//   const VehicleLinearization lin = linearize_straight_swim(parameters, swim_options, options);
//   const floquet::PlacementResult gains = vehicle_gain_table(lin.model, {});
//   // gains.gains: K_x(t_j) (6×12) at t_j = j P / N, closed loop A + B K_x (positive feedback)
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "aqua/body.hpp"

#include "floquet/model_file.hpp"
#include "floquet/pole_placement.hpp"

namespace aqua {

// §4.1.4: every controlled mode real at −1 1/s (a 1 s time constant, no oscillation).
inline constexpr double critically_damped_exponent = -1.0;

struct VehicleGainOptions {
  // Desired exponents of the controlled modes (1/s), real or in conjugate pairs, one per input.
  // Empty: critically_damped_exponent for each of the six controlled modes.
  std::vector<std::complex<double>> exponents;
  // Modes to control (indices into floquet::FloquetFactors::blocks()). Empty: integrator_modes().
  std::vector<int> modes;
  // With `exponents` and `modes` empty: the target of each integrator mode by the axis it
  // integrates, (X, Y, Z, φ, θ, ψ) (1/s, real, < 0); see integrator_mode_axes().
  std::optional<Vector6> axis_exponents;
  // Design on the five inputs the paddles realise: the reverse model turns a sway force into a
  // yaw moment (2.26) and never produces F_y itself, so a table gain on F_y would act as yaw
  // moment in the loop. F_y is dropped from B, the sway-position mode η_Y is not placed (it keeps
  // its zero exponent; Table 4-1's discussion allows choosing the modes), and the placement has
  // five inputs: K_x is 5×12 over (F_x, F_z, M_x, M_y, M_z). With axis_exponents its Y entry is
  // unused; without, the five modes get critically_damped_exponent.
  bool without_sway_force = false;
  // Also place the surge-velocity mode (1/s, real, < 0): the open-loop mode whose row of F⁻¹(0)
  // is largest at u (surge_velocity_mode_exponent(), −0.42 1/s at 0.5 m/s). It is not among
  // η1–η6, and placing it together with the X mode is impossible (both act through F_x alone:
  // G_c singular), so it is placed in a second stage on the first stage's closed loop, through
  // F_x (floquet/staged_placement.hpp), which keeps η1–η6 where the first stage put them.
  // nullopt: the thesis's design, the mode keeps its exponent.
  std::optional<double> surge_velocity_exponent;
  int phases = 0;     // gain-table phase points; 0: automatic (PlacementOptions::grid)
  int harmonics = 8;  // highest order of the K_x(t) harmonic fit (PlacementOptions::harmonics)

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// The thesis's η1–η6 (Table 4-1): the six 1×1 blocks with the smallest |exponent|, each zero to
// 1e-6 1/s, sorted. Throws NumericalError when the Floquet factors are not modal (a model with
// PositionRows::exact has Jordan blocks in its zero exponents), InputError(source, "modes", …)
// when there are not six zero exponents.
std::vector<int> integrator_modes(const floquet::Model& model, const std::string& source = "");

// The axis (0..5: X, Y, Z, φ, θ, ψ) each of integrator_modes() integrates: the position state
// with the largest |entry| in the mode's row of F⁻¹(0) (the thesis's Table 4-1 reads the same
// relation off the mean of F⁻¹). Throws as integrator_modes(), and InputError(source, "modes", …)
// when two modes claim one axis.
std::vector<int> integrator_mode_axes(const floquet::Model& model, const std::string& source = "");

// The exponent (1/s) of the surge-velocity mode: the 1×1 block, not an integrator mode, whose row
// of F⁻¹(0) has its largest |entry| at u (state 0). Throws as integrator_modes(), and
// InputError(source, "modes", …) when no such block exists.
double surge_velocity_mode_exponent(const floquet::Model& model, const std::string& source = "");

// The placement request the options describe for this model (the defaults filled in).
floquet::PlacementRequest vehicle_placement_request(const floquet::Model& model,
                                                    const VehicleGainOptions& options,
                                                    const std::string& source = "");

// place_exponents(model.A, model.B, vehicle_placement_request(...)) (B without its F_y column
// when without_sway_force), then, with surge_velocity_exponent, the second stage on its closed
// loop (the table is the sum of the two; expected/achieved those of the whole loop). Throws
// InputError for invalid options or a model without B, and as integrator_modes() and
// place_exponents().
floquet::PlacementResult vehicle_gain_table(const floquet::Model& model,
                                            const VehicleGainOptions& options,
                                            const std::string& source = "");

}  // namespace aqua
