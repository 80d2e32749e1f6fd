// Test systems with exactly known Floquet structure, built from an LTI system z' = A_lti z by a
// periodic Lyapunov transformation x = Q(t) z, Q(t) = exp(Ω G t) with G³ = −G (so Q is
// P-periodic, Q(0) = I and Q(t) = I + sin(Ωt) G + (1 − cos Ωt) G²). Then
// A(t) = Ω G + Q A_lti Qᵀ, the monodromy is exp(A_lti P), and the exponents are eig(A_lti).
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"

namespace floquet::testing {

// G = R J Rᵀ with J the rotation generator in the first `planes` coordinate planes.
inline Eigen::MatrixXd rotation_generator(const Eigen::MatrixXd& R, int planes) {
  const Eigen::Index n = R.rows();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < planes; ++k) {
    J(2 * k, 2 * k + 1) = 1.0;
    J(2 * k + 1, 2 * k) = -1.0;
  }
  return R * J * R.transpose();
}

inline Eigen::MatrixXd lyapunov_transformed_at(const Eigen::MatrixXd& A_lti,
                                               const Eigen::MatrixXd& G, double P, double t) {
  const double w = 2.0 * std::numbers::pi / P;
  const Eigen::Index n = A_lti.rows();
  const Eigen::MatrixXd Q =
      Eigen::MatrixXd::Identity(n, n) + std::sin(w * t) * G + (1.0 - std::cos(w * t)) * (G * G);
  return w * G + Q * A_lti * Q.transpose();
}

// The transformed system as trigonometric samples (8 samples resolve its order-2 content exactly).
inline PeriodicMatrix lyapunov_transformed(const Eigen::MatrixXd& A_lti, const Eigen::MatrixXd& G,
                                           double P) {
  std::vector<Eigen::MatrixXd> samples;
  for (int j = 0; j < 8; ++j)
    samples.push_back(lyapunov_transformed_at(A_lti, G, P, P * j / 8.0));
  return PeriodicMatrix::sampled(P, samples, Interpolation::trigonometric);
}

}  // namespace floquet::testing
