#include "floquet/linalg/expm.hpp"

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace floquet::linalg {

Eigen::MatrixXd expm(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("expm: matrix is not square");
  return A.exp();
}

Eigen::MatrixXd PrecisionExpResult::value() const {
  Eigen::MatrixXd T = increment;
  T.diagonal().array() += 1.0;
  return T;
}

PrecisionExpResult precise_expm(const Eigen::MatrixXd& A, double tau,
                                const PrecisionExpOptions& options) {
  if (A.rows() != A.cols()) throw std::invalid_argument("precise_expm: matrix is not square");
  if (!std::isfinite(tau)) throw std::invalid_argument("precise_expm: tau is not finite");
  int halvings = options.halvings;
  if (halvings <= 0) {
    // Zhong's N = 20 is tuned for ‖Aτ‖ ≈ 1: keep the sub-step norm at or below 2^-20 for any norm.
    const double norm = (A * tau).cwiseAbs().colwise().sum().maxCoeff();
    halvings = 20;
    if (norm > 1.0) halvings += static_cast<int>(std::ceil(std::log2(norm)));
  }
  const Eigen::MatrixXd X = A * std::ldexp(tau, -halvings);
  const Eigen::MatrixXd X2 = X * X;
  // T_a = X + X² (I + X/3 + X²/12) / 2 = X + X²/2 + X³/6 + X⁴/24.
  Eigen::MatrixXd inner = X / 3.0 + X2 / 12.0;
  inner.diagonal().array() += 1.0;
  Eigen::MatrixXd Ta = X + 0.5 * (X2 * inner);
  for (int i = 0; i < halvings; ++i)
    Ta = 2.0 * Ta + Ta * Ta;
  return PrecisionExpResult{std::move(Ta), halvings};
}

}  // namespace floquet::linalg
