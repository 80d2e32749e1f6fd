// A(t + P) = A(t): a periodic matrix in one of three forms — a harmonic series, samples over one
// period (trigonometric or piecewise-constant interpolation), or a user callable.
#pragma once

#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace floquet {

// One term of a harmonic series: cos · cos(order·Ω·t) + sin · sin(order·Ω·t), Ω = 2π/P.
struct Harmonic {
  int order = 1;        // positive, unique within a series
  Eigen::MatrixXd cos;  // same shape as the constant term
  Eigen::MatrixXd sin;
};

enum class Interpolation {
  trigonometric,      // the band-limited interpolant of the samples (exact for band-limited data)
  piecewise_constant  // A(t) = samples[j] on [t_j, t_{j+1}): exact for switched systems
};

class PeriodicMatrix {
 public:
  enum class Form { harmonic, sampled, callable };
  using Function = std::function<Eigen::MatrixXd(double t)>;

  // A 0×0 constant matrix with period 1; a placeholder to assign to.
  PeriodicMatrix();

  // A constant matrix, regarded as periodic with the given period (s, > 0).
  static PeriodicMatrix constant(double period, Eigen::MatrixXd value);

  // A(t) = mean + Σ_k (cos_k cos(k Ω t) + sin_k sin(k Ω t)). Throws InputError on bad shapes,
  // non-finite entries, a non-positive period, or non-positive or repeated orders.
  static PeriodicMatrix harmonic(double period, Eigen::MatrixXd mean, std::vector<Harmonic> terms);

  // N ≥ 1 samples at t_j = j P / N, j = 0..N−1.
  static PeriodicMatrix sampled(double period, std::vector<Eigen::MatrixXd> samples,
                                Interpolation interpolation = Interpolation::trigonometric);

  // A user function of t (s) returning a rows×cols matrix; it is called with t in [0, P) only.
  // breakpoints lists instants in (0, P) where A may jump, so that steps never straddle them.
  // The function must be thread-safe if more than one thread is requested from the stepping.
  static PeriodicMatrix callable(double period, Eigen::Index rows, Eigen::Index cols,
                                 Function function, std::vector<double> breakpoints = {});

  double period() const { return period_; }
  double angular_frequency() const;  // Ω = 2π / P (rad/s)
  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  Form form() const { return form_; }

  // A(t) for any real t (reduced modulo P). A callable returning the wrong shape throws
  // InputError, one returning non-finite values NumericalError (also from callable(), which
  // evaluates the function to compute the mean).
  Eigen::MatrixXd operator()(double t) const;
  void evaluate(double t, Eigen::MatrixXd& out) const;

  // The period average (1/P)∫A dt: exact for the harmonic and sampled forms, 10th-order composite
  // Gauss–Legendre quadrature between breakpoints for a callable.
  Eigen::MatrixXd mean() const;
  double mean_trace() const;  // trace of mean(), the Liouville reference (1/s)

  // Instants in [0, P) at which A may be discontinuous, sorted; always starts with 0.
  const std::vector<double>& breakpoints() const { return breakpoints_; }

  // True for the harmonic form and for trigonometric samples, whose interpolant is the harmonic
  // series returned by constant_term()/harmonics() (the Nyquist term of an even sample count is
  // split as the real interpolant requires).
  bool has_harmonic_series() const { return has_series_; }
  const Eigen::MatrixXd& constant_term() const { return mean_term_; }
  const std::vector<Harmonic>& harmonics() const { return terms_; }
  int highest_order() const;  // largest harmonic order, 0 when there is none or it is unknown

  // The samples and interpolation of the sampled form (empty otherwise).
  const std::vector<Eigen::MatrixXd>& samples() const { return samples_; }
  Interpolation interpolation() const { return interpolation_; }

  // An upper bound of sup_t ‖A(t)‖₁ (exact for the piecewise-constant form, the sum of the term
  // norms for a harmonic series, the maximum over a sampling grid for a callable).
  double norm_bound() const;

 private:
  Eigen::MatrixXd integrate_mean() const;
  void evaluate_series(double phase, Eigen::MatrixXd& out) const;

  double period_ = 1.0;
  Eigen::Index rows_ = 0, cols_ = 0;
  Form form_ = Form::harmonic;
  bool has_series_ = true;
  Eigen::MatrixXd mean_term_;
  std::vector<Harmonic> terms_;
  std::vector<Eigen::MatrixXd> samples_;
  Interpolation interpolation_ = Interpolation::trigonometric;
  std::shared_ptr<const Function> function_;
  std::vector<double> breakpoints_{0.0};
};

// Throws InputError("FIELD: must be square, got RxC") unless A is square.
void require_square(const PeriodicMatrix& A, std::string_view field = "A");

}  // namespace floquet
