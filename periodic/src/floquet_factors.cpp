#include "floquet/floquet_factors.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/format.hpp"
#include "floquet/harmonic_fit.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/linalg/logm.hpp"
#include "floquet/monodromy.hpp"
#include "floquet/spectrum.hpp"
#include "kernel_boundary.hpp"

namespace floquet {
namespace {

// A candidate mode before assembly: its real basis columns and its block of J.
struct Mode {
  Eigen::MatrixXd columns;  // n × size
  Eigen::MatrixXd block;    // size × size
  double sign = 1.0;        // column signature: F(t + P) = F(t) · sign
  std::complex<double> exponent;
};

// Sorts modes by decreasing real part of the exponent, then decreasing imaginary part.
void sort_modes(std::vector<Mode>& modes) {
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    if (a.exponent.real() != b.exponent.real()) return a.exponent.real() > b.exponent.real();
    return a.exponent.imag() > b.exponent.imag();
  });
}

// The accurate ln Θ (periodic Schur) nearest to ln θ (from the formed monodromy).
std::complex<double> nearest_log(std::complex<double> theta, const Eigen::VectorXcd& accurate,
                                 double& distance) {
  const std::complex<double> target = std::log(theta);
  distance = INFINITY;
  std::complex<double> best = target;
  for (Eigen::Index i = 0; i < accurate.size(); ++i) {
    const double d = exponent_distance(accurate[i], target, 2 * pi);
    if (d < distance) distance = d, best = accurate[i];
  }
  return best;
}

// The modes of a complex eigenvalue θ (positive imaginary part) with eigenvector v: a pair block,
// or, when θ is numerically real, one block of two equal negative multipliers (Im = π/P, so that
// e^{J_b P} = −r I and the columns stay P-periodic) or two real 1×1 modes on the same plane.
void add_pair_modes(std::vector<Mode>& modes, std::complex<double> theta, std::complex<double> log,
                    const Eigen::VectorXcd& v, double P) {
  Mode mode;
  mode.columns.resize(v.size(), 2);
  mode.columns.col(0) = v.real();
  mode.columns.col(1) = v.imag();
  mode.block.resize(2, 2);
  const bool numerically_real = theta.imag() <= 1e-13 * std::abs(theta);
  if (numerically_real && theta.real() < 0.0) {
    const double sigma = std::log(-theta.real()) / P;
    mode.block << sigma, pi / P, -pi / P, sigma;
    mode.exponent = {sigma, pi / P};
    modes.push_back(std::move(mode));
  } else if (numerically_real) {
    for (int c = 0; c < 2; ++c) {
      Mode single;
      single.columns = mode.columns.col(c).normalized();
      single.block = Eigen::MatrixXd::Constant(1, 1, std::log(theta.real()) / P);
      single.exponent = {single.block(0, 0), 0.0};
      modes.push_back(std::move(single));
    }
  } else {
    const double sigma = log.real() / P, omega = std::abs(log.imag()) / P;
    mode.block << sigma, omega, -omega, sigma;
    mode.exponent = {sigma, omega};
    modes.push_back(std::move(mode));
  }
}

// The mode of a real eigenvalue θ with eigenvector v (sign −1 for a negative multiplier).
Mode real_mode(double theta, std::complex<double> log, const Eigen::VectorXd& v, double P) {
  Mode mode;
  mode.columns = v / v.norm();
  mode.block = Eigen::MatrixXd::Constant(1, 1, log.real() / P);
  mode.sign = theta < 0.0 ? -1.0 : 1.0;
  mode.exponent = {log.real() / P, theta < 0.0 ? pi / P : 0.0};
  return mode;
}

// Real modal basis from the eigenvectors of M, the exponents from the accurate (periodic Schur)
// logarithms. Returns the modes; `negative` gets the indices of 1×1 negative-multiplier modes and
// `mismatch` the largest relative distance between formed and accurate logarithms.
std::vector<Mode> modes_of(const linalg::EigenDecomposition& eig, const Eigen::VectorXcd& accurate,
                           double P, std::vector<int>& negative, double& mismatch) {
  std::vector<Mode> modes;
  mismatch = 0.0;
  for (Eigen::Index i = 0; i < eig.values.size(); ++i) {
    const std::complex<double> theta = eig.values[i];
    if (theta.imag() < 0.0) continue;  // LAPACK lists a pair positive member first; it carries both
    double distance = 0.0;
    const std::complex<double> log = nearest_log(theta, accurate, distance);
    mismatch = std::max(mismatch, distance / std::max(1.0, std::abs(log)));
    if (theta.imag() > 0.0) {
      add_pair_modes(modes, theta, log, eig.vectors.col(i), P);
      continue;
    }
    if (theta.real() < 0.0) negative.push_back(static_cast<int>(modes.size()));
    modes.push_back(real_mode(theta.real(), log, eig.vectors.col(i).real(), P));
  }
  return modes;
}

// Equal negative multipliers pair into one real block with imaginary part π/P: e^{J_b P} = −r I,
// so those columns stay P-periodic. Returns the remaining modes, sorted.
std::vector<Mode> merge_negative_pairs(std::vector<Mode> modes, const std::vector<int>& negative,
                                       double P) {
  const Eigen::Index n = modes.empty() ? 0 : modes.front().columns.rows();
  std::vector<bool> merged(modes.size(), false);
  for (std::size_t a = 0; a < negative.size(); ++a) {
    if (merged[negative[a]]) continue;
    for (std::size_t b = a + 1; b < negative.size(); ++b) {
      Mode& first = modes[negative[a]];
      Mode& second = modes[negative[b]];
      if (merged[negative[b]]) continue;
      if (std::abs(first.block(0, 0) - second.block(0, 0)) >
          1e-9 * std::max(1.0, std::abs(first.block(0, 0))))
        continue;
      Mode pair;
      pair.columns.resize(n, 2);
      pair.columns << first.columns, second.columns;
      const double sigma = 0.5 * (first.block(0, 0) + second.block(0, 0));
      pair.block.resize(2, 2);
      pair.block << sigma, pi / P, -pi / P, sigma;
      pair.exponent = {sigma, pi / P};
      first = std::move(pair);
      merged[negative[b]] = true;
      break;
    }
  }
  std::vector<Mode> kept;
  for (std::size_t k = 0; k < modes.size(); ++k)
    if (!merged[k]) kept.push_back(std::move(modes[k]));
  sort_modes(kept);
  return kept;
}

// Steps: enough for the tolerance, a multiple of the grid and of the breakpoint segments (so that
// the step grid is uniform for equal segments).
int choose_steps(const PeriodicMatrix& A, const FloquetFactorOptions& options, int& grid) {
  int m = options.steps;
  if (m == 0) {
    ExponentOptions eo;
    eo.stepping.rule = options.rule == StepRule::npass ? StepRule::magnus6 : options.rule;
    eo.tolerance = options.tolerance;
    m = poincare_exponents(A, eo).steps;
  }
  grid = options.grid > 0 ? options.grid : m;
  const int segments = static_cast<int>(A.breakpoints().size());
  const long multiple = std::lcm(static_cast<long>(grid), static_cast<long>(segments));
  return static_cast<int>(((m + multiple - 1) / multiple) * multiple);
}

void require_uniform(const std::vector<double>& t, double P) {
  const int m = static_cast<int>(t.size()) - 1;
  const double h = P / m;
  for (int k = 0; k < m; ++k)
    if (std::abs(t[k + 1] - t[k] - h) > 1e-12 * P)
      throw InputError(
          "", "A",
          "Floquet factors need a uniform step grid; the breakpoints of A are not equally spaced");
}

}  // namespace

std::string to_string(FactorPeriodicity periodicity) {
  switch (periodicity) {
    case FactorPeriodicity::periodic:
      return "periodic";
    case FactorPeriodicity::antiperiodic:
      return "antiperiodic";
    case FactorPeriodicity::double_period:
      return "2P";
  }
  return "unknown";
}

bool FloquetFactorOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(grid >= 0, "grid", "must be ≥ 0")
      .require(harmonics >= 0, "harmonics", "must be ≥ 0")
      .require(steps >= 0, "steps", "must be ≥ 0")
      .require(tolerance > 0.0, "tolerance", "must be > 0")
      .require(defective_condition >= 1.0, "defective_condition", "must be ≥ 1")
      .ok();
}

// The stages of compute_floquet_factors(), each filling part of the result.
struct FloquetFactorsBuilder {
  FloquetFactors& f;
  const FloquetFactorOptions& options;

  // J, F(0), D and the modal blocks from the monodromy's eigenvectors; false when the basis is
  // not a valid coordinate change (nearly defective monodromy).
  bool modal_basis(const Eigen::MatrixXd& M, const Eigen::VectorXcd& accurate) {
    const Eigen::Index n = M.rows();
    const double P = f.period();
    const linalg::EigenDecomposition eig =
        detail::translate_kernel_errors([&] { return linalg::eigen_decomposition(M); });
    std::vector<int> negative;
    double mismatch = 0.0;
    std::vector<Mode> modes = modes_of(eig, accurate, P, negative, mismatch);
    if (mismatch > 1e-6)
      f.warn("the formed monodromy's eigenvalues differ from the periodic-Schur ones by " +
             format_number(mismatch) +
             " (relative): the eigenvectors of very small multipliers are inaccurate");
    const std::vector<Mode> kept = merge_negative_pairs(std::move(modes), negative, P);

    Eigen::MatrixXd F0(n, n);
    f.J_ = Eigen::MatrixXd::Zero(n, n);
    f.signature_.resize(n);
    int column = 0;
    for (const Mode& mode : kept) {
      const int size = static_cast<int>(mode.columns.cols());
      F0.middleCols(column, size) = mode.columns;
      f.J_.block(column, column, size, size) = mode.block;
      f.signature_.segment(column, size).setConstant(mode.sign);
      f.blocks_.push_back({column, size, mode.exponent});
      column += size;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(F0);
    const double smallest = svd.singularValues().minCoeff();
    f.eigenvector_condition_ =
        smallest > 0.0 ? svd.singularValues().maxCoeff() / smallest : INFINITY;
    f.step_F_.assign(1, F0);
    return column == n && f.eigenvector_condition_ <= options.defective_condition;
  }

  // Nearly defective: the real logarithm of M itself (F(0) = I); J is then not block-diagonal.
  void logarithm_fallback(const Eigen::MatrixXd& M) {
    const Eigen::Index n = M.rows();
    f.J_ = detail::translate_kernel_errors([&]() -> Eigen::MatrixXd {
      try {
        return linalg::logm(M) / f.period();
      } catch (const linalg::NoRealLogarithm&) {
        throw NumericalError("the monodromy is nearly defective (eigenvector condition " +
                             format_number(f.eigenvector_condition_) +
                             ") and has negative real multipliers: real Floquet factors for this "
                             "case are not supported yet");
      }
    });
    f.warn("monodromy nearly defective (eigenvector condition " +
           format_number(f.eigenvector_condition_) +
           "): using J = logm(M)/P and F(0) = I; J is not block-diagonal");
    f.step_F_.assign(1, Eigen::MatrixXd::Identity(n, n));
    f.signature_ = Eigen::VectorXd::Ones(n);
    f.blocks_.clear();
    f.eigenvector_condition_ = 1.0;
  }

  void classify_periodicity() {
    const bool all_positive = (f.signature_.array() > 0.0).all();
    const bool all_negative = (f.signature_.array() < 0.0).all();
    f.periodicity_ = all_positive ? FactorPeriodicity::periodic
                                  : (all_negative ? FactorPeriodicity::antiperiodic
                                                  : FactorPeriodicity::double_period);
  }

  // F(t_{k+1}) = H_{k+1} F(t_k) e^{−J h}: every column stays O(1). Then the grid subset.
  void propagate(const StepFactors& factors, int grid) {
    const int m = factors.steps();
    const Eigen::MatrixXd decay =
        detail::translate_kernel_errors([&] { return linalg::expm(-f.J_ * (f.period() / m)); });
    const Eigen::MatrixXd F0 = f.step_F_.front();
    f.step_F_.resize(m + 1);
    for (int k = 0; k < m; ++k)
      f.step_F_[k + 1] = factors.factors[k] * f.step_F_[k] * decay;
    f.closure_residual_ = (f.step_F_[m] - F0 * f.signature_.asDiagonal()).norm() / F0.norm();
    if (f.closure_residual_ > 1e-6)
      f.warn("F(P) deviates from F(0)·D by " + format_number(f.closure_residual_) + " (relative)");
    const int stride = m / grid;
    for (int k = 0; k < grid; ++k) {
      f.grid_t_.push_back(f.step_t_[k * stride]);
      f.grid_F_.push_back(f.step_F_[k * stride]);
    }
  }

  // Harmonic fit of F⁻¹ over the period of F, from the inverses at the step points; residual at
  // the step midpoints.
  void fit_inverse() {
    const double P = f.period();
    const int m = f.steps_;
    f.fit_period_ = f.periodicity_ == FactorPeriodicity::periodic ? P : 2.0 * P;
    std::vector<Eigen::MatrixXd> samples;
    for (int k = 0; k < m; ++k)
      samples.push_back(f.step_F_[k].inverse());
    if (f.periodicity_ != FactorPeriodicity::periodic)
      for (int k = 0; k < m; ++k)
        samples.push_back(f.signature_.asDiagonal() * samples[k]);
    f.inverse_fit_ = truncated_harmonic_fit(f.fit_period_, samples, options.harmonics);
    std::vector<double> midpoints;
    for (int k = 0; k < m; ++k)
      midpoints.push_back(f.step_t_[k] + 0.5 * P / m);
    f.inverse_fit_residual_ = relative_fit_residual(
        f.inverse_fit_, [this](double t) { return f.F_inverse(t); }, midpoints);
  }
};

FloquetFactors compute_floquet_factors(const PeriodicMatrix& A,
                                       const FloquetFactorOptions& options) {
  require_square(A);
  require_valid(options);
  FloquetFactors f;
  f.A_ = A;
  int grid = 0;
  f.steps_ = choose_steps(A, options, grid);

  SteppingOptions stepping;
  stepping.rule = options.rule;
  stepping.steps = f.steps_;
  const StepFactors factors = step_factors(A, stepping);
  f.step_t_ = factors.grid;
  require_uniform(f.step_t_, A.period());

  const Eigen::MatrixXd M = monodromy(factors);
  const Eigen::VectorXcd accurate = log_multipliers(grouped_factors(factors, 1e3));
  FloquetFactorsBuilder build{f, options};
  if (!build.modal_basis(M, accurate)) build.logarithm_fallback(M);
  build.classify_periodicity();
  build.propagate(factors, grid);
  build.fit_inverse();
  return f;
}

std::string FloquetFactors::brief_report() const {
  return status_report() + ": " + std::to_string(blocks_.size()) + " modes (" +
         to_string(periodicity_) + (is_modal() ? "" : ", logarithm fallback") + "), " +
         std::to_string(steps_) + " steps, F^-1 fit residual " +
         format_number(inverse_fit_residual_);
}

Eigen::VectorXcd FloquetFactors::exponents() const {
  Eigen::VectorXcd values(J_.rows());
  if (!is_modal()) {
    values = detail::translate_kernel_errors([&] { return linalg::eigenvalues(J_); });
  } else {
    Eigen::Index i = 0;
    for (const ModalBlock& b : blocks_) {
      values[i++] = b.exponent;
      if (b.size == 2) values[i++] = std::conj(b.exponent);
    }
  }
  // Principal values, as poincare_exponents(): imaginary parts in (−π/P, π/P].
  for (Eigen::Index i = 0; i < values.size(); ++i)
    values[i] = principal_exponent(values[i], A_.period());
  sort_exponents(values);
  return values;
}

Eigen::MatrixXd FloquetFactors::F(double t) const {
  const double P = A_.period();
  const double periods = std::floor(t / P);
  double r = t - periods * P;
  if (r >= P) r = 0.0;
  const int m = steps_;
  int k = std::clamp(static_cast<int>(std::floor(r / P * m)), 0, m - 1);
  while (k > 0 && step_t_[k] > r)
    --k;
  const double tau = r - step_t_[k];
  Eigen::MatrixXd value = step_F_[k];
  if (tau > 0.0) {
    // Magnus-6 for the short step whatever the rule: pim is prepared only for its own step size.
    const auto stepper = make_stepper(StepRule::magnus6, A_);
    value = stepper->step(step_t_[k], r).transition * value *
            detail::translate_kernel_errors([&] { return linalg::expm(-J_ * tau); });
  }
  // F(t + qP) = F(t) D^q.
  if (std::fmod(std::abs(periods), 2.0) == 1.0) value = value * signature_.asDiagonal();
  return value;
}

}  // namespace floquet
