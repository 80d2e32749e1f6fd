#include "floquet/linalg/product.hpp"

#include <sys/resource.h>

#include <cstddef>
#include <stdexcept>

#include "lapack_api.hpp"

namespace floquet::linalg {

bool detail::blas_product(std::ptrdiff_t m, std::ptrdiff_t n, std::ptrdiff_t k) {
  static const bool allowed = [] {
    rlimit limit{};
    return ::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
  }();
  return k > 0 &&
         static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k) >=
             blas_product_threshold &&
         allowed;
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
  if (!detail::blas_product(m, n, k)) {
    multiply_into<Eigen::MatrixXd>(A, B, C, alpha, beta);  // Eigen's product (product.hpp)
    return;
  }
  detail::lapack_api().dgemm(static_cast<int>(m), static_cast<int>(n), static_cast<int>(k), alpha,
                             A.data(), static_cast<int>(m), B.data(), static_cast<int>(k), beta,
                             C.data(), static_cast<int>(m));
}

}  // namespace floquet::linalg
