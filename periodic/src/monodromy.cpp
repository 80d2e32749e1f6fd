#include "floquet/monodromy.hpp"
#include "floquet/format.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "floquet/errors.hpp"
#include "floquet/linalg/product.hpp"
#include "floquet/status.hpp"
#include "flow_bounds.hpp"
#include "grouped_steps.hpp"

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

namespace {

// The number of threads to use for m steps of A (see SteppingOptions::threads).
int thread_count(const PeriodicMatrix& A, int requested, int m) {
  // A thread pays for itself once it gets some 50 µs of work; a step costs about 20 products
  // of 2n³ flops (≈ 2 ns per 1000 flops here), so require m·n³ ≥ 2·10⁵ per thread. Checked
  // first: hardware_concurrency() reads /sys on every call, which costs more than small problems.
  const double flops_scale = static_cast<double>(m) * std::pow(static_cast<double>(A.rows()), 3);
  const int affordable = std::max(1, static_cast<int>(flops_scale / 2e5));
  if (affordable == 1) return 1;
  int threads = requested;
  if (threads <= 0)
    threads = A.form() == PeriodicMatrix::Form::callable
                  ? 1
                  : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(threads, 1, affordable);
}

// Runs task(i, workspace) for i in [0, tasks) on `threads` threads, each with its own
// StepWorkspace, handing out the tasks in increasing order to whichever thread is free (tasks
// may differ in cost). The work of a task never depends on which thread runs it, so results are
// identical for every thread count. On failure no further task starts, and the exception of the
// lowest failing task is rethrown: every lower task had started, so that is the one a single
// thread would have met first.
// The workspaces are sized here, in the calling thread (Stepper::size_workspace), so that their
// memory comes from that thread's heap (in `floquet`, a huge-page one when it is the main thread)
// and, level after level of a search, from pages already touched, instead of from a new arena
// of each worker, where every page is a fault (docs/dense-performance.md, "Memory").
void run_tasks(int tasks, int threads, const Stepper& stepper,
               const std::function<void(int, StepWorkspace&)>& task) {
  threads = std::clamp(threads, 1, std::max(1, tasks));
  std::vector<StepWorkspace> workspaces(static_cast<std::size_t>(threads));
  for (StepWorkspace& w : workspaces)
    stepper.size_workspace(w);
  if (threads == 1) {
    for (int i = 0; i < tasks; ++i)
      task(i, workspaces.front());
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  int failed_task = tasks;
  std::mutex failure_mutex;
  auto worker = [&](StepWorkspace& workspace) {
    for (int i = next++; i < tasks && !failed; i = next++) {
      try {
        task(i, workspace);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (i < failed_task) failure = std::current_exception(), failed_task = i;
        failed = true;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int i = 1; i < threads; ++i)
      pool.emplace_back(worker, std::ref(workspaces[static_cast<std::size_t>(i)]));
    worker(workspaces.front());
  }
  if (failure) std::rethrow_exception(failure);
}

void check_finite(const Eigen::MatrixXd& H, int k, const std::vector<double>& grid) {
  if (!H.allFinite())
    throw NumericalError(
        "step " + std::to_string(k + 1) + " on [" + floquet::format_number(grid[k], 6) + ", " +
        floquet::format_number(grid[k + 1], 6) + "] s gave a non-finite transition matrix");
}

// A product of consecutive factors and a bound on the logarithm of its condition number.
struct Group {
  Eigen::MatrixXd product;
  double log_condition = 0.0;
};

// Multiplies consecutive factors into groups while the sum of their log condition bounds stays
// within ln(condition_limit), so that cond(group) ≤ exp(Σ bounds) ≤ condition_limit.
class FactorGrouping {
 public:
  explicit FactorGrouping(double condition_limit)
      : budget_(std::log(std::max(condition_limit, 1.0))) {}

  // Appends the next factor (or group) in time order: it acts after the previous ones.
  void add(const Eigen::MatrixXd& H, double log_condition) {
    if (!extends(log_condition)) return start(Eigen::MatrixXd(H), log_condition);
    linalg::multiply_into(H, open_.product, next_);
    open_.product.swap(next_);
    open_.log_condition += log_condition;
  }
  // The same, taking H's storage when it starts a group.
  void add(Eigen::MatrixXd&& H, double log_condition) {
    if (!extends(log_condition)) return start(std::move(H), log_condition);
    add(static_cast<const Eigen::MatrixXd&>(H), log_condition);
  }

  // The groups so far, the open one closed.
  std::vector<Group> finish() {
    close();
    return std::move(groups_);
  }

 private:
  bool extends(double log_condition) const {
    return open_.product.size() != 0 && open_.log_condition + log_condition <= budget_;
  }
  void start(Eigen::MatrixXd&& H, double log_condition) {
    close();
    open_.product = std::move(H);
    open_.log_condition = log_condition;
  }
  void close() {
    if (open_.product.size() != 0) groups_.push_back(std::move(open_));
    open_ = Group{};
  }

  double budget_;
  Group open_;
  Eigen::MatrixXd next_;
  std::vector<Group> groups_;
};

std::vector<Eigen::MatrixXd> products_of(std::vector<Group> groups) {
  std::vector<Eigen::MatrixXd> products;
  products.reserve(groups.size());
  for (Group& g : groups)
    products.push_back(std::move(g.product));
  return products;
}

}  // namespace

bool SteppingOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(steps >= 1, "steps", "must be at least 1, got " + std::to_string(steps))
      .require(threads >= 0, "threads", "must be ≥ 0 (0: automatic)")
      .nested(rule_options)
      .ok();
}

StepFactors step_factors(const PeriodicMatrix& A, const SteppingOptions& options) {
  require_square(A);
  require_valid(options);
  StepFactors result;
  result.rule = options.rule;
  result.grid = step_grid(A, options.steps);
  const int m = static_cast<int>(result.grid.size()) - 1;
  result.factors.resize(m);
  result.log_norms.resize(m);
  const std::unique_ptr<Stepper> stepper = make_stepper(options.rule, A, options.rule_options);
  stepper->prepare(result.grid);
  run_tasks(m, thread_count(A, options.threads, m), *stepper, [&](int k, StepWorkspace& workspace) {
    result.log_norms[k] =
        stepper->step(result.grid[k], result.grid[k + 1], result.factors[k], workspace);
    check_finite(result.factors[k], k, result.grid);
  });
  return result;
}

std::vector<Eigen::MatrixXd> grouped_step_factors(const PeriodicMatrix& A,
                                                  const SteppingOptions& options,
                                                  double condition_limit) {
  require_square(A);
  return detail::grouped_step_factors(A, options, condition_limit,
                                      detail::condition_growth_rate(A));
}

std::vector<Eigen::MatrixXd> detail::grouped_step_factors(const PeriodicMatrix& A,
                                                          const SteppingOptions& options,
                                                          double condition_limit, double rate) {
  require_square(A);
  require_valid(options);
  const std::vector<double> grid = step_grid(A, options.steps);
  const int m = static_cast<int>(grid.size()) - 1;
  const std::unique_ptr<Stepper> stepper = make_stepper(options.rule, A, options.rule_options);
  stepper->prepare(grid);
  // A step's log condition bound: 2‖Ω‖₁ (exact for e^Ω) or h times the growth rate of the
  // flow's condition (flow_bounds.hpp), whichever is smaller.
  // Fixed blocks of steps, independent of the thread count, grouped within each block and then
  // across the block edges in time order: the groups are identical for every thread count. A
  // finished block is merged as soon as the blocks before it are, so that only blocks finished
  // ahead of an earlier one wait (about one per thread), not every block of the period.
  constexpr int block = 8;
  const int blocks = (m + block - 1) / block;
  std::vector<std::vector<Group>> per_block(blocks);
  std::vector<bool> finished(blocks, false);
  int merged = 0;
  std::mutex merge_mutex;
  FactorGrouping across(condition_limit);
  run_tasks(blocks, thread_count(A, options.threads, m), *stepper,
            [&](int b, StepWorkspace& workspace) {
              // The step rules use the workspace's scratch; H and the grouping are local.
              Eigen::MatrixXd H;
              FactorGrouping grouping(condition_limit);
              for (int k = b * block; k < std::min(m, (b + 1) * block); ++k) {
                const double log_norm = stepper->step(grid[k], grid[k + 1], H, workspace);
                check_finite(H, k, grid);
                grouping.add(H, std::min(2.0 * log_norm, (grid[k + 1] - grid[k]) * rate));
              }
              std::lock_guard lock(merge_mutex);
              per_block[b] = grouping.finish();
              finished[b] = true;
              for (; merged < blocks && finished[merged]; ++merged) {
                for (Group& g : per_block[merged])
                  across.add(std::move(g.product), g.log_condition);
                per_block[merged] = {};
              }
            });
  return products_of(across.finish());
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
  FactorGrouping grouping(condition_limit);
  for (std::size_t k = 0; k < factors.factors.size(); ++k)
    grouping.add(factors.factors[k], 2.0 * factors.log_norms[k]);
  return products_of(grouping.finish());
}

}  // namespace floquet
