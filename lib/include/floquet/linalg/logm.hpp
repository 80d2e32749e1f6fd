// Real matrix logarithm.
#pragma once

#include <Eigen/Dense>

namespace floquet::linalg {

// The principal real logarithm L of a real matrix M (exp(L) = M, eigenvalues of L with imaginary
// parts in (−π, π)). Computed by inverse scaling and squaring on the Schur form (Eigen's
// MatrixLogarithm). Throws floquet::linalg::NoRealLogarithm when M has an eigenvalue on the
// closed negative real axis (no real principal logarithm exists) or is singular.
Eigen::MatrixXd logm(const Eigen::MatrixXd& M);

}  // namespace floquet::linalg
