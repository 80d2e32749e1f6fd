// How well a closed-loop run tracked its maneuver (thesis Table 4-3 and §4.3.4): settling time as
// MATLAB's lsiminfo defines it (the last time the response leaves the 2 % band) applied to the
// period-averaged tracked variable, overshoot, tracking errors, the largest force, and for a run
// with a current its peak deviation and recovery time.
#pragma once

#include <optional>
#include <string>

#include "aqua/closed_loop.hpp"
#include "aqua/maneuvers.hpp"

namespace aqua {

struct TrackingMetrics {
  // The first time after which the one-period moving average of the tracked variable stays
  // within 0.02 |step_to − step_from| of step_to to the end of the run, or of the maneuver's
  // settle window (s, from t = 0 as lsiminfo counts, not from the step); nullopt if it never
  // settles (or the maneuver has no step).
  std::optional<double> settling_time;
  // largest excursion of the averaged variable past step_to, % of the step (in the settle window)
  double overshoot = 0.0;
  double rms_error = 0.0;    // RMS of (averaged tracked variable − its reference) over the run
  double final_error = 0.0;  // averaged tracked variable − reference at the end
  double max_force = 0.0;    // largest ‖f_translational‖ commanded (N)
  double max_heading_error = 0.0;  // largest |ψ − ψ_d| (rad)
  // With a current: the largest |averaged tracked − reference| after the current starts, and the
  // time after the current ends until the averaged variable is back within the 2 % band
  // (relative to |step_to| when the maneuver has no step); nullopt otherwise.
  std::optional<double> peak_deviation;
  std::optional<double> recovery_time;
};

// The averaging period is the paddle period of the run's first update (P0 in the thesis's runs),
// else the simulation summary's period; 0 when neither is known (no averaging).
TrackingMetrics tracking_metrics(const ClosedLoopResult& run, const Maneuver& maneuver);
// With the averaging period given (s; 0: the raw samples). Throws floquet::InputError for a run
// without samples or a tracked index outside 0…11.
TrackingMetrics tracking_metrics(const ClosedLoopResult& run, const Maneuver& maneuver,
                                 double averaging_period);

}  // namespace aqua
