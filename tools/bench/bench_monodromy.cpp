// Monodromy step rules against each other and against the baseline users run today (scipy's
// solve_ivp DOP853 per column + eig, run by tools/bench/scipy_npass.py in the same run).
//
//   bench_monodromy [--quick]
//
// For each model with known exponents: a table of (method, steps, relative exponent error, wall
// time of one spectrum computation), the default poincare_exponents() run (automatic steps with
// its error estimate), the scipy baseline, their time ratio, and the per-step cost of the rules in
// units of one n×n matrix product. Times are medians of repeated runs on this machine.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "floquet/constants.hpp"
#include "floquet/exponents.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/model_file.hpp"
#include "floquet/monodromy.hpp"
#include "floquet/spectrum.hpp"
#include "synthetic_lyapunov_models.hpp"

namespace {

using namespace floquet;
using Clock = std::chrono::steady_clock;

// Median wall time (s) of `run`, repeated until about `budget` seconds or `max_repeats`.
template <class F>
double median_seconds(F&& run, double budget = 0.3, int max_repeats = 200) {
  std::vector<double> times;
  const auto start = Clock::now();
  do {
    const auto t0 = Clock::now();
    run();
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  } while (
      static_cast<int>(times.size()) < max_repeats &&
      (std::chrono::duration<double>(Clock::now() - start).count() < budget || times.size() < 3));
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// max_i |computed_i − exact_i| / max(max|exact|, 1/P), pairing nearest (imaginary parts mod Ω).
double relative_error(const Eigen::VectorXcd& computed, const Eigen::VectorXcd& exact, double P) {
  double scale = 1.0 / P;
  for (Eigen::Index i = 0; i < exact.size(); ++i)
    scale = std::max(scale, std::abs(exact[i]));
  return floquet::largest_pairing_distance(computed, exact, 2.0 * floquet::pi / P) / scale;
}

Eigen::VectorXcd spectrum_at(const PeriodicMatrix& A, StepRule rule, int steps) {
  SteppingOptions options;
  options.rule = rule;
  options.steps = steps;
  return log_multipliers(grouped_step_factors(A, options, 1e3)) / A.period();
}

std::string machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

struct Baseline {
  bool ok = false;
  double seconds = 0.0;
  long evaluations = 0;
  Eigen::VectorXcd exponents;
};

// Runs the scipy script on the model's harmonic series (JSON in a temporary file).
Baseline run_scipy(const PeriodicMatrix& A, int repeats) {
  Baseline b;
  char path[] = "/tmp/floquet-bench-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return b;
  close(fd);
  {
    std::ofstream out(path);
    out.precision(17);
    auto matrix = [&](const Eigen::MatrixXd& M) {
      out << "[";
      for (Eigen::Index i = 0; i < M.rows(); ++i) {
        out << (i ? ",[" : "[");
        for (Eigen::Index j = 0; j < M.cols(); ++j)
          out << (j ? "," : "") << M(i, j);
        out << "]";
      }
      out << "]";
    };
    out << "{\"period\": " << A.period() << ", \"constant\": ";
    matrix(A.constant_term());
    out << ", \"harmonics\": [";
    for (std::size_t k = 0; k < A.harmonics().size(); ++k) {
      out << (k ? ", " : "") << "{\"order\": " << A.harmonics()[k].order << ", \"cos\": ";
      matrix(A.harmonics()[k].cos);
      out << ", \"sin\": ";
      matrix(A.harmonics()[k].sin);
      out << "}";
    }
    out << "]}\n";
  }
  // The OPENBLAS_* settings of this machine slow numpy; the baseline gets its best conditions.
  const std::string command = "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 " +
                              std::string(FLOQUET_SCIPY_BASELINE) + " " + path + " " +
                              std::to_string(repeats);
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  if (pipe) {
    char buffer[4096];
    while (fgets(buffer, sizeof buffer, pipe))
      output += buffer;
    b.ok = pclose(pipe) == 0;
  }
  std::remove(path);
  if (!b.ok) return b;
  std::smatch match;
  if (std::regex_search(output, match, std::regex("\"median_seconds\": ([0-9.eE+-]+)")))
    b.seconds = std::stod(match[1]);
  if (std::regex_search(output, match, std::regex("\"rhs_evaluations\": ([0-9]+)")))
    b.evaluations = std::stol(match[1]);
  const std::regex pair("\\[(-?[0-9.eE+-]+), (-?[0-9.eE+-]+)\\]");
  const std::string tail = output.substr(output.find("\"exponents\""));
  std::vector<std::complex<double>> values;
  for (auto it = std::sregex_iterator(tail.begin(), tail.end(), pair); it != std::sregex_iterator();
       ++it)
    values.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  b.exponents =
      Eigen::Map<Eigen::VectorXcd>(values.data(), static_cast<Eigen::Index>(values.size()));
  return b;
}

struct Case {
  std::string name;
  PeriodicMatrix A;
  Eigen::VectorXcd exact;
  std::string exact_source;
};

void bench(const Case& c, bool quick) {
  const PeriodicMatrix& A = c.A;
  const Eigen::Index n = A.rows();
  std::printf("\n## %s (n = %ld, P = %g s; exact exponents: %s)\n\n", c.name.c_str(),
              static_cast<long>(n), A.period(), c.exact_source.c_str());

  Eigen::MatrixXd X = A(0.1), Y = A(0.2), Z(n, n);
  const double product = median_seconds([&] {
                           for (int r = 0; r < 1000; ++r) {
                             Z.noalias() = X * Y;
                             X(0, 0) += 1e-300 * Z(0, 0);
                           }
                         }) /
                         1000.0;

  const std::map<StepRule, std::vector<int>> ladder{
      {StepRule::pim, {256, 1024, 4096, 16384}},
      {StepRule::pim_richardson, {64, 256, 1024, 4096}},
      {StepRule::midpoint, {64, 256, 1024, 4096}},
      {StepRule::magnus4, {16, 64, 256, 1024}},
      {StepRule::magnus6, {8, 16, 32, 64, 128, 256}},
      {StepRule::npass, {1, 4}}};
  std::printf(
      "| method | steps | relative error | time (ms) | cost of one more step / one %ldx%ld product "
      "|\n",
      static_cast<long>(n), static_cast<long>(n));
  std::printf("|---|---:|---:|---:|---:|\n");
  struct Row {
    double error, seconds;
  };
  // Column 4: one spectrum at fixed steps (steps, grouping, periodic Schur; default threads).
  std::vector<Row> rows;
  for (StepRule rule : all_step_rules()) {
    for (int steps : ladder.at(rule)) {
      if (quick && steps > 1024) continue;
      Eigen::VectorXcd mu;
      const double t =
          median_seconds([&] { mu = spectrum_at(A, rule, steps); }, quick ? 0.05 : 0.3);
      // Marginal cost of one more step (forming H_k plus the one product that accumulates it),
      // free of the one-time setup: (t(2m) − t(m)) / m on one thread.
      SteppingOptions stepping;
      stepping.rule = rule;
      stepping.threads = 1;
      auto stepping_time = [&](int m) {
        stepping.steps = m;
        return median_seconds([&] { grouped_step_factors(A, stepping, 1e3); }, quick ? 0.05 : 0.2);
      };
      const double marginal = (stepping_time(2 * steps) - stepping_time(steps)) / steps;
      const double error = relative_error(mu, c.exact, A.period());
      rows.push_back({error, t});
      if (rule == StepRule::npass)  // adaptive: its work is set by the tolerance, not the steps
        std::printf("| %s | %d | %.2e | %.3f | n/a |\n", to_string(rule).c_str(), steps, error,
                    t * 1e3);
      else
        std::printf("| %s | %d | %.2e | %.3f | %.2f |\n", to_string(rule).c_str(), steps, error,
                    t * 1e3, marginal / product);
    }
  }

  ExponentResult r;
  const double t_default = median_seconds([&] { r = poincare_exponents(A); }, 0.5, 500);
  ExponentOptions single;
  single.stepping.threads = 1;
  const double t_single = median_seconds([&] { poincare_exponents(A, single); }, 0.5, 500);
  const double default_error = relative_error(r.exponents, c.exact, A.period());
  std::printf(
      "\ndefault poincare_exponents() (%s, automatic steps, tolerance 1e-10, error estimate "
      "included):\n",
      to_string(r.rule).c_str());
  std::printf(
      "  steps %d, estimate %.2e, actual relative error %.2e, time %.3f ms (%.3f ms on one "
      "thread)\n",
      r.steps, r.error_estimate, default_error, t_default * 1e3, t_single * 1e3);

  const Baseline b = run_scipy(A, quick ? 2 : 5);
  if (!b.ok) {
    std::printf("\nscipy baseline: could not run /usr/bin/python3 %s\n", FLOQUET_SCIPY_BASELINE);
    return;
  }
  const double scipy_error = relative_error(b.exponents, c.exact, A.period());
  std::printf(
      "scipy n-pass baseline (/usr/bin/python3: solve_ivp DOP853, rtol 1e-12, atol 1e-14, %ld "
      "right-hand "
      "sides, then eig; median of repeated runs):\n",
      b.evaluations);
  std::printf("  actual relative error %.2e, time %.3f ms\n", scipy_error, b.seconds * 1e3);
  std::printf(
      "ratio scipy time / default time: %.0fx (default error %.1e, within its tolerance: %s)\n",
      b.seconds / t_default, default_error, default_error <= 1e-10 ? "yes" : "NO");
  double best = INFINITY;
  for (const Row& row : rows)
    if (row.error <= scipy_error) best = std::min(best, row.seconds);
  if (std::isfinite(best))
    std::printf(
        "ratio scipy time / fastest table row at scipy's accuracy (%.1e) or better: %.0fx\n",
        scipy_error, b.seconds / best);
  else
    std::printf("no table row reaches scipy's accuracy %.1e (rounding level)\n", scipy_error);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  std::printf(
      "# floquet monodromy benchmark\n\nmachine: %s; floquet and the scipy baseline (a child "
      "process) are timed in this same benchmark run.\n",
      machine().c_str());
  std::vector<Case> cases;
  const Eigen::VectorXcd lti = linalg::eigenvalues(floquet::testing::synthetic_lti_matrix());
  cases.push_back({"synthetic-12-state",
                   load_model(std::string(FLOQUET_EXAMPLES_DIR) + "/synthetic-12-state.yaml").A,
                   lti, "eig(A_lti)"});
  cases.push_back(
      {"synthetic-12-state-rotating",
       load_model(std::string(FLOQUET_EXAMPLES_DIR) + "/synthetic-12-state-rotating.yaml").A, lti,
       "eig(A_lti)"});
  // Mathieu: no closed form; the reference is magnus6 at 4096 steps, cross-checked against npass.
  const PeriodicMatrix mathieu =
      load_model(std::string(FLOQUET_EXAMPLES_DIR) + "/damped-mathieu.yaml").A;
  const Eigen::VectorXcd reference = spectrum_at(mathieu, StepRule::magnus6, 4096);
  const Eigen::VectorXcd check = spectrum_at(mathieu, StepRule::npass, 8);
  char source[160];
  std::snprintf(source, sizeof source,
                "magnus6 at 4096 steps, which npass at rtol 1e-12 matches to %.1e",
                relative_error(check, reference, mathieu.period()));
  cases.push_back({"damped-mathieu", mathieu, reference, source});
  for (const Case& c : cases)
    bench(c, quick);
  return 0;
}
