// The pieces `floquet lqr`, `floquet lyapunov` and `floquet h2norm` share: the problem data taken
// from a model file (the cost: block, or the documented defaults), the stepping options, and the
// rule that a result with a numerical issue is an error, not output.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "floquet/model_file.hpp"
#include "floquet/periodic_riccati.hpp"
#include "floquet/status.hpp"

namespace floquet::cli {

struct RiccatiSetup {
  RiccatiProblem problem;
  RiccatiOptions options;
  std::string cost_source;            // "cost block" or "identity (no cost block)"
  std::vector<std::string> warnings;  // the identity weights' warning
};

// A, B of the model and Q, R of its cost: block; without a cost block Q = I (n×n) and R = I (m×m)
// with a warning. InputError naming `file` and B when the model has no B.
RiccatiSetup riccati_setup(const Model& model, const std::string& file, int steps,
                           const std::string& method);

// --steps N (steps over one period) and --method RULE, with their defaults in the help.
void add_stepping_options(CLI::App& command, int& steps, std::string& method);

// NumericalError "WHAT: <the warnings>" when `result` is not usable (Status::numerical_issue).
void require_usable(const Outcome& result, const std::string& what);

}  // namespace floquet::cli
