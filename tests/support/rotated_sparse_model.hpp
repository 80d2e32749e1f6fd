// A large sparse periodic system with exactly known exponents, for the sparse route's tests and
// benchmark: x = R(t) z, z' = A₀ z, with R(t) = blockdiag(rot(σ_i Ω t)), σ_i ∈ {0, 1}, and A₀ made
// of 2×2 blocks a I + b J ("complex numbers", J the quarter turn) in block-upper-triangular
// position. Because such blocks commute with rotations,
//   A(t) = R'Rᵀ + R A₀ Rᵀ = A_c + C cos Ωt + S sin Ωt
// exactly (one harmonic): block (i, j) is B_ij rot((σ_i − σ_j) Ω t). R(P) = R(0) = I, so
// Φ(P, 0) = exp(A₀ P) and the exponents are the diagonal blocks' a ± i b. The leading ones are
// placed apart from the bulk, and the couplings are small enough (Σ|c| per block row below the
// gap) that every eigenvalue is well conditioned.
#pragma once

#include <algorithm>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "floquet/constants.hpp"
#include "floquet/sparse_periodic_matrix.hpp"

namespace floquet::testing {

struct RotatedSparseModel {
  double period = 1.0;
  SparseRowMatrix constant, cos, sin;
  Eigen::VectorXcd exponents;  // all n, sorted by decreasing real part, positive imaginary first
  SparsePeriodicMatrix A() const {
    return SparsePeriodicMatrix::harmonic(period, constant, {{1, cos, sin}});
  }
};

// n even; `couplings` off-diagonal blocks per block row (on average); `leading` pairs at
// −0.1 k ± i (0.4 k) (k = 1..leading), the bulk with real parts in [−bulk_depth, −1].
inline RotatedSparseModel rotated_sparse_model(Eigen::Index n, int couplings = 2, int leading = 6,
                                               double bulk_depth = 8.0, unsigned seed = 7) {
  const Eigen::Index m = n / 2;
  const double period = 1.0, omega = 2.0 * pi / period;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> sigma(static_cast<std::size_t>(m));
  for (auto& s : sigma)
    s = unit(random) < 0.5 ? 0 : 1;
  std::vector<std::complex<double>> diagonal(static_cast<std::size_t>(m));
  for (auto& d : diagonal)
    d = {-1.0 - (bulk_depth - 1.0) * unit(random), 3.0 * (2.0 * unit(random) - 1.0)};
  for (int k = 1; k <= leading && k <= m; ++k)  // spread over the ordering
    diagonal[static_cast<std::size_t>((k * 7919L) % m)] = {-0.1 * k, 0.4 * k};

  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> constant, cosine, sine;
  auto put = [](std::vector<Triplet>& to, Eigen::Index i, Eigen::Index j, double a, double b) {
    // the block a I + b J at block position (i, j)
    to.emplace_back(2 * i, 2 * j, a), to.emplace_back(2 * i, 2 * j + 1, -b);
    to.emplace_back(2 * i + 1, 2 * j, b), to.emplace_back(2 * i + 1, 2 * j + 1, a);
  };
  const double coupling = 0.45 / std::max(1, 2 * couplings);  // Σ|c| per row below the gap 0.5
  std::uniform_int_distribution<int> how_many(0, 2 * couplings);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto d = diagonal[static_cast<std::size_t>(i)];
    put(constant, i, i, d.real(), d.imag() + sigma[static_cast<std::size_t>(i)] * omega);
    const int count = i + 1 < m ? how_many(random) : 0;
    for (int c = 0; c < count; ++c) {
      const Eigen::Index j = i + 1 + static_cast<Eigen::Index>(unit(random) * (m - i - 1));
      const double a = coupling * (2.0 * unit(random) - 1.0);
      const double b = coupling * (2.0 * unit(random) - 1.0);
      const int delta = sigma[static_cast<std::size_t>(i)] - sigma[static_cast<std::size_t>(j)];
      if (delta == 0) {
        put(constant, i, j, a, b);
      } else {  // B rot(δΩt) = B cos Ωt + δ B J sin Ωt, and (a + b J) J = −b + a J
        put(cosine, i, j, a, b);
        put(sine, i, j, -delta * b, delta * a);
      }
    }
  }
  RotatedSparseModel model;
  model.period = period;
  model.constant.resize(n, n), model.cos.resize(n, n), model.sin.resize(n, n);
  model.constant.setFromTriplets(constant.begin(), constant.end());
  model.cos.setFromTriplets(cosine.begin(), cosine.end());
  model.sin.setFromTriplets(sine.begin(), sine.end());
  std::vector<std::complex<double>> all;
  for (const auto& d : diagonal)
    all.push_back(d), all.push_back(std::conj(d));
  std::stable_sort(all.begin(), all.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
  });
  model.exponents = Eigen::Map<Eigen::VectorXcd>(all.data(), static_cast<Eigen::Index>(all.size()));
  return model;
}

// Writes M in Matrix Market coordinate form (17 significant digits, so that it reads back exactly).
inline void write_matrix_market(const std::filesystem::path& path, const SparseRowMatrix& M) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  std::fprintf(out, "%%%%MatrixMarket matrix coordinate real general\n%ld %ld %ld\n",
               static_cast<long>(M.rows()), static_cast<long>(M.cols()),
               static_cast<long>(M.nonZeros()));
  for (Eigen::Index i = 0; i < M.outerSize(); ++i)
    for (SparseRowMatrix::InnerIterator it(M, i); it; ++it)
      std::fprintf(out, "%ld %ld %.17g\n", static_cast<long>(i + 1),
                   static_cast<long>(it.col() + 1), it.value());
  std::fclose(out);
}

// The model as folder/model.yaml referring to A0.mtx, C1.mtx and S1.mtx beside it.
inline std::filesystem::path save_rotated_sparse_model(const RotatedSparseModel& model,
                                                       const std::filesystem::path& folder) {
  write_matrix_market(folder / "A0.mtx", model.constant);
  write_matrix_market(folder / "C1.mtx", model.cos);
  write_matrix_market(folder / "S1.mtx", model.sin);
  const auto path = folder / "model.yaml";
  std::ofstream(path) << "format: floquet-model/1\nname: rotated sparse system\nperiod: "
                      << model.period
                      << "\nA:\n  constant: {matrix-market: A0.mtx}\n  harmonics:\n"
                         "    - {order: 1, cos: {matrix-market: C1.mtx}, sin: {matrix-market: "
                         "S1.mtx}}\n";
  return path;
}

}  // namespace floquet::testing
