#include "floquet/monodromy.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "floquet/errors.hpp"

namespace floquet {

std::vector<double> step_grid(const PeriodicMatrix& A, int steps) {
  if (steps < 1) throw InputError("", "steps", "must be at least 1, got " + std::to_string(steps));
  const double P = A.period();
  const std::vector<double>& breaks = A.breakpoints();
  std::vector<double> grid{0.0};
  for (std::size_t s = 0; s < breaks.size(); ++s) {
    const double a = breaks[s];
    const double b = s + 1 < breaks.size() ? breaks[s + 1] : P;
    const double share = static_cast<double>(steps) * (b - a) / P;
    const int n = std::max(1, static_cast<int>(std::ceil(share - 1e-9)));
    for (int k = 1; k <= n; ++k)
      grid.push_back(k == n ? b : a + (b - a) * k / n);
  }
  grid.back() = P;
  return grid;
}

StepFactors step_factors(const PeriodicMatrix& A, const SteppingOptions& options) {
  if (A.rows() != A.cols())
    throw InputError(
        "", "A",
        "must be square, got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()));
  StepFactors result;
  result.rule = options.rule;
  result.grid = step_grid(A, options.steps);
  const int m = static_cast<int>(result.grid.size()) - 1;
  result.factors.resize(m);
  result.log_norms.resize(m);

  int threads = options.threads;
  if (threads <= 0)
    threads = A.form() == PeriodicMatrix::Form::callable
                  ? 1
                  : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Below a few dozen steps thread start-up costs more than it saves.
  threads = std::clamp(threads, 1, std::max(1, m / 32));

  auto work = [&](int first, int last) {
    for (int k = first; k < last; ++k) {
      StepTransition step = step_transition(options.rule, A, result.grid[k], result.grid[k + 1]);
      if (!step.transition.allFinite())
        throw NumericalError(
            "step " + std::to_string(k + 1) + " on [" + std::to_string(result.grid[k]) + ", " +
            std::to_string(result.grid[k + 1]) + "] s gave a non-finite transition matrix");
      result.factors[k] = std::move(step.transition);
      result.log_norms[k] = step.log_norm;
    }
  };
  if (threads == 1) {
    work(0, m);
    return result;
  }
  std::exception_ptr failure;
  std::mutex failure_mutex;
  {
    std::vector<std::jthread> pool;
    for (int i = 0; i < threads; ++i) {
      const int first = m * i / threads, last = m * (i + 1) / threads;
      pool.emplace_back([&, first, last] {
        try {
          work(first, last);
        } catch (...) {
          std::lock_guard lock(failure_mutex);
          if (!failure) failure = std::current_exception();
        }
      });
    }
  }
  if (failure) std::rethrow_exception(failure);
  return result;
}

Eigen::MatrixXd monodromy(const StepFactors& factors) {
  if (factors.factors.empty()) return Eigen::MatrixXd(0, 0);
  Eigen::MatrixXd M = factors.factors.front();
  for (std::size_t k = 1; k < factors.factors.size(); ++k)
    M = factors.factors[k] * M;
  return M;
}

Eigen::MatrixXd monodromy(const PeriodicMatrix& A, const SteppingOptions& options) {
  return monodromy(step_factors(A, options));
}

std::vector<Eigen::MatrixXd> grouped_factors(const StepFactors& factors, double condition_limit) {
  const double budget = 0.5 * std::log(std::max(condition_limit, 1.0));
  std::vector<Eigen::MatrixXd> groups;
  Eigen::MatrixXd product;
  double used = 0.0;
  for (std::size_t k = 0; k < factors.factors.size(); ++k) {
    const double cost = factors.log_norms[k];
    if (product.size() != 0 && used + cost <= budget) {
      product = factors.factors[k] * product;
      used += cost;
    } else {
      if (product.size() != 0) groups.push_back(std::move(product));
      product = factors.factors[k];
      used = cost;
    }
  }
  if (product.size() != 0) groups.push_back(std::move(product));
  return groups;
}

}  // namespace floquet
