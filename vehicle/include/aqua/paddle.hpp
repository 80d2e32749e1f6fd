// The forward paddle model (thesis §2.2, eqs. 2.10–2.20, with the errata of docs/aqua-model.md):
// strip-theory lift and drag on a tapered paddle whose outer strips bend as a cantilever, in the
// flow made of the self-induced inflow, the vehicle's motion and the paddle's own rotation, plus
// the motor PD loop that sets the paddle's actual motion.
//
// Geometry (body x–z plane, rotation about the hip axis ∥ y): the paddle angle θ = λ + γ is
// measured like the offset λ; the thrust line is t̂(λ) = (sin λ, cos λ) in (x, z), and the paddle
// points from hip to tip along −t̂(θ), like a fish tail. θ increases with a rotation about +y.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "aqua/params.hpp"

namespace aqua {

enum class PaddleQuadrature {
  elements,       // the thesis's n_elements equal strips (midpoint rule), n_rigid of them rigid
  gauss_legendre  // the rigid part by Gauss–Legendre quadrature, the flexible strips kept
};

// How the hip's motion through the water enters the paddle's flow.
enum class HipFlow {
  // The whole hip velocity (body velocity + ω × r): a paddle whose offset is not along the
  // stream meets a cross-flow and works as a fin (lift normal to its thrust line).
  full,
  // The thesis's model (§2.2, 2.28): only the hip velocity's component along the thrust line
  // t̂(λ) (the "u" in v_in − u); the paddle sees no cross-flow.
  axial
};

struct PaddleModelOptions {
  PaddleQuadrature quadrature = PaddleQuadrature::elements;
  int gauss_points = 6;  // nodes on the rigid part in gauss_legendre mode (converged by 5)
  // Load evaluations of the flexible tip: 1 = no bending (a rigid paddle); 2 = the tip bent by
  // the first pass's loads (the default; the bending is < 0.5°, a third pass changes the thrust
  // by < 1e-6 relative); …
  int flexible_passes = 2;
  HipFlow hip_flow = HipFlow::full;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

// The flow a paddle sees (body frame, x–z components).
struct PaddleFlow {
  Eigen::Vector2d hip_velocity = Eigen::Vector2d::Zero();  // hip velocity relative to water (m/s)
  double body_pitch_rate = 0.0;                            // q (rad/s)
  double inflow = 0.0;  // self-induced inflow speed, along −t̂(λ) (m/s)
};

struct PaddleLoad {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // (F_x, F_z) the paddle puts on the body (N)
  double hip_moment = 0.0;  // hydrodynamic moment on the paddle about its hip, about +y (N m)
  Eigen::Vector2d force_rate_derivative = Eigen::Vector2d::Zero();  // ∂force/∂θ̇ (N s)
  double hip_moment_rate_derivative = 0.0;                          // ∂hip_moment/∂θ̇ (N m s)
  // (the derivatives hold the bending fixed: its share is ~1e-4 of the flexible strips')
  double thrust = 0.0;          // force · t̂(λ) (N)
  double side_force = 0.0;      // force · n̂(λ), n̂ = (cos λ, −sin λ) (N)
  double tip_deflection = 0.0;  // largest |ζ| on the flexible part (rad)
};

// The paddle's actual rate under the motor loop τ = k_d(θ̇_d − θ̇) + k_p(θ_d − θ) with the
// inertia-free paddle of §2.2 (motor torque balances the hydrodynamic moment).
struct MotorSolution {
  double rate = 0.0;    // θ̇ relative to the body (rad/s)
  double torque = 0.0;  // motor torque on the paddle, about +y (N m)
  PaddleLoad load;      // at that rate
  int iterations = 0;   // Newton iterations
};

class PaddleModel {
 public:
  PaddleModel(const PaddleParameters& paddle, double rho, const PaddleModelOptions& options = {});

  // Load at paddle angle θ (rad) and rate θ̇ (rad/s, relative to the body) for offset λ (rad).
  PaddleLoad load(double offset, double angle, double angle_rate, const PaddleFlow& flow) const;

  // Solves the motor loop for θ̇ at angle θ, commanded θ_d and θ̇_d (torque balance to ~1e-8 N m).
  // Throws floquet::NumericalError if Newton's method does not converge (it takes 2 steps).
  MotorSolution solve_motor(double offset, double angle, double commanded_angle,
                            double commanded_rate, const PaddleFlow& flow) const;

  // Self-induced inflow (2.20) for period P (s), times the inflow factor (m/s).
  double inflow_velocity(double period) const;

  int station_count() const { return static_cast<int>(stations_.size()); }
  const PaddleParameters& parameters() const { return paddle_; }

 private:
  struct Station {
    double x;              // distance from the hip along the paddle (m)
    double half_rho_area;  // ½ ρ S (kg/m)
    bool flexible;
  };
  struct Angles {
    double sin_offset, cos_offset, sin_angle, cos_angle;
  };
  PaddleLoad load(const Angles& angles, double angle_rate, const PaddleFlow& flow) const;
  void bending_slopes(const double* H, double* zeta) const;

  PaddleParameters paddle_;
  PaddleModelOptions options_;
  std::vector<Station> stations_;
  std::size_t first_flexible_ = 0;
  double x_rigid_end_ = 0.0;  // x₉₀ of (2.13)
};

}  // namespace aqua
