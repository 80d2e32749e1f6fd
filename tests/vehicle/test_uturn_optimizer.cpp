// The U-turn optimizer (uturn_optimizer.hpp) on synthetic costs with known optima: the thesis's GA
// and the particle swarm find them, stay within the bounds (5.3) and give the same result for the
// same seed on any thread count; the cost orders unsettled runs after settled ones.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "aqua/uturn_optimizer.hpp"
#include "floquet/errors.hpp"

namespace {

using aqua::UturnDesign;

// Smooth, with its minimum 10 s at R = 1.7 m, u = 0.42 m/s, φ = 0.3 rad (inside the bounds).
double bowl(const UturnDesign& d) {
  return 10.0 + 4.0 * (d.radius - 1.7) * (d.radius - 1.7) +
         30.0 * (d.speed - 0.42) * (d.speed - 0.42) + (d.bank - 0.3) * (d.bank - 0.3);
}

TEST(UturnOptimizer, BothMethodsFindTheOptimumOfASyntheticCost) {
  for (const char* algorithm : {"pso", "thesis-ga"}) {
    aqua::UturnOptimizationOptions o;
    o.algorithm = algorithm;
    o.speed = o.bank = true;
    o.improvement = 1e-6;
    o.refine_evaluations = 60;
    const aqua::UturnOptimum best = aqua::optimize_uturn(6.0, bowl, o);
    EXPECT_NEAR(best.design.radius, 1.7, 0.02) << algorithm;
    EXPECT_NEAR(best.design.speed, 0.42, 0.01) << algorithm;
    EXPECT_NEAR(best.design.bank, 0.3, 0.05) << algorithm;
    EXPECT_NEAR(best.cost, 10.0, 2e-3) << algorithm;
    EXPECT_LE(best.cost, best.population_best) << algorithm;
    EXPECT_EQ(best.design.distance, 6.0);
    EXPECT_GT(best.generations, 0);
    EXPECT_EQ(best.evaluations, 12 + 12 * best.generations + best.refinement_evaluations)
        << algorithm;
  }
}

TEST(UturnOptimizer, OneVariableKeepsTheThesisFixedValues) {
  aqua::UturnOptimizationOptions o;  // radius only: u 0.5 m/s, φ 0
  o.algorithm = "thesis-ga";
  const aqua::UturnOptimum best = aqua::optimize_uturn(6.0, bowl, o);
  EXPECT_NEAR(best.design.radius, 1.7, 0.02);
  EXPECT_EQ(best.design.speed, 0.5);
  EXPECT_EQ(best.design.bank, 0.0);
  EXPECT_EQ(best.evaluations, 8 + 8 * best.generations + best.refinement_evaluations);
}

TEST(UturnOptimizer, TheSameSeedGivesTheSameOptimumOnAnyThreadCount) {
  aqua::UturnOptimizationOptions o;
  o.speed = true;
  o.seed = 7;
  o.threads = 1;
  const aqua::UturnOptimum one = aqua::optimize_uturn(6.0, bowl, o);
  for (const int threads : {2, 3}) {
    o.threads = threads;
    const aqua::UturnOptimum many = aqua::optimize_uturn(6.0, bowl, o);
    EXPECT_EQ(many.design.radius, one.design.radius);
    EXPECT_EQ(many.design.speed, one.design.speed);
    EXPECT_EQ(many.cost, one.cost);
    EXPECT_EQ(many.evaluations, one.evaluations);
  }
  o.seed = 8;
  const aqua::UturnOptimum other = aqua::optimize_uturn(6.0, bowl, o);
  EXPECT_NE(other.design.radius, one.design.radius);
}

TEST(UturnOptimizer, OptimaOnTheBoundsStayWithinThem) {
  aqua::UturnOptimizationOptions o;
  o.speed = o.bank = true;
  // Falls with R and φ, rises with u: the corner R = D/2, u = 0.3 m/s, φ = π/2.
  const aqua::UturnCost corner = [](const UturnDesign& d) {
    return 20.0 - d.radius + 10.0 * d.speed - d.bank;
  };
  for (const char* algorithm : {"pso", "thesis-ga"}) {
    o.algorithm = algorithm;
    const aqua::UturnOptimum best = aqua::optimize_uturn(4.0, corner, o);
    EXPECT_LE(best.design.radius, 2.0) << algorithm;
    EXPECT_GE(best.design.speed, 0.3) << algorithm;
    EXPECT_LE(best.design.bank, 0.5 * std::numbers::pi) << algorithm;
    EXPECT_NEAR(best.design.radius, 2.0, 0.02) << algorithm;
    EXPECT_NEAR(best.design.speed, 0.3, 0.01) << algorithm;
    std::string why;
    EXPECT_TRUE(best.design.is_valid(&why)) << why;
  }
}

TEST(UturnOptimizer, BadOptionsAreInputErrors) {
  aqua::UturnOptimizationOptions none;
  none.radius = false;
  EXPECT_THROW(aqua::optimize_uturn(6.0, bowl, none), floquet::InputError);
  aqua::UturnOptimizationOptions unknown;
  unknown.algorithm = "ga";
  EXPECT_THROW(aqua::optimize_uturn(6.0, bowl, unknown), floquet::InputError);
  EXPECT_THROW(aqua::optimize_uturn(std::nan(""), bowl, {}), floquet::InputError);
  aqua::UturnOptimizationOptions threads;
  threads.threads = 0;
  EXPECT_THROW(aqua::optimize_uturn(6.0, bowl, threads), floquet::InputError);
}

// fly_uturn checks these before it flies (the command maps the field to its option).
TEST(UturnOptimizer, FlightOptionsNameTheFieldThatIsWrong) {
  const auto why_invalid = [](const aqua::UturnFlightOptions& o) {
    std::string why;
    return o.is_valid(&why) ? std::string() : why;
  };
  aqua::UturnFlightOptions o;
  EXPECT_EQ(why_invalid(o), "");
  o.roll_limit = std::numeric_limits<double>::infinity();  // no limit: the thesis's criterion
  EXPECT_EQ(why_invalid(o), "");
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    o.roll_limit = bad;
    EXPECT_EQ(why_invalid(o).rfind("roll_limit: must be > 0 rad", 0), 0u) << bad;
  }
  o = {};
  o.duration_factor = -1.0;
  EXPECT_EQ(why_invalid(o).rfind("duration_factor: ", 0), 0u);
  o.duration_factor = 0.0;  // a run of extra_duration alone
  EXPECT_EQ(why_invalid(o), "");
  o.extra_duration = 0.0;
  EXPECT_EQ(why_invalid(o).rfind("duration_factor: ", 0), 0u);
  o = {};
  o.extra_duration = std::numeric_limits<double>::infinity();
  EXPECT_EQ(why_invalid(o).rfind("extra_duration: ", 0), 0u);
}

TEST(UturnOptimizer, FailedFlightsArePenalisedAndOtherErrorsReachTheCaller) {
  // Designs beyond R = 2.5 m "tumble": they cost 3000 and the optimum is found among the rest.
  const aqua::UturnCost tumbling = [](const UturnDesign& d) {
    if (d.radius > 2.5) throw floquet::NumericalError("the vehicle tumbled");
    return bowl(d);
  };
  const aqua::UturnOptimum best = aqua::optimize_uturn(8.0, tumbling, {});
  EXPECT_NEAR(best.design.radius, 1.7, 0.02);
  // Any other exception ends the run, from the parallel population (pso on 2 threads) and from
  // the refinement (the 17th evaluation, after 8 + 8 in one generation).
  const aqua::UturnCost broken = [](const UturnDesign&) -> double {
    throw std::runtime_error("broken cost");
  };
  EXPECT_THROW(aqua::optimize_uturn(6.0, broken, {}), std::runtime_error);
  std::atomic<int> calls{0};
  const aqua::UturnCost late = [&](const UturnDesign& d) {
    if (++calls > 16) throw std::runtime_error("broken in the refinement");
    return bowl(d);
  };
  aqua::UturnOptimizationOptions one_generation;
  one_generation.max_generations = 1;
  EXPECT_THROW(aqua::optimize_uturn(6.0, late, one_generation), std::runtime_error);
  EXPECT_EQ(calls.load(), 17);
}

// Constant costs: nothing ever settles, or everything settles alike.
double never_settles(const UturnDesign&) {
  return 1000.5;
}
double always_settles(const UturnDesign&) {
  return 20.0;
}

aqua::UturnOptimizationOptions short_search(int max_generations, int stall_generations,
                                            int restarts) {
  aqua::UturnOptimizationOptions o;
  o.max_generations = max_generations;
  o.stall_generations = stall_generations;
  o.refine_evaluations = 0;
  o.restarts = restarts;
  return o;
}

// Stalls count only once a design has settled: a cost that is a penalty everywhere runs to
// max_generations, while a settled constant stops after stall_generations.
TEST(UturnOptimizer, StallsCountOnlyOnceADesignHasSettled) {
  const aqua::UturnOptimizationOptions o = short_search(12, 3, 0);
  EXPECT_EQ(aqua::optimize_uturn(6.0, never_settles, o).generations, 12);
  EXPECT_EQ(aqua::optimize_uturn(6.0, always_settles, o).generations, 3);
}

// A search that ends with nothing settled is followed by up to `restarts` new ones from new
// populations, and the evaluations and generations count every search.
TEST(UturnOptimizer, RestartsFollowASearchThatSettledNothing) {
  aqua::UturnOptimizationOptions o = short_search(4, 2, 2);
  const aqua::UturnOptimum never = aqua::optimize_uturn(6.0, never_settles, o);
  EXPECT_EQ(never.generations, 3 * 4);
  EXPECT_EQ(never.evaluations, 3 * (8 + 8 * 4));
  EXPECT_FALSE(never.warnings.empty());
  // A settled first search is not followed by another.
  const aqua::UturnOptimum once = aqua::optimize_uturn(6.0, always_settles, o);
  EXPECT_EQ(once.generations, 2);
  EXPECT_EQ(once.evaluations, 8 + 8 * 2);
  o.restarts = 0;
  EXPECT_EQ(aqua::optimize_uturn(6.0, never_settles, o).generations, 4);
}

TEST(UturnOptimizer, UnsettledRunsCostMoreThanAnySettledOne) {
  aqua::UturnSettling settled;
  settled.reached = true;
  settled.settling_time = 25.0;
  aqua::UturnSettling off;
  off.reached = true;
  off.lateral_error = -0.4;
  const aqua::UturnSettling lost;
  EXPECT_EQ(aqua::uturn_cost(settled), 25.0);
  EXPECT_EQ(aqua::uturn_cost(off), 1000.4);
  EXPECT_EQ(aqua::uturn_cost(lost), 2000.0);
}

// A flight that rolled past the limit costs 1000 + the excess roll (+ the lateral term when it
// did not settle either): above every settled flight, below every flight that never arrived.
TEST(UturnOptimizer, FlightsThatRollOverCostByTheirExcessRoll) {
  aqua::UturnFlightOptions o;
  o.roll_limit = 1.5;
  aqua::UturnFlight f;
  f.settling.reached = true;
  f.settling.settling_time = 25.0;
  f.max_roll = 1.4;
  EXPECT_EQ(aqua::uturn_cost(f, o), 25.0);  // rolled_over is fly_uturn's verdict
  f.rolled_over = true;
  f.max_roll = 2.25;
  EXPECT_DOUBLE_EQ(aqua::uturn_cost(f, o), 1000.75);
  f.settling.settling_time.reset();
  f.settling.lateral_error = -0.4;
  f.settling.hold_rms = 0.1;
  EXPECT_DOUBLE_EQ(aqua::uturn_cost(f, o), 1001.15);
  f.settling.reached = false;
  EXPECT_EQ(aqua::uturn_cost(f, o), 2000.0);
}

}  // namespace
