// The U-turn optimization (uturn_optimizer.hpp): the closed-loop flight, its cost, the pagmo
// problem, the two population methods and the NLopt refinement.
#include "aqua/uturn_optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <thread>

#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/generic.hpp>

#include "aqua/vehicle_state.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"

namespace aqua {

bool UturnFlightOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(roll_limit > 0.0, "roll_limit", "must be > 0 rad (a large value: no limit)");
  check.require(std::isfinite(duration_factor) && duration_factor >= 0.0, "duration_factor",
                "must be a finite number >= 0");
  check.require(std::isfinite(extra_duration) && extra_duration >= 0.0, "extra_duration",
                "must be a finite number >= 0 s");
  check.require(duration_factor > 0.0 || extra_duration > 0.0, "duration_factor",
                "and extra_duration are both 0: the run would have no duration");
  return check.ok();
}

UturnFlight fly_uturn(const VehicleParameters& parameters, const PaddleForceMap& map,
                      const Controller& controller, const UturnDesign& design,
                      const UturnFlightOptions& options) {
  if (std::string why; !options.is_valid(&why)) throw floquet::InputError("", "uturn flight", why);
  const UturnManeuver m = make_uturn_maneuver(design, options.maneuver);
  const UturnGuidance guided(controller, design, options.maneuver, options.guidance);
  ClosedLoopOptions loop = options.loop;
  loop.duration = m.maneuver.duration * options.duration_factor + options.extra_duration;
  UturnFlight flight;
  flight.design = design;
  flight.turn_start = m.turn_start;
  flight.run = run_closed_loop(parameters, map, guided, m.maneuver, loop);
  flight.settling = uturn_settling(flight.run.simulation.samples, design.distance, m.turn_start);
  for (const TrajectorySample& s : flight.run.simulation.samples)
    flight.max_roll = std::max(flight.max_roll, std::abs(s.x[state_index::roll]));
  flight.rolled_over = flight.max_roll > options.roll_limit;
  return flight;
}

namespace {

// How far an unsettled run that reached x = −5 m was from holding the line (m): the larger of
// |y − D| there and the RMS over the last minimum_hold seconds; 0 for a settled run.
double unsettled_lateral_term(const UturnSettling& settling) {
  return settling.settling_time ? 0.0
                                : std::max(std::abs(settling.lateral_error), settling.hold_rms);
}

}  // namespace

double uturn_cost(const UturnSettling& settling) {
  if (settling.settling_time) return *settling.settling_time;
  return settling.reached ? uturn_unsettled_cost + unsettled_lateral_term(settling) : 2000.0;
}

double uturn_cost(const UturnFlight& flight, const UturnFlightOptions& options) {
  const UturnSettling& settling = flight.settling;
  if (!flight.rolled_over || !settling.reached) return uturn_cost(settling);
  return uturn_unsettled_cost + (flight.max_roll - options.roll_limit) +
         unsettled_lateral_term(settling);
}

bool UturnOptimizationOptions::is_valid(std::string* why) const {
  floquet::OptionsCheck check(why);
  check.require(radius || speed || bank, "variables", "at least one of radius, speed, bank");
  check.require(algorithm == "pso" || algorithm == "thesis-ga", "algorithm",
                "must be pso or thesis-ga");
  check.require(population == 0 || (population >= 4 && population <= 1000), "population",
                "must be 0 (the thesis's) or in [4, 1000]");
  check.require(max_generations >= 1 && max_generations <= 10000, "max_generations",
                "must be in [1, 10000]");
  check.require(stall_generations >= 1, "stall_generations", "must be >= 1");
  check.require(std::isfinite(improvement) && improvement >= 0.0, "improvement", "must be >= 0 s");
  check.require(refine_evaluations >= 0, "refine_evaluations", "must be >= 0");
  check.require(restarts >= 0 && restarts <= 100, "restarts", "must be in [0, 100]");
  check.require(threads >= 1 && threads <= 256, "threads", "must be in [1, 256]");
  return check.ok();
}

namespace {

// What every copy of the pagmo problem shares: the design space and the cost.
struct SearchSpace {
  double distance = 0.0;
  UturnOptimizationOptions options;
  UturnCost cost;
  mutable std::atomic<int> evaluations{0};

  UturnDesign design(const std::vector<double>& x) const {
    UturnDesign d = options.fixed;
    d.distance = distance;
    d.radius = std::min(d.radius, 0.5 * distance);
    std::size_t k = 0;
    if (options.radius) d.radius = x[k++];
    if (options.speed) d.speed = x[k++];
    if (options.bank) d.bank = x[k++];
    return d;
  }
  std::pair<std::vector<double>, std::vector<double>> bounds() const {
    std::vector<double> lo, hi;
    if (options.radius) lo.push_back(0.05), hi.push_back(0.5 * distance);
    if (options.speed) lo.push_back(0.3), hi.push_back(0.6);
    if (options.bank) lo.push_back(0.0), hi.push_back(0.5 * floquet::pi);
    return {lo, hi};
  }
  // A flight whose simulation fails (a NumericalError: the vehicle tumbled until the integrator
  // gave up) costs more than any flight that ended.
  double evaluate(const std::vector<double>& x) const {
    ++evaluations;
    try {
      return cost(design(x));
    } catch (const floquet::NumericalError&) {
      return 3000.0;
    }
  }
};

// The pagmo user-defined problem (single objective, box bounds).
struct UturnProblem {
  std::shared_ptr<const SearchSpace> space;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {space->evaluate(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return space->bounds();
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return "aqua U-turn settling time"; }
};

// Batch evaluation on a fixed number of threads, each taking every threads-th decision vector:
// the fitness of each vector does not depend on which thread computed it, so the result is the
// same for any thread count.
struct ThreadedEvaluator {
  int threads = 1;
  pagmo::vector_double operator()(const pagmo::problem& problem,
                                  const pagmo::vector_double& dvs) const {
    const auto* udp = problem.extract<UturnProblem>();
    const std::size_t dim = problem.get_nx(), n = dvs.size() / dim;
    pagmo::vector_double out(n);
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
    const auto work = [&](std::size_t first) {
      try {
        for (std::size_t i = first; i < n; i += static_cast<std::size_t>(threads))
          out[i] = udp->space->evaluate({dvs.begin() + i * dim, dvs.begin() + (i + 1) * dim});
      } catch (...) {  // rethrown on the calling thread, after every worker has stopped
        failures[first] = std::current_exception();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
      pool.emplace_back(work, static_cast<std::size_t>(t));
    work(0);
    for (std::thread& th : pool)
      th.join();
    for (const std::exception_ptr& failure : failures)
      if (failure) std::rethrow_exception(failure);
    const_cast<pagmo::problem&>(problem).increment_fevals(n);
    return out;
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }
  std::string get_name() const { return "aqua threaded evaluator"; }
};

// The initial population: seeded random designs, evaluated in one parallel batch.
pagmo::population initial_population(const pagmo::problem& problem, int size, unsigned seed,
                                     int threads) {
  pagmo::detail::random_engine_type engine(seed);
  const std::size_t dim = problem.get_nx();
  pagmo::vector_double dvs;
  for (int i = 0; i < size; ++i) {
    const pagmo::vector_double x = pagmo::random_decision_vector(problem, engine);
    dvs.insert(dvs.end(), x.begin(), x.end());
  }
  const pagmo::vector_double f = ThreadedEvaluator{threads}(problem, dvs);
  pagmo::population pop(problem, 0u, seed);
  for (int i = 0; i < size; ++i)
    pop.push_back(pagmo::vector_double(dvs.begin() + i * dim, dvs.begin() + (i + 1) * dim),
                  {f[static_cast<std::size_t>(i)]});
  return pop;
}

std::string describe(const UturnDesign& d) {
  char line[160];
  std::snprintf(line, sizeof line, "R %.3f m, u %.3f m/s, bank %.3f rad", d.radius, d.speed,
                d.bank);
  return line;
}

// The population method, one generation per call: a new sga per generation (its mutation
// width changes with the generation), one pso_gen for the whole run (it keeps its velocities
// between calls: `memory`).
class PopulationMethod {
 public:
  PopulationMethod(const UturnOptimizationOptions& o, std::size_t dim)
      : options_(o), dim_(dim), swarm_(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, o.seed) {
    swarm_.set_bfe(pagmo::bfe{ThreadedEvaluator{o.threads}});
  }
  pagmo::population evolve(pagmo::population pop, int generation) {
    if (options_.algorithm != "thesis-ga") return swarm_.evolve(pop);
    // §5.6: σ_n = σ_{n−1} (1 − s (n − 1) / N), σ₀ half the range, s = 1, N = 75; pagmo's
    // Gaussian width is a fraction of the range.
    if (generation > 1) sigma_ *= std::max(0.0, 1.0 - (generation - 1) / 75.0);
    const bool one = dim_ == 1;
    pagmo::sga ga(1u, one ? 0.0 : 3.0 / 12.0, 1.0, 1.0, std::max(sigma_, 1e-6), one ? 1u : 3u,
                  "binomial", "gaussian", "truncated",
                  options_.seed * 7919u + static_cast<unsigned>(generation));
    return ga.evolve(pop);
  }

 private:
  UturnOptimizationOptions options_;
  std::size_t dim_;
  double sigma_ = 0.5;
  pagmo::pso_gen swarm_;
};

struct RefinementData {
  const SearchSpace* space;
  nlopt_opt opt;
  int evaluations = 0;
  std::exception_ptr failure;  // an exception of the cost, held across NLopt's C frames
};

double refinement_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* d = static_cast<RefinementData*>(data);
  ++d->evaluations;
  try {
    return d->space->evaluate(std::vector<double>(x, x + n));
  } catch (...) {
    d->failure = std::current_exception();
    nlopt_force_stop(d->opt);
    return HUGE_VAL;
  }
}

// COBYLA from the population's best, within the bounds, its first steps 5 % of each range.
std::pair<std::vector<double>, double> refine(const SearchSpace& space, std::vector<double> x,
                                              double fx, int budget, int& used) {
  const auto [lo, hi] = space.bounds();
  const unsigned n = static_cast<unsigned>(x.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, n);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i)
    step[i] = 0.05 * (hi[i] - lo[i]);
  RefinementData data{&space, opt, 0, nullptr};
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_min_objective(opt, refinement_objective, &data);
  nlopt_set_maxeval(opt, budget);
  nlopt_set_xtol_rel(opt, 1e-3);
  std::vector<double> start = x;
  double f = fx;
  const nlopt_result r = nlopt_optimize(opt, start.data(), &f);
  nlopt_destroy(opt);
  used = data.evaluations;
  if (data.failure) std::rethrow_exception(data.failure);
  if (r > 0 && f < fx) return {start, f};
  return {x, fx};
}

struct PopulationSearch {
  pagmo::vector_double x;  // the best design found
  double cost = 0.0;
  int generations = 0;
};

// One population search from run.seed, generation by generation until `stall_generations`
// without improvement (counted from the first settled design) or `max_generations`.
PopulationSearch search_population(const pagmo::problem& problem, const SearchSpace& space,
                                   const UturnOptimizationOptions& run, int size,
                                   const std::string& tag) {
  pagmo::population pop = initial_population(problem, size, run.seed, run.threads);
  PopulationMethod method(run, problem.get_nx());
  PopulationSearch out;
  double best = pop.champion_f()[0];
  int stall = 0;
  while (out.generations < run.max_generations && stall < run.stall_generations) {
    pop = method.evolve(std::move(pop), ++out.generations);
    const double now = pop.champion_f()[0];
    // While no design has settled the best is a penalty: keep searching (up to max_generations).
    const bool settled = std::min(best, now) < uturn_unsettled_cost;
    stall = !settled || now < best - run.improvement ? 0 : stall + 1;
    best = std::min(best, now);
    if (run.progress)
      run.progress(tag + "generation " + std::to_string(out.generations) + ": best " +
                   std::to_string(best) + " (" + describe(space.design(pop.champion_x())) + "), " +
                   std::to_string(space.evaluations.load()) + " evaluations");
  }
  out.x = pop.champion_x();
  out.cost = best;
  return out;
}

}  // namespace

UturnOptimum optimize_uturn(double distance, const UturnCost& cost,
                            const UturnOptimizationOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw floquet::InputError("", "uturn optimization", why);
  if (!(std::isfinite(distance) && distance > 0.1))
    throw floquet::InputError("", "distance", "must be > 0.1 m");
  auto space = std::make_shared<SearchSpace>();
  space->distance = distance;
  space->options = options;
  space->cost = cost;
  const pagmo::problem problem{UturnProblem{space}};
  const std::size_t dim = problem.get_nx();
  const int size = options.population > 0 ? options.population : (dim == 1 ? 8 : 12);

  UturnOptimum out;
  pagmo::vector_double x;
  double best = HUGE_VAL;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    // A restart (only when nothing settled) starts from a new population and a new seed.
    UturnOptimizationOptions run = options;
    run.seed = options.seed + static_cast<unsigned>(attempt) * 1000003u;
    const std::string tag = attempt == 0 ? "" : "restart " + std::to_string(attempt) + ": ";
    const PopulationSearch found = search_population(problem, *space, run, size, tag);
    out.generations += found.generations;
    if (found.cost < best) best = found.cost, x = found.x;
    if (best < uturn_unsettled_cost) break;
  }
  out.population_best = best;
  double fx = best;
  if (options.refine_evaluations > 0)
    std::tie(x, fx) = refine(*space, x, fx, options.refine_evaluations, out.refinement_evaluations);
  out.design = space->design(x);
  out.cost = fx;
  out.evaluations = space->evaluations.load();
  if (fx >= uturn_unsettled_cost)
    out.warn("no design settled within the run (best cost " + std::to_string(fx) + ")");
  return out;
}

}  // namespace aqua
