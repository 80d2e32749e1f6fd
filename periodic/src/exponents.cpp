#include "floquet/exponents.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "floquet/errors.hpp"
#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/periodic_schur.hpp"
#include "floquet/monodromy.hpp"

namespace floquet {
namespace {

constexpr double pi = std::numbers::pi;

struct Spectrum {
  Eigen::VectorXcd log_multipliers;  // sorted
  int factors_used = 0;
};

// Sorts by decreasing real part, then decreasing imaginary part.
void sort_logs(Eigen::VectorXcd& logs) {
  std::sort(logs.data(), logs.data() + logs.size(),
            [](const std::complex<double>& a, const std::complex<double>& b) {
              if (a.real() != b.real()) return a.real() > b.real();
              return a.imag() > b.imag();
            });
}

Spectrum spectrum(const PeriodicMatrix& A, int steps, const ExponentOptions& options) {
  SteppingOptions stepping;
  stepping.rule = options.rule;
  stepping.steps = steps;
  stepping.threads = options.threads;
  stepping.rule_options = options.rule_options;
  const std::vector<Eigen::MatrixXd> groups =
      grouped_step_factors(A, stepping, options.group_condition_limit);
  Spectrum s;
  s.log_multipliers = log_multipliers(groups);
  s.factors_used = static_cast<int>(groups.size());
  sort_logs(s.log_multipliers);
  return s;
}

// Distance between two exponents with the imaginary parts compared modulo Ω.
double exponent_distance(std::complex<double> a, std::complex<double> b, double omega) {
  double di = std::remainder(a.imag() - b.imag(), omega);
  return std::hypot(a.real() - b.real(), di);
}

// Largest change of an exponent between two runs, pairing each fine exponent with the nearest
// unused coarse one (the lists are short).
double largest_change(const Eigen::VectorXcd& coarse, const Eigen::VectorXcd& fine, double omega) {
  std::vector<bool> used(coarse.size(), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < fine.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index best_j = -1;
    for (Eigen::Index j = 0; j < coarse.size(); ++j) {
      if (used[j]) continue;
      const double d = exponent_distance(fine[i], coarse[j], omega);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    if (best_j >= 0) used[best_j] = true;
    worst = std::max(worst, best);
  }
  return worst;
}

// An upper bound of sup_t ‖A(t)‖₂ (‖X‖₂ ≤ √(‖X‖₁‖X‖∞) per term).
double two_norm_bound(const PeriodicMatrix& A) {
  auto bound = [](const Eigen::MatrixXd& X) {
    if (X.size() == 0) return 0.0;
    return std::sqrt(X.cwiseAbs().colwise().sum().maxCoeff() *
                     X.cwiseAbs().rowwise().sum().maxCoeff());
  };
  if (!A.has_harmonic_series()) return A.norm_bound();
  double b = bound(A.constant_term());
  for (const Harmonic& h : A.harmonics())
    b += bound(h.cos) + bound(h.sin);
  return b;
}

// A first step count: Magnus converges for h·sup‖A‖₂ < π (Moan–Niesen), kept at ≤ 2.5 here, and
// the highest harmonic is resolved by at least six steps per its period.
int initial_steps(const PeriodicMatrix& A) {
  const double by_norm = A.period() * two_norm_bound(A) / 2.5;
  const double by_harmonics = 6.0 * A.highest_order();
  const double wanted = std::max({8.0, std::ceil(by_norm), by_harmonics});
  return std::max(static_cast<int>(std::min(wanted, double(1 << 20))),
                  static_cast<int>(A.breakpoints().size()));
}

std::string format_double(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

}  // namespace

std::string to_string(Stability stability) {
  switch (stability) {
    case Stability::stable:
      return "stable";
    case Stability::marginal:
      return "marginal";
    case Stability::unstable:
      return "unstable";
  }
  return "unknown";
}

Eigen::VectorXcd log_multipliers(const std::vector<Eigen::MatrixXd>& factors) {
  linalg::PeriodicSchurResult schur;
  try {
    schur = linalg::periodic_schur(factors);
  } catch (const linalg::LinalgError& e) {
    throw NumericalError(e.what());
  }
  Eigen::VectorXcd logs(static_cast<Eigen::Index>(schur.eigenvalues.size()));
  for (std::size_t i = 0; i < schur.eigenvalues.size(); ++i)
    logs[i] = schur.eigenvalues[i].log();
  return logs;
}

ExponentResult poincare_exponents(const PeriodicMatrix& A, const ExponentOptions& options) {
  if (A.rows() != A.cols())
    throw InputError(
        "", "A",
        "must be square, got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()));
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw InputError("", "tolerance", "must be a finite number > 0");
  if (options.steps < 0) throw InputError("", "steps", "must be ≥ 1 (or 0 for automatic)");
  if (options.max_steps < 1) throw InputError("", "max_steps", "must be ≥ 1");

  const double P = A.period();
  const double omega = A.angular_frequency();
  ExponentResult result;
  result.period = P;
  result.dimension = A.rows();
  result.rule = options.rule;

  auto scale_of = [&](const Eigen::VectorXcd& logs) {
    double s = 1.0 / P;
    for (Eigen::Index i = 0; i < logs.size(); ++i)
      s = std::max(s, std::abs(logs[i] / P));
    return s;
  };

  // Step doubling. With d the change of the exponents from m to 2m steps and p the rule's order,
  // the error of the 2m result is d / (2^p − 1) in the asymptotic regime, and the error of the m
  // result is d · 2^p / (2^p − 1). When three levels show convergence much slower than h^p
  // (pre-asymptotic), d itself is used.
  const int order = nominal_order(options.rule);
  const double gain = order > 0 ? std::ldexp(1.0, order) : 1.0;
  Spectrum chosen;
  double change = 0.0;
  if (options.steps > 0) {
    chosen = spectrum(A, options.steps, options);
    const Spectrum finer = spectrum(A, 2 * options.steps, options);
    const double d = largest_change(chosen.log_multipliers, finer.log_multipliers, omega * P) / P;
    change = order > 0 ? d * gain / (gain - 1.0) : d;
    result.steps = options.steps;
    result.error_estimate = change / scale_of(finer.log_multipliers);
    result.converged = result.error_estimate <= options.tolerance;
  } else {
    int m = std::min(initial_steps(A), std::max(1, options.max_steps / 2));
    Spectrum coarse = spectrum(A, m, options);
    double previous_d = -1.0;
    while (true) {
      Spectrum fine = spectrum(A, 2 * m, options);
      const double d = largest_change(coarse.log_multipliers, fine.log_multipliers, omega * P) / P;
      const double scale = scale_of(fine.log_multipliers);
      const bool rounding_level = d <= 1e-14 * scale;
      const bool pre_asymptotic =
          previous_d >= 0.0 && !rounding_level && previous_d < d * gain / 4.0;
      change = (order > 0 && !pre_asymptotic) ? d / (gain - 1.0) : d;
      const double estimate = change / scale;
      chosen = std::move(fine);
      result.steps = 2 * m;
      result.error_estimate = estimate;
      if (estimate <= options.tolerance) break;
      if (4 * m > options.max_steps) {
        result.converged = false;
        result.warnings.push_back("step cap reached: " + std::to_string(2 * m) +
                                  " steps give an error estimate of " + format_double(estimate) +
                                  ", above the tolerance " + format_double(options.tolerance));
        break;
      }
      coarse = std::move(chosen);
      previous_d = d;
      m *= 2;
    }
  }
  result.absolute_error_estimate = change;
  result.factors_used = chosen.factors_used;

  const Eigen::Index n = chosen.log_multipliers.size();
  result.log_multipliers = chosen.log_multipliers;
  result.exponents = chosen.log_multipliers / P;
  result.multipliers.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> log = chosen.log_multipliers[i];
    // Real multipliers stay exactly real (exp(iπ) would add a rounding-level imaginary part).
    if (log.imag() == 0.0 || log.imag() == pi)
      result.multipliers[i] = (log.imag() == 0.0 ? 1.0 : -1.0) * std::exp(log.real());
    else
      result.multipliers[i] = std::exp(log);
  }

  const double scale = scale_of(chosen.log_multipliers);
  const double band = std::max(options.marginal_tolerance * scale, 10.0 * change);
  result.verdicts.resize(n);
  bool any_unstable = false, any_marginal = false;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double re = result.exponents[i].real();
    Stability v =
        re > band ? Stability::unstable : (re < -band ? Stability::stable : Stability::marginal);
    result.verdicts[i] = v;
    any_unstable |= v == Stability::unstable;
    any_marginal |= v == Stability::marginal;
  }
  result.stability =
      any_unstable ? Stability::unstable : (any_marginal ? Stability::marginal : Stability::stable);

  result.sum_exponents = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    result.sum_exponents += result.exponents[i].real();
  result.mean_trace = A.mean_trace();
  const double liouville_gap = std::abs(result.sum_exponents - result.mean_trace);
  const double liouville_allowed =
      std::max(1e-8 * scale * static_cast<double>(std::max<Eigen::Index>(n, 1)),
               10.0 * static_cast<double>(n) * change);
  if (liouville_gap > liouville_allowed)
    result.warnings.push_back("Liouville check off: sum of exponents " +
                              format_double(result.sum_exponents) + " vs mean trace " +
                              format_double(result.mean_trace));
  return result;
}

}  // namespace floquet
