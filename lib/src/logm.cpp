#include "floquet/linalg/logm.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "floquet/linalg/errors.hpp"

namespace floquet::linalg {

Eigen::MatrixXd logm(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols()) throw std::invalid_argument("logm: matrix is not square");
  if (!M.allFinite()) throw std::invalid_argument("logm: matrix has non-finite entries");
  const Eigen::VectorXcd lambda = M.eigenvalues();
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    const double tiny = 1e-14 * scale;
    if (std::abs(lambda[i]) <= tiny * 1e-2)
      throw NoRealLogarithm("logm: matrix is singular (eigenvalue 0), no logarithm exists");
    if (lambda[i].real() < 0.0 && std::abs(lambda[i].imag()) <= tiny) {
      char value[32];
      std::snprintf(value, sizeof value, "%.6g", lambda[i].real());
      throw NoRealLogarithm(std::string("logm: eigenvalue on the negative real axis (") + value +
                            "), no real principal logarithm exists");
    }
  }
  // Eigen works in complex Schur form for real input and returns the real part; for matrices
  // without eigenvalues on the closed negative axis the principal logarithm is real, so the
  // discarded imaginary part is rounding only.
  return M.log();
}

}  // namespace floquet::linalg
