// Eigenvalues of a product of matrices without forming the product: periodic Hessenberg reduction
// and periodic QR (SLICOT MB03VD, MB03VY and the periodic QZ MB03BD). Eigenvalues are returned as
// logarithms computed from sums of logarithms of the diagonal blocks of the periodic Schur factors,
// so that products whose eigenvalues span far more than the double range (or whose formed product
// would lose the small eigenvalues to rounding) are resolved to high relative accuracy.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace floquet::linalg {

// λ = exp(log_modulus) · exp(i · argument), with the argument in (−π, π].
struct LogEigenvalue {
  double log_modulus = 0.0;
  double argument = 0.0;
  std::complex<double> log() const { return {log_modulus, argument}; }
  // exp(log()); may over- or underflow where log_modulus is beyond about ±709.
  std::complex<double> value() const;
};

struct PeriodicSchurOptions {
  // Also return the periodic Schur factors T_j and the orthogonal Z_j.
  bool compute_schur_factors = false;
};

struct PeriodicSchurResult {
  // One per eigenvalue, in the order of the diagonal of the Schur form (complex pairs adjacent,
  // positive argument first).
  std::vector<LogEigenvalue> eigenvalues;
  // With compute_schur_factors, in SLICOT's order (see periodic_schur()): Z[j]ᵀ A_j Z[j+1] = T[j],
  // Z[p] = Z[0]; T[0] quasi-upper-triangular, the others upper triangular. Z[0] is the Schur basis
  // of the whole product.
  std::vector<Eigen::MatrixXd> T;
  std::vector<Eigen::MatrixXd> Z;
};

// Eigenvalues of the product  factors[p−1] ⋯ factors[1] · factors[0]  (factors[0] acts first, as
// in a sequence of time steps) without forming it. All factors must be n×n and finite; p ≥ 1.
// Internally SLICOT's A_1 ⋯ A_p is used with A_j = factors[p−j]. Throws std::invalid_argument on
// bad shapes and LinalgError when the periodic QR iteration does not converge.
PeriodicSchurResult periodic_schur(const std::vector<Eigen::MatrixXd>& factors,
                                   const PeriodicSchurOptions& options = {});

}  // namespace floquet::linalg
