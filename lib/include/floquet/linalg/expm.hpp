// Matrix exponential: Padé scaling-and-squaring or, for moderate norms and sizes, the truncated
// Taylor series (the default chooses), and Zhong's precise-integration 2^N algorithm with increment
// storage (for fidelity to the Cai–Gu–Zhong single-pass method and as an independent cross-check).
#pragma once

#include <Eigen/Dense>

namespace floquet::linalg {

// exp(A) by scaling and squaring with a Padé approximant of degree 3, 5, 7, 9 or 13 (Higham 2005,
// the algorithm Eigen's MatrixExponential also implements), the degrees below 13 chosen from the
// norms of A's formed powers, ‖A^k‖₁^{1/k}, as Al-Mohy & Higham (2009) do, with upper bounds where
// they estimate. Accurate to a few ulps of ‖exp(A)‖ for well-behaved A.
//
// For dynamic sizes up to taylor_size_limit and ‖A^k‖₁^{1/k} small enough, the truncated Taylor
// series of degree 6, 9, 12, 16, 20, 25 or 30 instead, evaluated by Paterson–Stockmeyer in 3–9
// products, the degree from Al-Mohy & Higham (2011)'s backward-error bound (θ_m recomputed as
// their §3 defines it; lib/src/expm.cpp): the same backward error below the unit roundoff, without
// the Padé solve. That solve, a flop count of 4/3 product, took 14 products' time at n = 50, 8.5 at
// n = 100, 4.1 at n = 200 and 3.1 at n = 400 (OpenBLAS's Cooperlake kernels, one thread;
// docs/dense-performance.md).
Eigen::MatrixXd expm(const Eigen::MatrixXd& A);

// Which approximant expm_into() uses: `automatic` the Taylor series when the matrix is dynamic, at
// most taylor_size_limit in size and the degree 30 suffices, else Padé; `pade` always Padé;
// `taylor` the Taylor series whenever the degree 30 suffices (any size), else Padé.
enum class ExpmApproximant { automatic, pade, taylor };
// Above it the Padé solve costs about as much as the Taylor series' extra products (3.1 products
// at n = 400, 2.5 at n = 600, on this project's development machine).
inline constexpr Eigen::Index taylor_size_limit = 400;

// Scratch storage for expm_into(); reusing one across calls of the same size allocates nothing.
template <class Matrix>
struct BasicExpmWorkspace {
  Matrix A2, A4, A6, U, V, T;
  Matrix A3, A5;  // of the Taylor series
  Eigen::PartialPivLU<Matrix> lu;
  Eigen::VectorXi pivots;  // of LAPACK's dgesv, which solves the Padé system from n = 16 on
  // Every matrix an exponential of size n may need at n×n (A3 and A5, of the Taylor series, only
  // up to taylor_size_limit, where the automatic choice uses it), so that the calls allocate
  // nothing.
  void resize(Eigen::Index n) {
    for (Matrix* m : {&A2, &A4, &A6, &U, &V, &T})
      m->resize(n, n);
    if (n <= taylor_size_limit)
      for (Matrix* m : {&A3, &A5})
        m->resize(n, n);
  }
};
using ExpmWorkspace = BasicExpmWorkspace<Eigen::MatrixXd>;
// Fixed-size scratch (N = 2, 3, 4): small problems skip the heap and the dynamic-size kernels.
template <int N>
using FixedExpmWorkspace = BasicExpmWorkspace<Eigen::Matrix<double, N, N>>;

struct ExpmInfo {
  int pade_degree = 0;    // 3, 5, 7, 9 or 13; 0 when the Taylor series was used
  int taylor_degree = 0;  // 6, 9, 12, 16, 20, 25 or 30; 0 when a Padé approximant was used
  int squarings = 0;      // s in exp(A) = (r(A / 2^s))^(2^s) (Padé only)
};

// The same algorithm as expm(), writing into `result` (A and result must not alias).
ExpmInfo expm_into(const Eigen::MatrixXd& A, Eigen::MatrixXd& result, ExpmWorkspace& workspace,
                   ExpmApproximant approximant = ExpmApproximant::automatic);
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
