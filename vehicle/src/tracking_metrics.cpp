// The tracking metrics of a closed-loop run (docs/controllers.md §Metrics). The paddles make the
// vehicle oscillate at the paddle period, so the metrics judge the one-period moving average of
// the tracked variable, as the thesis's smooth curves of Figures 4-9 to 4-18 suggest.
#include "aqua/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"

namespace aqua {
namespace {

// A sampled signal y(t) and the running trapezoidal integral of its linear interpolant.
class SampledSignal {
 public:
  SampledSignal(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)) {
    integral_.assign(t_.size(), 0.0);
    for (std::size_t i = 1; i < t_.size(); ++i)
      integral_[i] = integral_[i - 1] + 0.5 * (t_[i] - t_[i - 1]) * (y_[i] + y_[i - 1]);
  }
  // ∫ y from t_0 to tau (tau clamped to the samples).
  double integral_to(double tau) const {
    tau = std::clamp(tau, t_.front(), t_.back());
    const auto upper = std::upper_bound(t_.begin(), t_.end(), tau);
    const std::size_t k = upper == t_.end() ? t_.size() - 1 : (upper - t_.begin()) - 1;
    if (k + 1 >= t_.size()) return integral_.back();
    const double w = (tau - t_[k]) / (t_[k + 1] - t_[k]);
    const double y_tau = (1.0 - w) * y_[k] + w * y_[k + 1];
    return integral_[k] + 0.5 * (tau - t_[k]) * (y_[k] + y_tau);
  }
  // The moving average over one `period` centred on each sample, on [t_0, end]: near either end
  // the window is the first or last whole period inside it (a clipped window would not average a
  // periodic ripple away); the whole span when it is shorter than a period.
  std::vector<double> moving_average(double period, double end) const {
    end = std::min(end, t_.back());
    if (!(period > 0.0) || t_.size() < 2 || !(end > t_.front())) return y_;
    const double half = 0.5 * std::min(period, end - t_.front());
    std::vector<double> mean(t_.size());
    for (std::size_t i = 0; i < t_.size(); ++i) {
      const double centre = std::clamp(t_[i], t_.front() + half, end - half);
      mean[i] = (integral_to(centre + half) - integral_to(centre - half)) / (2.0 * half);
    }
    return mean;
  }
  const std::vector<double>& t() const { return t_; }

 private:
  std::vector<double> t_, y_, integral_;
};

double tracked_entry(const Reference& r, int index) {
  return index < 6 ? r.position[index] : r.velocity[index - 6];
}

double wrapped(double angle) {
  return std::remainder(angle, 2.0 * floquet::pi);
}

// The first time after which y stays within `band` of `target` among the samples t_i ≤ end
// (interpolated linearly at the last crossing of the band's edge); nullopt if the last sample in
// the window is outside the band.
std::optional<double> last_band_exit(const std::vector<double>& t, const std::vector<double>& y,
                                     double target, double band, double start, double end) {
  std::size_t last = t.size();
  for (std::size_t i = 0; i < t.size() && t[i] <= end; ++i)
    last = i;
  if (last == t.size()) return std::nullopt;
  if (std::abs(y[last] - target) > band) return std::nullopt;
  for (std::size_t j = last; j-- > 0 && t[j] >= start;) {
    if (std::abs(y[j] - target) <= band) continue;
    const double edge = target + (y[j] > target ? band : -band);
    return t[j] + (edge - y[j]) / (y[j + 1] - y[j]) * (t[j + 1] - t[j]);
  }
  return std::max(start, t.front());
}

double averaging_period_of(const ClosedLoopResult& run) {
  if (!run.updates.empty() && run.updates.front().input.paddle_period > 0.0)
    return run.updates.front().input.paddle_period;
  return std::max(run.simulation.summary.period, 0.0);
}

void settling_metrics(const SampledSignal& signal, const Maneuver& m, double period,
                      TrackingMetrics& out) {
  const double step = m.step_to - m.step_from;
  if (step == 0.0) return;
  const double end = std::min(m.settle_window_end, signal.t().back());
  const std::vector<double> mean = signal.moving_average(period, end);
  out.settling_time =
      last_band_exit(signal.t(), mean, m.step_to, 0.02 * std::abs(step), signal.t().front(), end);
  double excess = 0.0;
  for (std::size_t i = 0; i < mean.size() && signal.t()[i] <= end; ++i)
    excess = std::max(excess, (step > 0.0 ? 1.0 : -1.0) * (mean[i] - m.step_to));
  out.overshoot = 100.0 * excess / std::abs(step);
}

// Peak deviation after the current starts; recovery after it ends (back within the band of the
// reference for good).
void disturbance_metrics(const std::vector<double>& t, const std::vector<double>& error,
                         const Maneuver& m, TrackingMetrics& out) {
  if (m.current.speed == 0.0) return;
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= m.current.start) peak = std::max(peak, std::abs(error[i]));
  out.peak_deviation = peak;
  if (!std::isfinite(m.current.end) || m.current.end > t.back()) return;
  const double step = std::abs(m.step_to - m.step_from);
  const double band = 0.02 * (step > 0.0 ? step : std::abs(m.step_to));
  const std::optional<double> back = last_band_exit(t, error, 0.0, band, m.current.end, t.back());
  if (back) out.recovery_time = *back - m.current.end;
}

}  // namespace

TrackingMetrics tracking_metrics(const ClosedLoopResult& run, const Maneuver& maneuver) {
  return tracking_metrics(run, maneuver, averaging_period_of(run));
}

TrackingMetrics tracking_metrics(const ClosedLoopResult& run, const Maneuver& m,
                                 double averaging_period) {
  const std::vector<TrajectorySample>& samples = run.simulation.samples;
  if (samples.empty()) throw floquet::InputError("", "samples", "the run has no samples");
  if (m.tracked < 0 || m.tracked >= 12)
    throw floquet::InputError("", "tracked", "must index eta or nu (0-11)");
  if (!std::isfinite(averaging_period) || averaging_period < 0.0)
    throw floquet::InputError("", "averaging_period", "must be >= 0 (s)");
  std::vector<double> t, y, deviation;
  TrackingMetrics out;
  for (const TrajectorySample& s : samples) {
    const Reference r = m.reference(s.t);
    t.push_back(s.t);
    y.push_back(s.x[m.tracked]);
    deviation.push_back(y.back() - tracked_entry(r, m.tracked));
    out.max_heading_error =
        std::max(out.max_heading_error, std::abs(wrapped(s.x[5] - r.position[5])));
  }
  // The error is averaged as a whole (the tracked variable and its reference over the same
  // window), so a reference that moves within the window adds no bias at the run's ends.
  const std::vector<double> error =
      SampledSignal(t, deviation).moving_average(averaging_period, t.back());
  double sum = 0.0;
  for (double e : error)
    sum += e * e;
  out.rms_error = std::sqrt(sum / static_cast<double>(t.size()));
  out.final_error = error.back();
  for (const ControlUpdate& u : run.updates)
    out.max_force = std::max(out.max_force, u.force.head<3>().norm());
  settling_metrics(SampledSignal(t, y), m, averaging_period, out);
  disturbance_metrics(t, error, m, out);
  return out;
}

}  // namespace aqua
