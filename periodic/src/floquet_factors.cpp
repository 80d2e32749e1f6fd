#include "floquet/floquet_factors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "floquet/errors.hpp"
#include "floquet/exponents.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/linalg/logm.hpp"
#include "floquet/monodromy.hpp"

namespace floquet {
namespace {

constexpr double pi = std::numbers::pi;

std::string short_number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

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
    const double d = std::hypot(accurate[i].real() - target.real(),
                                std::remainder(accurate[i].imag() - target.imag(), 2 * pi));
    if (d < distance) distance = d, best = accurate[i];
  }
  return best;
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

FloquetFactors::FloquetFactors(const PeriodicMatrix& A, const FloquetFactorOptions& options)
    : A_(A), rule_(options.rule) {
  if (A.rows() != A.cols())
    throw InputError(
        "", "A",
        "must be square, got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()));
  if (options.grid < 0) throw InputError("", "grid", "must be ≥ 0");
  if (options.harmonics < 0) throw InputError("", "harmonics", "must be ≥ 0");
  if (options.steps < 0) throw InputError("", "steps", "must be ≥ 0");
  if (!(options.tolerance > 0.0)) throw InputError("", "tolerance", "must be > 0");
  const Eigen::Index n = A.rows();
  const double P = A.period();

  // Steps: enough for the tolerance, a multiple of the grid and of the breakpoint segments (so
  // that the step grid is uniform for equal segments).
  int m = options.steps;
  if (m == 0) {
    ExponentOptions eo;
    eo.rule = options.rule == StepRule::npass ? StepRule::magnus6 : options.rule;
    eo.tolerance = options.tolerance;
    m = poincare_exponents(A, eo).steps;
  }
  const int grid = options.grid > 0 ? options.grid : m;
  const int segments = static_cast<int>(A.breakpoints().size());
  const long multiple = std::lcm(static_cast<long>(grid), static_cast<long>(segments));
  m = static_cast<int>(((m + multiple - 1) / multiple) * multiple);
  steps_ = m;

  SteppingOptions stepping;
  stepping.rule = options.rule;
  stepping.steps = m;
  const StepFactors factors = step_factors(A, stepping);
  step_t_ = factors.grid;
  const double h = P / m;
  for (int k = 0; k < m; ++k)
    if (std::abs(step_t_[k + 1] - step_t_[k] - h) > 1e-12 * P)
      throw InputError(
          "", "A",
          "Floquet factors need a uniform step grid; the breakpoints of A are not equally spaced");

  const Eigen::MatrixXd M = monodromy(factors);
  const Eigen::VectorXcd accurate = log_multipliers(grouped_factors(factors, 1e3));
  const linalg::EigenDecomposition eig = linalg::eigen_decomposition(M);

  // Real modal basis from the eigenvectors of M.
  std::vector<Mode> modes;
  std::vector<int> negative;  // indices into `modes` of 1×1 negative-multiplier modes
  double worst_mismatch = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> theta = eig.values[i];
    if (theta.imag() < 0.0) continue;  // LAPACK lists a pair positive member first; it carries both
    double mismatch = 0.0;
    const std::complex<double> log = nearest_log(theta, accurate, mismatch);
    worst_mismatch = std::max(worst_mismatch, mismatch / std::max(1.0, std::abs(log)));
    if (theta.imag() > 0.0) {
      // A pair: its invariant plane is spanned by the real and imaginary parts of the eigenvector.
      Mode mode;
      mode.columns.resize(n, 2);
      mode.columns.col(0) = eig.vectors.col(i).real();
      mode.columns.col(1) = eig.vectors.col(i).imag();
      mode.block.resize(2, 2);
      const bool numerically_real = theta.imag() <= 1e-13 * std::abs(theta);
      if (numerically_real && theta.real() < 0.0) {
        // Two equal negative multipliers (rounding made them a pair): one block with Im = π/P,
        // e^{J_b P} = −r I, so the columns stay P-periodic.
        const double sigma = std::log(-theta.real()) / P;
        mode.block << sigma, pi / P, -pi / P, sigma;
        mode.exponent = {sigma, pi / P};
        modes.push_back(std::move(mode));
      } else if (numerically_real) {
        // Two equal positive multipliers: two real 1×1 modes on the same plane.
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
      continue;
    }
    Mode mode;
    Eigen::VectorXd v = eig.vectors.col(i).real();
    v /= v.norm();
    mode.columns = v;
    mode.block = Eigen::MatrixXd::Constant(1, 1, log.real() / P);
    mode.sign = theta.real() < 0.0 ? -1.0 : 1.0;
    mode.exponent = {log.real() / P, theta.real() < 0.0 ? pi / P : 0.0};
    if (theta.real() < 0.0) negative.push_back(static_cast<int>(modes.size()));
    modes.push_back(std::move(mode));
  }
  if (worst_mismatch > 1e-6)
    warnings_.push_back(
        "the formed monodromy's eigenvalues differ from the periodic-Schur ones by " +
        short_number(worst_mismatch) +
        " (relative): the eigenvectors of very small multipliers are inaccurate");

  // Equal negative multipliers pair into one real block with imaginary part π/P: e^{J_b P} = −r I,
  // so those columns stay P-periodic.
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

  Eigen::MatrixXd F0(n, n);
  J_ = Eigen::MatrixXd::Zero(n, n);
  signature_.resize(n);
  int column = 0;
  for (const Mode& mode : kept) {
    const int size = static_cast<int>(mode.columns.cols());
    F0.middleCols(column, size) = mode.columns;
    J_.block(column, column, size, size) = mode.block;
    signature_.segment(column, size).setConstant(mode.sign);
    blocks_.push_back({column, size, mode.exponent});
    column += size;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(F0);
  const double smallest = svd.singularValues().minCoeff();
  eigenvector_condition_ = smallest > 0.0 ? svd.singularValues().maxCoeff() / smallest : INFINITY;
  if (column != n || !(eigenvector_condition_ <= options.defective_condition)) {
    // Nearly defective: the eigenvector basis is not a valid coordinate change. Use the real
    // logarithm of M itself (F(0) = I); J is then not block-diagonal.
    try {
      J_ = linalg::logm(M) / P;
    } catch (const linalg::NoRealLogarithm&) {
      throw NumericalError("the monodromy is nearly defective (eigenvector condition " +
                           short_number(eigenvector_condition_) +
                           ") and has negative real multipliers: real Floquet factors for this "
                           "case are not supported yet");
    }
    warnings_.push_back("monodromy nearly defective (eigenvector condition " +
                        short_number(eigenvector_condition_) +
                        "): using J = logm(M)/P and F(0) = I; J is not block-diagonal");
    fallback_ = true;
    F0 = Eigen::MatrixXd::Identity(n, n);
    signature_ = Eigen::VectorXd::Ones(n);
    blocks_.clear();
    eigenvector_condition_ = 1.0;
  }
  const bool all_positive = (signature_.array() > 0.0).all();
  const bool all_negative = (signature_.array() < 0.0).all();
  periodicity_ = all_positive ? FactorPeriodicity::periodic
                              : (all_negative ? FactorPeriodicity::antiperiodic
                                              : FactorPeriodicity::double_period);

  // F(t_{k+1}) = H_{k+1} F(t_k) e^{−J h}: every column stays O(1).
  const Eigen::MatrixXd decay = linalg::expm(-J_ * h);
  step_F_.resize(m + 1);
  step_F_[0] = F0;
  for (int k = 0; k < m; ++k)
    step_F_[k + 1] = factors.factors[k] * step_F_[k] * decay;
  closure_residual_ = (step_F_[m] - F0 * signature_.asDiagonal()).norm() / F0.norm();
  if (closure_residual_ > 1e-6)
    warnings_.push_back("F(P) deviates from F(0)·D by " + short_number(closure_residual_) +
                        " (relative)");

  const int stride = m / grid;
  for (int k = 0; k < grid; ++k) {
    grid_t_.push_back(step_t_[k * stride]);
    grid_F_.push_back(step_F_[k * stride]);
  }

  // Harmonic fit of F⁻¹ over the period of F, from the inverses at the step points.
  fit_period_ = periodicity_ == FactorPeriodicity::periodic ? P : 2.0 * P;
  std::vector<Eigen::MatrixXd> samples;
  for (int k = 0; k < m; ++k)
    samples.push_back(step_F_[k].inverse());
  if (periodicity_ != FactorPeriodicity::periodic)
    for (int k = 0; k < m; ++k)
      samples.push_back(signature_.asDiagonal() * samples[k]);
  const PeriodicMatrix interpolant =
      PeriodicMatrix::sampled(fit_period_, samples, Interpolation::trigonometric);
  std::vector<Harmonic> terms;
  for (const Harmonic& term : interpolant.harmonics())
    if (term.order <= options.harmonics) terms.push_back(term);
  inverse_fit_ = PeriodicMatrix::harmonic(fit_period_, interpolant.constant_term(), terms);
  double largest = 0.0, deviation = 0.0;
  for (int k = 0; k < m; ++k) {
    const double t = step_t_[k] + 0.5 * h;
    const Eigen::MatrixXd exact = F_inverse(t);
    largest = std::max(largest, exact.norm());
    deviation = std::max(deviation, (exact - inverse_fit_(t)).norm());
  }
  inverse_fit_residual_ = deviation / largest;
}

Eigen::VectorXcd FloquetFactors::exponents() const {
  Eigen::VectorXcd values(J_.rows());
  if (fallback_) {
    values = linalg::eigenvalues(J_);
  } else {
    Eigen::Index i = 0;
    for (const ModalBlock& b : blocks_) {
      values[i++] = b.exponent;
      if (b.size == 2) values[i++] = std::conj(b.exponent);
    }
  }
  // Principal values, as poincare_exponents(): imaginary parts in (−π/P, π/P].
  const double P = A_.period(), omega = 2.0 * pi / P;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    double im = std::remainder(values[i].imag(), omega);
    if (im <= -pi / P) im += omega;
    values[i].imag(im);
  }
  std::sort(values.data(), values.data() + values.size(),
            [](std::complex<double> a, std::complex<double> b) {
              return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
            });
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
    value = stepper->step(step_t_[k], r).transition * value * linalg::expm(-J_ * tau);
  }
  // F(t + qP) = F(t) D^q.
  if (std::fmod(std::abs(periods), 2.0) == 1.0) value = value * signature_.asDiagonal();
  return value;
}

}  // namespace floquet
