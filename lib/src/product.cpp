#include "floquet/linalg/product.hpp"

#include <sys/resource.h>

#include <stdexcept>

#include "lapack_api.hpp"

namespace floquet::linalg {

bool detail::blas_products_allowed() {
  static const bool allowed = [] {
    rlimit limit{};
    return ::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
  }();
  return allowed;
}

void multiply_into(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C,
                   double alpha, double beta) {
  if (A.cols() != B.rows()) throw std::invalid_argument("multiply_into: inner dimensions differ");
  const Eigen::Index m = A.rows(), n = B.cols(), k = A.cols();
  if (beta == 0.0) {
    C.resize(m, n);
  } else if (C.rows() != m || C.cols() != n) {
    throw std::invalid_argument("multiply_into: C has the wrong size");
  }
  if (static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k) <
          blas_product_threshold ||
      k == 0 || !detail::blas_products_allowed()) {
    if (beta == 0.0) {
      C.noalias() = alpha * (A * B);
    } else {
      if (beta != 1.0) C *= beta;
      C.noalias() += alpha * (A * B);
    }
    return;  // the same as the template of product.hpp
  }
  detail::lapack_api().dgemm(static_cast<int>(m), static_cast<int>(n), static_cast<int>(k), alpha,
                             A.data(), static_cast<int>(m), B.data(), static_cast<int>(k), beta,
                             C.data(), static_cast<int>(m));
}

}  // namespace floquet::linalg
