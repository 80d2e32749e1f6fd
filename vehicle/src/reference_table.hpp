// A desired motion tabulated on a fine uniform grid (private to the vehicle layer): the maneuvers
// and the CSV references define ν_d(t), v̇_d(t) and some entries of s_d(t); the entries they leave
// out are integrated once through the kinematics ṡ = J(η₂) ν (2.3), so the reference is
// kinematically consistent, and every later look-up is one linear interpolation (the closed loop
// asks for the reference at every update and every output sample).
#pragma once

#include <array>
#include <functional>

#include "aqua/controllers/controller.hpp"

namespace aqua::detail {

struct ReferenceDefinition {
  double duration = 0.0;                          // (s), > 0
  std::function<Vector6(double t)> velocity;      // ν_d(t), body frame (m/s, rad/s)
  std::function<Vector6(double t)> acceleration;  // v̇_d(t)
  // s_d(t): only the entries marked in `prescribed` are read; may be empty when none is.
  std::function<Vector6(double t)> position;
  std::array<bool, 6> prescribed{};
  Vector6 initial_position = Vector6::Zero();  // s_d(0) of the integrated entries
};

// (p, q, r) = J₂⁻¹(η₂) η̇₂, the inverse of (2.5) in closed form, for angles (φ, θ, ψ) and their
// rates.
Eigen::Vector3d body_rates(const Eigen::Vector3d& angles, const Eigen::Vector3d& rates);

// The grid step used for a reference of this duration: 1 ms, coarser for references longer than
// 100 s so that the table stays below 10⁵ cells (about 15 MB).
double reference_grid_step(double duration);

// Integrates the left-out entries of s_d by the classical Runge–Kutta method on the grid (exact
// for the straight or constant-attitude paths of the maneuvers up to rounding; O(h⁴) otherwise)
// and returns the look-up: s_d, v_d and v̇_d interpolated linearly between grid points (a jump is
// spread over one cell; between jumps the error is h²/8 times the second derivative). After the
// duration the reference coasts: the linear velocity and the attitude are held, the angular
// velocity and v̇_d are zero, and the position moves on along J₁(η₂(T)) (u, v, w)(T); before 0 it
// is the value at 0. Throws floquet::NumericalError when the attitude reaches pitch ±90°.
std::function<Reference(double t)> tabulate_reference(const ReferenceDefinition& definition);

}  // namespace aqua::detail
