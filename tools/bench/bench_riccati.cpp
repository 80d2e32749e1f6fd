// The periodic Riccati solver and periodic LQR (floquet/periodic_riccati.hpp) on problems with
// exact answers, against the baseline users run today (tools/bench/scipy_riccati.py: the Riccati
// ODE integrated backwards over periods from X = 0 with scipy's solve_ivp until periodic, then the
// closed-loop n-pass monodromy), run as a child process in the same run.
//
//   bench_riccati [--quick]
//
// Problems: PeriodicMatrixEquations.jl's Johansson example (n = 2, period π) and random LTI
// problems (n = 4, 6, 8, 12) carried to periodic ones by z = P(t) x with P(t) = V blockdiag(rot(ω_j
// t)) Vᵀ, ω_j = (j + 1) 2π/P: the exact solution is P X_lti Pᵀ (X_lti from the stable eigenvectors
// of the constant Hamiltonian) and the closed-loop exponents are eig(A − B R⁻¹Bᵀ X_lti). For each:
// the error of X (max over the grid of ‖X − X_exact‖_F / ‖X_exact‖_F), of the closed-loop exponents
// (max |ω − ω_exact| / max |ω_exact|, paired modulo iΩ), and the wall time (median), for floquet
// and for scipy, and the time ratio.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "periodic_rotation.hpp"

#include "floquet/constants.hpp"
#include "floquet/periodic_riccati.hpp"
#include "floquet/spectrum.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using Eigen::MatrixXd;
using floquet::PeriodicMatrix;

// Median wall time (s) of `run`, repeated until about `budget` seconds (at least 3 runs).
template <class F>
double median_seconds(F&& run, double budget) {
  std::vector<double> times;
  const auto start = Clock::now();
  do {
    const auto t0 = Clock::now();
    run();
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  } while (times.size() < 3 ||
           std::chrono::duration<double>(Clock::now() - start).count() < budget);
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// An LTI problem and the rotation z = P(t) x that makes it periodic.
struct Case {
  std::string name;
  double period = 1.0;
  MatrixXd A, B, Q, R, V;
  std::vector<double> rates;  // ω_j (rad/s), one per 2×2 block

  MatrixXd rotation(double t, bool derivative) const {
    return floquet::testing::PeriodicRotation{V, rates}.value(t, derivative);
  }
};

Case johansson() {
  Case c;
  c.name = "Johansson (PeriodicMatrixEquations.jl)";
  c.period = floquet::pi;
  c.A = MatrixXd{{1.0, 0.5}, {3.0, 5.0}};
  c.B = MatrixXd{{3.0}, {1.0}};
  c.Q = MatrixXd::Identity(2, 2);
  c.R = MatrixXd::Identity(1, 1);
  c.V = MatrixXd::Identity(2, 2);
  c.rates = {2.0};
  return c;
}

Case random_case(int n, int m, unsigned seed) {
  const auto problem = floquet::testing::random_lqr_problem(n, m, seed, 2.0);
  Case c;
  c.name = "random rotated LTI, seed " + std::to_string(seed);
  c.period = 2.0;
  c.A = problem.A, c.B = problem.B, c.Q = problem.Q, c.R = problem.R;
  c.V = problem.rotation.V;
  c.rates = problem.rotation.rates;
  return c;
}

// A_p(t), B_p(t), Q_p(t) are band-limited (orders ≤ 2 max ω_j/Ω), so trigonometric samples at
// more than twice the highest order give them exactly, as harmonic series.
PeriodicMatrix sampled(const Case& c, const std::function<MatrixXd(double)>& f) {
  const int highest = 2 * static_cast<int>(c.rates.size());
  const int count = 2 * highest + 1;
  std::vector<MatrixXd> samples;
  for (int k = 0; k < count; ++k)
    samples.push_back(f(c.period * k / count));
  return PeriodicMatrix::sampled(c.period, std::move(samples));
}

floquet::RiccatiProblem periodic_problem(const Case& c) {
  floquet::RiccatiProblem p;
  p.A = sampled(c, [&](double t) {
    const MatrixXd P = c.rotation(t, false);
    return MatrixXd(c.rotation(t, true) * P.transpose() + P * c.A * P.transpose());
  });
  p.B = sampled(c, [&](double t) { return MatrixXd(c.rotation(t, false) * c.B); });
  p.Q = sampled(c, [&](double t) {
    const MatrixXd P = c.rotation(t, false);
    return MatrixXd(P * c.Q * P.transpose());
  });
  p.R = PeriodicMatrix::constant(c.period, c.R);
  return p;
}

// The stabilizing solution of AᵀX + XA − XBR⁻¹BᵀX + Q = 0 from the Hamiltonian's stable
// eigenvectors.
MatrixXd care(const Case& c) {
  const Eigen::Index n = c.A.rows();
  MatrixXd H(2 * n, 2 * n);
  H << c.A, -c.B * c.R.inverse() * c.B.transpose(), -c.Q, -c.A.transpose();
  const Eigen::EigenSolver<MatrixXd> eig(H);
  Eigen::MatrixXcd U(2 * n, n);
  Eigen::Index col = 0;
  for (Eigen::Index i = 0; i < 2 * n && col < n; ++i)
    if (eig.eigenvalues()(i).real() < 0) U.col(col++) = eig.eigenvectors().col(i);
  return (U.bottomRows(n) * U.topRows(n).inverse()).real();
}

struct Exact {
  MatrixXd X;
  Eigen::VectorXcd exponents;
};

Exact exact_answer(const Case& c) {
  Exact e;
  e.X = care(c);
  e.exponents =
      Eigen::EigenSolver<MatrixXd>(c.A - c.B * c.R.inverse() * c.B.transpose() * e.X).eigenvalues();
  return e;
}

double solution_error(const Case& c, const Exact& e, const std::vector<double>& times,
                      const std::vector<MatrixXd>& X) {
  double worst = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const MatrixXd P = c.rotation(times[k], false);
    worst = std::max(worst, (X[k] - P * e.X * P.transpose()).norm());
  }
  return worst / e.X.norm();
}

double exponent_error(const Case& c, const Exact& e, const Eigen::VectorXcd& computed) {
  return floquet::largest_pairing_distance(computed, e.exponents, 2.0 * floquet::pi / c.period) /
         e.exponents.cwiseAbs().maxCoeff();
}

struct Baseline {
  bool ok = false;
  double riccati_seconds = 0.0, closed_loop_seconds = 0.0;
  int periods = 0;
  std::vector<MatrixXd> X;
  Eigen::VectorXcd exponents;
};

void write_matrix(std::ofstream& out, const MatrixXd& M) {
  out << "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out << (i ? ",[" : "[");
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out << (j ? "," : "") << M(i, j);
    out << "]";
  }
  out << "]";
}

void write_problem(const std::string& path, const Case& c, const std::vector<double>& times) {
  std::ofstream out(path);
  out.precision(17);
  out << "{\"period\": " << c.period;
  for (const auto& [key, M] :
       {std::pair{"A", &c.A}, {"B", &c.B}, {"Q", &c.Q}, {"R", &c.R}, {"V", &c.V}}) {
    out << ", \"" << key << "\": ";
    write_matrix(out, *M);
  }
  out << ", \"rates\": [";
  for (std::size_t j = 0; j < c.rates.size(); ++j)
    out << (j ? "," : "") << c.rates[j];
  out << "], \"times\": [";
  for (std::size_t k = 0; k < times.size(); ++k)
    out << (k ? "," : "") << times[k];
  out << "]}\n";
}

std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  const std::regex number("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

void parse_baseline(const std::string& output, Eigen::Index n, std::size_t samples, Baseline& b) {
  std::smatch match;
  if (std::regex_search(output, match, std::regex("\"riccati_seconds\": ([0-9.eE+-]+)")))
    b.riccati_seconds = std::stod(match[1]);
  if (std::regex_search(output, match, std::regex("\"closed_loop_seconds\": ([0-9.eE+-]+)")))
    b.closed_loop_seconds = std::stod(match[1]);
  if (std::regex_search(output, match, std::regex("\"periods\": ([0-9]+)")))
    b.periods = std::stoi(match[1]);
  const std::size_t x_at = output.find("\"X\""), e_at = output.find("\"exponents\"");
  const std::vector<double> x = numbers_in(output.substr(x_at, e_at - x_at));
  const std::vector<double> z = numbers_in(output.substr(e_at));
  b.ok = x.size() == samples * n * n && z.size() == 2 * static_cast<std::size_t>(n);
  if (!b.ok) return;
  for (std::size_t k = 0; k < samples; ++k)
    b.X.push_back(Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(
        x.data() + k * n * n, n, n));
  b.exponents.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    b.exponents(i) = {z[2 * i], z[2 * i + 1]};
}

// Runs the scipy script on the case (JSON in a temporary file); X at `times`.
Baseline run_scipy(const Case& c, const std::vector<double>& times, int repeats) {
  Baseline b;
  char path[] = "/tmp/floquet-bench-riccati-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return b;
  close(fd);
  write_problem(path, c, times);
  // The OPENBLAS_* settings of this machine slow numpy; the baseline gets its best conditions.
  const std::string command = "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 " +
                              std::string(FLOQUET_SCIPY_RICCATI) + " " + path + " " +
                              std::to_string(repeats);
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  bool exited_ok = false;
  if (pipe) {
    char buffer[4096];
    while (fgets(buffer, sizeof buffer, pipe))
      output += buffer;
    exited_ok = pclose(pipe) == 0;
  }
  std::remove(path);
  if (exited_ok) parse_baseline(output, c.A.rows(), times.size(), b);
  if (!b.ok) std::fprintf(stderr, "scipy baseline output: %s\n", output.substr(0, 300).c_str());
  return b;
}

void run_case(const Case& c, bool quick) {
  const Exact exact = exact_answer(c);
  const floquet::RiccatiProblem problem = periodic_problem(c);
  floquet::LqrResult lqr;
  const double seconds =
      median_seconds([&] { lqr = floquet::periodic_lqr(problem); }, quick ? 0.2 : 1.0);
  const double riccati_seconds =
      median_seconds([&] { floquet::periodic_riccati(problem); }, quick ? 0.2 : 1.0);
  const double x_error = solution_error(c, exact, lqr.riccati.grid, lqr.riccati.X);
  const double z_error = exponent_error(c, exact, lqr.closed_loop.exponents);
  std::printf(
      "| %s | %ld | %ld | floquet (magnus6, %zu steps, %d sweeps) | %.1e | %.1e | %.2f | "
      "%.2f |",
      c.name.c_str(), long(c.A.rows()), long(c.B.cols()), lqr.riccati.grid.size(),
      lqr.riccati.sweeps, x_error, z_error, riccati_seconds * 1e3, seconds * 1e3);
  // scipy's X is compared on every 8th grid point (the dense output is exact data there too).
  std::vector<double> times;
  for (std::size_t k = 0; k < lqr.riccati.grid.size(); k += 8)
    times.push_back(lqr.riccati.grid[k]);
  const Baseline b = run_scipy(c, times, quick ? 1 : 3);
  if (!b.ok) {
    std::printf(" scipy baseline failed |\n");
    return;
  }
  const double total = b.riccati_seconds + b.closed_loop_seconds;
  std::printf(" %.0fx |\n", total / seconds);
  std::printf(
      "| | | | scipy (backward DOP853 rtol 1e-10, %d periods; n-pass closed loop) | %.1e | "
      "%.1e | %.2f | %.2f | |\n",
      b.periods, solution_error(c, exact, times, b.X), exponent_error(c, exact, b.exponents),
      b.riccati_seconds * 1e3, total * 1e3);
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

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  std::printf(
      "# floquet periodic Riccati / LQR benchmark\n\nmachine: %s; floquet and the scipy "
      "baseline (a child process) are timed in this same run; times are medians "
      "(floquet) and best of %d (scipy).\n\n",
      machine().c_str(), quick ? 1 : 3);
  std::printf(
      "| problem | n | m | solver | X error | closed-loop error | Riccati time (ms) | "
      "LQR time (ms) | scipy / floquet (LQR) |\n|---|---:|---:|---|---:|---:|---:|---:|"
      "---:|\n");
  run_case(johansson(), quick);
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{4, 2}, {6, 2}, {8, 3}, {12, 4}}) {
    if (quick && n > 6) break;
    run_case(random_case(n, m, 100u + unsigned(n)), quick);
  }
  return 0;
}
