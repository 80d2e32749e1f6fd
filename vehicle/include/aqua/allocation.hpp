// The reverse model (thesis §2.5): body force/moment command → per-paddle thrust and offset
// (minimum-norm allocation, 2.25–2.27) → amplitude and period (the constrained minimisation 2.30,
// solved numerically) under either the forward model's own mean thrust (a ThrustMap: what the
// simulator realises) or the thesis's speed-corrected closed-form law (2.29).
#pragma once

#include <array>
#include <string>

#include <Eigen/Dense>

#include "aqua/body.hpp"
#include "aqua/gait.hpp"
#include "aqua/paddle_force_map.hpp"
#include "aqua/params.hpp"
#include "aqua/thrust_map.hpp"
#include "floquet/status.hpp"

namespace aqua {

using PaddleForces = Eigen::Matrix<double, 12, 1>;  // (f_x1 … f_x6, f_z1 … f_z6) (N)

// A of (2.25): f = A f_p for forces f_p applied at the hips (row 2, F_y, is zero: the paddles
// cannot push sideways).
Eigen::Matrix<double, 6, 12> allocation_matrix(const VehicleParameters& parameters);

struct ForceAllocation {
  Vector6 command = Vector6::Zero();  // f of (2.26): F_y turned into yaw, M_z + k F_y (N, N m)
  // The minimum-norm f_p with A f_p = command, its yaw part scaled by yaw_scale.
  PaddleForces paddle_forces = PaddleForces::Zero();
  Vector6 achieved = Vector6::Zero();  // A f_p
  double residual = 0.0;               // ‖A f_p − command‖ / max(1, ‖command‖)
  // The share of the yaw moment M_z + k F_y realised (1 unless the thrust floor limited it).
  double yaw_scale = 1.0;
};

// Minimum-norm allocation (H = I in 2.25) after the lateral-force conversion (2.26), with one
// departure: when F_x > 0, the yaw moment's part of the solution is scaled down (yaw_scale < 1)
// as far as needed to keep every paddle's forward force f_x at least
// gait.min_thrust_share · F_x / 6 (or its force without the yaw moment, if that is lower). The
// thesis's allocation lowers the thrust of one side for a yaw moment until, at cruise thrust, a
// paddle turns backwards (λ ≈ −90°), and the flipping paddles roll the vehicle over
// (docs/aqua-model.md §4.4). F_x, F_z, M_x and M_y are kept exactly. The yaw moment allowed
// vanishes as F_x → 0⁺ (no forward thrust to share); the limit is off for F_x <= 0, where a yaw
// moment needs a backward paddle anyway.
// Throws floquet::InputError for non-finite forces.
ForceAllocation allocate_forces(const VehicleParameters& parameters, const Vector6& force);

enum class PaddleMotionStatus {
  optimal,   // interior minimiser of (2.30)
  at_limit,  // the minimiser lies on an amplitude or period limit
  idle,      // no thrust requested: the paddle is held still
  fallback   // no (A, P) within the limits produces the thrust: (A₀, P₀) returned
};
const char* to_string(PaddleMotionStatus status);

struct PaddleMotion {
  double thrust = 0.0;          // requested T (N)
  double offset = 0.0;          // λ = atan2(f_x, f_z) (rad)
  double axial_speed = 0.0;     // the hip's speed along the thrust line used in (2.29) (m/s)
  double amplitude = 0.0;       // A, full sweep (rad)
  double period = 0.0;          // P (s)
  double mass_flow_rate = 0.0;  // ρ A_f v_in at (A, P) (kg/s)
  // Law: within the 0.75–2.35 kg/s where (2.21) was fitted; map: the axial speed is inside the
  // map's table.
  bool in_fit_range = false;
  PaddleMotionStatus status = PaddleMotionStatus::optimal;
  std::string reason;  // for fallback: why no solution exists
};

// (A, P) minimising W_A (A − A₀)² + W_P (P − P₀)² subject to T = K1 ρ A_f (v_in − u) + K2 and the
// parameters' limits. Throws floquet::InputError for a negative or non-finite thrust or speed.
PaddleMotion solve_paddle_motion(const VehicleParameters& parameters, double thrust,
                                 double axial_speed);

// The same minimisation on the constraint T = map.mean_thrust(A, P, u): the (A, P) the simulator's
// paddle model turns into the requested period-mean thrust. The minimum is found by a 32-point
// scan of P and golden-section refinement.
PaddleMotion solve_paddle_motion(const VehicleParameters& parameters, const ThrustMap& map,
                                 double thrust, double axial_speed);

// status: converged when every paddle realises its thrust; not_converged when some paddle fell
// back to (A₀, P₀), with one warning per such paddle ("paddle FL: <reason>").
struct ReverseSolution : floquet::Outcome {
  ForceAllocation allocation;
  std::array<PaddleMotion, paddle_count> paddles{};
  // "converged: allocation residual 1e-16, 6 paddles optimal"
  std::string brief_report() const;
  // The commands (phases from the parameters' gait).
  Gait gait(const VehicleParameters& parameters) const;
};

// The whole reverse model at surge speed U (m/s) under the thesis's law (2.29): paddle i sees
// U sin λ_i along its thrust line.
ReverseSolution reverse_model(const VehicleParameters& parameters, const Vector6& force,
                              double surge_speed);

// The reverse model that inverts the forward model (the map of its mean thrust): paddle i sees
// (1 − w) U sin λ_i along its thrust line (w the wake fraction, as in the simulator).
ReverseSolution reverse_model(const VehicleParameters& parameters, const ThrustMap& map,
                              const Vector6& force, double surge_speed);

// The reverse model that inverts the forward model's mean force VECTOR (PaddleForceMap, with the
// cross-flow a paddle meets when its offset is not 90°): after the allocation (2.25)–(2.26) each
// paddle's (f_x, f_z) is produced by the (A, λ) that the map says gives it at surge speed U, at
// the map's period (P0: the thesis's large W_P, §4.1.4). λ is then not atan2(f_x, f_z) (2.27):
// at speed most of a heave or pitch force comes from the paddle's incidence to the stream.
// status not_converged, with a warning per paddle, when a force is beyond reach (the paddle then
// gives the closest force it can).
ReverseSolution reverse_model(const VehicleParameters& parameters, const PaddleForceMap& map,
                              const Vector6& force, double surge_speed);

}  // namespace aqua
