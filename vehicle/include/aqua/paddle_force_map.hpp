// The forward paddle model's period-mean force VECTOR on the body, F(A, λ, U): one paddle
// oscillating with full sweep A about offset λ at the period P, its hip moving forward through
// the water at U (the straight swim). It extends ThrustMap (thrust along t̂(λ) at the axial speed
// U sin λ only) by the cross-flow U cos λ: a paddle whose offset is not 90° meets the stream at
// an angle and works as a hydrofoil, with a mean force normal to t̂ that is much larger than
// the oscillation's thrust (at 0.5 m/s, 17° off the cruise offset gives ~1.5 N of normal force
// per paddle against ~0.05 N of thrust). The thesis's reverse model (§2.5, 2.27) assumes the
// force lies along t̂; inverting F instead lets the reverse model realise heave, roll and pitch
// commands on our forward model (docs/aqua-model.md §4.3).
//
//   PaddleForceMap map(parameters);                            // ~3000 steady states, ~2 s
//   Eigen::Vector2d f = map.mean_force(0.4, 1.45, 0.5);        // (F_x, F_z) in N
//   PaddleForceSolution s = map.solve({0.17, 0.05}, 0.5);      // (A, λ) giving that force
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "aqua/params.hpp"
#include "aqua/single_paddle.hpp"
#include "aqua/thrust_map.hpp"

namespace aqua {

struct PaddleForceMapOptions {
  int amplitude_nodes = 12;     // A over [amplitude_min, limits.amplitude_max] (rad, full sweep)
  double amplitude_min = 0.02;  // the smallest sweep (rad): below it the paddle is as if still
  int offset_nodes = 36;        // λ over [0, 2π), periodic (rad)
  int speed_nodes = 7;          // forward speed U over [speed_min, speed_max] (m/s)
  double speed_min = -0.2;
  double speed_max = 1.0;
  double period = 0.0;  // P (s); 0: the parameters' P0
  SinglePaddleOptions paddle = ThrustMapOptions::default_paddle();
  int threads = 0;  // node computations in parallel; 0: the hardware's cores (same result)
  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// One paddle's motion for a requested mean force.
struct PaddleForceSolution {
  double amplitude = 0.0;                              // A (rad, full sweep)
  double offset = 0.0;                                 // λ (rad, in (−π, π])
  Eigen::Vector2d achieved = Eigen::Vector2d::Zero();  // F(A, λ, U) (N)
  double residual = 0.0;                               // ‖achieved − requested‖ (N)
  bool reached = false;  // residual within 1e-3 (1 + ‖request‖) N; else the closest force
  int iterations = 0;    // Levenberg–Marquardt steps from this solution's start (accepted or not)
};

class PaddleForceMap {
 public:
  // Throws floquet::InputError for bad options, NumericalError if a steady state is not found.
  explicit PaddleForceMap(const VehicleParameters& parameters,
                          const PaddleForceMapOptions& options = {});

  // Interpolated period-mean (F_x, F_z) on the body (N); A and U are clamped to the table.
  Eigen::Vector2d mean_force(double amplitude, double offset, double forward_speed) const;

  // (A, λ) whose mean force is `force` at forward speed U: Levenberg–Marquardt on the
  // interpolant from the best offset (2° scan) and from λ = 90° at every amplitude node up to
  // peak_amplitude(U), and
  // from λ = atan2(f_x, f_z), the sweep kept below peak_amplitude(U);
  // of the solutions that reach the force, the one nearest the preferred amplitude A0 ((2.30)
  // at the fixed period); when none does, the closest force within the amplitude limits.
  PaddleForceSolution solve(const Eigen::Vector2d& force, double forward_speed) const;

  // The sweep beyond which the thrust at the cruise offset (λ = 90°) falls again (rad); solve()
  // keeps to amplitudes below it.
  double peak_amplitude(double forward_speed) const;

  double period() const { return period_; }
  double amplitude_max() const { return amplitude_max_; }
  int node_count() const { return static_cast<int>(forces_.size()); }

 private:
  // The table interpolated to one forward speed (paddle_force_map.cpp): solve() evaluates the
  // interpolant thousands of times at one speed, and on the slice each evaluation takes 16
  // nodes, or 4 at a node amplitude, instead of 64.
  class SpeedSlice;
  SpeedSlice slice(double forward_speed) const;
  double peak_amplitude(const SpeedSlice& slice) const;
  Eigen::Vector2d node(int k_amplitude, int k_offset, int k_speed) const;
  PaddleForceSolution refine(const SpeedSlice& slice, const Eigen::Vector2d& force,
                             double amplitude, double offset, double ceiling) const;

  int n_amplitude_ = 0, n_offset_ = 0, n_speed_ = 0;
  double amplitude_min_ = 0.0, amplitude_max_ = 0.0;
  double speed_min_ = 0.0, speed_max_ = 0.0;
  double period_ = 0.0;
  double preferred_amplitude_ = 0.0;  // A0 of (2.30)
  std::vector<Eigen::Vector2d>
      forces_;  // index (k_speed · n_offset + k_offset) · n_amplitude + k_A
};

}  // namespace aqua
