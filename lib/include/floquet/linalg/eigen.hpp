// Dense eigen-decomposition and real Schur form through LAPACK (dgeev, dgees).
#pragma once

#include <Eigen/Dense>

namespace floquet::linalg {

struct EigenDecomposition {
  Eigen::VectorXcd values;   // eigenvalues, in LAPACK's order (conjugate pairs adjacent)
  Eigen::MatrixXcd vectors;  // right eigenvectors, columns of unit 2-norm: A V = V diag(values)
  double vector_condition = 0.0;  // 2-norm condition number of V (∞ when V is singular)
};

// Eigenvalues and right eigenvectors of a real square matrix (LAPACK dgeev, with balancing).
// Throws LinalgError if the QR algorithm fails.
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A);

// Eigenvalues only (LAPACK dgeev without vectors).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A);

struct RealSchur {
  Eigen::MatrixXd T;        // quasi-upper-triangular; 2x2 diagonal blocks hold complex pairs
  Eigen::MatrixXd Z;        // orthogonal: A = Z T Zᵀ
  Eigen::VectorXcd values;  // eigenvalues in the order of T's diagonal
};

// Real Schur form A = Z T Zᵀ (LAPACK dgees, no ordering). Throws LinalgError on failure.
RealSchur real_schur(const Eigen::MatrixXd& A);

}  // namespace floquet::linalg
