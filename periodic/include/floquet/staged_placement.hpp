// More modes than inputs: modal pole placement in stages (Calico & Wiesel's law applied again on
// the closed loop of an earlier placement).
//
// A placement (pole_placement.hpp) moves as many modes as there are inputs and leaves every other
// mode's exponent where it was: its law feeds back the controlled modal coordinates only, so the
// closed loop is block-triangular in the modal basis. Placing again on that closed loop,
// A₁ = A + B K̃₁ (K̃₁ the first table's trigonometric interpolant, the gain a consumer applies),
// moves further modes and, by the same argument, keeps the ones placed before. The sum
// K₁ + K₂ of the two tables (on one phase grid) is then the gain of the whole design: a
// controllable mode that the first stage could not reach — e.g. because it and a placed mode act
// through the same input, so that placing both at once makes G_c singular — is placed second.
//
//   const floquet::PlacementResult first = floquet::place_exponents(A, B, request);
//   floquet::PlacementStage next;
//   next.from = {-0.42};     // the mode of A + B K̃₁ with this exponent (1/s) …
//   next.exponents = {-1.0}; // … goes to −1 1/s,
//   next.inputs = {0};       // through input 0 alone (one target per input used)
//   const floquet::PlacementResult both = floquet::place_more_exponents(A, B, first, next);
//   // both.gains: K₁ + K₂ on first's grid; both.expected/achieved: the whole closed loop's
#pragma once

#include <complex>
#include <vector>

#include "floquet/periodic_matrix.hpp"
#include "floquet/pole_placement.hpp"

namespace floquet {

struct PlacementStage {
  // The modes to move, named by their exponents in the closed loop of the earlier placement
  // (1/s; each matches the nearest block not matched yet, a complex pair by either member).
  std::vector<std::complex<double>> from;
  // Their targets: real values, or complex values with their conjugates; one per input used.
  std::vector<std::complex<double>> exponents;
  // Columns of B this stage feeds (sorted, distinct). Empty: all of them.
  std::vector<int> inputs;
  // A `from` value matches a block within max(match_tolerance, match_tolerance·|value|) (1/s).
  double match_tolerance = 1e-3;
};

// Places stage's modes on A + B K̃_earlier and returns the combined design: gains = earlier.gains +
// the stage's table (its rows scattered to the stage's inputs), on earlier's phase grid; gain and
// gain_fit the sums of the two; expected, achieved, table_check and largest_deviation those of the
// whole closed loop (computed by the stage's own verification, which closes the loop on A + B K̃
// with K̃ the earlier table's interpolant); conditioning the smaller of the two; controlled_modes
// and J_controlled the stage's (block indices of the earlier closed loop's factors); warnings of
// both. options.grid is ignored (the grid is earlier's). Throws InputError for a stage that does
// not fit (input indices, counts, no mode near a `from` value — the message lists the closed
// loop's exponents) and as place_exponents().
PlacementResult place_more_exponents(const PeriodicMatrix& A, const PeriodicMatrix& B,
                                     const PlacementResult& earlier, const PlacementStage& stage,
                                     const PlacementOptions& options = {});

}  // namespace floquet
