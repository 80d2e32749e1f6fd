// Parameters of the Aqua six-paddle vehicle model (thesis ch. 2; defaults and provenance in
// docs/aqua-model.md and examples/vehicle/aqua.yaml). SI units and radians throughout; Fossen's
// sign convention (hydrodynamic derivatives are negative).
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include <Eigen/Dense>

#include "floquet/constants.hpp"

namespace aqua {

// Paddle order used everywhere (arrays of six, CSV columns, allocation matrix columns).
inline constexpr int paddle_count = 6;
inline constexpr std::array<const char*, paddle_count> paddle_names = {
    "front_left", "front_right", "middle_left", "middle_right", "back_left", "back_right"};
// The two middle paddles (indices 2 and 3) are the ones the middle-off gait puts in antiphase.
inline constexpr bool is_middle_paddle(int i) {
  return i == 2 || i == 3;
}

struct BodyParameters {
  double mass = 12.39;                           // m (kg)
  double length = 0.66;                          // L (m)
  double width = 0.21;                           // B (m)
  double height = 0.13;                          // H (m)
  double Ixx = 0.063, Iyy = 0.150, Izz = 0.178;  // rigid-body inertia about the CG (kg m²)
  // Added mass (kg, kg m²), eq. (2.7).
  double Xu_dot = -1.37, Yv_dot = -14.4, Zw_dot = -32.2;
  double Lp_dot = -0.048, Mq_dot = -1.25, Nr_dot = -0.52;
  // Quadratic damping (N s²/m², N m s²), eq. (2.8).
  double Xu2 = -4.2, Yv2 = -55.0, Zw2 = -89.0, Lp2 = -0.05, Mq2 = -0.800, Nr2 = -0.50;
  // Hull lift in sideslip and yaw (hull_lift.hpp; not in the thesis, docs/aqua-model.md §5.1): the
  // sectional sway added mass shed at the stern, Yuv_lift = −a(x_lift) (kg/m, ≤ 0), and where
  // it is shed, x_lift (m, ≤ 0, on the body). 0 turns the term off (the thesis's model).
  double Yuv_lift = -21.8;
  double x_lift = -0.33;
  // Buoyancy minus weight (N); 0 = neutrally buoyant. With cb_offset = 0 (the thesis's
  // coincident centres) gravity and buoyancy cancel, as in §2.1.
  double net_buoyancy = 0.0;
  Eigen::Vector3d cb_offset = Eigen::Vector3d::Zero();  // centre of buoyancy − CG, body frame (m)
};

struct PaddleParameters {
  double length = 0.20;   // l (m)
  double w1 = 0.04;       // width at the hip (m)
  double w2 = 0.07;       // width at the tip (m)
  double CDmax = 1.11;    // CD = CDmax sin²α
  double CLmax = 1.2;     // CL = CLmax sin 2α
  double EI = 0.05;       // bending stiffness of the flexible tip (N m²)
  int n_elements = 100;   // strips of equal length (§2.2)
  int n_rigid = 90;       // strips from the hip that are rigid; the rest bend
  double K1 = 0.1963;     // thrust fit (2.21): T = K1 ρ A_f v_in + K2
  double K2 = -0.1554;    // (N)
  double motor_kd = 5.0;  // motor PD loop (N m s per rad/s), Table 2-3 "new"
  double motor_kp = 5.0;  // (N m per rad)
  // Self-induced inflow v_in = factor · (2.20 at P = 0.5 s) · (0.5 s / P)^exponent; factor 1 and
  // exponent 1 are (2.20) itself. Defaults calibrated on Table 2-2 (docs/aqua-model.md).
  double inflow_factor = 0.7;
  double inflow_period_exponent = 1.5;
  // Wake fraction w: the paddles work in the hull's boundary layer and wake and see (1 − w) of the
  // surge component of their hips' motion through the water (propeller-theory advance speed).
  double wake_fraction = 0.0;
};

struct GaitParameters {
  double delta_corners = 0.0;         // phase of the four corner paddles (rad), middle-off gait
  double delta_middle = floquet::pi;  // phase of the two middle paddles (rad)
  double A0 = 0.4;                    // preferred amplitude of the reverse model (rad, full sweep)
  double P0 = 0.5;                    // preferred period of the reverse model (s)
  double weight_amplitude = 1.0;      // W_A of (2.30) (1/rad²)
  double weight_period = 1.0;         // W_P of (2.30) (1/s²)
  double k_yaw_from_Fy = 1.0;         // k of (2.26) (m)
  // The allocation keeps every paddle's forward force at least this share of its part of a
  // positive F_x, F_x / 6, by limiting the yaw moment (not in the thesis: its minimum-norm
  // allocation turns a paddle backwards for a yaw command at low thrust; allocation.hpp). 0:
  // the thesis's minimum-norm allocation alone.
  double min_thrust_share = 0.25;
};

// What the motors can do; commands and reverse-model solutions outside are rejected.
struct PaddleLimits {
  double amplitude_max = 2.0943951023931953;  // full sweep (rad); 120°
  double period_min = 0.2;                    // (s)
  double period_max = 1.0;                    // (s)
};

struct VehicleParameters {
  double rho = 1000.0;    // water density (kg/m³)
  double gravity = 9.81;  // (m/s²)
  BodyParameters body;
  PaddleParameters paddle;
  // Hip positions relative to the CG, body frame (m), in paddle_names order.
  std::array<Eigen::Vector3d, paddle_count> hips = {
      Eigen::Vector3d(0.25, -0.185, 0.0),  Eigen::Vector3d(0.25, 0.185, 0.0),
      Eigen::Vector3d(0.00, -0.240, 0.0),  Eigen::Vector3d(0.00, 0.240, 0.0),
      Eigen::Vector3d(-0.25, -0.185, 0.0), Eigen::Vector3d(-0.25, 0.185, 0.0)};
  GaitParameters gait;
  PaddleLimits limits;
  std::string source = "built-in defaults";  // file name when loaded
};

// The compiled-in defaults (identical to examples/vehicle/aqua.yaml).
VehicleParameters default_parameters();

// Reads an `aqua-vehicle/1` YAML file. Keys left out keep their defaults; unknown keys, wrong
// types, non-finite numbers and physically impossible values throw floquet::InputError naming
// the file, the key path and the line.
VehicleParameters load_parameters(const std::filesystem::path& path);

// Parses the same format from text (`source` names it in errors).
VehicleParameters parse_parameters(const std::string& text, const std::string& source);

// Throws floquet::InputError (file = parameters.source) for impossible values: non-positive
// lengths, masses, inertias or densities, positive hydrodynamic derivatives, n_rigid > n_elements,
// a non-positive total mass or inertia once added mass is included, inconsistent limits.
void validate(const VehicleParameters& parameters);

}  // namespace aqua
