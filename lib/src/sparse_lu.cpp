#include "floquet/linalg/sparse_lu.hpp"

#include <klu.h>

#include <algorithm>
#include <string>

#include "floquet/linalg/errors.hpp"

namespace floquet::linalg {
namespace {

std::string klu_reason(int status) {
  switch (status) {
    case KLU_SINGULAR:
      return "the matrix is numerically singular (a zero pivot)";
    case KLU_OUT_OF_MEMORY:
      return "out of memory";
    case KLU_INVALID:
      return "invalid input";
    case KLU_TOO_LARGE:
      return "the matrix is too large for int indices";
    default:
      return "status " + std::to_string(status);
  }
}

klu_common defaults() {
  klu_common common;
  klu_defaults(&common);
  return common;
}

}  // namespace

SparseLuAnalysis::SparseLuAnalysis(const SparseColumnMatrix& pattern)
    : rows_(pattern.rows()), nonzeros_(pattern.nonZeros()) {
  if (pattern.rows() != pattern.cols() || pattern.rows() == 0)
    throw LinalgError("sparse LU: the matrix must be square and non-empty, got " +
                      std::to_string(pattern.rows()) + "×" + std::to_string(pattern.cols()));
  if (!pattern.isCompressed()) throw LinalgError("sparse LU: the matrix must be compressed");
  outer_ = Eigen::Map<const Eigen::VectorXi>(pattern.outerIndexPtr(), pattern.cols() + 1);
  inner_ = Eigen::Map<const Eigen::VectorXi>(pattern.innerIndexPtr(), pattern.nonZeros());
  klu_common common = defaults();
  symbolic_ = klu_analyze(static_cast<int>(rows_), outer_.data(), inner_.data(), &common);
  if (!symbolic_) throw LinalgError("sparse LU (KLU analysis): " + klu_reason(common.status));
}

SparseLuAnalysis::~SparseLuAnalysis() {
  klu_common common = defaults();
  auto* symbolic = static_cast<klu_symbolic*>(symbolic_);
  klu_free_symbolic(&symbolic, &common);
}

bool SparseLuAnalysis::matches(const SparseColumnMatrix& M) const {
  return M.isCompressed() && M.rows() == rows_ && M.cols() == rows_ && M.nonZeros() == nonzeros_ &&
         std::equal(outer_.data(), outer_.data() + outer_.size(), M.outerIndexPtr()) &&
         std::equal(inner_.data(), inner_.data() + inner_.size(), M.innerIndexPtr());
}

SparseLu::SparseLu(std::shared_ptr<const SparseLuAnalysis> analysis, const SparseColumnMatrix& M)
    : analysis_(std::move(analysis)) {
  if (!analysis_ || !analysis_->matches(M))
    throw LinalgError("sparse LU: the matrix is not on the analysed pattern");
  const Eigen::Map<const Eigen::VectorXd> values(M.valuePtr(), M.nonZeros());
  if (!values.allFinite()) throw LinalgError("sparse LU: the matrix has non-finite entries");
  klu_common common = defaults();
  auto* symbolic = static_cast<klu_symbolic*>(analysis_->symbolic_);
  // KLU takes non-const arrays but does not write them.
  klu_numeric* numeric =
      klu_factor(const_cast<int*>(M.outerIndexPtr()), const_cast<int*>(M.innerIndexPtr()),
                 const_cast<double*>(M.valuePtr()), symbolic, &common);
  if (!numeric || common.status != KLU_OK) {
    if (numeric) klu_free_numeric(&numeric, &common);
    throw LinalgError("sparse LU (KLU factorization): " + klu_reason(common.status));
  }
  numeric_ = numeric;
  // L and U of the diagonal blocks of the block triangular form, and the entries off them.
  const auto lu = static_cast<std::size_t>(numeric->lnz) + static_cast<std::size_t>(numeric->unz);
  const auto off = static_cast<std::size_t>(numeric->nzoff);
  factor_entries_ = lu + off;
  bytes_ = 16 * lu + 12 * off + 40 * static_cast<std::size_t>(analysis_->rows()) +
           static_cast<std::size_t>(numeric->worksize);
  klu_rcond(symbolic, numeric, &common);
  pivot_ratio_ = common.rcond;
}

SparseLu::~SparseLu() {
  klu_common common = defaults();
  auto* numeric = static_cast<klu_numeric*>(numeric_);
  klu_free_numeric(&numeric, &common);
}

void SparseLu::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (B.rows() != analysis_->rows())
    throw LinalgError("sparse LU solve: expected " + std::to_string(analysis_->rows()) +
                      " rows, got " + std::to_string(B.rows()));
  if (B.cols() == 0) return;
  const std::lock_guard<std::mutex> lock(solving_);  // klu_solve uses the factor's workspace
  klu_common common = defaults();
  const int ok = klu_solve(static_cast<klu_symbolic*>(analysis_->symbolic_),
                           static_cast<klu_numeric*>(numeric_), static_cast<int>(B.outerStride()),
                           static_cast<int>(B.cols()), B.data(), &common);
  if (!ok) throw LinalgError("sparse LU solve (KLU): " + klu_reason(common.status));
}

}  // namespace floquet::linalg
