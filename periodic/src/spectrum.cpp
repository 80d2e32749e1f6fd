#include "floquet/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "floquet/constants.hpp"

namespace floquet {

void sort_exponents(Eigen::VectorXcd& exponents) {
  std::sort(exponents.data(), exponents.data() + exponents.size(),
            [](const std::complex<double>& a, const std::complex<double>& b) {
              if (a.real() != b.real()) return a.real() > b.real();
              return a.imag() > b.imag();
            });
}

std::complex<double> principal_exponent(std::complex<double> z, double period) {
  const double omega = 2.0 * pi / period;
  double im = std::remainder(z.imag(), omega);
  if (im <= -pi / period) im += omega;
  return {z.real(), im};
}

double exponent_distance(std::complex<double> a, std::complex<double> b, double modulus) {
  return std::hypot(a.real() - b.real(), std::remainder(a.imag() - b.imag(), modulus));
}

double largest_pairing_distance(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& values,
                                double modulus) {
  std::vector<bool> used(static_cast<std::size_t>(reference.size()), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index best_j = -1;
    for (Eigen::Index j = 0; j < reference.size(); ++j) {
      if (used[j]) continue;
      const double d = exponent_distance(values[i], reference[j], modulus);
      if (d < best) {
        best = d;
        best_j = j;
      }
    }
    if (best_j < 0) continue;
    used[best_j] = true;
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace floquet
