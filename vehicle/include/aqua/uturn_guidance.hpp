// Path following for the U-turn: a controller wrapper that, at every update, replaces the
// time-parameterised reference of make_uturn_maneuver by one taken at the point of the path
// nearest the vehicle, with the heading steered onto the path by a line-of-sight law.
//
// Why (a departure from §5.2, docs/uturn.md): the thesis's reference runs along the path in time
// and its PID tracks the position. Through our paddles the yaw moment is small (the allocation's
// thrust floor leaves about 0.13 N m at cruise), the vehicle falls behind the reference in the
// first quarter circle, and the position errors, rotated into a rolled body frame, then command
// metres' worth of heave and surge braking and roll the vehicle over (D = 10 m, R = 1 m,
// u = 0.4 m/s under the PID: roll 8 rad). Following the path from where the vehicle is keeps
// the reference reachable whatever the lag:
//   s*  = the arc length of the nearest path point (never more than `backtrack` behind the
//         last one, so that the two track lines cannot be confused),
//   ψ_los = ψ_path(s*) − atan(e / lookahead), e the signed distance left of the path; the PID
//         sees ψ_d = ψ + the error ψ_los − ψ limited to max_heading_error, and the turn rate
//         u κ(s*) + (ψ_los − ψ) / turn_time_constant limited to max_turn_rate;
//   u_d = the speed profile at s*, φ_d = the bank profile of §5.2 at s* (its time at u_in),
//   s_d = (x, y)(s*), z_d = θ_d = 0; (p, q, r)_d from the bank rate and that turn rate (2.5);
//   the inner controller sees u_d raised by speed_integral_rate ∫(u_d − u) dt: the projection
//   keeps the along-track error at zero, so without it nothing builds the thrust the drag
//   needs, and the PID's K_d e_u alone flew the D = 6 m semicircle at 0.437 m/s for 0.5.
//
//   PidController pid(uturn_pid_gains());
//   UturnGuidance guided(pid, design);
//   ClosedLoopResult run = run_closed_loop(parameters, map, guided,
//   make_uturn_maneuver(design).maneuver);
#pragma once

#include <string>
#include <vector>

#include "aqua/controllers/controller.hpp"
#include "aqua/controllers/pid.hpp"
#include "aqua/uturn.hpp"

namespace aqua {

struct UturnGuidanceOptions {
  double lookahead = 1.0;  // Δ of the line-of-sight law (m), > 0
  double backtrack = 0.5;  // how far behind the last projection the next may fall (m), >= 0
  // The heading loop: the PID sees at most this heading error (rad), and a yaw-rate reference
  // of the path's u κ plus the error over `turn_time_constant`, capped at `max_turn_rate`, so
  // that a heading change
  // larger than the paddles can turn through at once neither saturates the yaw loop nor
  // overshoots (the paddles turn the vehicle at about 0.2 rad/s, uturn.md).
  double max_heading_error = 0.3;   // (rad), > 0
  double turn_time_constant = 2.0;  // (s), > 0
  double max_turn_rate = 0.2;       // (rad/s), > 0
  // The speed loop: the inner controller sees u_d + speed_integral_rate ∫(u_d − u) dt (the
  // boost held within ±max_speed_boost), so that a controller without a surge integral (the
  // PID of uturn_pid_gains, whose along-track position error the projection keeps at zero)
  // still reaches u_d against the drag. 0 turns it off.
  double speed_integral_rate = 0.3;  // (1/s), >= 0
  double max_speed_boost = 0.3;      // (m/s), >= 0
  bool is_valid(std::string* why) const;
};

// The arc length s of the path point nearest (x, y) among those with s >= s_min (the path of
// uturn_path_point: first track line, quarter circle, straight, quarter circle, second line).
double uturn_path_projection(double distance, double radius, double x, double y, double s_min);

// The U-turn reference at arc length s for a vehicle at (x, y) heading ψ.
Reference uturn_guided_reference(const UturnDesign& design, const UturnOptions& options,
                                 const UturnGuidanceOptions& guidance, double s, double x, double y,
                                 double heading);

// The PID of §5.3 "tuned specifically for this maneuver", for our vehicle: the default gains
// (aqua_model_gains) without the horizontal position terms (K_p, K_I on x and y: the guidance
// keeps the along-track error at zero, and the cross-track error, which the paddles cannot act
// on sideways, is steered out through the heading), the yaw K_d and K_p × 15 (1.05 N m s/rad and
// N m/rad, three times Table 4-2's) and no yaw integral: the paddles' yaw moment saturates
// through most of a turn, and the integral of the heading error then winds up and swings the
// vehicle past the heading (D = 10 m, R = 5 m: never settled with K_I, 32.2 s without; uturn.md).
PidGains uturn_pid_gains();

class UturnGuidance final : public Controller {
 public:
  // `inner` must outlive this object. Throws floquet::InputError for an invalid design or
  // options.
  UturnGuidance(const Controller& inner, const UturnDesign& design,
                const UturnOptions& options = {}, const UturnGuidanceOptions& guidance = {});
  std::string name() const override { return inner_.name(); }
  // The inner controller's state, then s* of the last update and the speed integral (m).
  ControllerState initial_state(const ControllerInput& first) const override;
  Vector6 update(const ControllerInput& input, double dt, ControllerState& state) const override;
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics(const ControllerState& state) const override;

 private:
  ControllerInput guided(const ControllerInput& input, double& s) const;
  double advance_speed_integral(double integral, double error, double dt) const;
  const Controller& inner_;
  UturnDesign design_;
  UturnOptions options_;
  UturnGuidanceOptions guidance_;
};

}  // namespace aqua
