// The U-turn of the thesis's chapter 5: the path between two parallel track lines a distance D
// apart (Fig. 5-1: a quarter circle of radius R, a straight of D − 2R, a quarter circle; its
// length is (5.1)), the reference a controller flies along it (§5.2: the speed u_in in the turns,
// the bank φ_in, the heading tangent to the path, z_d = θ_d = 0), the bounds (5.3) and the
// settling time the optimization minimises (§5.4, (5.2)), with its lower bound T_min (5.5).
//
//   const UturnDesign design{.distance = 10.0, .radius = 1.0, .speed = 0.4, .bank = 0.0};
//   const Maneuver m = make_uturn_maneuver(design);         // the reference, from x = −lead_in
//   const ClosedLoopResult run = run_closed_loop(parameters, map, pid, m);
//   const UturnSettling s = uturn_settling(run.simulation.samples, design);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aqua/maneuvers.hpp"
#include "aqua/simulator.hpp"

namespace aqua {

// The decision variables of (5.3) and the track-line separation.
struct UturnDesign {
  double distance = 10.0;                 // D (m), > 0
  double radius = 1.0;                    // R_in (m), in [0.05, D/2]
  double speed = 0.5;                     // u_in (m/s), in [0.3, 0.6]
  double bank = 0.0;                      // φ_in (rad), in [0, π/2]
  bool is_valid(std::string* why) const;  // false with "radius: reason" in *why
};

// (5.1): S = D + (π − 2) R, the length from the first turn's start to the second turn's end.
double uturn_path_length(double distance, double radius);

// (5.5): T_min = D / 0.6, the time at the upper speed bound on a path of zero radius (s).
double uturn_minimum_time(double distance);

// A point of the path at arc length s from the first turn's start (s < 0: the first track line,
// heading along +x towards the origin; s > S: the second track line, y = D, heading −x).
struct UturnPathPoint {
  double x = 0.0, y = 0.0;  // (m), earth frame; the turn goes towards +y
  double heading = 0.0;     // ψ, tangent to the path (rad): 0 before, π after
  double curvature = 0.0;   // dψ/ds (1/m): 1/R on the quarter circles, 0 elsewhere
};
UturnPathPoint uturn_path_point(double distance, double radius, double s);

struct UturnOptions {
  double lead_in = 2.0;  // (m) of the first track line before the turn; the run starts there
  // After the turn the reference runs on along the second track line until x = −(x_end + R) m.
  double x_end = 8.0;
  // The speed on the straight between the turns when u_in is below it: ramped up over the first
  // quarter of the straight and down over its last quarter (Fig. 5-3: "the desired speed is
  // increased during the straight part"; for u_in >= 0.5 m/s it stays constant).
  double straight_speed = 0.5;
  double bank_rate = 0.8;  // the bank's largest rate (rad/s): the thesis's 45.8°/s
  bool is_valid(std::string* why) const;
};

// u_d at arc length s (m/s): u_in, raised on the straight between the turns to
// options.straight_speed (linear ramps over its first and last quarter) when u_in is below it.
double uturn_reference_speed(const UturnDesign& design, const UturnOptions& options, double s);

// The reference of §5.2 along the path: u_d(s), the bank φ_d(t) rising at bank_rate from the
// first turn's start to φ_in, held to the second turn's end and returned to 0 at the same rate,
// ψ_d the path's heading, z_d = θ_d = 0; body rates p = φ̇, q = ψ̇ sin φ, r = ψ̇ cos φ (2.5 at
// θ = 0). The run starts level at (x, y) = (−lead_in, 0), heading 0, with u = u_in; tracked
// variable u. `turn_start` is when the reference reaches the first turn. Throws
// floquet::InputError for an invalid design or options.
struct UturnManeuver {
  Maneuver maneuver;
  double turn_start = 0.0;  // (s)
};
UturnManeuver make_uturn_maneuver(const UturnDesign& design, const UturnOptions& options = {});

// §5.4: the settling time of a flown U-turn. N₅ is the first sample after turn_start at which
// x <= −5 m on the far side (y > D/2). Going back in time from it, the RMS of the
// lateral error y − D over [t, t(N₅)] grows as the window takes in the turn; the maneuver is
// settled from the latest t at which that RMS reaches `fraction` · D, and the settling time is
// that t minus turn_start. Departure from (5.2): the thesis writes E = (1/n) √Σ (y − D)² over the
// last n samples, which is the RMS divided by √n and so depends on the sampling rate; we use the
// RMS over time (the samples' linear interpolant, integrated exactly).
struct UturnSettlingOptions {
  double fraction = 0.015;  // of D (the thesis's 1.5 %)
  double x_settled = -5.0;  // x at N₅ (m)
  // A departure: the run counts as settled only if it was settled at least this long before
  // N₅, i.e. the RMS over the last `minimum_hold` seconds is within the limit. Without it a
  // vehicle that crosses the far line at x = −5 m at a steep angle is "settled" just before N₅
  // (the RMS over a short enough window tends to |y − D| at N₅). (s), >= 0
  double minimum_hold = 2.0;
  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};
struct UturnSettling {
  // (s) from the turn's start; nullopt when x_settled is never reached, or when it is reached
  // with |y − D| above the limit (the RMS over a window ending at N₅ tends to |y − D| at N₅),
  // or settled less than minimum_hold before N₅.
  std::optional<double> settling_time;
  bool reached = false;            // x_settled reached on the far side
  double time_at_x_settled = 0.0;  // t(N₅) (s), when reached
  double lateral_error = 0.0;      // y − D at N₅ (m), when reached
  double hold_rms = 0.0;  // the RMS of y − D over [t(N₅) − minimum_hold, t(N₅)] (m), when reached
  double final_rms = 0.0;  // the RMS of y − D over the whole [turn_start, t(N₅)]
};
// Throws floquet::InputError for invalid options.
UturnSettling uturn_settling(const std::vector<TrajectorySample>& samples, double distance,
                             double turn_start, const UturnSettlingOptions& options = {});

}  // namespace aqua
