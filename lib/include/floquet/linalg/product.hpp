// Dense matrix products for the stepping loops: C = α A B + β C through OpenBLAS's dgemm when the
// matrices are large enough for its kernels to win, Eigen's own GEMM below that.
//
//   Eigen::MatrixXd C;
//   floquet::linalg::multiply_into(A, B, C);             // C = A B
//   floquet::linalg::multiply_into(A, B, C, -0.5, 1.0);  // C -= 0.5 A B
//
// Why: Eigen's GEMM is compiled for the baseline x86-64 instruction set (SSE2) of a portable
// build, while OpenBLAS picks the kernels of the CPU it runs on at load time (AVX2/FMA on current
// machines). The choice depends on
// the sizes alone, so a run's results do not depend on the thread count. In the command-line
// programs OpenBLAS runs single-threaded (the stepping loops are parallel over steps instead).
#pragma once

#include <Eigen/Dense>

namespace floquet::linalg {

// The smallest m·n·k (of an m×k times k×n product) that goes to dgemm: 16³. From there on
// OpenBLAS is 1.5–4× faster on one thread (n = 16 … 400, docs/ARCHITECTURE.md, "Products").
inline constexpr double blas_product_threshold = 16.0 * 16.0 * 16.0;

// C = alpha · A · B + beta · C (C is resized when beta = 0). C must not alias A or B.
// Throws std::invalid_argument when the inner dimensions or C's size (beta ≠ 0) do not match.
void multiply_into(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C,
                   double alpha = 1.0, double beta = 0.0);

// The same for fixed-size matrices (Eigen's product): lets code written for any matrix type
// (the step rules' formulas, the exponential) call one name.
template <class Matrix>
void multiply_into(const Matrix& A, const Matrix& B, Matrix& C, double alpha = 1.0,
                   double beta = 0.0) {
  if (beta == 0.0) {
    C.noalias() = alpha * (A * B);
    return;
  }
  if (beta != 1.0) C *= beta;
  C.noalias() += alpha * (A * B);
}

}  // namespace floquet::linalg
