// Commanded paddle motion, eq. (1.1): θ_d,i(t) = λ_i + (A_i/2) sin(2π t/P_i + δ_i).
#pragma once

#include <array>

#include "aqua/params.hpp"

namespace aqua {

struct PaddleCommand {
  double amplitude = 0.0;  // A, full sweep (rad); 0 holds the paddle still at the offset
  double period = 0.5;     // P (s)
  double offset = 1.5707963267948966;  // λ (rad); π/2 thrusts straight forward
  double phase = 0.0;                  // δ (rad)
};

using Gait = std::array<PaddleCommand, paddle_count>;

// Phase δ of paddle i in the parameters' gait (middle-off by default: corners 0, middle π).
double gait_phase(const VehicleParameters& parameters, int paddle);

// All six paddles at amplitude A (rad) and period P (s), offsets λ_i (rad), with the phases of
// the parameters' gait (middle-off by default: corners δ = 0, middle paddles δ = π).
Gait symmetric_gait(const VehicleParameters& parameters, double amplitude, double period,
                    const std::array<double, paddle_count>& offsets);

// Throws floquet::InputError naming the paddle and the field when a command is non-finite or
// outside the parameters' limits (amplitude in [0, amplitude_max], period in
// [period_min, period_max]).
void check_gait(const VehicleParameters& parameters, const Gait& gait);

}  // namespace aqua
