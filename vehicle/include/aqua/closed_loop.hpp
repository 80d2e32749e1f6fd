// The closed control loop of the thesis's Figure 4-1: every update_interval the controller reads
// the state and the reference and commands a body force f; the reverse model (§2.5, on the
// thrust map of the forward model) turns f into paddle amplitudes, periods and offsets at the
// measured surge speed; the simulator (§2.3) integrates the vehicle under those commands until the
// next update. In ideal-force mode f is applied straight to the body instead (for debugging a
// controller without the paddles' periodic thrust).
//
//   PaddleForceMap map(parameters);  // ~2 s; share it between runs
//   PidController pid(thesis_simulation_gains());
//   ClosedLoopResult r = run_closed_loop(parameters, map, pid, make_maneuver("surge-step", p));
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aqua/allocation.hpp"
#include "aqua/controllers/controller.hpp"
#include "aqua/maneuvers.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/simulator.hpp"
#include "floquet/status.hpp"

namespace aqua {

struct ClosedLoopOptions {
  double duration = 0.0;          // (s); 0: the maneuver's own
  double update_interval = 0.05;  // control update period (s), §4.1
  // W_P / W_A in (2.30): large, so the reverse model keeps the paddle period at P0 (§4.1.4; the
  // Floquet controller's gain table is valid at that period only). The force map works at its
  // own fixed period (P0), so this weight matters only to a period-varying reverse model.
  double period_weight_ratio = 1e6;
  bool ideal_force = false;  // f applied straight to the body (ForceSchedule), no paddles
  // The simulator's settings; its duration and current are replaced by the run's.
  SimulationOptions simulation;
  std::function<void(const std::string&)> progress;  // a line every simulated second; may be empty
  bool is_valid(std::string* why) const;             // false with "field: reason" in *why
};

// One control update: what the controller saw and what it commanded.
struct ControlUpdate {
  ControllerInput input;            // t, measured state, paddle phase, reference
  Vector6 force = Vector6::Zero();  // f the controller commanded (N, N m)
  Gait gait{};                      // the reverse model's commands (idle gait in ideal-force mode)
  // false when some paddle could not produce its force, or the allocation limited the yaw
  // moment (its thrust floor, allocation.hpp)
  bool realised = true;
  std::vector<double> diagnostics;  // the controller's diagnostics() at this update
};

struct ClosedLoopResult : floquet::Outcome {
  std::string controller;  // Controller::name()
  std::string maneuver;    // Maneuver::name
  std::vector<std::string> diagnostic_names;
  SimulationResult simulation;  // samples every simulation.output_interval
  std::vector<ControlUpdate> updates;
  // status: converged. A warning when the paddles could not produce the commanded force at some
  // updates ("... at 12 of 601 updates ..., first at t = 1.35 s: ..."): saturation is the
  // actuators' limit, part of the plant, and the run is still the vehicle's true response, so
  // it does not change the status (a controller that asks for more than the paddles give at a
  // step's first instants is not a failed run).
  // "converged: pid on surge-step, 30 s, 600 updates, final u 0.5003 m/s"
  std::string brief_report() const;
};

// Throws floquet::InputError for bad options, NumericalError when the simulation or a controller
// fails.
ClosedLoopResult run_closed_loop(const VehicleParameters& parameters, const PaddleForceMap& map,
                                 const Controller& controller, const Maneuver& maneuver,
                                 const ClosedLoopOptions& options = {});

// Ideal-force mode without a thrust map (options.ideal_force must be set: InputError otherwise).
ClosedLoopResult run_closed_loop(const VehicleParameters& parameters, const Controller& controller,
                                 const Maneuver& maneuver, const ClosedLoopOptions& options);

// The run as CSV, one row per simulation sample: the simulate columns
// t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r (SI, rad); the reference u_d,v_d,w_d,p_d,q_d,r_d,x_d,y_d,z_d,
// phi_d,theta_d,psi_d; the commanded f_X,f_Y,f_Z,f_K,f_M,f_N; per paddle A_<name>,P_<name>,
// lambda_<name> (rad, s, rad); then the controller's diagnostics by name. Commands and
// references are those of the latest update at or before the sample (zero-order hold).
std::string closed_loop_csv(const ClosedLoopResult& result);

}  // namespace aqua
