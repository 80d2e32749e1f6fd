#include "floquet/linalg/eigen.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "floquet/linalg/errors.hpp"
#include "lapack_api.hpp"

namespace floquet::linalg {
namespace {

void require_square_finite(const Eigen::MatrixXd& A, const char* who) {
  if (A.rows() != A.cols())
    throw std::invalid_argument(std::string(who) + ": matrix is not square");
  if (!A.allFinite())
    throw std::invalid_argument(std::string(who) + ": matrix has non-finite entries");
}

// LAPACK returns complex pairs as consecutive real columns (re, im); expand to complex columns.
Eigen::MatrixXcd expand_real_eigenvectors(const Eigen::MatrixXd& vr, const Eigen::VectorXd& wi) {
  const Eigen::Index n = vr.rows();
  Eigen::MatrixXcd V(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (wi[j] == 0.0) {
      V.col(j) = vr.col(j).cast<std::complex<double>>();
    } else if (wi[j] > 0.0 && j + 1 < n) {
      for (Eigen::Index i = 0; i < n; ++i) {
        V(i, j) = {vr(i, j), vr(i, j + 1)};
        V(i, j + 1) = {vr(i, j), -vr(i, j + 1)};
      }
      ++j;
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double norm = V.col(j).norm();
    if (norm > 0.0) V.col(j) /= norm;
  }
  return V;
}

}  // namespace

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A) {
  require_square_finite(A, "eigen_decomposition");
  const int n = static_cast<int>(A.rows());
  EigenDecomposition result;
  if (n == 0) return result;
  Eigen::MatrixXd a = A;
  Eigen::VectorXd wr(n), wi(n);
  Eigen::MatrixXd vr(n, n);
  double vl_dummy = 0.0;
  const int info = detail::lapack_api().dgeev('N', 'V', n, a.data(), n, wr.data(), wi.data(),
                                              &vl_dummy, 1, vr.data(), n);
  if (info != 0)
    throw LinalgError("eigen_decomposition: LAPACK dgeev failed (info = " + std::to_string(info) +
                      ")");
  result.values.resize(n);
  for (int i = 0; i < n; ++i)
    result.values[i] = {wr[i], wi[i]};
  result.vectors = expand_real_eigenvectors(vr, wi);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(result.vectors);
  const double smallest = svd.singularValues().minCoeff();
  result.vector_condition = smallest > 0.0 ? svd.singularValues().maxCoeff() / smallest
                                           : std::numeric_limits<double>::infinity();
  return result;
}

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A) {
  require_square_finite(A, "eigenvalues");
  const int n = static_cast<int>(A.rows());
  Eigen::VectorXcd values(n);
  if (n == 0) return values;
  Eigen::MatrixXd a = A;
  Eigen::VectorXd wr(n), wi(n);
  double dummy = 0.0;
  const int info = detail::lapack_api().dgeev('N', 'N', n, a.data(), n, wr.data(), wi.data(),
                                              &dummy, 1, &dummy, 1);
  if (info != 0)
    throw LinalgError("eigenvalues: LAPACK dgeev failed (info = " + std::to_string(info) + ")");
  for (int i = 0; i < n; ++i)
    values[i] = {wr[i], wi[i]};
  return values;
}

RealSchur real_schur(const Eigen::MatrixXd& A) {
  require_square_finite(A, "real_schur");
  const int n = static_cast<int>(A.rows());
  RealSchur result;
  result.T = A;
  result.Z.resize(n, n);
  result.values.resize(n);
  if (n == 0) return result;
  Eigen::VectorXd wr(n), wi(n);
  const int info = detail::lapack_api().dgees('V', n, result.T.data(), n, wr.data(), wi.data(),
                                              result.Z.data(), n);
  if (info != 0)
    throw LinalgError("real_schur: LAPACK dgees failed (info = " + std::to_string(info) + ")");
  for (int i = 0; i < n; ++i)
    result.values[i] = {wr[i], wi[i]};
  return result;
}

}  // namespace floquet::linalg
