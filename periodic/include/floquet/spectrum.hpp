// Small helpers on lists of characteristic exponents, shared by every computation that sorts,
// wraps or compares them. An exponent ω = ln Θ / P is defined modulo iΩ, Ω = 2π/P: the helpers
// compare imaginary parts modulo Ω and wrap them into the principal strip (−π/P, π/P].
//
//   Eigen::VectorXcd w(2);
//   w << std::complex<double>(-1.0, 0.0), std::complex<double>(0.5, 7.0);
//   floquet::sort_exponents(w);                         // (0.5+7i, -1)
//   floquet::principal_exponent({0.5, 7.0}, 1.0);       // 0.5 + (7 − 2π) i
#pragma once

#include <complex>

#include <Eigen/Dense>

namespace floquet {

// Sorts by decreasing real part, then decreasing imaginary part (complex pairs: positive first).
void sort_exponents(Eigen::VectorXcd& exponents);

// z with its imaginary part wrapped into (−π/P, π/P] (P the period, s).
std::complex<double> principal_exponent(std::complex<double> z, double period);

// |a − b| with the imaginary parts compared modulo `modulus` (Ω for exponents, 2π for logarithms
// of multipliers).
double exponent_distance(std::complex<double> a, std::complex<double> b, double modulus);

// The largest distance when each of `values` is paired with the nearest not yet paired entry of
// `reference` (greedy, in the order of `values`; the lists are short). Entries of `values`
// beyond the size of `reference` are not counted.
double largest_pairing_distance(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& values,
                                double modulus);

}  // namespace floquet
