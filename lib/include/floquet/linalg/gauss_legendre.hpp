// Gauss–Legendre quadrature nodes and weights.
#pragma once

#include <vector>

namespace floquet::linalg {

// The n-point Gauss–Legendre rule on [a, b]: nodes in increasing order and their weights, so that
// Σ_k weights[k] f(nodes[k]) integrates polynomials of degree ≤ 2n − 1 exactly. The nodes are the
// roots of the Legendre polynomial P_n, found by Newton's method from Chebyshev-like initial
// guesses (P_n by the three-term recurrence); accurate to a few ulps. Throws std::invalid_argument
// for n < 1.
void gauss_legendre(int n, double a, double b, std::vector<double>& nodes,
                    std::vector<double>& weights);

}  // namespace floquet::linalg
