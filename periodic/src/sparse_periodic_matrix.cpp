#include "floquet/sparse_periodic_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace floquet {
namespace {

std::string shape(const SparseRowMatrix& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void require_term(const SparseRowMatrix& m, Eigen::Index n, const std::string& field) {
  if (m.rows() != n || m.cols() != n)
    throw InputError(
        "", field, "expected " + std::to_string(n) + "x" + std::to_string(n) + ", got " + shape(m));
  for (Eigen::Index i = 0; i < m.outerSize(); ++i)  // also right for an uncompressed m
    for (SparseRowMatrix::InnerIterator it(m, i); it; ++it)
      if (!std::isfinite(it.value())) throw InputError("", field, "has non-finite entries");
}

// The values of m placed on `pattern` (compressed), which contains m's pattern: both have their
// columns sorted within each row, so one merge per row finds every position.
Eigen::VectorXd values_on(const SparseRowMatrix& pattern, const SparseRowMatrix& m) {
  Eigen::VectorXd values = Eigen::VectorXd::Zero(pattern.nonZeros());
  if (m.size() == 0) return values;
  const auto* outer = pattern.outerIndexPtr();
  const auto* columns = pattern.innerIndexPtr();
  for (Eigen::Index i = 0; i < m.outerSize(); ++i) {
    auto position = outer[i];
    for (SparseRowMatrix::InnerIterator it(m, i); it; ++it) {
      while (columns[position] < it.col())
        ++position;
      values[position] += it.value();
    }
  }
  return values;
}

double one_norm(const SparseRowMatrix& m) {
  if (m.size() == 0) return 0.0;
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(m.cols());
  for (Eigen::Index i = 0; i < m.outerSize(); ++i)
    for (SparseRowMatrix::InnerIterator it(m, i); it; ++it)
      sums[it.col()] += std::abs(it.value());
  return sums.size() ? sums.maxCoeff() : 0.0;
}

// The one-norm of the matrix with these values on the pattern (the pattern's value order), read
// from the values and the column indices without forming the matrix.
double one_norm_on_pattern(const SparseRowMatrix& pattern, const Eigen::VectorXd& values) {
  if (pattern.cols() == 0) return 0.0;
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(pattern.cols());
  const auto* columns = pattern.innerIndexPtr();
  for (Eigen::Index p = 0; p < values.size(); ++p)
    sums[columns[p]] += std::abs(values[p]);
  return sums.maxCoeff();
}

}  // namespace

SparsePeriodicMatrix SparsePeriodicMatrix::harmonic(double period, const SparseRowMatrix& constant,
                                                    const std::vector<SparseHarmonic>& terms) {
  if (!std::isfinite(period) || period <= 0.0)
    throw InputError("", "period", "must be a finite number > 0, got " + format_number(period, 6));
  const Eigen::Index n = constant.rows();
  if (constant.cols() != n)
    throw InputError("", "A.constant", "must be square, got " + shape(constant));
  require_term(constant, n, "A.constant");
  std::map<int, const SparseHarmonic*> by_order;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const std::string where = "A.harmonics[" + std::to_string(k) + "]";
    if (terms[k].order <= 0) throw InputError("", where + ".order", "must be a positive integer");
    if (!by_order.emplace(terms[k].order, &terms[k]).second)
      throw InputError("", where + ".order",
                       "order " + std::to_string(terms[k].order) + " repeated");
    if (terms[k].cos.size()) require_term(terms[k].cos, n, where + ".cos");
    if (terms[k].sin.size()) require_term(terms[k].sin, n, where + ".sin");
  }
  SparsePeriodicMatrix A;
  A.period_ = period;
  // The union pattern: the sum of the terms' patterns with all values 1 (no cancellation).
  auto ones = [](const SparseRowMatrix& m) {
    SparseRowMatrix p = m;
    std::fill(p.valuePtr(), p.valuePtr() + p.nonZeros(), 1.0);
    return p;
  };
  SparseRowMatrix pattern = ones(constant);
  for (const auto& [order, term] : by_order) {
    if (term->cos.size()) pattern += ones(term->cos);
    if (term->sin.size()) pattern += ones(term->sin);
  }
  pattern.makeCompressed();
  A.pattern_ = std::move(pattern);
  A.constant_ = values_on(A.pattern_, constant);
  for (const auto& [order, term] : by_order) {
    A.orders_.push_back(order);
    A.cos_.push_back(values_on(A.pattern_, term->cos));
    A.sin_.push_back(values_on(A.pattern_, term->sin));
  }
  return A;
}

SparsePeriodicMatrix SparsePeriodicMatrix::piecewise_constant(
    double period, const std::vector<SparseRowMatrix>& samples) {
  if (!std::isfinite(period) || period <= 0.0)
    throw InputError("", "period", "must be a finite number > 0, got " + format_number(period, 6));
  if (samples.empty()) throw InputError("", "A.samples", "needs at least one sample");
  const Eigen::Index n = samples.front().rows();
  if (samples.front().cols() != n)
    throw InputError("", "A.samples[0]", "must be square, got " + shape(samples.front()));
  SparseRowMatrix pattern(n, n);
  for (std::size_t j = 0; j < samples.size(); ++j) {
    require_term(samples[j], n, "A.samples[" + std::to_string(j) + "]");
    SparseRowMatrix ones = samples[j];
    std::fill(ones.valuePtr(), ones.valuePtr() + ones.nonZeros(), 1.0);
    pattern += ones;
  }
  pattern.makeCompressed();
  SparsePeriodicMatrix A;
  A.period_ = period;
  A.pattern_ = std::move(pattern);
  A.constant_ = Eigen::VectorXd::Zero(A.pattern_.nonZeros());
  for (const SparseRowMatrix& sample : samples) {
    A.pieces_.push_back(values_on(A.pattern_, sample));
    A.constant_ += A.pieces_.back() / static_cast<double>(samples.size());
  }
  return A;
}

SparsePeriodicMatrix SparsePeriodicMatrix::from_dense(const PeriodicMatrix& A) {
  if (A.form() == PeriodicMatrix::Form::sampled &&
      A.interpolation() == Interpolation::piecewise_constant) {
    std::vector<SparseRowMatrix> samples;
    for (const Eigen::MatrixXd& sample : A.samples())
      samples.push_back(sample.sparseView(1.0, 0.0));
    return piecewise_constant(A.period(), samples);
  }
  if (!A.has_harmonic_series())
    throw InputError("", "A",
                     "the sparse route takes a harmonic series (constant/harmonics or "
                     "trigonometric samples) or piecewise-constant samples");
  std::vector<SparseHarmonic> terms;
  for (const Harmonic& h : A.harmonics())
    terms.push_back({h.order, h.cos.sparseView(1.0, 0.0), h.sin.sparseView(1.0, 0.0)});
  return harmonic(A.period(), A.constant_term().sparseView(1.0, 0.0), terms);
}

double SparsePeriodicMatrix::mean_trace() const {
  double trace = 0.0;
  const auto* outer = pattern_.outerIndexPtr();
  const auto* columns = pattern_.innerIndexPtr();
  for (Eigen::Index i = 0; i < pattern_.outerSize(); ++i)
    for (auto position = outer[i]; position < outer[i + 1]; ++position)
      if (columns[position] == i) trace += constant_[position];
  return trace;
}

double SparsePeriodicMatrix::norm_bound() const {
  auto norm_of = [&](const Eigen::VectorXd& values) {
    return one_norm_on_pattern(pattern_, values);
  };
  if (!pieces_.empty()) {
    double largest = 0.0;
    for (const Eigen::VectorXd& piece : pieces_)
      largest = std::max(largest, norm_of(piece));
    return largest;
  }
  double bound = norm_of(constant_);
  for (std::size_t k = 0; k < orders_.size(); ++k)
    bound += norm_of(cos_[k]) + norm_of(sin_[k]);
  return bound;
}

void SparsePeriodicMatrix::combination(std::span<const double> times,
                                       std::span<const double> weights,
                                       SparseRowMatrix& out) const {
  if (times.size() != weights.size())
    throw InputError("", "weights",
                     "expected one weight per time, got " + std::to_string(weights.size()) +
                         " for " + std::to_string(times.size()));
  // `out` keeps the pattern across calls; anything else gets it (compared by its arrays, since
  // an equal count of nonzeros does not make an equal pattern).
  const bool same_pattern =
      out.isCompressed() && out.rows() == pattern_.rows() && out.cols() == pattern_.cols() &&
      out.nonZeros() == pattern_.nonZeros() &&
      (out.innerIndexPtr() == pattern_.innerIndexPtr() ||
       (std::equal(pattern_.outerIndexPtr(), pattern_.outerIndexPtr() + pattern_.outerSize() + 1,
                   out.outerIndexPtr()) &&
        std::equal(pattern_.innerIndexPtr(), pattern_.innerIndexPtr() + pattern_.nonZeros(),
                   out.innerIndexPtr())));
  if (!same_pattern) out = pattern_;
  Eigen::Map<Eigen::VectorXd> values(out.valuePtr(), out.nonZeros());
  if (!pieces_.empty()) {
    values.setZero();
    const auto count = static_cast<double>(pieces_.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      const double phase = times[i] / period_ - std::floor(times[i] / period_);  // in [0, 1)
      const auto j = std::min(pieces_.size() - 1, static_cast<std::size_t>(phase * count));
      values += weights[i] * pieces_[j];
    }
    return;
  }
  double total = 0.0;
  for (double w : weights)
    total += w;
  values = total * constant_;
  const double omega = 2.0 * pi / period_;
  for (std::size_t k = 0; k < orders_.size(); ++k) {
    double c = 0.0, s = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const double phase = orders_[k] * omega * times[i];
      c += weights[i] * std::cos(phase);
      s += weights[i] * std::sin(phase);
    }
    values += c * cos_[k] + s * sin_[k];
  }
}

SparseRowMatrix SparsePeriodicMatrix::at(double t) const {
  SparseRowMatrix out;
  const double times[] = {t}, weights[] = {1.0};
  combination(times, weights, out);
  return out;
}

namespace {
SparseRowMatrix on_pattern(const SparseRowMatrix& pattern, const Eigen::VectorXd& values) {
  SparseRowMatrix out = pattern;
  Eigen::Map<Eigen::VectorXd>(out.valuePtr(), out.nonZeros()) = values;
  return out;
}
}  // namespace

SpectralBounds SparsePeriodicMatrix::spectral_bounds() const {
  const Eigen::Index n = rows();
  auto parts = [&](const Eigen::VectorXd& values, bool centre, Eigen::VectorXd& low,
                   Eigen::VectorXd& high, double& skew) {
    const SparseRowMatrix M = on_pattern(pattern_, values);
    const SparseRowMatrix T = M.transpose();
    const SparseRowMatrix sym = 0.5 * (M + T), anti = 0.5 * (M - T);
    for (int r = 0; r < n; ++r) {
      double diagonal = 0.0, off = 0.0;
      for (SparseRowMatrix::InnerIterator it(sym, r); it; ++it) {
        if (it.col() == r)
          diagonal += it.value();
        else
          off += std::abs(it.value());
      }
      // A harmonic term swings both ways: its diagonal counts with either sign.
      if (!centre) off += std::abs(diagonal), diagonal = 0.0;
      low[r] += diagonal - off;
      high[r] += diagonal + off;
    }
    skew += one_norm(anti);
  };
  SpectralBounds bounds;
  if (!pieces_.empty()) {  // the pieces' own bounds, the widest of them
    bounds.lowest_symmetric = INFINITY, bounds.highest_symmetric = -INFINITY;
    for (const Eigen::VectorXd& piece : pieces_) {
      Eigen::VectorXd low = Eigen::VectorXd::Zero(n), high = low;
      double skew = 0.0;
      parts(piece, true, low, high, skew);
      bounds.lowest_symmetric = std::min(bounds.lowest_symmetric, low.minCoeff());
      bounds.highest_symmetric = std::max(bounds.highest_symmetric, high.maxCoeff());
      bounds.skew_norm = std::max(bounds.skew_norm, skew);
    }
    return bounds;
  }
  Eigen::VectorXd low = Eigen::VectorXd::Zero(n), high = low;
  parts(constant_, true, low, high, bounds.skew_norm);
  double swing = 0.0, swing_skew = 0.0;
  for (std::size_t k = 0; k < orders_.size(); ++k)
    for (const Eigen::VectorXd* term : {&cos_[k], &sin_[k]}) {
      Eigen::VectorXd l = Eigen::VectorXd::Zero(n), h = l;
      parts(*term, false, l, h, swing_skew);
      swing += h.maxCoeff();
    }
  bounds.lowest_symmetric = low.minCoeff() - swing;
  bounds.highest_symmetric = high.maxCoeff() + swing;
  bounds.skew_norm += swing_skew;
  return bounds;
}

SparseRowMatrix SparsePeriodicMatrix::constant_term() const {
  return on_pattern(pattern_, constant_);
}

SparseRowMatrix SparsePeriodicMatrix::cos_term(std::size_t index) const {
  if (index >= cos_.size()) throw InputError("", "harmonic", "no term " + std::to_string(index));
  return on_pattern(pattern_, cos_[index]);
}

SparseRowMatrix SparsePeriodicMatrix::sin_term(std::size_t index) const {
  if (index >= sin_.size()) throw InputError("", "harmonic", "no term " + std::to_string(index));
  return on_pattern(pattern_, sin_[index]);
}

}  // namespace floquet
