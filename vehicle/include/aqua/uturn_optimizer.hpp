// The U-turn optimization of the thesis's chapter 5 (§5.6–5.7): the design (R_in, u_in, φ_in) of
// (5.3) that minimises the settling time of §5.4, by a population method on pagmo2 and a local
// refinement on NLopt (COBYLA, in place of the thesis's fmincon SQP: the settling time is a
// simulation output with no gradient).
//
// Two population methods:
// - "thesis-ga": §5.6's genetic algorithm on pagmo's sga, one generation per call: truncated
//   selection of the elites (1 of 8 for one variable, 3 of 12 for several), Gaussian mutation of
//   width σ_n = σ_{n−1}(1 − s(n−1)/N) (σ₀ half the range, s = 1, N = 75), binomial crossover
//   (probability 3/12 for several variables, none for one), and pagmo's reinsertion (the best of
//   parents and children, which keeps at least the thesis's elites). Sequential, as sga is.
// - "pso" (the default): pagmo's generational particle swarm (pso_gen) on the same population,
//   its evaluations in parallel through a batch evaluator on a fixed number of threads (each
//   takes every k-th design, so the result does not depend on the thread count).
// Both stop after `stall_generations` without improvement of the best (the thesis's 10) or at
// `max_generations`; generations count as stalls only once a design has settled (before that,
// the best is a penalty, and on the narrow turns a settled design is a small target). Seeded: the
// same seed gives the same optimum for any thread count.
//
//   const UturnCost cost = [&](const UturnDesign& d) { return uturn_cost(fly_uturn(..., d)); };
//   UturnOptimum best = optimize_uturn(10.0, cost, {});   // R_in only, u 0.5, φ 0
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aqua/closed_loop.hpp"
#include "aqua/uturn.hpp"
#include "aqua/uturn_guidance.hpp"
#include "floquet/constants.hpp"
#include "floquet/status.hpp"

namespace aqua {

// One flown U-turn: the closed loop under UturnGuidance and its settling.
struct UturnFlight {
  UturnDesign design;
  double turn_start = 0.0;  // (s)
  UturnSettling settling;
  ClosedLoopResult run;
  double max_roll = 0.0;     // the largest |φ| of the run's samples (rad)
  bool rolled_over = false;  // max_roll above UturnFlightOptions::roll_limit
};

struct UturnFlightOptions {
  // The reference ends 0.5 m past x = −5 m (the guidance follows the path, not the reference's
  // time, so only the run's duration decides how far the vehicle can get).
  UturnOptions maneuver = [] {
    UturnOptions o;
    o.x_end = 5.5;
    return o;
  }();
  UturnGuidanceOptions guidance;
  ClosedLoopOptions loop = [] {
    ClosedLoopOptions o;
    o.simulation.relative_tolerance = 1e-5;  // the settling time moves by < 1e-3 s (uturn.md)
    o.simulation.absolute_tolerance = 1e-7;
    o.simulation.output_interval = 0.02;
    return o;
  }();
  // The run lasts duration_factor times the reference's own duration plus extra_duration: a
  // vehicle that cannot turn as tightly as the path loops wide and needs the time to come back
  // (D = 1 m: x = −5 m at about 42 s, against the reference's 19 s).
  double duration_factor = 1.2;
  double extra_duration = 20.0;  // (s)
  // A flight that rolls further than this (rad) does not count as settled, whatever its lateral
  // error (a departure: §5.4 has no bound on the roll; docs/uturn.md). π/2, the top of (5.3)'s
  // bank: past it the vehicle has rolled beyond its side, and the D = 1 and 2 m optima without
  // the bound rolled to 2.26 and 2.39 rad. Infinity gives the thesis's criterion.
  double roll_limit = 0.5 * floquet::pi;
  // false with "field: reason" in *why; checks the fields above the nested options (those are
  // checked where they are used: make_uturn_maneuver, UturnGuidance, run_closed_loop)
  bool is_valid(std::string* why) const;
};

// Flies `design` with `controller` wrapped in UturnGuidance. Throws floquet::InputError for an
// invalid design or options (UturnFlightOptions::is_valid), NumericalError when the simulation
// fails.
UturnFlight fly_uturn(const VehicleParameters& parameters, const PaddleForceMap& map,
                      const Controller& controller, const UturnDesign& design,
                      const UturnFlightOptions& options = {});

// The cost the optimizer minimises: the settling time (s) when settled; otherwise a penalty
// above any settling time, ordered by how far the run got: 1000 + the larger of |y − D| at
// x = −5 m and the RMS of y − D over the last minimum_hold seconds when it got there unsettled,
// 2000 when it never got there. (optimize_uturn gives 3000 to a design whose flight throws
// floquet::NumericalError.)
double uturn_cost(const UturnSettling& settling);

// The cost of a flight: uturn_cost(flight.settling), except that a flight that rolled over costs
// 1000 + (max_roll − roll_limit) + the unsettled run's lateral term when it has one (2000 when it
// never reached x = −5 m), above any settled run and ordered by how far it rolled past the limit.
double uturn_cost(const UturnFlight& flight, const UturnFlightOptions& options);

// Costs from this one up are penalties of unsettled runs (uturn_cost).
inline constexpr double uturn_unsettled_cost = 1000.0;

// Must be thread-safe. A floquet::NumericalError it throws costs 3000; any other exception ends
// the optimization and reaches the caller.
using UturnCost = std::function<double(const UturnDesign&)>;

struct UturnOptimizationOptions {
  // The decision variables (5.3); the others keep their value in `fixed` (the thesis's one-
  // variable runs: u_in = 0.5 m/s, R_in = 0.25 m, φ_in = 0).
  bool radius = true, speed = false, bank = false;
  UturnDesign fixed = {.distance = 0.0, .radius = 0.25, .speed = 0.5, .bank = 0.0};
  std::string algorithm = "pso";  // "pso" or "thesis-ga"
  unsigned seed = 1;
  int population = 0;  // 0: the thesis's, 8 for one variable and 12 for several
  int max_generations = 40;
  int stall_generations = 10;   // counted from the first settled design
  double improvement = 0.01;    // (s): a generation whose best gains less counts as a stall
  int refine_evaluations = 20;  // of COBYLA from the best; 0: no refinement
  // When no design has settled by the end of a search, search again from a new population (the
  // seed moved on), up to this many times; the best over all the searches is refined.
  int restarts = 1;
  int threads = 2;                                   // for "pso"'s evaluations
  std::function<void(const std::string&)> progress;  // a line per generation; may be empty
  bool is_valid(std::string* why) const;             // false with "field: reason" in *why
};

struct UturnOptimum : floquet::Outcome {
  UturnDesign design;  // the best found (within the bounds of (5.3))
  double cost = 0.0;   // its uturn_cost (the settling time when below 1000)
  int evaluations = 0;
  int generations = 0;  // over all the searches
  int refinement_evaluations = 0;
  double population_best = 0.0;  // the best cost before the refinement
};

// Throws floquet::InputError for bad options or distance.
UturnOptimum optimize_uturn(double distance, const UturnCost& cost,
                            const UturnOptimizationOptions& options = {});

}  // namespace aqua
