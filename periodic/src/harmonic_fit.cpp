#include "floquet/harmonic_fit.hpp"

#include <algorithm>

namespace floquet {

PeriodicMatrix truncated_harmonic_fit(double period, const std::vector<Eigen::MatrixXd>& samples,
                                      int max_order) {
  const PeriodicMatrix all = PeriodicMatrix::sampled(period, samples, Interpolation::trigonometric);
  std::vector<Harmonic> terms;
  for (const Harmonic& h : all.harmonics())
    if (h.order <= max_order) terms.push_back(h);
  return PeriodicMatrix::harmonic(period, all.constant_term(), terms);
}

double relative_fit_residual(const PeriodicMatrix& fit,
                             const std::function<Eigen::MatrixXd(double)>& exact,
                             const std::vector<double>& times) {
  double largest = 0.0, deviation = 0.0;
  for (const double t : times) {
    const Eigen::MatrixXd value = exact(t);
    largest = std::max(largest, value.norm());
    deviation = std::max(deviation, (value - fit(t)).norm());
  }
  return largest > 0.0 ? deviation / largest : 0.0;
}

}  // namespace floquet
