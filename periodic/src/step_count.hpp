// The step-count rule shared by the sparse monodromy actions: at least one step, and a multiple of
// a piecewise-constant A's pieces, so that no step straddles a jump.
#pragma once

#include <string>

#include "floquet/errors.hpp"
#include "floquet/sparse_periodic_matrix.hpp"

namespace floquet::detail {

inline void require_step_count(const SparsePeriodicMatrix& A, int steps) {
  if (steps < 1) throw InputError("", "steps", "must be at least 1, got " + std::to_string(steps));
  if (A.pieces() > 0 && steps % A.pieces() != 0)
    throw InputError(
        "", "steps",
        "must be a multiple of the " + std::to_string(A.pieces()) +
            " pieces of a piecewise-constant A (steps must not straddle a jump), got " +
            std::to_string(steps));
}

}  // namespace floquet::detail
