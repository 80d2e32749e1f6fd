#include "floquet/sparse_monodromy.hpp"

#include <cmath>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "step_count.hpp"

namespace floquet {
namespace {

// The commutator-free rule's nodes and weights (Gauss–Legendre, two points).
const double root3 = std::sqrt(3.0);
const double node_1 = 0.5 - root3 / 6.0, node_2 = 0.5 + root3 / 6.0;
const double weight_big = 0.25 + root3 / 6.0, weight_small = 0.25 - root3 / 6.0;

// The two generators' node times and weights of step k (h = P / steps).
struct StepGenerators {
  double times[2];
  const double* weights[2];
};

const double first_weights[] = {weight_big, weight_small},
             second_weights[] = {weight_small, weight_big};

// The earlier node weighs most in the first exponential, the later one in the second.
StepGenerators step_generators(int k, double h) {
  return {{k * h + node_1 * h, k * h + node_2 * h}, {first_weights, second_weights}};
}

}  // namespace

SparseMonodromy::SparseMonodromy(const SparsePeriodicMatrix& A, int steps, int threads)
    : A_(&A), steps_(steps) {
  detail::require_step_count(A, steps);
  if (threads < 1)
    throw InputError("", "threads", "must be at least 1, got " + std::to_string(threads));
  expmv_.threads = threads;
  const double h = A.period() / steps;
  SparseRowMatrix generator;
  norms_.reserve(2 * static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    const StepGenerators step = step_generators(k, h);
    for (const double* weights : step.weights) {
      A.combination(step.times, {weights, 2}, generator);
      norms_.push_back(linalg::shifted_norm(generator));
      const double substeps = h * norms_.back().norm1 / expmv_.max_scaled_norm;
      if (!(substeps <= static_cast<double>(expmv_.max_substeps)))
        throw NumericalError(
            "the explicit sparse route would need " + format_number(substeps) +
            " exponential sub-steps per step (h·‖A − μI‖₁ = " +
            format_number(h * norms_.back().norm1) +
            "): the model is too stiff for it (use the implicit route: --route implicit)");
    }
  }
}

SparseMonodromyWork SparseMonodromy::apply(Eigen::Ref<Eigen::MatrixXd> X) const {
  if (X.rows() != A_->rows())
    throw InputError(
        "", "X",
        "expected " + std::to_string(A_->rows()) + " rows, got " + std::to_string(X.rows()));
  SparseMonodromyWork work;
  SparseRowMatrix generator;
  linalg::ExpmvWorkspace scratch;
  const double h = A_->period() / steps_;
  std::size_t next = 0;
  for (int k = 0; k < steps_; ++k) {
    const StepGenerators step = step_generators(k, h);
    for (const double* weights : step.weights) {
      A_->combination(step.times, {weights, 2}, generator);
      const linalg::ExpmvInfo info =
          linalg::expmv_in_place(generator, norms_[next++], h, X, scratch, expmv_);
      work.products += info.products;
      work.terms_exhausted = work.terms_exhausted || info.terms_exhausted;
    }
  }
  return work;
}

}  // namespace floquet
