#include "floquet/periodic_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/linalg/gauss_legendre.hpp"

namespace floquet {
namespace {

constexpr double two_pi = 2.0 * pi;

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void require_period(double period) {
  if (!std::isfinite(period) || period <= 0.0)
    throw InputError("", "period", "must be a finite number > 0, got " + std::to_string(period));
}

void require_matrix(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                    const std::string& field) {
  if (m.rows() != rows || m.cols() != cols)
    throw InputError(
        "", field,
        "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " + shape(m));
  if (!m.allFinite()) throw InputError("", field, "has non-finite entries");
}

double one_norm(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff();
}

// Reduces t to [0, P).
double reduce(double t, double period) {
  double r = std::fmod(t, period);
  if (r < 0.0) r += period;
  if (r >= period) r = 0.0;
  return r;
}

}  // namespace

PeriodicMatrix::PeriodicMatrix() : mean_term_(0, 0) {}

double PeriodicMatrix::angular_frequency() const {
  return two_pi / period_;
}

PeriodicMatrix PeriodicMatrix::constant(double period, Eigen::MatrixXd value) {
  return harmonic(period, std::move(value), {});
}

PeriodicMatrix PeriodicMatrix::harmonic(double period, Eigen::MatrixXd mean,
                                        std::vector<Harmonic> terms) {
  require_period(period);
  if (!mean.allFinite()) throw InputError("", "constant", "has non-finite entries");
  std::set<int> orders;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    Harmonic& h = terms[k];
    const std::string field = "harmonics[" + std::to_string(k) + "]";
    if (h.order <= 0) throw InputError("", field + ".order", "must be a positive integer");
    if (!orders.insert(h.order).second)
      throw InputError("", field + ".order", "order " + std::to_string(h.order) + " repeats");
    if (h.cos.size() == 0) h.cos = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
    if (h.sin.size() == 0) h.sin = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
    require_matrix(h.cos, mean.rows(), mean.cols(), field + ".cos");
    require_matrix(h.sin, mean.rows(), mean.cols(), field + ".sin");
  }
  std::sort(terms.begin(), terms.end(),
            [](const Harmonic& a, const Harmonic& b) { return a.order < b.order; });
  PeriodicMatrix p;
  p.period_ = period;
  p.rows_ = mean.rows();
  p.cols_ = mean.cols();
  p.form_ = Form::harmonic;
  p.has_series_ = true;
  p.mean_term_ = std::move(mean);
  p.terms_ = std::move(terms);
  return p;
}

PeriodicMatrix PeriodicMatrix::sampled(double period, std::vector<Eigen::MatrixXd> samples,
                                       Interpolation interpolation) {
  require_period(period);
  if (samples.empty()) throw InputError("", "samples", "needs at least one sample");
  const Eigen::Index rows = samples.front().rows(), cols = samples.front().cols();
  for (std::size_t j = 0; j < samples.size(); ++j)
    require_matrix(samples[j], rows, cols, "samples[" + std::to_string(j) + "]");

  PeriodicMatrix p;
  p.period_ = period;
  p.rows_ = rows;
  p.cols_ = cols;
  p.form_ = Form::sampled;
  p.interpolation_ = interpolation;
  const std::size_t N = samples.size();
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(rows, cols);
  for (const auto& s : samples)
    mean += s;
  mean /= static_cast<double>(N);
  p.mean_term_ = mean;
  if (interpolation == Interpolation::trigonometric) {
    // Discrete Fourier coefficients; the interpolant through the samples is this series.
    p.has_series_ = true;
    for (std::size_t k = 1; 2 * k <= N; ++k) {
      Harmonic h{static_cast<int>(k), Eigen::MatrixXd::Zero(rows, cols),
                 Eigen::MatrixXd::Zero(rows, cols)};
      const bool nyquist = 2 * k == N;
      const double weight = (nyquist ? 1.0 : 2.0) / static_cast<double>(N);
      for (std::size_t j = 0; j < N; ++j) {
        // The angle 2πkj/N is formed from the integer k·j mod N to keep it exact.
        const double angle = two_pi * static_cast<double>((k * j) % N) / static_cast<double>(N);
        h.cos += weight * std::cos(angle) * samples[j];
        if (!nyquist) h.sin += weight * std::sin(angle) * samples[j];
      }
      p.terms_.push_back(std::move(h));
    }
  } else {
    p.has_series_ = false;
    p.breakpoints_.clear();
    for (std::size_t j = 0; j < N; ++j)
      p.breakpoints_.push_back(period * static_cast<double>(j) / static_cast<double>(N));
  }
  p.samples_ = std::move(samples);
  return p;
}

PeriodicMatrix PeriodicMatrix::callable(double period, Eigen::Index rows, Eigen::Index cols,
                                        Function function, std::vector<double> breakpoints) {
  require_period(period);
  if (rows < 0 || cols < 0) throw InputError("", "shape", "negative dimensions");
  if (!function) throw InputError("", "function", "is empty");
  PeriodicMatrix p;
  p.period_ = period;
  p.rows_ = rows;
  p.cols_ = cols;
  p.form_ = Form::callable;
  p.has_series_ = false;
  p.function_ = std::make_shared<const Function>(std::move(function));
  std::set<double> points{0.0};
  for (double b : breakpoints) {
    if (!std::isfinite(b)) throw InputError("", "breakpoints", "non-finite breakpoint");
    const double r = reduce(b, period);
    points.insert(r);
  }
  p.breakpoints_.assign(points.begin(), points.end());
  // The mean of a callable is computed once here (it is needed for every Liouville check).
  p.mean_term_ = p.integrate_mean();
  return p;
}

// mean + Σ_k cos(k φ) C_k + sin(k φ) S_k, three harmonics per pass over `out`: each pass reads
// its six coefficient matrices once and `out` once (at n = 50, one pass per matrix made the
// evaluation a tenth of a Magnus-6 step). Each entry is summed left to right, term by term, in
// the order one pass per matrix summed it (`out = out + a + b`, not `out += a + b`, which adds
// a + b first), so the values are the same to the bit.
void PeriodicMatrix::evaluate_series(double phase, Eigen::MatrixXd& out) const {
  const auto cos_of = [&](const Harmonic& h) { return std::cos(h.order * phase); };
  const auto sin_of = [&](const Harmonic& h) { return std::sin(h.order * phase); };
  const std::size_t count = terms_.size();
  if (count == 0) {
    out = mean_term_;
    return;
  }
  std::size_t k = 0;
  if (count >= 3) {  // the first pass also copies the mean
    const Harmonic &first = terms_[0], &second = terms_[1], &third = terms_[2];
    out = mean_term_ + cos_of(first) * first.cos + sin_of(first) * first.sin +
          cos_of(second) * second.cos + sin_of(second) * second.sin + cos_of(third) * third.cos +
          sin_of(third) * third.sin;
    k = 3;
  } else {
    out = mean_term_ + cos_of(terms_[0]) * terms_[0].cos + sin_of(terms_[0]) * terms_[0].sin;
    k = 1;
  }
  for (; k + 3 <= count; k += 3) {
    const Harmonic &first = terms_[k], &second = terms_[k + 1], &third = terms_[k + 2];
    out = out + cos_of(first) * first.cos + sin_of(first) * first.sin +
          cos_of(second) * second.cos + sin_of(second) * second.sin + cos_of(third) * third.cos +
          sin_of(third) * third.sin;
  }
  for (; k < count; ++k)
    out = out + cos_of(terms_[k]) * terms_[k].cos + sin_of(terms_[k]) * terms_[k].sin;
}

void PeriodicMatrix::evaluate(double t, Eigen::MatrixXd& out) const {
  const double r = reduce(t, period_);
  switch (form_) {
    case Form::harmonic:
    case Form::sampled:
      if (has_series_) {
        evaluate_series(angular_frequency() * r, out);
      } else {
        const std::size_t N = samples_.size();
        std::size_t j = static_cast<std::size_t>(std::floor(r / period_ * static_cast<double>(N)));
        if (j >= N) j = N - 1;
        // Guard the boundary against rounding of r·N/P: samples_[j] starts at breakpoints_[j].
        if (j + 1 < N && r >= breakpoints_[j + 1]) ++j;
        if (r < breakpoints_[j] && j > 0) --j;
        out = samples_[j];
      }
      return;
    case Form::callable: {
      out = (*function_)(r);
      if (out.rows() != rows_ || out.cols() != cols_)
        throw InputError("", "A(t)",
                         "the callable returned a " + shape(out) +
                             " matrix at t = " + std::to_string(r) + ", expected " +
                             std::to_string(rows_) + "x" + std::to_string(cols_));
      if (!out.allFinite())
        throw NumericalError("callable A(t) returned non-finite values at t = " +
                             std::to_string(r));
      return;
    }
  }
}

Eigen::MatrixXd PeriodicMatrix::operator()(double t) const {
  Eigen::MatrixXd out;
  evaluate(t, out);
  return out;
}

Eigen::MatrixXd PeriodicMatrix::mean() const {
  return mean_term_;
}

Eigen::MatrixXd PeriodicMatrix::integrate_mean() const {
  // Composite Gauss–Legendre, 64 panels of 5 nodes (order 10) per segment between breakpoints.
  std::vector<double> nodes, weights;  // on [0, 1]
  linalg::gauss_legendre(5, 0.0, 1.0, nodes, weights);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(rows_, cols_);
  Eigen::MatrixXd value;
  const int panels = 64;
  for (std::size_t s = 0; s < breakpoints_.size(); ++s) {
    const double a = breakpoints_[s];
    const double b = s + 1 < breakpoints_.size() ? breakpoints_[s + 1] : period_;
    const double width = (b - a) / panels;
    for (int k = 0; k < panels; ++k)
      for (int q = 0; q < 5; ++q) {
        evaluate(a + (k + nodes[q]) * width, value);
        sum += (weights[q] * width) * value;
      }
  }
  return sum / period_;
}

double PeriodicMatrix::mean_trace() const {
  if (rows_ != cols_) throw InputError("", "A", "trace of a non-square matrix");
  return mean_term_.trace();
}

int PeriodicMatrix::highest_order() const {
  int order = 0;
  for (const Harmonic& h : terms_)
    order = std::max(order, h.order);
  return order;
}

double PeriodicMatrix::norm_bound() const {
  if (has_series_) {
    double bound = one_norm(mean_term_);
    for (const Harmonic& h : terms_)
      bound += one_norm(h.cos) + one_norm(h.sin);
    return bound;
  }
  if (form_ == Form::sampled) {
    double bound = 0.0;
    for (const auto& s : samples_)
      bound = std::max(bound, one_norm(s));
    return bound;
  }
  double bound = 0.0;
  Eigen::MatrixXd value;
  for (int k = 0; k < 64; ++k) {
    evaluate(period_ * (k + 0.5) / 64.0, value);
    bound = std::max(bound, one_norm(value));
  }
  return bound;
}

void require_square(const PeriodicMatrix& A, std::string_view field) {
  if (A.rows() != A.cols())
    throw InputError(
        "", std::string(field),
        "must be square, got " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()));
}

}  // namespace floquet
