#include "floquet/implicit_sparse_monodromy.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <thread>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/linalg/errors.hpp"
#include "step_count.hpp"

namespace floquet {
namespace {

// Radau IIA, three stages (Hairer & Wanner II, Table IV.5.6): nodes c and the matrix a.
const double root6 = std::sqrt(6.0);
const double radau_c[3] = {(4.0 - root6) / 10.0, (4.0 + root6) / 10.0, 1.0};
const double radau_a[3][3] = {
    {(88.0 - 7.0 * root6) / 360.0, (296.0 - 169.0 * root6) / 1800.0, (-2.0 + 3.0 * root6) / 225.0},
    {(296.0 + 169.0 * root6) / 1800.0, (88.0 + 7.0 * root6) / 360.0, (-2.0 - 3.0 * root6) / 225.0},
    {(16.0 - root6) / 36.0, (16.0 + root6) / 36.0, 1.0 / 9.0}};

// Other steps' factors may fill in more than the first one's (partial pivoting): a margin.
constexpr double fill_margin = 1.25;

}  // namespace

ImplicitSparseMonodromy::ImplicitSparseMonodromy(const SparsePeriodicMatrix& A, int steps,
                                                 const ImplicitMonodromyOptions& options)
    : A_(&A), steps_(steps), h_(A.period() / std::max(steps, 1)) {
  detail::require_step_count(A, steps);
  if (options.threads < 1)
    throw InputError("", "threads", "must be at least 1, got " + std::to_string(options.threads));
  const Eigen::Index n = A.rows();
  // KLU indexes with int: the stage matrix's 3n rows and 9(nnz + n) entries must fit.
  if (9 * (A.nonzeros() + n) >= Eigen::Index{std::numeric_limits<int>::max()})
    throw InputError("", "A",
                     "too large for the implicit route (its 3n × 3n stage matrix would have " +
                         std::to_string(9 * (A.nonzeros() + n)) +
                         " entries, beyond the int indices of the sparse LU)");

  // The pattern of A ∪ I, row by row: (row, column, index of A's value or −1).
  const SparseRowMatrix a0 = A.at(0.0);
  struct Entry {
    int row, column, source;
  };
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(a0.nonZeros() + n));
  for (int r = 0; r < n; ++r) {
    bool has_diagonal = false;
    for (int p = a0.outerIndexPtr()[r]; p < a0.outerIndexPtr()[r + 1]; ++p) {
      entries.push_back({r, a0.innerIndexPtr()[p], p});
      has_diagonal = has_diagonal || a0.innerIndexPtr()[p] == r;
    }
    if (!has_diagonal) entries.push_back({r, r, -1});
  }
  // Every block of the stage matrix on that pattern; each triplet's value is its id + 1, so that
  // the compressed matrix tells where each id went.
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(9 * entries.size());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (std::size_t e = 0; e < entries.size(); ++e)
        triplets.emplace_back(static_cast<int>(i * n + entries[e].row),
                              static_cast<int>(j * n + entries[e].column),
                              static_cast<double>((3 * i + j) * entries.size() + e + 1));
  pattern_.resize(3 * n, 3 * n);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();
  const auto stored = static_cast<std::size_t>(pattern_.nonZeros());
  block_.resize(stored);
  source_.resize(stored);
  diagonal_.resize(stored);
  for (std::size_t p = 0; p < stored; ++p) {
    const auto id = static_cast<std::size_t>(pattern_.valuePtr()[p]) - 1;
    const Entry& entry = entries[id % entries.size()];
    block_[p] = static_cast<int>(id / entries.size());
    source_[p] = entry.source;
    diagonal_[p] = entry.row == entry.column;
  }
  analysis_ = std::make_shared<const linalg::SparseLuAnalysis>(pattern_);

  std::unique_ptr<linalg::SparseLu> first = factor(0);
  factor_entries_ = first->factor_entries();
  const double kept_bytes = fill_margin * static_cast<double>(first->bytes()) * steps;
  if (kept_bytes > static_cast<double>(options.kept_factor_bytes)) return;
  factors_.resize(static_cast<std::size_t>(steps));
  factors_[0] = std::move(first);
  // Each step's factorization is independent of the others: thread w takes steps w + 1, w + 1 +
  // threads, …
  const int threads = std::min(options.threads, steps);
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
  {
    std::vector<std::jthread> workers;
    for (int w = 0; w < threads; ++w)
      workers.emplace_back([&, w] {
        try {
          for (int k = 1 + w; k < steps; k += threads)
            factors_[k] = factor(k);
        } catch (...) {
          failures[w] = std::current_exception();  // rethrown as it was, below
        }
      });
  }
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

void ImplicitSparseMonodromy::stage_matrix(int k, linalg::SparseColumnMatrix& M) const {
  // The last node is the step's end, where a piecewise-constant A jumps to its next piece: a
  // piece is constant over its steps, so there every node takes it from the step's middle.
  // (A piecewise-constant matrix is therefore evaluated once per step, not once per node.)
  const bool piecewise = A_->pieces() > 0;
  SparseRowMatrix at_node[3];
  for (int j = 0; j < (piecewise ? 1 : 3); ++j)
    at_node[j] = A_->at((k + (piecewise ? 0.5 : radau_c[j])) * h_);
  const double* node_values[3];
  for (int j = 0; j < 3; ++j)
    node_values[j] = at_node[piecewise ? 0 : j].valuePtr();
  double* values = M.valuePtr();
  for (std::size_t p = 0; p < block_.size(); ++p) {
    const int i = block_[p] / 3, j = block_[p] % 3;
    const double a = source_[p] >= 0 ? node_values[j][source_[p]] : 0.0;
    values[p] = (i == j && diagonal_[p] ? 1.0 : 0.0) - h_ * radau_a[i][j] * a;
  }
}

std::unique_ptr<linalg::SparseLu> ImplicitSparseMonodromy::factor(int k) const {
  linalg::SparseColumnMatrix M = pattern_;
  stage_matrix(k, M);
  try {
    return std::make_unique<linalg::SparseLu>(analysis_, M);
  } catch (const linalg::LinalgError& e) {
    throw NumericalError("the implicit step " + std::to_string(k) + " of " +
                         std::to_string(steps_) + " (h = " + format_number(h_) +
                         " s) cannot be solved: " + e.what() + " (try more steps)");
  }
}

SparseMonodromyWork ImplicitSparseMonodromy::apply(Eigen::Ref<Eigen::MatrixXd> X) const {
  const Eigen::Index n = A_->rows();
  if (X.rows() != n)
    throw InputError("", "X",
                     "expected " + std::to_string(n) + " rows, got " + std::to_string(X.rows()));
  SparseMonodromyWork work;
  Eigen::MatrixXd stages(3 * n, X.cols());
  for (int k = 0; k < steps_; ++k) {
    for (int i = 0; i < 3; ++i)
      stages.middleRows(i * n, n) = X;
    std::unique_ptr<linalg::SparseLu> fresh;
    if (factors_.empty()) {
      fresh = factor(k);
      ++work.factorizations;
    }
    (fresh ? *fresh : *factors_[static_cast<std::size_t>(k)]).solve_in_place(stages);
    ++work.solves;
    X = stages.bottomRows(n);  // stiffly accurate: the new x is the last stage value
  }
  return work;
}

}  // namespace floquet
