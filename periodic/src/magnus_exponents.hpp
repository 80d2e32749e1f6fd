// The exponents Ω of the exponential step rules (midpoint, 4th- and 6th-order Magnus) from A at
// the rule's Gauss nodes, written once for any Eigen matrix type: the dynamic-size rules of
// step_rules.cpp and the fixed-size ones of fixed_size_rules.cpp share these formulas (internal).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/linalg/expm.hpp"
#include "floquet/linalg/product.hpp"
#include "floquet/step_rules.hpp"
#include "kernel_boundary.hpp"

namespace floquet::detail {

// Scratch of the formulas: A at the nodes in s[0..2], the exponent in one of the others.
template <class Matrix>
using MagnusScratch = std::array<Matrix, 12>;

// The rule's nodes, as offsets from the step's midpoint in units of h (Gauss–Legendre nodes).
inline std::vector<double> magnus_node_offsets(StepRule rule) {
  switch (rule) {
    case StepRule::midpoint:
      return {0.0};
    case StepRule::magnus4:
      return {-std::sqrt(3.0) / 6.0, std::sqrt(3.0) / 6.0};
    case StepRule::magnus6:
      return {-std::sqrt(15.0) / 10.0, 0.0, std::sqrt(15.0) / 10.0};
    default:
      return {};
  }
}

// How many matrices of MagnusScratch the rule's formulas below use (s[0] up to it).
inline std::size_t magnus_scratch_used(StepRule rule) {
  switch (rule) {
    case StepRule::midpoint:
      return 1;
    case StepRule::magnus4:
      return 3;
    default:
      return 12;
  }
}

// target += scale · (X Y − Y X) (products through linalg::multiply_into: OpenBLAS for large ones)
template <class Matrix>
void add_commutator(Matrix& target, double scale, const Matrix& X, const Matrix& Y) {
  linalg::multiply_into(X, Y, target, scale, 1.0);
  linalg::multiply_into(Y, X, target, -scale, 1.0);
}

// target = scale · (X Y − Y X)
template <class Matrix>
void set_commutator(Matrix& target, double scale, const Matrix& X, const Matrix& Y) {
  linalg::multiply_into(X, Y, target, scale, 0.0);
  linalg::multiply_into(Y, X, target, -scale, 1.0);
}

// Ω = h A(t0 + h/2), with s[0] = A at the midpoint.
template <class Matrix>
const Matrix& midpoint_exponent(double h, MagnusScratch<Matrix>& s) {
  s[0] *= h;
  return s[0];
}

// Ω4 = (h/2)(A1 + A2) + (√3/12) h² [A2, A1] at the Gauss nodes c = 1/2 ∓ √3/6 (s[0], s[1]).
template <class Matrix>
const Matrix& magnus4_exponent(double h, MagnusScratch<Matrix>& s) {
  const Matrix &A1 = s[0], &A2 = s[1];
  Matrix& omega = s[2];
  omega = (0.5 * h) * (A1 + A2);
  add_commutator(omega, std::sqrt(3.0) / 12.0 * h * h, A2, A1);
  return omega;
}

// Sixth-order Magnus with three Gauss nodes (Blanes, Casas & Ros 2000; Blanes et al., Phys. Rep.
// 470, 2009), A at c = 1/2 − √15/10, 1/2, 1/2 + √15/10 in s[0..2]: α1 = h A2,
// α2 = (√15 h/3)(A3 − A1), α3 = (10h/3)(A3 − 2A2 + A1), C1 = [α1, α2], C2 = −(1/60)[α1, 2α3 + C1],
// Ω6 = α1 + α3/12 + (1/240)[−20α1 − α3 + C1, α2 + C2]. Three commutators (6 products).
template <class Matrix>
const Matrix& magnus6_exponent(double h, MagnusScratch<Matrix>& s) {
  const Matrix &A1 = s[0], &A2 = s[1], &A3 = s[2];
  Matrix &a1 = s[3], &a2 = s[4], &a3 = s[5], &C1 = s[6], &X = s[7], &C2 = s[8];
  Matrix &left = s[9], &right = s[10], &omega = s[11];
  a1 = h * A2;
  a2 = (std::sqrt(15.0) * h / 3.0) * (A3 - A1);
  a3 = (10.0 * h / 3.0) * (A3 - 2.0 * A2 + A1);
  set_commutator(C1, 1.0, a1, a2);
  X = 2.0 * a3 + C1;
  set_commutator(C2, -1.0 / 60.0, a1, X);
  left = -20.0 * a1 - a3 + C1;
  right = a2 + C2;
  omega = a1 + a3 / 12.0;
  add_commutator(omega, 1.0 / 240.0, left, right);
  return omega;
}

// The exponent of `rule` (midpoint, magnus4 or magnus6) from A at its nodes in s.
template <class Matrix>
const Matrix& magnus_exponent(StepRule rule, double h, MagnusScratch<Matrix>& s) {
  if (rule == StepRule::midpoint) return midpoint_exponent(h, s);
  if (rule == StepRule::magnus4) return magnus4_exponent(h, s);
  return magnus6_exponent(h, s);
}

// H = exp(Ω); returns ‖Ω‖₁ (the step's log-norm, see StepTransition).
template <class Matrix>
double exponential_of(const Matrix& omega, double t0, double t1, Matrix& transition,
                      linalg::BasicExpmWorkspace<Matrix>& w) {
  const double norm = omega.size() == 0 ? 0.0 : omega.cwiseAbs().colwise().sum().maxCoeff();
  if (!std::isfinite(norm))
    throw NumericalError("the Magnus exponent of the step [" + floquet::format_number(t0, 6) +
                         ", " + floquet::format_number(t1, 6) +
                         "] s is not finite (A(t) too large for double precision?)");
  translate_kernel_errors([&] { linalg::expm_into(omega, transition, w); });
  return norm;
}

}  // namespace floquet::detail
