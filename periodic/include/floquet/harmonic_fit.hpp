// The truncated trigonometric fit of samples of a periodic matrix, and its residual: how gains,
// Floquet factors and linearizations become harmonic series.
//
//   std::vector<Eigen::MatrixXd> samples = ...;           // at t_j = j P / N, j = 0..N−1
//   floquet::PeriodicMatrix fit = floquet::truncated_harmonic_fit(P, samples, 4);
//   double r = floquet::relative_fit_residual(fit, exact, midpoints);
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"

namespace floquet {

// The band-limited interpolant of N equally spaced samples over one period (s), keeping the
// constant term and the harmonics of order ≤ max_order (the DFT coefficients, so that with
// max_order ≥ N/2 the fit interpolates the samples).
PeriodicMatrix truncated_harmonic_fit(double period, const std::vector<Eigen::MatrixXd>& samples,
                                      int max_order);

// max_t ‖exact(t) − fit(t)‖_F / max_t ‖exact(t)‖_F over the given instants (0 when exact vanishes).
double relative_fit_residual(const PeriodicMatrix& fit,
                             const std::function<Eigen::MatrixXd(double)>& exact,
                             const std::vector<double>& times);

}  // namespace floquet
