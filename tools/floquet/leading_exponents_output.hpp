// `floquet exponents MODEL --leading K`: the K leading exponents of a large sparse model
// (docs/sparse-models.md), printed as a table or as the JSON of `floquet exponents` with the
// sparse route's extra keys.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "floquet/hill_exponents.hpp"
#include "floquet/leading_exponents.hpp"
#include "floquet/sparse_model_file.hpp"

namespace floquet::cli {

struct LeadingRequest {
  int count = 10;
  int subspace = 0;  // Krylov dimension, 0: automatic
  int initial_steps = 0;
  double tolerance = 1e-10;
  int steps = 0;
  int max_steps = 1 << 14;
  bool json = false;
  bool allow_unconverged = false;
  SparseRoute route = SparseRoute::automatic;
};

// Above this dimension `floquet exponents` takes the sparse route without being asked: the dense
// route's n×n factors per step would not fit (n = 2000: 32 MB each, hundreds of them).
inline constexpr long automatic_leading_dimension = 2000;

// The model read sparse when A's constant term (or first sample) is a Matrix Market file whose
// size line says more than automatic_leading_dimension rows (then the dense route would not
// fit); nullopt otherwise. Throws the sparse reader's InputError once that route is chosen.
std::optional<SparseModel> large_sparse_model(const std::filesystem::path& path);

// Computes and prints; returns the exit code (1 when not converged unless allowed).
int run_leading_exponents(const SparseModel& model, const LeadingRequest& request);

// `floquet exponents MODEL --method hill`: the Hill route's exponents (count: --leading, default
// min(10, n)), as a table or JSON with the keys of the sparse route that apply.
struct HillRequest {
  int count = 0;  // 0: min(10, n)
  int harmonics = 0;
  int subspace = 0;  // Arnoldi's Krylov dimension, 0: automatic
  double shift = std::numeric_limits<double>::quiet_NaN();
  double tolerance = 1e-8;
  bool json = false;
  bool allow_unconverged = false;
};
int run_hill_exponents(const SparseModel& model, const HillRequest& request);

}  // namespace floquet::cli
