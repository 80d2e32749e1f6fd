// The state matrix A(t) of a floquet-model/1 file read sparse, for models too large to hold
// densely (docs/sparse-models.md): Matrix Market references (`{matrix-market: FILE}`) stay
// sparse, inline matrices are converted. A is taken in the harmonic form (`constant` with optional
// `harmonics`) or as piecewise-constant samples; B, C and cost are allowed in the file and not
// read. A parametric model, and trigonometric samples, are read by the dense reader (at the
// defaults) and converted.
//
//   const floquet::SparseModel m = floquet::load_sparse_model("heat.yaml");
//   std::printf("n = %ld, %ld nonzeros\n", long(m.A.rows()), long(m.A.nonzeros()));
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "floquet/sparse_periodic_matrix.hpp"

namespace floquet {

struct SparseModel {
  std::string name;
  double period = 1.0;          // P (s)
  std::optional<double> omega;  // the file gave omega (rad/s)
  SparsePeriodicMatrix A;
};

// Loads and validates format, name, period/omega and A; throws InputError naming the file, the
// key path and the line (a Matrix Market file's own errors name it and its line).
SparseModel load_sparse_model(const std::filesystem::path& path);

// The dimension of A when the model file gives A's constant term (or first sample) as a Matrix
// Market file, read from that file's size line alone; nullopt otherwise, and for a file that does
// not parse (the reader that loads it then says what is wrong). For choosing the route.
std::optional<long> matrix_market_dimension(const std::filesystem::path& path);

}  // namespace floquet
