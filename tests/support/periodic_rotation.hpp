// P(t) = V · blockdiag(rot(ω_j t)) · Vᵀ: an orthogonal periodic transformation (ω_j multiples of
// 2π/period) that carries an LTI problem to an LTP one with a known answer, and its derivative
// P' = V · blockdiag(ω_j rot'(ω_j t)) · Vᵀ. rot(θ) = [cos θ, sin θ; −sin θ, cos θ], the rotation
// of PeriodicMatrixEquations.jl's test; an odd last state is not rotated.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

namespace floquet::testing {

struct PeriodicRotation {
  Eigen::MatrixXd V;
  std::vector<double> rates;  // ω_j (rad/s), one per 2×2 block

  Eigen::MatrixXd value(double t, bool derivative) const {
    const Eigen::Index n = V.rows();
    Eigen::MatrixXd D = Eigen::MatrixXd::Identity(n, n);
    if (derivative) D.setZero();
    for (std::size_t j = 0; j < rates.size(); ++j) {
      const double w = rates[j], c = std::cos(w * t), s = std::sin(w * t);
      const auto i = static_cast<Eigen::Index>(2 * j);
      if (derivative)
        D.block(i, i, 2, 2) << -w * s, w * c, -w * c, -w * s;
      else
        D.block(i, i, 2, 2) << c, s, -s, c;
    }
    return V * D * V.transpose();
  }
};

// A random LTI LQR problem of n states and m inputs (A ~ N(0, 1/n), B ~ N(0, 1), Q = CᵀC/n +
// 0.1 I, R = DᵀD + I), with a random orthogonal V and the rates 1, 2, … (× 2π/period) per 2×2
// block: rotated by `rotation`, a periodic problem whose Riccati solution is P X_lti Pᵀ. Seeded:
// the same problem for the test of the solver and for its benchmark.
struct RandomLqrProblem {
  Eigen::MatrixXd A, B, Q, R;
  PeriodicRotation rotation;
};

inline RandomLqrProblem random_lqr_problem(int n, int m, unsigned seed, double period) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> normal;
  auto random = [&](int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        M(i, j) = normal(engine);
    return M;
  };
  RandomLqrProblem c;
  c.A = random(n, n) / std::sqrt(static_cast<double>(n));
  c.B = random(n, m);
  const Eigen::MatrixXd C = random(n, n);
  c.Q = C.transpose() * C / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd D = random(m, m);
  c.R = D.transpose() * D + Eigen::MatrixXd::Identity(m, m);
  c.rotation.V = Eigen::HouseholderQR<Eigen::MatrixXd>(random(n, n)).householderQ();
  for (int j = 0; j < n / 2; ++j)
    c.rotation.rates.push_back(2.0 * 3.141592653589793238 / period * (j + 1));
  return c;
}

}  // namespace floquet::testing
