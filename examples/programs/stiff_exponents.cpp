// The library used directly: Poincaré exponents of the stiff Colaneri system
// A(t) = [[0, 1], [−10 cos t, −24 − 10 sin t]], P = 2π (exact exponents 0 and −24), compared with
// the eigenvalues of the formed monodromy matrix, which lose the multiplier e^{−48π} ≈ 3e−66.
#include <cmath>
#include <iostream>
#include <numbers>

#include "floquet/exponents.hpp"
#include "floquet/linalg/eigen.hpp"
#include "floquet/monodromy.hpp"

int main() {
  const double P = 2.0 * std::numbers::pi;
  Eigen::MatrixXd A0(2, 2), cos1(2, 2), sin1(2, 2);
  A0 << 0, 1, 0, -24;
  cos1 << 0, 0, -10, 0;
  sin1 << 0, 0, 0, -10;
  const floquet::PeriodicMatrix A = floquet::PeriodicMatrix::harmonic(P, A0, {{1, cos1, sin1}});

  const floquet::ExponentResult r = floquet::poincare_exponents(A);
  std::cout.precision(12);
  std::cout << "periodic Schur: exponents " << r.exponents.transpose() << "  (" << r.steps
            << " steps, error estimate " << r.error_estimate << ")\n";

  floquet::SteppingOptions stepping;
  stepping.steps = r.steps;
  const Eigen::VectorXcd theta = floquet::linalg::eigenvalues(floquet::monodromy(A, stepping));
  std::cout << "formed monodromy + eig: exponents";
  for (Eigen::Index i = 0; i < theta.size(); ++i)
    std::cout << " " << std::log(theta[i]) / P;
  std::cout << "\n";
  return 0;
}
