#include "floquet/linalg/expmv.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include <vector>
#include "floquet/linalg/errors.hpp"

namespace floquet::linalg {
namespace {

struct TermNorms {
  double term = 0.0, sum = 0.0;  // max |entry| of the new term and of the partial sum
};

// Rows [first, first + count) of one Taylor term: next = (τ/k)(G − μI) term, sum += next.
TermNorms term_rows(const SparseRowMatrix& G, double shift, double factor,
                    const Eigen::MatrixXd& term, Eigen::MatrixXd& next, Eigen::MatrixXd& sum,
                    Eigen::Index first, Eigen::Index count) {
  auto rows = next.middleRows(first, count);
  rows.noalias() = G.middleRows(first, count) * term;
  rows = factor * (rows - shift * term.middleRows(first, count));
  auto partial = sum.middleRows(first, count);
  partial += rows;
  TermNorms norms;
  if (count > 0 && rows.cols() > 0) {
    norms.term = rows.cwiseAbs().maxCoeff();
    norms.sum = partial.cwiseAbs().maxCoeff();
  }
  return norms;
}

// One term on `threads` contiguous row ranges of about equal nonzeros; the maxima combine in any
// order, and every row is formed by one thread in the same order, so the result does not depend
// on the count.
TermNorms next_term(const SparseRowMatrix& G, double shift, double factor, ExpmvWorkspace& w,
                    int threads) {
  const Eigen::Index n = G.rows();
  if (threads <= 1) return term_rows(G, shift, factor, w.term, w.next, w.sum, 0, n);
  std::vector<Eigen::Index> bounds(static_cast<std::size_t>(threads) + 1, n);
  const auto* outer = G.outerIndexPtr();
  for (int part = 0; part < threads; ++part) {
    const auto target = static_cast<long>(G.nonZeros()) * part / threads;
    bounds[static_cast<std::size_t>(part)] = std::lower_bound(outer, outer + n, target) - outer;
  }
  std::vector<TermNorms> parts(static_cast<std::size_t>(threads));
  auto run = [&](int part) {
    const auto p = static_cast<std::size_t>(part);
    parts[p] =
        term_rows(G, shift, factor, w.term, w.next, w.sum, bounds[p], bounds[p + 1] - bounds[p]);
  };
  {
    // jthread joins in its destructor, also when starting a later helper throws.
    std::vector<std::jthread> helpers;
    for (int part = 1; part < threads; ++part)
      helpers.emplace_back(run, part);
    run(0);
  }
  TermNorms norms;
  for (const auto& p : parts)
    norms.term = std::max(norms.term, p.term), norms.sum = std::max(norms.sum, p.sum);
  return norms;
}

// One sub-step: X ← e^{μτ} Σ_k (τ B)^k / k! X, B = G − μI, summed until two consecutive terms are
// negligible.
void taylor_substep(const SparseRowMatrix& G, double tau, double shift,
                    Eigen::Ref<Eigen::MatrixXd> X, ExpmvWorkspace& w, const ExpmvOptions& options,
                    int threads, ExpmvInfo& info) {
  w.sum = X;
  w.term = X;
  w.next.resize(X.rows(), X.cols());
  double previous = X.size() ? X.cwiseAbs().maxCoeff() : 0.0;
  for (int k = 1;; ++k) {
    if (k > options.max_terms) {
      info.terms_exhausted = true;
      break;
    }
    const TermNorms norms = next_term(G, shift, tau / k, w, threads);
    ++info.products;
    w.term.swap(w.next);
    if (previous + norms.term <= options.tolerance * norms.sum) break;
    previous = norms.term;
  }
  X = std::exp(shift * tau) * w.sum;
}

}  // namespace

double shifted_norm1(const SparseRowMatrix& G, double* shift) {
  const Eigen::Index n = G.rows();
  const double mu = n > 0 ? G.diagonal().sum() / static_cast<double>(n) : 0.0;
  Eigen::VectorXd column_sums = Eigen::VectorXd::Zero(G.cols());
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(G.cols());
  for (Eigen::Index i = 0; i < G.outerSize(); ++i)
    for (SparseRowMatrix::InnerIterator it(G, i); it; ++it) {
      if (it.col() == i)
        diagonal[i] += it.value();
      else
        column_sums[it.col()] += std::abs(it.value());
    }
  column_sums += (diagonal.array() - mu).abs().matrix();
  if (shift) *shift = mu;
  return column_sums.size() ? column_sums.maxCoeff() : 0.0;
}

ShiftedNorm shifted_norm(const SparseRowMatrix& G) {
  ShiftedNorm norm;
  norm.norm1 = shifted_norm1(G, &norm.shift);
  return norm;
}

ExpmvInfo expmv_in_place(const SparseRowMatrix& G, double t, Eigen::Ref<Eigen::MatrixXd> X,
                         ExpmvWorkspace& work, const ExpmvOptions& options) {
  return expmv_in_place(G, shifted_norm(G), t, X, work, options);
}

ExpmvInfo expmv_in_place(const SparseRowMatrix& G, const ShiftedNorm& norm, double t,
                         Eigen::Ref<Eigen::MatrixXd> X, ExpmvWorkspace& work,
                         const ExpmvOptions& options) {
  ExpmvInfo info;
  const double scaled = std::abs(t) * norm.norm1;
  const double substeps = std::max(1.0, std::ceil(scaled / options.max_scaled_norm));
  if (!(substeps <= static_cast<double>(options.max_substeps)))
    throw LinalgError("expmv: ‖t (G − μI)‖₁ = " + std::to_string(scaled) + " needs " +
                      std::to_string(substeps) + " sub-steps, more than the cap of " +
                      std::to_string(options.max_substeps));
  info.substeps = static_cast<int>(substeps);
  const int threads =
      G.nonZeros() * std::max<Eigen::Index>(1, X.cols()) >= options.parallel_nonzeros
          ? std::max(1, options.threads)
          : 1;
  const double tau = t / info.substeps;
  for (int s = 0; s < info.substeps; ++s)
    taylor_substep(G, tau, norm.shift, X, work, options, threads, info);
  return info;
}

}  // namespace floquet::linalg
