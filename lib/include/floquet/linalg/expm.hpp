// Matrix exponential: Padé scaling-and-squaring (the default) and Zhong's precise-integration
// 2^N algorithm with increment storage (for fidelity to the Cai–Gu–Zhong single-pass method and as
// an independent cross-check).
#pragma once

#include <Eigen/Dense>

namespace floquet::linalg {

// exp(A) by scaling and squaring with a Padé approximant of degree 3, 5, 7, 9 or 13 (Higham 2005,
// the algorithm Eigen's MatrixExponential also implements), the degrees below 13 chosen from the
// norms of A's formed powers, ‖A^k‖₁^{1/k}, as Al-Mohy & Higham (2009) do, with upper bounds where
// they estimate. Accurate to a few ulps of ‖exp(A)‖ for well-behaved A.
Eigen::MatrixXd expm(const Eigen::MatrixXd& A);

// Scratch storage for expm_into(); reusing one across calls of the same size allocates nothing.
template <class Matrix>
struct BasicExpmWorkspace {
  Matrix A2, A4, A6, U, V, T;
  Eigen::PartialPivLU<Matrix> lu;
  Eigen::VectorXi pivots;  // of LAPACK's dgesv, which solves the Padé system from n = 16 on
  // Every matrix at n×n, as expm_into() would size them for an exponential of that size (A4 and
  // A6 from degree 5 and 7 on).
  void resize(Eigen::Index n) {
    for (Matrix* m : {&A2, &A4, &A6, &U, &V, &T})
      m->resize(n, n);
  }
};
using ExpmWorkspace = BasicExpmWorkspace<Eigen::MatrixXd>;
// Fixed-size scratch (N = 2, 3, 4): small problems skip the heap and the dynamic-size kernels.
template <int N>
using FixedExpmWorkspace = BasicExpmWorkspace<Eigen::Matrix<double, N, N>>;

struct ExpmInfo {
  int pade_degree = 0;  // 3, 5, 7, 9 or 13
  int squarings = 0;    // s in exp(A) = (r(A / 2^s))^(2^s)
};

// The same algorithm as expm(), writing into `result` (A and result must not alias).
ExpmInfo expm_into(const Eigen::MatrixXd& A, Eigen::MatrixXd& result, ExpmWorkspace& workspace);
// The same on fixed-size matrices, N = 2, 3, 4 (instantiated in expm.cpp).
template <int N>
ExpmInfo expm_into(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& result,
                   FixedExpmWorkspace<N>& workspace);

struct PrecisionExpOptions {
  // Number of halvings N (τ is split into 2^N sub-steps). 0 chooses N from ‖Aτ‖₁ so that the
  // sub-step norm is below 2^-20 (Zhong's N = 20 for ‖Aτ‖ ≤ 1, more for larger norms).
  int halvings = 0;
};

struct PrecisionExpResult {
  Eigen::MatrixXd increment;  // T − I, kept separately: it carries the digits that I + T_a loses
  int halvings = 0;           // the N actually used
  Eigen::MatrixXd value() const;  // T = I + increment
};

// exp(A τ) by Zhong's 2^N precise-integration algorithm: 4th-order Taylor start on A τ / 2^N for
// the increment T_a = e^X − I, then N times T_a ← 2 T_a + T_a², adding I only at the end.
// τ is a duration (s) when A is in 1/s.
PrecisionExpResult precise_expm(const Eigen::MatrixXd& A, double tau,
                                const PrecisionExpOptions& options = {});

}  // namespace floquet::linalg
