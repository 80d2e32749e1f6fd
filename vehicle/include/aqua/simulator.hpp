// Time simulation of the Aqua vehicle (thesis §2.3) with Boost.Odeint's Dormand–Prince 5(4)
// (adaptive, dense output), from commanded paddle motion or from a schedule that updates the
// commands (e.g. the reverse model of a force command). Deterministic: the same inputs give the
// same samples bit for bit.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aqua/gait.hpp"
#include "aqua/paddle.hpp"
#include "aqua/params.hpp"
#include "aqua/single_paddle.hpp"
#include "aqua/vehicle_dynamics.hpp"
#include "floquet/status.hpp"

namespace aqua {

struct SimulationOptions {
  double duration = 30.0;         // (s)
  double output_interval = 0.01;  // between trajectory samples (s)
  // The fast paddle model by default (Gauss–Legendre rigid part + flexible strips); it agrees
  // with the 100-strip model to 3e-5 in mean thrust, the 100-strip model's own midpoint error.
  PaddleModelOptions paddle = {PaddleQuadrature::gauss_legendre, 6, 2};
  MotorModel motor = MotorModel::pd_loop;
  Current current;
  double relative_tolerance = 1e-7;  // of the integrator (mean speed error ~3e-8 relative)
  double absolute_tolerance = 1e-9;
  int summary_samples_per_period = 64;  // for the steady-state means
  // Towing-tank mode: the body velocity ν stays at its initial value (η still follows it), so the
  // paddles work at a fixed steady speed; the summary's mean_force is then the period-mean force
  // the paddles produce at that speed.
  bool hold_velocity = false;
  // Called after each trajectory sample with its time and the duration (for a progress display);
  // empty: silent.
  std::function<void(double t, double duration)> progress;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct InitialConditions {
  Vector6 eta = Vector6::Zero();  // (X, Y, Z, φ, θ, ψ) (m, rad)
  Vector6 nu = Vector6::Zero();   // (u, v, w, p, q, r) (m/s, rad/s)
};

// Called at t = 0, interval, 2·interval, … with the state; returns the commands from then on
// (amplitude, period, offset; the phase is continued by the simulator so the motion stays
// smooth).
struct CommandSchedule {
  double interval = 0.5;  // (s)
  std::function<Gait(double t, const VehicleState& x)> update;
};

// Ideal-force mode (for controller debugging): f(t, x) (N, N m, body frame, as f of 2.6) applied
// directly to the body; no paddles (their angles stay at the forward offset and they produce no
// force). interval 0: f is evaluated at every model evaluation; > 0: f is sampled at t = 0,
// interval, 2·interval, … and held in between (like a controller's zero-order hold).
struct ForceSchedule {
  double interval = 0.0;  // (s)
  std::function<Vector6(double t, const VehicleState& x)> force;
};

struct TrajectorySample {
  double t = 0.0;
  VehicleState x{};                 // η, ν, paddle angles
  Vector6 force = Vector6::Zero();  // f on the body (N, N m)
};

struct MotionSummary {
  double mean_speed = 0.0;  // surge u averaged over whole paddle periods at the end (m/s)
  double window_start = 0.0, window_end = 0.0;  // the averaging window (s)
  int periods = 0;                              // whole periods in it
  double period = 0.0;                          // the paddle period used (s)
  double speed_drift = 0.0;  // |mean u over the window's last period − over its first| (m/s)
  Vector6 mean_velocity = Vector6::Zero();       // ν averaged over the window
  Vector6 velocity_amplitude = Vector6::Zero();  // half peak-to-peak of ν in the window
  Eigen::Vector3d angle_amplitude = Eigen::Vector3d::Zero();  // of (φ, θ, ψ) (rad)
  // f averaged over the window: at the summary samples (uniform in each period) in towing-tank
  // and ideal-force runs, else over the output samples in the window
  Vector6 mean_force = Vector6::Zero();
  double max_tip_deflection = 0.0;  // over all samples (rad)
};

struct SimulationResult : floquet::Outcome {
  std::vector<TrajectorySample> samples;  // every output_interval from 0 to duration
  MotionSummary summary;
  long long steps = 0;                            // accepted integrator steps
  long long evaluations = 0;                      // model evaluations
  std::vector<std::pair<double, Gait>> commands;  // the commands in force and when they began
  // status: converged (a failing integration throws); warnings: none yet.

  // "converged: 3001 samples, mean speed 0.452 m/s over 30 periods, 5210 steps"
  std::string brief_report() const;
};

// Throws floquet::InputError for bad options, commands or initial state; NumericalError if the
// integration fails (non-finite state, gimbal lock).
SimulationResult simulate(const VehicleParameters& parameters, const Gait& gait,
                          const InitialConditions& initial, const SimulationOptions& options = {});

SimulationResult simulate(const VehicleParameters& parameters, const CommandSchedule& schedule,
                          const InitialConditions& initial, const SimulationOptions& options = {});

// Ideal-force mode; samples' force is the applied f; `commands` holds the idle gait only.
SimulationResult simulate(const VehicleParameters& parameters, const ForceSchedule& force,
                          const InitialConditions& initial, const SimulationOptions& options = {});

// The trajectory as CSV: t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r then the six paddle angles
// (angle_<paddle>, rad) and Fx,Fy,Fz,Mx,My,Mz (N, N m).
std::string trajectory_csv(const SimulationResult& result);

}  // namespace aqua
