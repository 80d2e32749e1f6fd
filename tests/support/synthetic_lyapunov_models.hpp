// Synthetic test fixtures: two 12-state linear time-periodic models with exactly known Poincaré
// exponents, obtained by passing an LTI model through a periodic Lyapunov transformation. They are
// not a model of the Aqua vehicle (that is vehicle/, namespace aqua); their states are only named
// and sized like a vehicle linearization's. An LTI system z' = A_lti z (velocities u, v, w, p, q,
// r and positions X, Y, Z, φ, θ, ψ) is seen through a periodic Lyapunov transformation x = Q(t) z
// with Q(0) = Q(P) = I. Then A(t) = Q' Q⁻¹ + Q A_lti Q⁻¹ has the exponents eig(A_lti) and the
// monodromy exp(A_lti P).
//
// Used by the tests (tests/periodic), the benchmark (tools/bench/bench_monodromy) and the program
// that writes examples/models/synthetic-12-state*.yaml (examples/programs/make_synthetic_models).
//
// synthetic_periodic_matrix(): the shear Q(t) = I + ε sin(Ωt) N with N² = 0 (so
// Q⁻¹ = I − ε sin(Ωt) N):
//   A(t) = A_lti − (ε²/2) N A N + εΩ N cos Ωt + ε [N, A] sin Ωt + (ε²/2) N A N cos 2Ωt
// — a mean plus first and second harmonics of moderate size, as a paddle-driven linearization has.
//
// rotating_synthetic_periodic_matrix(): the rotation Q(t) = exp(Ω G t),
// G = R · blockdiag(J, J, J, 0) · Rᵀ, J = [[0, 1], [−1, 0]]; since G³ = −G,
// Q = I + sin(Ωt) G + (1 − cos Ωt) G² and
//   A(t) = Ω G + Q A_lti Qᵀ,
// dominated by the fast frame rotation ΩG (a rotor-like, harder case).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"

namespace floquet::testing {

inline constexpr double synthetic_period = 0.5;  // s

// The LTI system: damped, coupled body velocities; roll and pitch restoring; positions integrate
// the velocities (small-angle kinematics).
inline Eigen::MatrixXd synthetic_lti_matrix() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12);
  const double damping[6] = {-0.8, -1.2, -1.5, -3.0, -2.5, -1.8};
  for (int i = 0; i < 6; ++i)
    A(i, i) = damping[i];
  A(0, 2) = 0.15, A(2, 0) = -0.1;  // surge–heave coupling
  A(1, 5) = 0.3, A(5, 1) = -0.2;   // sway–yaw coupling
  A(3, 9) = -6.0;                  // roll restoring (p' ∝ −φ)
  A(4, 10) = -4.0;                 // pitch restoring (q' ∝ −θ)
  A(2, 4) = 0.25;                  // heave driven by pitch rate
  A(3, 1) = 0.4, A(1, 3) = -0.3;   // roll–sway coupling (both ways)
  A(4, 2) = 0.3;                   // pitch rate driven by heave
  for (int i = 0; i < 6; ++i)
    A(6 + i, i) = 1.0;  // X' = u, …, ψ' = r
  return A;
}

// A deterministic orthogonal R (QR of a fixed, well-mixed matrix).
inline Eigen::MatrixXd synthetic_mixing_rotation() {
  Eigen::MatrixXd M(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      M(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j * j) + (i == j ? 2.0 : 0.0);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.householderQ() * Eigen::MatrixXd::Identity(12, 12);
}

inline Eigen::MatrixXd synthetic_rotation_generator() {
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(12, 12);
  for (int k = 0; k < 3; ++k) {
    block(2 * k, 2 * k + 1) = 1.0;
    block(2 * k + 1, 2 * k) = -1.0;
  }
  const Eigen::MatrixXd R = synthetic_mixing_rotation();
  return R * block * R.transpose();
}

// Q(t) = exp(Ω G t) in closed form.
inline Eigen::MatrixXd synthetic_rotation(double t) {
  const double omega = 2.0 * std::numbers::pi / synthetic_period;
  const Eigen::MatrixXd G = synthetic_rotation_generator();
  return Eigen::MatrixXd::Identity(12, 12) + std::sin(omega * t) * G +
         (1.0 - std::cos(omega * t)) * (G * G);
}

// A(t) = Ω G + Q A_lti Qᵀ as an exact harmonic series (orders 1 and 2), obtained from 8 samples
// of the band-limited function (exact up to rounding).
inline PeriodicMatrix rotating_synthetic_periodic_matrix() {
  const double omega = 2.0 * std::numbers::pi / synthetic_period;
  const Eigen::MatrixXd G = synthetic_rotation_generator();
  const Eigen::MatrixXd A_lti = synthetic_lti_matrix();
  std::vector<Eigen::MatrixXd> samples;
  for (int j = 0; j < 8; ++j) {
    const Eigen::MatrixXd Q = synthetic_rotation(synthetic_period * j / 8.0);
    samples.push_back(omega * G + Q * A_lti * Q.transpose());
  }
  const PeriodicMatrix fit = PeriodicMatrix::sampled(synthetic_period, samples);
  auto clean = [](Eigen::MatrixXd M) {
    for (Eigen::Index k = 0; k < M.size(); ++k)
      if (std::abs(M.data()[k]) < 1e-13) M.data()[k] = 0.0;
    return M;
  };
  std::vector<Harmonic> terms;
  for (const Harmonic& h : fit.harmonics())
    if (h.order <= 2) terms.push_back({h.order, clean(h.cos), clean(h.sin)});
  return PeriodicMatrix::harmonic(synthetic_period, clean(fit.constant_term()), terms);
}

inline constexpr double synthetic_shear_amplitude = 0.15;  // ε

// N = U S Vᵀ with U, V orthonormal column blocks of the mixing rotation, VᵀU = 0, so N² = 0.
inline Eigen::MatrixXd synthetic_shear_generator() {
  const Eigen::MatrixXd R = synthetic_mixing_rotation();
  Eigen::MatrixXd S(3, 3);
  S << 1.0, 0.5, -0.3, 0.2, -1.0, 0.4, 0.7, 0.1, 0.8;
  return R.leftCols(3) * S * R.middleCols(3, 3).transpose();
}

// The LTI input matrix: six generalized forces (surge, sway, heave, roll, pitch and yaw) acting on
// the velocities through an inverse mass matrix of moderate coupling.
inline Eigen::MatrixXd synthetic_lti_input_matrix() {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(12, 6);
  const double inverse_mass[6] = {0.5, 0.4, 0.45, 2.0, 1.5, 1.2};
  for (int i = 0; i < 6; ++i)
    B(i, i) = inverse_mass[i];
  B(0, 4) = 0.05, B(4, 0) = 0.05;    // surge–pitch coupling
  B(1, 3) = -0.08, B(3, 1) = -0.08;  // sway–roll coupling
  return B;
}

// B(t) = Q(t) B_lti = B_lti + ε sin(Ωt) N B_lti for the shear transformation.
inline PeriodicMatrix synthetic_input_matrix() {
  const Eigen::MatrixXd B = synthetic_lti_input_matrix();
  return PeriodicMatrix::harmonic(synthetic_period, B,
                                  {{1, Eigen::MatrixXd::Zero(12, 6),
                                    synthetic_shear_amplitude * synthetic_shear_generator() * B}});
}

inline PeriodicMatrix synthetic_periodic_matrix() {
  const double omega = 2.0 * std::numbers::pi / synthetic_period;
  const double eps = synthetic_shear_amplitude;
  const Eigen::MatrixXd A = synthetic_lti_matrix();
  const Eigen::MatrixXd N = synthetic_shear_generator();
  const Eigen::MatrixXd NAN_ = N * A * N;
  std::vector<Harmonic> terms{{1, eps * omega * N, eps * (N * A - A * N)},
                              {2, 0.5 * eps * eps * NAN_, Eigen::MatrixXd::Zero(12, 12)}};
  return PeriodicMatrix::harmonic(synthetic_period, A - 0.5 * eps * eps * NAN_, terms);
}

}  // namespace floquet::testing
