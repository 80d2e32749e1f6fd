#include "floquet/linearize.hpp"

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/harmonic_fit.hpp"

namespace floquet {
namespace {

using State = std::vector<double>;

std::string short_number(double x) {
  return format_number(x);
}

Eigen::VectorXd nominal(const NonlinearSystem& s, double t) {
  if (!s.nominal_input) return Eigen::VectorXd::Zero(s.inputs);
  Eigen::VectorXd u = s.nominal_input(t);
  if (u.size() != s.inputs)
    throw InputError("", "nominal_input",
                     "returned " + std::to_string(u.size()) + " values for " +
                         std::to_string(s.inputs) + " inputs");
  return u;
}

Eigen::VectorXd evaluate(const NonlinearSystem& s, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& u, double t, const char* stage) {
  Eigen::VectorXd dx = s.rhs(x, u, t);
  if (dx.size() != s.states)
    throw InputError("", "rhs",
                     "returned " + std::to_string(dx.size()) + " values for " +
                         std::to_string(s.states) + " states");
  if (!dx.allFinite())
    throw NumericalError(std::string(stage) +
                         ": f(x, u, t) is not finite at t = " + floquet::format_number(t, 6));
  return dx;
}

void validate(const NonlinearSystem& s, const Eigen::VectorXd& guess) {
  if (!(s.period > 0.0) || !std::isfinite(s.period))
    throw InputError("", "period", "must be a finite number > 0");
  if (s.states < 1) throw InputError("", "states", "needs at least one state");
  if (s.inputs < 0) throw InputError("", "inputs", "negative count");
  if (!s.rhs) throw InputError("", "rhs", "is empty");
  if (guess.size() != s.states)
    throw InputError(
        "", "guess",
        std::to_string(guess.size()) + " values for " + std::to_string(s.states) + " states");
  if (!guess.allFinite()) throw InputError("", "guess", "has non-finite values");
  if (!s.drift.empty() && static_cast<Eigen::Index>(s.drift.size()) != s.states)
    throw InputError(
        "", "drift",
        std::to_string(s.drift.size()) + " flags for " + std::to_string(s.states) + " states");
}

bool is_drift(const NonlinearSystem& s, Eigen::Index i) {
  return !s.drift.empty() && s.drift[static_cast<std::size_t>(i)];
}

}  // namespace

Eigen::VectorXd integrate_state(const NonlinearSystem& system, const Eigen::VectorXd& x0, double t0,
                                double t1, const SteadyStateOptions& options) {
  namespace odeint = boost::numeric::odeint;
  const Eigen::Index n = system.states;
  State x(x0.data(), x0.data() + n);
  auto rhs = [&](const State& state, State& dxdt, double t) {
    const Eigen::Map<const Eigen::VectorXd> xv(state.data(), n);
    const Eigen::VectorXd dx = evaluate(system, xv, nominal(system, t), t, "integration");
    std::copy(dx.data(), dx.data() + n, dxdt.begin());
  };
  if (t1 > t0) {
    auto stepper = odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                           odeint::runge_kutta_fehlberg78<State>());
    odeint::integrate_adaptive(stepper, rhs, x, t0, t1, (t1 - t0) / 64.0);
  }
  return Eigen::Map<const Eigen::VectorXd>(x.data(), n);
}

namespace {

// The shooting problem: the period map restricted to the shot (non-drift) states.
struct Shooting {
  const NonlinearSystem& system;
  const Eigen::VectorXd& guess;
  const SteadyStateOptions& options;
  std::vector<Eigen::Index> shot;  // indices of the states in the shooting

  Shooting(const NonlinearSystem& s, const Eigen::VectorXd& g, const SteadyStateOptions& o)
      : system(s), guess(g), options(o) {
    for (Eigen::Index i = 0; i < s.states; ++i)
      if (!is_drift(s, i)) shot.push_back(i);
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(shot.size()); }
  Eigen::VectorXd map(const Eigen::VectorXd& x) const {
    return integrate_state(system, x, 0.0, system.period, options);
  }
  Eigen::VectorXd with_drift_reset(Eigen::VectorXd x) const {
    for (Eigen::Index i = 0; i < system.states; ++i)
      if (is_drift(system, i)) x[i] = guess[i];
    return x;
  }
  // x(P) − x(0) on the shot states.
  Eigen::VectorXd defect(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd after = map(x);
    Eigen::VectorXd d(size());
    for (Eigen::Index j = 0; j < size(); ++j)
      d[j] = after[shot[j]] - x[shot[j]];
    return d;
  }
  // ‖d‖∞ / max(1, ‖x_shot‖∞), the tolerance's measure.
  double measure(const Eigen::VectorXd& x, const Eigen::VectorXd& d) const {
    double scale = 1.0;
    for (Eigen::Index j : shot)
      scale = std::max(scale, std::abs(x[j]));
    return d.size() ? d.cwiseAbs().maxCoeff() / scale : 0.0;
  }
  // Jacobian of the defect by central differences of the period map.
  Eigen::MatrixXd defect_jacobian(const Eigen::VectorXd& x) const {
    Eigen::MatrixXd J(size(), size());
    for (Eigen::Index j = 0; j < size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[shot[j]]));
      Eigen::VectorXd plus = x, minus = x;
      plus[shot[j]] += h;
      minus[shot[j]] -= h;
      J.col(j) = (defect(plus) - defect(minus)) / (2.0 * h);
    }
    return J;
  }
  // ∂x(P)/∂x(0) of all states by central differences.
  Eigen::MatrixXd monodromy(const Eigen::VectorXd& x) const {
    const Eigen::Index n = system.states;
    Eigen::MatrixXd M(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      Eigen::VectorXd plus = x, minus = x;
      plus[j] += h;
      minus[j] -= h;
      M.col(j) = (map(plus) - map(minus)) / (2.0 * h);
    }
    return M;
  }
};

// One damped Newton iteration from (x, d, residual); false when even the most damped step makes
// no progress.
bool newton_iteration(const Shooting& shooting, Eigen::VectorXd& x, Eigen::VectorXd& d,
                      double& residual) {
  const Eigen::VectorXd step = shooting.defect_jacobian(x).partialPivLu().solve(-d);
  if (!step.allFinite())
    throw NumericalError(
        "shooting: the Newton step is not finite (x(P) − x(0) has a singular Jacobian; are there "
        "pure integrators to mark as drift?)");
  double alpha = 1.0;
  Eigen::VectorXd trial, trial_defect;
  double trial_residual = INFINITY;
  for (int halving = 0; halving < 12; ++halving, alpha *= 0.5) {
    trial = x;
    for (Eigen::Index j = 0; j < shooting.size(); ++j)
      trial[shooting.shot[j]] += alpha * step[j];
    trial_defect = shooting.defect(trial);
    trial_residual = shooting.measure(trial, trial_defect);
    if (trial_residual < residual) break;
  }
  if (!(trial_residual < residual)) return false;  // no progress even with damping
  x = trial;
  d = trial_defect;
  residual = trial_residual;
  return true;
}

}  // namespace

bool SteadyStateOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(warmup_periods >= 0, "warmup_periods", "must be ≥ 0")
      .require(max_newton_iterations >= 0, "max_newton_iterations", "must be ≥ 0")
      .require(tolerance > 0.0, "tolerance", "must be > 0")
      .require(relative_tolerance > 0.0 && absolute_tolerance > 0.0, "relative_tolerance",
               "the integrator tolerances must be > 0")
      .ok();
}

std::string SteadyState::brief_report() const {
  return status_report() + ": periodicity defect " + format_number(residual) + " after " +
         std::to_string(newton_iterations) + " Newton iterations";
}

SteadyState periodic_steady_state(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                                  const SteadyStateOptions& options) {
  validate(system, guess);
  require_valid(options);
  const Shooting shooting(system, guess, options);
  auto report = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  Eigen::VectorXd x = guess;
  report("warm-up: " + std::to_string(options.warmup_periods) + " periods of plain integration");
  for (int p = 0; p < options.warmup_periods; ++p)
    x = shooting.with_drift_reset(shooting.map(x));

  SteadyState result;
  Eigen::VectorXd d = shooting.defect(x);
  result.residual = shooting.measure(x, d);
  while (result.residual > options.tolerance &&
         result.newton_iterations < options.max_newton_iterations) {
    ++result.newton_iterations;
    if (!newton_iteration(shooting, x, d, result.residual)) break;
    report("shooting: Newton iteration " + std::to_string(result.newton_iterations) +
           ", periodicity defect " + short_number(result.residual));
  }
  if (!(result.residual <= options.tolerance))
    throw NumericalError(
        "shooting did not converge: after " + std::to_string(result.newton_iterations) +
        " Newton iterations the periodicity defect is " + short_number(result.residual) +
        " (tolerance " + short_number(options.tolerance) + ")");
  result.initial_state = x;
  result.monodromy = shooting.monodromy(x);
  return result;
}

namespace {

struct PhaseSamples {
  Eigen::VectorXd mean_state, mean_input;  // orbit means of |x| and |u*| (averaged perturbations)
  std::vector<double> times;
  std::vector<Eigen::VectorXd> orbit;
  std::vector<Eigen::MatrixXd> A, B;
};

// Jacobians along the orbit at `phases` phases. The averaged perturbations come from the orbit
// means of `reference` when given (so that a finer repetition perturbs by the same amounts).
PhaseSamples sample_jacobians(const NonlinearSystem& s, const Eigen::VectorXd& x0, int phases,
                              const LinearizationOptions& options,
                              const PhaseSamples* reference = nullptr) {
  PhaseSamples out;
  const Eigen::Index n = s.states, m = s.inputs;
  Eigen::VectorXd x = x0;
  double t_previous = 0.0;
  for (int i = 0; i < phases; ++i) {
    const double t = s.period * i / phases;
    x = integrate_state(s, x, t_previous, t, options.steady_state);
    t_previous = t;
    out.times.push_back(t);
    out.orbit.push_back(x);
  }
  // Perturbation sizes: per phase and state (central), or one per state from the orbit (averaged).
  const bool averaged = options.method == JacobianMethod::averaged_perturbation;
  Eigen::VectorXd mean_state = Eigen::VectorXd::Zero(n), mean_input = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < phases; ++i) {
    mean_state += out.orbit[i].cwiseAbs() / phases;
    mean_input += nominal(s, out.times[i]).cwiseAbs() / phases;
  }
  if (reference) mean_state = reference->mean_state, mean_input = reference->mean_input;
  out.mean_state = mean_state;
  out.mean_input = mean_input;
  auto step = [&](double value, double mean) {
    return averaged ? options.perturbation_fraction * std::max(mean, options.perturbation_floor)
                    : options.step_scale * std::max(std::abs(value), 1.0);
  };
  // ∂g/∂z_j by a central difference, or the averaged perturbation's one-sided rate response.
  auto column = [&](auto&& g, Eigen::VectorXd z, Eigen::Index j, double h) -> Eigen::VectorXd {
    const double base = z[j];
    z[j] = base + h;
    const Eigen::VectorXd plus = g(z);
    z[j] = averaged ? base : base - h;
    const Eigen::VectorXd other = g(z);
    return (plus - other) / (averaged ? h : 2.0 * h);
  };
  for (int i = 0; i < phases; ++i) {
    const double t = out.times[i];
    const Eigen::VectorXd& xi = out.orbit[i];
    const Eigen::VectorXd u = nominal(s, t);
    Eigen::MatrixXd A(n, n), B(n, m);
    auto of_state = [&](const Eigen::VectorXd& z) { return evaluate(s, z, u, t, "Jacobian"); };
    auto of_input = [&](const Eigen::VectorXd& z) { return evaluate(s, xi, z, t, "Jacobian"); };
    for (Eigen::Index j = 0; j < n; ++j)
      A.col(j) = column(of_state, xi, j, step(xi[j], mean_state[j]));
    for (Eigen::Index j = 0; j < m; ++j)
      B.col(j) = column(of_input, u, j, step(u[j], mean_input[j]));
    out.A.push_back(std::move(A));
    out.B.push_back(std::move(B));
  }
  return out;
}

double largest_coefficient_change(const PeriodicMatrix& a, const PeriodicMatrix& b) {
  double change = (a.constant_term() - b.constant_term()).norm();
  for (std::size_t k = 0; k < std::min(a.harmonics().size(), b.harmonics().size()); ++k) {
    change = std::max(change, (a.harmonics()[k].cos - b.harmonics()[k].cos).norm());
    change = std::max(change, (a.harmonics()[k].sin - b.harmonics()[k].sin).norm());
  }
  return change;
}

}  // namespace

namespace {

// Ā, the RMS table, the harmonic fits of A and B and their residuals at the sample phases.
void fit_samples(const NonlinearSystem& system, const PhaseSamples& samples, int harmonics,
                 Linearization& result) {
  const double P = system.period;
  result.phase_times = samples.times;
  result.orbit = samples.orbit;
  result.A_samples = samples.A;
  result.B_samples = samples.B;
  result.A = truncated_harmonic_fit(P, samples.A, harmonics);
  result.A_mean = result.A.constant_term();
  const double scale = std::max(result.A_mean.norm(), 1.0);
  result.A_rms = Eigen::MatrixXd::Zero(system.states, system.states);
  for (std::size_t i = 0; i < samples.A.size(); ++i) {
    result.A_rms += (samples.A[i] - result.A_mean).cwiseAbs2();
    result.A_fit_residual =
        std::max(result.A_fit_residual, (samples.A[i] - result.A(samples.times[i])).norm() / scale);
  }
  result.A_rms = (result.A_rms / static_cast<double>(samples.A.size())).cwiseSqrt();
  if (system.inputs == 0) return;
  result.B = truncated_harmonic_fit(P, samples.B, harmonics);
  for (std::size_t i = 0; i < samples.B.size(); ++i)
    result.B_fit_residual =
        std::max(result.B_fit_residual, (samples.B[i] - result.B(samples.times[i])).norm() /
                                            std::max(result.B.constant_term().norm(), 1.0));
}

// Aliasing: the kept coefficients must not move when the phases are doubled.
void check_aliasing(const NonlinearSystem& system, const PhaseSamples& samples,
                    const LinearizationOptions& options, Linearization& result) {
  if (options.progress)
    options.progress("aliasing check with " + std::to_string(2 * options.phases) + " phases");
  const PhaseSamples finer = sample_jacobians(system, result.steady_state.initial_state,
                                              2 * options.phases, options, &samples);
  const double scale = std::max(result.A_mean.norm(), 1.0);
  result.aliasing_change =
      largest_coefficient_change(
          result.A, truncated_harmonic_fit(system.period, finer.A, options.harmonics)) /
      scale;
  if (result.aliasing_change > 1e-6)
    result.warn("the fitted coefficients change by " + short_number(result.aliasing_change) +
                " (relative) when the phases are doubled: raise --phases (aliasing)");
}

}  // namespace

bool LinearizationOptions::is_valid(std::string* why) const {
  return OptionsCheck(why)
      .require(phases >= 1, "phases", "must be ≥ 1")
      .require(harmonics >= 0, "harmonics", "must be ≥ 0")
      .require(step_scale > 0.0, "step_scale", "must be > 0")
      .nested(steady_state, "steady_state")
      .ok();
}

std::string Linearization::brief_report() const {
  return status_report() + ": " + std::to_string(A_mean.rows()) + " states, " +
         std::to_string(phase_times.size()) + " phases, " + std::to_string(A.harmonics().size()) +
         " harmonics, fit residual " + format_number(A_fit_residual) + ", aliasing change " +
         format_number(aliasing_change);
}

Linearization linearize(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                        const LinearizationOptions& options) {
  validate(system, guess);
  require_valid(options);
  Linearization result;
  if (options.phases < 2 * options.harmonics + 1)
    result.warn(std::to_string(options.phases) + " phases cannot resolve " +
                std::to_string(options.harmonics) + " harmonics (need at least " +
                std::to_string(2 * options.harmonics + 1) + ")");
  SteadyStateOptions steady = options.steady_state;
  if (!steady.progress) steady.progress = options.progress;
  result.steady_state = periodic_steady_state(system, guess, steady);
  if (options.progress)
    options.progress("Jacobians at " + std::to_string(options.phases) +
                     " phases (steady-state defect " + short_number(result.steady_state.residual) +
                     ")");
  const PhaseSamples samples =
      sample_jacobians(system, result.steady_state.initial_state, options.phases, options);
  fit_samples(system, samples, options.harmonics, result);
  check_aliasing(system, samples, options, result);
  return result;
}

}  // namespace floquet
