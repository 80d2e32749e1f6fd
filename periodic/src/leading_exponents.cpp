#include "floquet/leading_exponents.hpp"

#include <Spectra/GenEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <thread>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/implicit_sparse_monodromy.hpp"
#include "floquet/sparse_monodromy.hpp"

namespace floquet {
namespace {

// Below this dimension Φ is formed from its action on the identity and all its eigenvalues are
// taken densely: Arnoldi needs m ≥ K + 3 ≤ n, and for small n the dense route costs less anyway.
constexpr Eigen::Index dense_below = 64;

// Spectra's operator concept: y = Φ x, counting the work.
class MonodromyOperator {
 public:
  using Scalar = double;
  explicit MonodromyOperator(const MonodromyAction& phi) : phi_(phi) {}
  Eigen::Index rows() const { return phi_.dimension(); }
  Eigen::Index cols() const { return phi_.dimension(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    const SparseMonodromyWork work = phi_.apply(y);
    products += work.products;
    solves += work.solves;
    factorizations += work.factorizations;
    exhausted = exhausted || work.terms_exhausted;
    ++applications;
  }
  mutable long products = 0, applications = 0, solves = 0, factorizations = 0;
  mutable bool exhausted = false;

 private:
  const MonodromyAction& phi_;
};

// The eigenpairs of one step count.
struct Level {
  int steps = 0;
  // The operator of this level (its generators' norms computed once), kept for the residuals.
  std::shared_ptr<const MonodromyAction> monodromy;
  Eigen::VectorXcd multipliers;
  Eigen::MatrixXcd vectors;      // unit columns
  bool complete = true;          // every requested Ritz value converged
  bool terms_exhausted = false;  // some exponential's series hit its term cap
  // Per value: |ln μ_i − ln ν| for the nearest ν of the level before (∞ at the first level).
  Eigen::VectorXd change;
  long applications = 0, products = 0, solves = 0, factorizations = 0;
  void add(const SparseMonodromyWork& work) {
    products += work.products;
    solves += work.solves;
    factorizations += work.factorizations;
    terms_exhausted = terms_exhausted || work.terms_exhausted;
  }
};

// The order of the result: decreasing modulus (real part of the exponent), then positive
// imaginary part first.
std::vector<Eigen::Index> result_order(const Eigen::VectorXcd& mu) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(mu.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  // A strict order by modulus (NaN last), then each conjugate pair put positive imaginary part
  // first: the pair's moduli differ only by rounding, so a tolerance in the comparison itself
  // would not be a strict weak ordering.
  auto key = [&](Eigen::Index i) {
    const double m = std::abs(mu[i]);
    return std::isnan(m) ? -1.0 : m;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return key(a) > key(b); });
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::complex<double> a = mu[order[k]], b = mu[order[k + 1]];
    if (a.imag() < 0.0 && std::abs(b - std::conj(a)) <= 1e-10 * std::abs(a))
      std::swap(order[k], order[k + 1]);
  }
  return order;
}

Level sorted(Level level, Eigen::Index keep) {
  const auto order = result_order(level.multipliers);
  const Eigen::Index count = std::min<Eigen::Index>(keep, level.multipliers.size());
  Eigen::VectorXcd mu(count);
  Eigen::MatrixXcd X(level.vectors.rows(), count);
  for (Eigen::Index i = 0; i < count; ++i) {
    mu[i] = level.multipliers[order[i]];
    X.col(i) = level.vectors.col(order[i]);
  }
  level.multipliers = mu;
  level.vectors = X;
  return level;
}

// Small n: Φ from its action on I, every eigenpair.
Level dense_level(const MonodromyAction& phi, Eigen::Index keep) {
  Level level;
  level.steps = phi.steps();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(phi.dimension(), phi.dimension());
  level.add(phi.apply(M));
  level.applications = phi.dimension();
  Eigen::EigenSolver<Eigen::MatrixXd> eig(M);
  if (eig.info() != Eigen::Success) throw NumericalError("the dense eigensolver did not converge");
  level.multipliers = eig.eigenvalues();
  level.vectors = eig.eigenvectors().colwise().normalized();
  return sorted(std::move(level), keep);
}

// Large n: implicitly restarted Arnoldi for `want` values of largest modulus.
Level arnoldi_level(const MonodromyAction& phi, Eigen::Index want, Eigen::Index subspace,
                    const Eigen::VectorXd& start, const LeadingExponentOptions& options) {
  MonodromyOperator op(phi);
  Spectra::GenEigsSolver<MonodromyOperator> solver(op, want, subspace);
  if (start.size() == phi.dimension() && start.norm() > 0.0)
    solver.init(start.data());
  else
    solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.ritz_tolerance,
                 Spectra::SortRule::LargestMagn);
  Level level;
  level.steps = phi.steps();
  level.complete = solver.info() == Spectra::CompInfo::Successful;
  level.multipliers = solver.eigenvalues();
  level.vectors = solver.eigenvectors(level.multipliers.size()).colwise().normalized();
  level.applications = op.applications;
  level.products = op.products;
  level.solves = op.solves;
  level.factorizations = op.factorizations;
  level.terms_exhausted = op.exhausted;
  return sorted(std::move(level), want);
}

// A multiplier below this fraction of the largest one is noise of the action's rounding (an
// exponent of a stiff mode, e^{-48π} beside 1): dropped, with a warning. Those between it and
// `steering_resolution` are returned with their honest (residual-dominated) error estimates but do
// not steer the step doubling, whose differences they would fill with rounding noise.
constexpr double noise_resolution = 1e-14, steering_resolution = 1e-6;

// The fallback when Arnoldi does not converge: block subspace iteration with Rayleigh–Ritz
// (Saad, "Numerical Methods for Large Eigenvalue Problems", 2nd ed., §5.2). The block of
// `subspace` vectors is applied at once (one block product per sparse product), started from the
// Ritz vectors Arnoldi did find and seeded random vectors, and iterated until the `want` leading
// Ritz pairs have residuals ‖ΦXv − θXv‖ ≤ ritz_tolerance |θ| ‖Xv‖. It converges like
// |μ_{subspace+1} / μ_want| per iteration: slower than Arnoldi, but without its restarts.
Level subspace_level(const MonodromyAction& phi, Eigen::Index want, Eigen::Index subspace,
                     const Level& partial, const LeadingExponentOptions& options) {
  const Eigen::Index n = phi.dimension();
  Eigen::MatrixXd start(n, subspace);
  std::mt19937_64 random(1);
  std::normal_distribution<double> normal;
  for (Eigen::Index j = 0; j < subspace; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      start(i, j) = normal(random);
  for (Eigen::Index j = 0; j < std::min(subspace / 2, partial.vectors.cols()); ++j)
    start.col(j) = partial.vectors.col(j).real() + partial.vectors.col(j).imag();
  Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(start).householderQ() *
                      Eigen::MatrixXd::Identity(n, subspace);
  Level level;
  level.steps = phi.steps();
  level.complete = false;
  for (int iteration = 0; iteration < options.subspace_iterations; ++iteration) {
    Eigen::MatrixXd Y = Q;
    level.add(phi.apply(Y));
    level.applications += subspace;
    Eigen::EigenSolver<Eigen::MatrixXd> small(Q.transpose() * Y);
    if (small.info() != Eigen::Success)
      throw NumericalError("subspace iteration: the Rayleigh quotient's eigenvalues failed");
    Level ritz;
    ritz.multipliers = small.eigenvalues();
    ritz.vectors = small.eigenvectors();  // in the basis Q
    ritz = sorted(std::move(ritz), want);
    const Eigen::MatrixXcd X = Q.cast<std::complex<double>>() * ritz.vectors;
    const Eigen::MatrixXcd image = Y.cast<std::complex<double>>() * ritz.vectors;
    bool converged = true;
    for (Eigen::Index i = 0; i < ritz.multipliers.size() && converged; ++i)
      converged = (image.col(i) - ritz.multipliers[i] * X.col(i)).norm() <=
                  options.ritz_tolerance * std::abs(ritz.multipliers[i]) * X.col(i).norm();
    level.multipliers = ritz.multipliers;
    level.vectors = X.colwise().normalized();
    if (converged) {
      level.complete = true;
      break;
    }
    Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Y).householderQ() *
        Eigen::MatrixXd::Identity(n, subspace);
  }
  return level;
}

// The values of a level above the noise, at most K of them, the conjugate of a pair cut by K
// included.
Eigen::Index returned_count(const Eigen::VectorXcd& mu, Eigen::Index K) {
  Eigen::Index resolved = 0;
  while (resolved < mu.size() && std::abs(mu[resolved]) > noise_resolution * std::abs(mu[0]))
    ++resolved;
  if (resolved <= K) return resolved;
  const std::complex<double> last = mu[K - 1], next = mu[K];
  const bool cut = last.imag() != 0.0 && std::abs(next - std::conj(last)) <= 1e-8 * std::abs(last);
  return cut ? K + 1 : K;
}

// The index of the ν_j of `other` nearest to μ_i by |ln(μ_i / ν_j)| (the exponent distance, P
// times; through the ratio, so no branch jump), −1 when `other` is empty.
Eigen::Index nearest_index(const Eigen::VectorXcd& mu, Eigen::Index i,
                           const Eigen::VectorXcd& other) {
  Eigen::Index best = -1;
  double distance = INFINITY;
  for (Eigen::Index j = 0; j < other.size(); ++j) {
    const double d = std::abs(std::log(mu[i] / other[j]));
    if (d < distance) best = j, distance = d;
  }
  return best;
}

// ln(μ_i / ν_j) for that nearest ν_j; infinite when `other` is empty.
std::complex<double> log_ratio_to_nearest(const Eigen::VectorXcd& mu, Eigen::Index i,
                                          const Eigen::VectorXcd& other) {
  const Eigen::Index j = nearest_index(mu, i, other);
  return j < 0 ? std::complex<double>(INFINITY, 0.0) : std::log(mu[i] / other[j]);
}

// One Richardson step on the log-multipliers of N and 2N steps of a rule of order p:
// ln μ_R = ln μ_2N + ln(μ_2N / μ_N) / (2^p − 1). It leaves O(h^(p+2)) for the time-symmetric
// exponential rule (p = 4, error in h⁴, h⁶, …) and O(h^(p+1)) for Radau IIA (p = 5).
double richardson_divisor(const MonodromyAction& phi) {
  return std::ldexp(1.0, phi.order()) - 1.0;
}

// The error estimates take the difference of two levels over 2^p − 1 for the symmetric rule, whose
// next error term is two powers of h higher, and over 2^(p−1) − 1 for Radau IIA, whose next term
// is only one power higher, so that its ratio approaches 2^p more slowly (on a 600-state rotated
// model at 16 steps the 32/31 estimate fell up to 3e-4 relative short of the true error).
double estimate_divisor(const MonodromyAction& phi) {
  return std::ldexp(1.0, phi.symmetric() ? phi.order() : phi.order() - 1) - 1.0;
}

// ‖Φ x − μ x‖ / (|μ| ‖x‖) of each pair, Φ applied once to the block [Re X, Im X].
Eigen::VectorXd residuals(const MonodromyAction& phi, const Level& level, Eigen::Index count,
                          long& applications, SparseMonodromyWork& total) {
  const Eigen::Index n = phi.dimension();
  Eigen::MatrixXd block(n, 2 * count);
  block.leftCols(count) = level.vectors.leftCols(count).real();
  block.rightCols(count) = level.vectors.leftCols(count).imag();
  const SparseMonodromyWork work = phi.apply(block);
  total.products += work.products;
  total.solves += work.solves;
  total.factorizations += work.factorizations;
  applications += 2 * count;
  Eigen::VectorXd r(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::VectorXcd image =
        block.col(i).cast<std::complex<double>>() +
        std::complex<double>(0.0, 1.0) * block.col(count + i).cast<std::complex<double>>();
    const std::complex<double> mu = level.multipliers[i];
    r[i] =
        (image - mu * level.vectors.col(i)).norm() / (std::abs(mu) * level.vectors.col(i).norm());
  }
  return r;
}

int first_steps(const SparsePeriodicMatrix& A, const LeadingExponentOptions& options) {
  if (options.steps > 0) return options.steps;
  if (options.initial_steps > 0) return options.initial_steps;
  // A piecewise-constant A: one step per piece is exact already (the doubling confirms it).
  if (A.pieces() > 0) return A.pieces();
  // Four steps a period of the highest harmonic: the expmv sub-steps take care of the norm, so
  // h·‖A‖ needs no bound here, and a coarse first level costs little (on the rotated test system
  // of 20000 states, 4 → 8 steps took 4.6 s where 8 → 16 took 7.6 s, both to 1e-13).
  const long by_harmonic = 4L * A.highest_order();
  return static_cast<int>(std::clamp<long>(by_harmonic, 4, std::max(1, options.max_steps / 2)));
}

}  // namespace

bool LeadingExponentOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(count >= 1, "count", "must be at least 1")
      .require(subspace == 0 || subspace >= count + 3, "subspace",
               "must be 0 or at least count + 3")
      .require(std::isfinite(tolerance) && tolerance > 0.0, "tolerance",
               "must be a finite number > 0")
      .require(std::isfinite(ritz_tolerance) && ritz_tolerance > 0.0, "ritz_tolerance",
               "must be a finite number > 0")
      .require(steps >= 0, "steps", "must be 0 (automatic) or positive")
      .require(initial_steps >= 0, "initial_steps", "must be 0 (automatic) or positive")
      .require(max_steps >= 1, "max_steps", "must be at least 1")
      .require(max_restarts >= 1, "max_restarts", "must be at least 1")
      .require(threads >= 0, "threads", "must be 0 (all cores) or positive")
      .require(subspace_iterations >= 0, "subspace_iterations",
               "must be 0 (no fallback) or positive")
      .require(std::isfinite(implicit_stiffness) && implicit_stiffness > 0.0, "implicit_stiffness",
               "must be a finite number > 0")
      .ok();
}

std::string LeadingExponentResult::brief_report() const {
  return status_report() + ": " + std::to_string(count) + " leading exponents of " +
         std::to_string(dimension) + ", " + std::to_string(steps) + " " + route + " steps, " +
         std::to_string(operator_applications) + " applications of the monodromy, error estimate " +
         format_number(error_estimate);
}

LeadingExponentResult leading_exponents(const SparsePeriodicMatrix& A,
                                        const LeadingExponentOptions& options) {
  require_valid(options);
  const Eigen::Index n = A.rows();
  if (n == 0) throw InputError("", "A", "is empty");
  // Beyond n/2 the Krylov basis is most of the space: the dense route is the one to use (it
  // gives every exponent), and below dense_below Φ is formed here anyway.
  if (n >= dense_below && options.count > n / 2)
    throw InputError("", "count",
                     "at most n/2 = " + std::to_string(n / 2) + " leading values of a " +
                         std::to_string(n) + "-state model, got " + std::to_string(options.count) +
                         " (the dense route gives every exponent)");
  const Eigen::Index K = std::min<Eigen::Index>(options.count, n);
  const Eigen::Index want = std::min<Eigen::Index>(K + 1, n);  // one more: a cut pair shows
  const bool dense = n < dense_below;  // above it K ≤ n/2, so Arnoldi's m ≥ K + 3 fits
  const Eigen::Index subspace = options.subspace > 0
                                    ? std::min<Eigen::Index>(options.subspace, n)
                                    : std::min<Eigen::Index>(std::max(2 * want + 1, want + 12), n);
  const double P = A.period();
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  LeadingExponentResult result;
  result.period = P;
  result.dimension = n;
  // Dissipative stiffness only: a fast oscillation is what the exponential route resolves and an
  // L-stable implicit step would damp away.
  const SpectralBounds bounds = A.spectral_bounds();
  result.stiffness = P * std::max(0.0, -bounds.lowest_symmetric);
  const bool implicit =
      options.route == SparseRoute::implicit ||
      (options.route == SparseRoute::automatic && result.stiffness > options.implicit_stiffness);
  result.route = implicit ? "implicit" : "exponential";
  auto make_action = [&](int steps) -> std::shared_ptr<const MonodromyAction> {
    if (!implicit) return std::make_shared<const SparseMonodromy>(A, steps, threads);
    ImplicitMonodromyOptions settings;
    settings.kept_factor_bytes = options.kept_factor_bytes;
    settings.threads = threads;
    return std::make_shared<const ImplicitSparseMonodromy>(A, steps, settings);
  };
  auto solve = [&](int steps, const Eigen::VectorXd& start) {
    const std::shared_ptr<const MonodromyAction> monodromy = make_action(steps);
    const MonodromyAction& phi = *monodromy;
    Level level =
        dense ? dense_level(phi, want) : arnoldi_level(phi, want, subspace, start, options);
    if (!level.complete && options.subspace_iterations > 0) {
      result.warn("Arnoldi did not converge within " + std::to_string(options.max_restarts) +
                  " restarts at " + std::to_string(steps) +
                  " steps; block subspace iteration was used");
      const long arnoldi_applications = level.applications, arnoldi_products = level.products;
      level = subspace_level(phi, want, subspace, level, options);
      level.applications += arnoldi_applications;
      level.products += arnoldi_products;
    }
    level.monodromy = monodromy;
    result.operator_applications += level.applications;
    result.sparse_products += level.products;
    result.linear_solves += level.solves;
    result.factorizations += level.factorizations;
    return level;
  };
  auto start_from = [&](const Level& level) {
    Eigen::VectorXd v = level.vectors.real().rowwise().sum() + level.vectors.imag().rowwise().sum();
    return Eigen::VectorXd(v);
  };

  // Each level's change against the one before, per value.
  auto measure_change = [&](Level& level, const Level* before) {
    level.change.setConstant(level.multipliers.size(), INFINITY);
    if (before)
      for (Eigen::Index i = 0; i < level.multipliers.size(); ++i)
        level.change[i] = std::abs(log_ratio_to_nearest(level.multipliers, i, before->multipliers));
  };
  // The extrapolation is taken for a value whose change shrank at least 10 times since the level
  // before (16 in the asymptotic range of an h⁴ error), and not for the others (a cluster of
  // nearly equal multipliers, which moves like the root of the error, or a first pair of levels).
  auto asymptotic = [&](const Level& finer, const Level& coarser, Eigen::Index i) {
    if (options.steps > 0 || !std::isfinite(finer.change[i])) return false;
    const Eigen::Index nearest = nearest_index(finer.multipliers, i, coarser.multipliers);
    // The first level has no change (∞): its pair with the second is never extrapolated.
    return nearest >= 0 && coarser.change.size() > nearest &&
           std::isfinite(coarser.change[nearest]) &&
           coarser.change[nearest] >= 10.0 * finer.change[i];
  };
  // The per-value discretization estimate (1/s) of what is returned.
  auto value_estimate = [&](const Level& finer, const Level& coarser, Eigen::Index i) {
    return finer.change[i] / P /
           (asymptotic(finer, coarser, i) ? estimate_divisor(*finer.monodromy) : 1.0);
  };

  Level current = solve(first_steps(A, options), Eigen::VectorXd());
  measure_change(current, nullptr);
  Level finer = solve(2 * current.steps, start_from(current));
  measure_change(finer, &current);
  Eigen::Index count = returned_count(finer.multipliers, K);
  // Over the values that steer (see steering_resolution); NaN-safe: anything not finite is ∞.
  auto estimate_of = [&](const Level& coarser, const Level& fine) {
    double worst = 0.0, scale = 1.0 / P;
    for (Eigen::Index i = 0; i < count; ++i) {
      if (std::abs(fine.multipliers[i]) < steering_resolution * std::abs(fine.multipliers[0]))
        break;
      const double d = value_estimate(fine, coarser, i);
      worst = std::isfinite(d) ? std::max(worst, d) : INFINITY;
      scale = std::max(scale, std::abs(std::log(fine.multipliers[i])) / P);
    }
    return worst / scale;
  };
  double estimate = estimate_of(current, finer);
  if (options.progress) options.progress({finer.steps, result.operator_applications, estimate});
  while (options.steps == 0 && !(estimate <= options.tolerance) &&
         2L * finer.steps <= options.max_steps) {
    current = std::move(finer);
    finer = solve(2 * current.steps, start_from(current));
    measure_change(finer, &current);
    count = returned_count(finer.multipliers, K);
    estimate = estimate_of(current, finer);
    if (options.progress) options.progress({finer.steps, result.operator_applications, estimate});
  }
  // With a fixed step count the coarser level is the result and the finer one the estimate.
  const Level& kept = options.steps > 0 ? current : finer;
  count = returned_count(kept.multipliers, K);
  const Eigen::Index resolved_count = count;
  for (Eigen::Index i = 0; i < kept.multipliers.size(); ++i)
    if (!std::isfinite(std::abs(kept.multipliers[i])))
      throw NumericalError(
          "a multiplier is out of the double range (|Re ω|·P above about 700): the sparse route "
          "applies Φ unscaled; use the dense route, or a shorter period");

  SparseMonodromyWork residual_work;
  result.residuals =
      residuals(*kept.monodromy, kept, count, result.operator_applications, residual_work);
  result.sparse_products += residual_work.products;
  result.linear_solves += residual_work.solves;
  result.factorizations += residual_work.factorizations;
  const double divisor = richardson_divisor(*kept.monodromy),
               cautious = estimate_divisor(*kept.monodromy);
  result.count = static_cast<int>(count);
  result.steps = kept.steps;
  const Level& other_level = options.steps > 0 ? finer : current;
  result.log_multipliers.resize(count);
  Eigen::VectorXd differences(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    const std::complex<double> step =
        options.steps > 0 ? log_ratio_to_nearest(kept.multipliers, i, finer.multipliers)
                          : log_ratio_to_nearest(kept.multipliers, i, current.multipliers);
    const bool extrapolated = asymptotic(finer, current, i);
    result.log_multipliers[i] =
        std::log(kept.multipliers[i]) + (extrapolated ? step / divisor : 0.0);
    // Fixed steps: |ω_N − ω_2N| is (2^p − 1)/2^p of the N-step values' error in the asymptotic
    // range of an order-p rule, so it is scaled up to that error (p − 1 for Radau IIA, above).
    differences[i] = std::abs(step) / P *
                     (options.steps > 0 ? (cautious + 1.0) / cautious
                      : extrapolated    ? 1.0 / cautious
                                        : 1.0);
  }
  result.multipliers = result.log_multipliers.array().exp();
  for (Eigen::Index i = 0; i < count; ++i)  // a real multiplier stays real (no 1e-16 i)
    if (kept.multipliers[i].imag() == 0.0) result.multipliers[i].imag(0.0);
  result.log_multipliers = result.multipliers.array().log();  // the imaginary part in (−π, π]
  result.exponents = result.log_multipliers / P;
  result.absolute_errors.resize(count);
  double scale = 1.0 / P;
  for (Eigen::Index i = 0; i < count; ++i)
    scale = std::max(scale, std::abs(result.exponents[i]));
  for (Eigen::Index i = 0; i < count; ++i) {
    result.absolute_errors[i] = differences[i] + result.residuals[i] / P;
    result.converged_values.push_back(result.absolute_errors[i] <= options.tolerance * scale);
  }
  result.absolute_error_estimate =
      result.absolute_errors.size() ? result.absolute_errors.maxCoeff() : 0.0;
  // Radau IIA's |R(iy)| ≈ 3/|y| for |y| ≫ 1: a mode oscillating faster than about 1/h is damped
  // away at both step counts alike, so the doubling cannot see that it is missing.
  const double h = P / kept.steps;
  if (implicit && h * bounds.skew_norm > 1.0)
    result.warn(
        "the implicit steps (h = " + format_number(h) +
        " s) damp modes oscillating faster than about 1/h, and A's skew part allows up to " +
        format_number(bounds.skew_norm) +
        " rad/s: a lightly damped fast mode could be missing from the leading values (more "
        "steps: --initial-steps)");
  result.error_estimate = result.absolute_error_estimate / scale;
  if (!current.complete || !finer.complete)
    result.warn("neither Arnoldi (" + std::to_string(options.max_restarts) +
                    " restarts) nor block subspace iteration (" +
                    std::to_string(options.subspace_iterations) +
                    " iterations) converged every Ritz value",
                Status::not_converged);
  const bool all_found = kept.multipliers.size() >= std::min<Eigen::Index>(want, n);
  if (resolved_count < K && all_found)
    result.warn(std::to_string(K - resolved_count) + " of the " + std::to_string(K) +
                    " values requested are below " + format_number(noise_resolution) +
                    " of the largest multiplier, where the monodromy's action resolves nothing "
                    "(a stiff system: the dense route resolves them)",
                Status::not_converged);
  if (!all_found)
    result.warn("only " + std::to_string(kept.multipliers.size()) + " of the " +
                    std::to_string(want) + " Ritz values converged",
                Status::not_converged);
  if (kept.terms_exhausted || other_level.terms_exhausted)
    result.warn("an exponential's Taylor series reached its term cap before the tolerance",
                Status::not_converged);
  if (std::count(result.converged_values.begin(), result.converged_values.end(), false) > 0)
    result.warn("some values miss the tolerance (see their error estimates)",
                Status::not_converged);
  if (!(result.error_estimate <= options.tolerance))
    result.warn("error estimate " + format_number(result.error_estimate) + " above the tolerance " +
                    format_number(options.tolerance) + " at " + std::to_string(kept.steps) +
                    " steps (max_steps " + std::to_string(options.max_steps) + ")",
                Status::not_converged);
  return result;
}

}  // namespace floquet
