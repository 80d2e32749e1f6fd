// The offline tuning of MIAC's adaptive gains (thesis §4.1.3, Fig. 4-3): a predetermined
// sinusoidal input drives the linear model (the truth, with the A' of 4.2) and the parallel
// model; Γ is chosen per DOF so that the estimate Â_ii settles fastest (Fig. 4-4) with its
// overshoot at most 5 %. (The thesis states the aim as ‖ε‖ converging fastest; on our model that
// criterion only falls as Γ grows, docs/controllers-miac.md.) The thesis used MATLAB's fminunc;
// this is a deterministic log-grid plus golden-section search per DOF, in coordinate sweeps.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "aqua/controllers/miac.hpp"
#include "floquet/errors.hpp"

namespace aqua {
namespace {

struct TuningInput {
  double surge_bias = 0.0;   // constant surge force holding the mean speed (N)
  Vector6 amplitude;         // a_j (N, N m)
  Vector6 frequency;         // ω_j (rad/s)
  Vector6 initial_velocity;  // the steady state under the bias alone
  Vector6 at(double t) const {
    Vector6 u = amplitude.cwiseProduct((frequency * t).array().sin().matrix());
    u[0] += surge_bias;
    return u;
  }
};

TuningInput tuning_input(const Matrix6& A, const Matrix6& B, const MiacTuningOptions& o) {
  TuningInput in;
  const Matrix6 static_gain = -A.partialPivLu().solve(B);  // v_ss = −A⁻¹ B u
  in.surge_bias = o.speed / static_gain(0, 0);
  in.initial_velocity = static_gain.col(0) * in.surge_bias;
  in.frequency = o.frequency;
  for (int j = 0; j < 6; ++j)
    in.amplitude[j] = o.velocity_amplitude[j] *
                      std::abs(std::complex<double>(-A(j, j), o.frequency[j])) / B(j, j);
  return in;
}

Vector6 truth_step(const Matrix6& A, const Matrix6& B, const Vector6& v, const Vector6& u,
                   double h) {
  auto rate = [&](const Vector6& x) -> Vector6 { return A * x + B * u; };
  const Vector6 k1 = rate(v), k2 = rate(v + 0.5 * h * k1), k3 = rate(v + 0.5 * h * k2),
                k4 = rate(v + h * k3);
  return v + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

double golden_section(const std::function<double(double)>& f, double a, double b, int iterations,
                      int& evaluations) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  evaluations += 2;
  for (int k = 0; k < iterations; ++k) {
    if (fc <= fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = f(d);
    }
    ++evaluations;
  }
  return fc <= fd ? c : d;
}

std::string vector_text(const Vector6& v) {
  std::string text;
  char buffer[32];
  for (int i = 0; i < 6; ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.4g", i ? ", " : "", v[i]);
    text += buffer;
  }
  return text;
}

}  // namespace

bool MiacTuningOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(std::isfinite(duration) && duration > 0.0, "duration", "must be > 0");
  check.require(std::isfinite(step) && step > 0.0 && step <= duration, "step",
                "must be in (0, duration]");
  check.require(std::isfinite(speed), "speed", "must be finite");
  check.require(velocity_amplitude.allFinite() && (velocity_amplitude.array() >= 0.0).all(),
                "velocity_amplitude", "must be finite and >= 0");
  check.require(frequency.allFinite() && (frequency.array() > 0.0).all(), "frequency",
                "must be finite and > 0");
  check.require(initial_error > 0.0 && initial_error < 1.0, "initial_error", "must be in (0, 1)");
  check.require(max_overshoot >= 0.0 && std::isfinite(max_overshoot), "max_overshoot",
                "must be finite and >= 0");
  check.require(gamma_ratio > 0.0 && std::isfinite(gamma_ratio), "gamma_ratio", "must be > 0");
  check.require(gamma_min > 0.0 && gamma_max > gamma_min && std::isfinite(gamma_max), "gamma_min",
                "must satisfy 0 < gamma_min < gamma_max < inf");
  check.require(grid_points >= 3, "grid_points", "must be >= 3");
  check.require(golden_iterations >= 0, "golden_iterations", "must be >= 0");
  check.require(sweeps >= 1, "sweeps", "must be >= 1");
  return check.ok();
}

MiacTrial miac_tuning_trial(const Matrix6& A, const Matrix6& B, const Vector6& gamma_A,
                            const Vector6& gamma_B, const MiacTuningOptions& o) {
  floquet::require_valid(o);
  const TuningInput input = tuning_input(A, B, o);
  MiacEstimate e{input.initial_velocity, A, B};
  const Vector6 truth_diagonal = A.diagonal();
  for (int i = 0; i < 6; ++i)
    e.A_hat(i, i) *= 1.0 - o.initial_error;
  const Vector6 initial_error = e.A_hat.diagonal() - truth_diagonal;
  Vector6 v = input.initial_velocity, itse = Vector6::Zero(), past = Vector6::Zero();
  MiacTrial trial;
  const int steps = static_cast<int>(std::lround(o.duration / o.step));
  for (int k = 0; k < steps; ++k) {
    const double t = k * o.step;
    const Vector6 u = input.at(t);  // held over the step, as the controller holds its command
    const Vector6 v_next = truth_step(A, B, v, u, o.step);
    advance_estimate(e, v, v_next, u, o.step, gamma_A, gamma_B, 1);
    v = v_next;
    const double t_next = t + o.step;
    trial.epsilon_itse += t_next * o.step * (v - e.x_hat).cwiseAbs2();
    const Vector6 error = e.A_hat.diagonal() - truth_diagonal;
    itse += t_next * o.step * error.cwiseQuotient(initial_error).cwiseAbs2();
    for (int i = 0; i < 6; ++i) {
      // Past the truth: the error's sign opposite to the initial error's.
      past[i] = std::max(past[i], -error[i] / initial_error[i]);
      if (std::abs(error[i]) > 0.02 * std::abs(initial_error[i])) trial.settling_time[i] = t_next;
    }
  }
  if (!e.A_hat.allFinite() || !e.B_hat.allFinite()) {
    trial.cost.setConstant(1e300);
    trial.overshoot.setConstant(1e300);
    trial.settling_time.setConstant(o.duration);
    return trial;
  }
  trial.overshoot = past;
  for (int i = 0; i < 6; ++i) {
    const double excess =
        std::max(0.0, past[i] - o.max_overshoot) / std::max(o.max_overshoot, 1e-3);
    trial.cost[i] = itse[i] * (1.0 + 100.0 * excess);  // continuous penalty above the limit
  }
  return trial;
}

double minimize_on_log_interval(const std::function<double(double)>& f, double lo, double hi,
                                int grid_points, int golden_iterations, int* evaluations) {
  int count = 0;
  auto g = [&](double log_x) { return f(std::exp(log_x)); };
  const double a = std::log(lo), b = std::log(hi);
  int best = 0;
  double best_value = 1e300;
  for (int k = 0; k < grid_points; ++k) {
    const double value = g(a + (b - a) * k / (grid_points - 1));
    ++count;
    if (value < best_value) best = k, best_value = value;
  }
  const double step = (b - a) / (grid_points - 1);
  const double left = std::max(a, a + (best - 1) * step),
               right = std::min(b, a + (best + 1) * step);
  const double refined = golden_section(g, left, right, golden_iterations, count);
  const double refined_value = g(refined);
  ++count;
  if (evaluations) *evaluations = count;
  return refined_value <= best_value ? std::exp(refined) : std::exp(a + best * step);
}

MiacTuning tune_miac_gains(const Matrix6& A, const Matrix6& B, const MiacTuningOptions& o) {
  floquet::require_valid(o);
  MiacTuning result;
  Vector6 gamma = Vector6::Constant(std::sqrt(o.gamma_min * o.gamma_max));
  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    for (int i = 0; i < 6; ++i) {
      auto cost = [&](double g) {
        Vector6 trial_gamma = gamma;
        trial_gamma[i] = g;
        return miac_tuning_trial(A, B, trial_gamma, o.gamma_ratio * trial_gamma, o).cost[i];
      };
      int evaluations = 0;
      gamma[i] = minimize_on_log_interval(cost, o.gamma_min, o.gamma_max, o.grid_points,
                                          o.golden_iterations, &evaluations);
      result.trials += evaluations;
    }
  }
  result.gamma_A = gamma;
  result.gamma_B = o.gamma_ratio * gamma;
  result.trial = miac_tuning_trial(A, B, result.gamma_A, result.gamma_B, o);
  ++result.trials;
  for (int i = 0; i < 6; ++i) {
    if (result.trial.overshoot[i] > o.max_overshoot * 1.001)
      result.warn("gamma[" + std::to_string(i) + "]: overshoot " +
                  std::to_string(100.0 * result.trial.overshoot[i]) + " % above the limit");
    if (gamma[i] > 0.999 * o.gamma_max || gamma[i] < 1.001 * o.gamma_min)
      result.warn("gamma[" + std::to_string(i) + "] is at the end of the search interval");
  }
  if (!result.warnings.empty()) result.status = floquet::Status::not_converged;
  return result;
}

std::string MiacTuning::brief_report() const {
  return status_report() + ": gamma (" + vector_text(gamma_A) + "), settling (" +
         vector_text(trial.settling_time) + ") s, overshoot (" +
         vector_text(100.0 * trial.overshoot) + ") %, " + std::to_string(trials) + " trials";
}

}  // namespace aqua
