// One paddle on a fixed hip (the thesis's stagnant-water thrust rig of §2.4.1, or a towed hip):
// the periodic steady state of the motor loop and the thrust it produces.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "aqua/paddle.hpp"
#include "aqua/params.hpp"
#include "floquet/status.hpp"

namespace aqua {

enum class MotorModel {
  pd_loop,  // the motor PD loop of §2.4.2 sets the actual motion (the default)
  ideal     // the paddle follows the commanded motion exactly
};

struct SinglePaddleOptions {
  PaddleModelOptions model;
  MotorModel motor = MotorModel::pd_loop;
  int samples_per_period = 256;       // uniform samples for means (spectrally accurate)
  double shooting_tolerance = 1e-11;  // on |θ(P) − θ(0)| (rad)
  double relative_tolerance = 1e-10;  // of the Dormand–Prince 5(4) integrator
  double absolute_tolerance = 1e-12;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// status: converged (a shooting that does not converge throws floquet::NumericalError).
struct SinglePaddleThrust : floquet::Outcome {
  double mean_thrust = 0.0;      // time average over one period at steady state (N)
  double mean_side_force = 0.0;  // (N), 0 for a symmetric stroke
  Eigen::Vector2d mean_force = Eigen::Vector2d::Zero();  // (F_x, F_z) on the body, mean (N)
  double max_thrust = 0.0, min_thrust = 0.0;             // instantaneous extremes (N)
  double achieved_amplitude = 0.0;  // actual full sweep (rad); the command under `ideal`
  double max_motor_torque = 0.0;    // (N m)
  double max_tip_deflection = 0.0;  // (rad)
  double mass_flow_rate = 0.0;      // ρ A_f v_in of (2.19)–(2.20) at the commanded A, P (kg/s)
  int shooting_iterations = 0;
  std::vector<double> time;    // one steady period, samples_per_period points from 0 (s)
  std::vector<double> thrust;  // instantaneous thrust (N)
  std::vector<double> angle;   // paddle angle γ relative to the thrust line (rad)

  // "converged: mean thrust 0.221 N after 3 shooting iterations"
  std::string brief_report() const;
};

// Commanded γ_d = (A/2) sin(2πt/P) on a hip held fixed in water moving at `speed` (m/s) towards
// the paddle along the thrust line (0: stagnant water). amplitude A (rad, full sweep) and period
// P (s) must be positive; throws floquet::InputError otherwise.
SinglePaddleThrust single_paddle_thrust(const VehicleParameters& parameters, double amplitude,
                                        double period, double speed,
                                        const SinglePaddleOptions& options = {});

// The general rig: γ_d = offset + (A/2) sin(2πt/P) with the hip moving through the water at
// `hip_velocity` (body x, z components, m/s). With the hip velocity not along the thrust line
// t̂(λ) = (sin λ, cos λ) the paddle also meets a cross-flow and its mean force has a component
// normal to t̂ (a hydrofoil's lift); mean_force holds both components. single_paddle_thrust is
// this rig at λ = 90° with the hip moving along t̂.
SinglePaddleThrust single_paddle_steady_state(const VehicleParameters& parameters, double amplitude,
                                              double period, double offset,
                                              const Eigen::Vector2d& hip_velocity,
                                              const SinglePaddleOptions& options = {});

}  // namespace aqua
