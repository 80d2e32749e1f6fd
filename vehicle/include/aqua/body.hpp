// The rigid-body part of the Aqua model (thesis §2.1, eqs. 2.1–2.9): kinematics and the
// Fossen-form equation of motion M ν̇ + C(ν)ν + D(ν)ν + g(η) = f.
#pragma once

#include <Eigen/Dense>

#include "aqua/params.hpp"

namespace aqua {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// J₁(η₂) of (2.4): body-frame linear velocity → inertial position rate (a rotation matrix).
Eigen::Matrix3d linear_velocity_transform(double phi, double theta, double psi);

// J₂(η₂) of (2.5): body rates (p, q, r) → Euler angle rates. Singular at θ = ±90°; throws
// floquet::NumericalError within 1e-9 rad of it.
Eigen::Matrix3d angular_velocity_transform(double phi, double theta);

// ṡ = J(η₂) ν, (2.3); eta = (X, Y, Z, φ, θ, ψ) (m, rad), nu = (u, v, w, p, q, r) (m/s, rad/s).
Vector6 kinematics(const Vector6& eta, const Vector6& nu);

// M of (2.7): rigid body plus added mass (diagonal).
Matrix6 mass_matrix(const BodyParameters& body);

// C(ν) of (2.9): rigid body plus added mass Coriolis and centripetal terms.
Matrix6 coriolis_matrix(const BodyParameters& body, const Vector6& nu);

// D(ν) of (2.8): diagonal quadratic damping (positive entries).
Matrix6 damping_matrix(const BodyParameters& body, const Vector6& nu);

// g(η) + b(η): gravity and buoyancy in the body frame (N, N m). Zero for the thesis's neutral
// vehicle with coincident centres.
Vector6 restoring_forces(const VehicleParameters& parameters, const Vector6& eta);

// ν̇ = M⁻¹ [f − C(ν)ν − D(ν)ν − g(η) − b(η)], with ν the velocity relative to the water.
Vector6 body_acceleration(const VehicleParameters& parameters, const Vector6& eta,
                          const Vector6& nu, const Vector6& force);

}  // namespace aqua
