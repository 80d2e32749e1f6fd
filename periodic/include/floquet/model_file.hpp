// Model files in the `floquet-model/1` format (docs/model-format.md):
// x' = A(t) x + B(t) u, y = C(t) x, A(t + P) = A(t); YAML or JSON.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "floquet/periodic_matrix.hpp"

namespace floquet {

// The optional `cost:` block: the weights of the quadratic cost ∫ xᵀQ(t)x + uᵀR(t)u dt of the
// periodic LQR, and the Q of the periodic Lyapunov equations.
struct ModelCost {
  PeriodicMatrix Q;                 // n×n, symmetric positive semidefinite
  std::optional<PeriodicMatrix> R;  // m×m, symmetric positive definite; given exactly when B is
};

struct Model {
  std::string name;
  double period = 1.0;  // P (s)
  // The file gave omega (rad/s) rather than period; saving writes omega back unchanged.
  std::optional<double> omega;
  std::vector<std::string> states, inputs,
      outputs;                      // empty, or one unique name per state/input/output
  PeriodicMatrix A;                 // n×n
  std::optional<PeriodicMatrix> B;  // n×m
  std::optional<PeriodicMatrix> C;  // p×n
  std::optional<ModelCost> cost;    // the `cost:` block, when the file has one
};

// Loads and fully validates a model file. Throws InputError naming the file, the key path
// (e.g. "A.harmonics[1].cos") and, where known, the line; the cost weights must be symmetric, Q
// positive semidefinite and R positive definite at every sample, or on a grid finer than the
// highest harmonic (docs/model-format.md, "cost"). Matrix Market references are resolved
// relative to the model file's folder.
Model load_model(const std::filesystem::path& path);

// The same from text; `source` names it in messages, `base_folder` resolves Matrix Market files.
Model parse_model(const std::string& text, const std::string& source = "<input>",
                  const std::filesystem::path& base_folder = ".");

// YAML text of a model; numbers are written in shortest round-trip form, so loading the text
// gives back identical values. Throws InputError for a callable matrix (it has no file form).
std::string format_model(const Model& model);

// Writes format_model(model) to path through a temporary file and a rename, so that a failure
// leaves no partial file.
void save_model(const Model& model, const std::filesystem::path& path);

}  // namespace floquet
