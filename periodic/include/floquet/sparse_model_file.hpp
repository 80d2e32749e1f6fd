// The state matrix A(t) of a floquet-model/1 file read sparse, for models too large to hold
// densely (docs/sparse-models.md): Matrix Market references (`{matrix-market: FILE}`) stay
// sparse, inline matrices are converted. Only the harmonic form (`constant` with optional
// `harmonics`) is accepted; B, C and cost are allowed in the file and not read. A parametric
// model is read by the dense reader at its defaults and converted.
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

}  // namespace floquet
