// P(t) = V · blockdiag(rot(ω_j t)) · Vᵀ: an orthogonal periodic transformation (ω_j multiples of
// 2π/period) that carries an LTI problem to an LTP one with a known answer, and its derivative
// P' = V · blockdiag(ω_j rot'(ω_j t)) · Vᵀ. rot(θ) = [cos θ, sin θ; −sin θ, cos θ], the rotation
// of PeriodicMatrixEquations.jl's test; an odd last state is not rotated.
#pragma once

#include <cmath>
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

}  // namespace floquet::testing
