#include "floquet/linearize.hpp"

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <sstream>

#include "floquet/errors.hpp"

namespace floquet {
namespace {

using State = std::vector<double>;

std::string short_number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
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
                         ": f(x, u, t) is not finite at t = " + std::to_string(t));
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

SteadyState periodic_steady_state(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                                  const SteadyStateOptions& options) {
  validate(system, guess);
  const Eigen::Index n = system.states;
  const double P = system.period;
  std::vector<Eigen::Index> shot;  // indices of the states in the shooting
  for (Eigen::Index i = 0; i < n; ++i)
    if (!is_drift(system, i)) shot.push_back(i);
  const Eigen::Index k = static_cast<Eigen::Index>(shot.size());

  auto with_drift_reset = [&](Eigen::VectorXd x) {
    for (Eigen::Index i = 0; i < n; ++i)
      if (is_drift(system, i)) x[i] = guess[i];
    return x;
  };
  auto map = [&](const Eigen::VectorXd& x) { return integrate_state(system, x, 0.0, P, options); };
  auto defect = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd after = map(x);
    Eigen::VectorXd d(k);
    for (Eigen::Index j = 0; j < k; ++j)
      d[j] = after[shot[j]] - x[shot[j]];
    return d;
  };
  auto measure = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& d) {
    double scale = 1.0;
    for (Eigen::Index j : shot)
      scale = std::max(scale, std::abs(x[j]));
    return d.size() ? d.cwiseAbs().maxCoeff() / scale : 0.0;
  };

  auto report = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  Eigen::VectorXd x = guess;
  report("warm-up: " + std::to_string(options.warmup_periods) + " periods of plain integration");
  for (int p = 0; p < options.warmup_periods; ++p)
    x = with_drift_reset(map(x));

  SteadyState result;
  Eigen::VectorXd d = defect(x);
  result.residual = measure(x, d);
  while (result.residual > options.tolerance &&
         result.newton_iterations < options.max_newton_iterations) {
    // Jacobian of the defect by central differences of the period map.
    Eigen::MatrixXd J(k, k);
    for (Eigen::Index j = 0; j < k; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[shot[j]]));
      Eigen::VectorXd plus = x, minus = x;
      plus[shot[j]] += h;
      minus[shot[j]] -= h;
      J.col(j) = (defect(plus) - defect(minus)) / (2.0 * h);
    }
    const Eigen::VectorXd step = J.partialPivLu().solve(-d);
    if (!step.allFinite())
      throw NumericalError(
          "shooting: the Newton step is not finite (x(P) − x(0) has a singular Jacobian; are there "
          "pure integrators to mark as drift?)");
    double alpha = 1.0;
    Eigen::VectorXd trial;
    Eigen::VectorXd trial_defect;
    double trial_residual = INFINITY;
    for (int halving = 0; halving < 12; ++halving, alpha *= 0.5) {
      trial = x;
      for (Eigen::Index j = 0; j < k; ++j)
        trial[shot[j]] += alpha * step[j];
      trial_defect = defect(trial);
      trial_residual = measure(trial, trial_defect);
      if (trial_residual < result.residual) break;
    }
    ++result.newton_iterations;
    if (!(trial_residual < result.residual)) break;  // no progress even with damping
    x = trial;
    d = trial_defect;
    result.residual = trial_residual;
    report("shooting: Newton iteration " + std::to_string(result.newton_iterations) +
           ", periodicity defect " + short_number(result.residual));
  }
  result.converged = result.residual <= options.tolerance;
  if (!result.converged)
    throw NumericalError(
        "shooting did not converge: after " + std::to_string(result.newton_iterations) +
        " Newton iterations the periodicity defect is " + short_number(result.residual) +
        " (tolerance " + short_number(options.tolerance) + ")");
  result.initial_state = x;
  result.monodromy.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    result.monodromy.col(j) = (map(plus) - map(minus)) / (2.0 * h);
  }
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

// The trigonometric fit of the samples truncated to order K.
PeriodicMatrix truncated_fit(double period, const std::vector<Eigen::MatrixXd>& samples,
                             int harmonics) {
  const PeriodicMatrix all = PeriodicMatrix::sampled(period, samples, Interpolation::trigonometric);
  std::vector<Harmonic> terms;
  for (const Harmonic& h : all.harmonics())
    if (h.order <= harmonics) terms.push_back(h);
  return PeriodicMatrix::harmonic(period, all.constant_term(), terms);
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

Linearization linearize(const NonlinearSystem& system, const Eigen::VectorXd& guess,
                        const LinearizationOptions& options) {
  validate(system, guess);
  if (options.phases < 1) throw InputError("", "phases", "must be ≥ 1");
  if (options.harmonics < 0) throw InputError("", "harmonics", "must be ≥ 0");
  Linearization result;
  if (options.phases < 2 * options.harmonics + 1)
    result.warnings.push_back(std::to_string(options.phases) + " phases cannot resolve " +
                              std::to_string(options.harmonics) + " harmonics (need at least " +
                              std::to_string(2 * options.harmonics + 1) + ")");
  SteadyStateOptions steady = options.steady_state;
  if (!steady.progress) steady.progress = options.progress;
  result.steady_state = periodic_steady_state(system, guess, steady);
  if (options.progress)
    options.progress("Jacobians at " + std::to_string(options.phases) +
                     " phases (steady-state defect " + short_number(result.steady_state.residual) +
                     ")");
  const double P = system.period;
  PhaseSamples samples =
      sample_jacobians(system, result.steady_state.initial_state, options.phases, options);
  result.phase_times = samples.times;
  result.orbit = samples.orbit;
  result.A_samples = samples.A;
  result.B_samples = samples.B;
  result.A = truncated_fit(P, samples.A, options.harmonics);
  result.A_mean = result.A.constant_term();
  const double scale = std::max(result.A_mean.norm(), 1.0);
  result.A_rms = Eigen::MatrixXd::Zero(system.states, system.states);
  for (std::size_t i = 0; i < samples.A.size(); ++i) {
    result.A_rms += (samples.A[i] - result.A_mean).cwiseAbs2();
    result.A_fit_residual =
        std::max(result.A_fit_residual, (samples.A[i] - result.A(samples.times[i])).norm() / scale);
  }
  result.A_rms = (result.A_rms / static_cast<double>(samples.A.size())).cwiseSqrt();
  if (system.inputs > 0) {
    result.B = truncated_fit(P, samples.B, options.harmonics);
    for (std::size_t i = 0; i < samples.B.size(); ++i)
      result.B_fit_residual =
          std::max(result.B_fit_residual, (samples.B[i] - result.B(samples.times[i])).norm() /
                                              std::max(result.B.constant_term().norm(), 1.0));
  }
  // Aliasing: the kept coefficients must not move when the phases are doubled.
  if (options.progress)
    options.progress("aliasing check with " + std::to_string(2 * options.phases) + " phases");
  const PhaseSamples finer = sample_jacobians(system, result.steady_state.initial_state,
                                              2 * options.phases, options, &samples);
  result.aliasing_change =
      largest_coefficient_change(result.A, truncated_fit(P, finer.A, options.harmonics)) / scale;
  if (result.aliasing_change > 1e-6)
    result.warnings.push_back("the fitted coefficients change by " +
                              short_number(result.aliasing_change) +
                              " (relative) when the phases are doubled: raise --phases (aliasing)");
  return result;
}

}  // namespace floquet
