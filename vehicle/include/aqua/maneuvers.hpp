// The reference maneuvers of the thesis's chapter 4 (§4.2 surge, roll and pitch trajectories,
// §4.3.4 the surge run in a current) and user references read from CSV. A maneuver is the
// desired motion s_d(t), v_d(t), v̇_d(t) (controller.hpp) plus the starting motion, the variable
// its settling is judged on, and any current it is flown in.
//
//   Maneuver m = make_maneuver("surge-step", default_parameters());
//   Reference r = m.reference(2.0);   // u_d = 0.5 m/s, x_d = ...
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "aqua/controllers/controller.hpp"
#include "aqua/params.hpp"
#include "aqua/simulator.hpp"

namespace aqua {

struct Maneuver {
  std::string name;           // "surge-step", or the file name for a CSV reference
  std::string description;    // one line, with its thesis figure
  double duration = 30.0;     // default run length (s)
  InitialConditions initial;  // the motion at t = 0 (e.g. u = 0.3 m/s for the surge step)
  // The desired motion at t (t in [0, duration]; held constant after it).
  std::function<Reference(double t)> reference;
  // The variable the settling metrics judge (a VehicleState index: state_index::u for surge,
  // roll or pitch for the attitude maneuvers), and the step it must settle after: from
  // step_from to step_to, so the 2 % band is 0.02 |step_to − step_from| around step_to.
  int tracked = 6;  // state_index::u
  double step_from = 0.0, step_to = 0.0;
  // The settling metrics look at [0, settle_window_end) only (the pitch pulses are judged on the
  // first pulse, [2, 7) s); infinity: the whole run.
  double settle_window_end = std::numeric_limits<double>::infinity();
  Current current;  // a disturbance (§4.3.4); none by default
};

// The named maneuvers, in the thesis's order: surge-step, surge-parabolic, surge-sine,
// roll-ramps, roll-sine, roll-step, pitch-pulses, pitch-sine, surge-current.
std::vector<std::string> maneuver_names();

// Throws floquet::InputError("", "--maneuver", ...) listing the names for an unknown one.
Maneuver make_maneuver(const std::string& name, const VehicleParameters& parameters);

// A reference from CSV: a header row naming the columns, then rows of numbers. Column `t` (s,
// increasing) is required; any of u_d, v_d, w_d, p_d, q_d, r_d (m/s, rad/s) and x_d, y_d, z_d,
// phi_d, theta_d, psi_d (m, rad) may follow, the rest are zero. Between rows the reference is
// interpolated linearly; positions left out are integrated from the velocities through the
// kinematics (2.3) along the reference attitude, and v̇_d is the slope of v_d. The initial motion
// is the reference's at t = 0; the tracked variable is u. Throws floquet::InputError naming the
// file, the line and the column for malformed input.
Maneuver load_reference(const std::filesystem::path& csv);

}  // namespace aqua
