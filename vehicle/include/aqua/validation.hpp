// The thesis's published validation cases (§2.4), computed with the model: the stagnant-water
// thrust grid of Table 2-1 against eq. (2.22), and the steady speeds of Table 2-2 with the fit of
// eq. (2.24). Used by the tests, `aqua validate` and docs/aqua-model.md.
#pragma once

#include <vector>

#include "aqua/params.hpp"
#include "aqua/simulator.hpp"
#include "aqua/single_paddle.hpp"

namespace aqua {

struct ThrustCase {
  double period = 0.0;              // (s)
  double amplitude = 0.0;           // full sweep (rad)
  double law = 0.0;                 // eq. (2.22) (N)
  double model = 0.0;               // mean thrust of the paddle model at steady state (N)
  double achieved_amplitude = 0.0;  // (rad)
};

struct ThrustValidation {
  std::vector<ThrustCase> cases;
  double rms_difference = 0.0;  // (N)
  double max_difference = 0.0;  // (N)
};

// The (P, A) pairs of Table 2-1 (A converted from degrees to radians).
std::vector<std::pair<double, double>> table_2_1_grid();

ThrustValidation thrust_validation(const VehicleParameters& parameters,
                                   const SinglePaddleOptions& options = {});

struct SpeedCase {
  double amplitude = 0.0;    // (rad)
  double period = 0.0;       // (s)
  double thesis = 0.0;       // Table 2-2 "Simulation" column (m/s)
  double experiment = 0.0;   // Table 2-2 "Experiment" column (m/s)
  double model = 0.0;        // mean steady surge speed (m/s)
  double speed_drift = 0.0;  // steadiness of the model's mean (m/s)
};

struct SpeedValidation {
  std::vector<SpeedCase> cases;
  double max_relative_error = 0.0;  // against the thesis's simulated column
  // Least-squares u = slope √(A/P) + intercept (A in rad), as eq. (2.24) (thesis: 0.7345, −0.155).
  double slope = 0.0, intercept = 0.0;
};

// Straight swimming (all offsets π/2, middle-off gait) from rest for `duration` seconds.
SpeedValidation speed_validation(const VehicleParameters& parameters, double duration = 30.0,
                                 const SimulationOptions& options = {});

}  // namespace aqua
