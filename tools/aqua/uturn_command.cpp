// `aqua uturn --distance D | --distances A:B[:STEP] [--variables radius,speed,bank]
//  [--algorithm pso|thesis-ga] [--seed S] [--roll-limit RAD] [--json] [--out TABLE.csv]
//  [--plot PATHS.png]`:
// the optimal U-turn of the thesis's chapter 5 (Tables 5-1, 5-2) on the vehicle model.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "aqua/uturn_optimizer.hpp"
#include "aqua/vehicle_state.hpp"
#include "commands.hpp"
#include "control_run.hpp"
#include "controller_choice.hpp"
#include "floquet/errors.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "plot.hpp"

namespace aqua::cli {
namespace {

struct UturnArguments {
  ModelOptions model;
  double distance = 0.0;
  std::string distances;  // A:B[:STEP]
  std::string variables = "radius";
  std::string controller = "pid";
  UturnOptimizationOptions optimization;
  double roll_limit = UturnFlightOptions{}.roll_limit;  // (rad)
  std::string out, plot;
  bool json = false;
};

// One distance's optimum and the semicircle beside it, each with its flight (none when the
// simulation failed), which the table's roll and the --plot paths are taken from.
struct UturnRow {
  double distance = 0.0;
  UturnOptimum optimum;
  std::optional<UturnFlight> optimum_flight;
  double semicircle = 0.0;  // uturn_cost of R = D/2, u = 0.5 m/s, φ = 0
  std::optional<UturnFlight> semicircle_flight;
  double wall_time = 0.0;  // (s), the optimization alone
  // The largest |φ| the optimum flew (rad): the settling time does not see a vehicle that rolls
  // over on its way (NaN when its flight failed).
  double max_roll() const {
    return optimum_flight ? optimum_flight->max_roll : std::numeric_limits<double>::quiet_NaN();
  }
};

std::vector<double> check_distances(std::vector<double> distances, const std::string& option) {
  if (distances.size() > 1000) throw floquet::InputError("", option, "more than 1000 distances");
  for (const double d : distances)
    if (!(d > 0.1 && d <= 1000.0))
      throw floquet::InputError("", option, "each D must be in (0.1, 1000] m");
  return distances;
}

std::vector<double> distance_list(const UturnArguments& a) {
  if ((a.distance != 0.0) == !a.distances.empty())
    throw floquet::InputError("", "--distance", "give exactly one of --distance and --distances");
  if (a.distances.empty()) return check_distances({a.distance}, "--distance");
  std::vector<double> parts;
  std::stringstream in(a.distances);
  for (std::string item; std::getline(in, item, ':');) {
    char* end = nullptr;
    parts.push_back(std::strtod(item.c_str(), &end));
    if (item.empty() || *end != '\0' || !std::isfinite(parts.back()))
      throw floquet::InputError("", "--distances", "'" + item + "' is not a number (A:B[:STEP])");
  }
  const double step = parts.size() == 3 ? parts[2] : 1.0;
  if (parts.size() < 2 || parts.size() > 3 || step <= 0.0 || parts[1] < parts[0])
    throw floquet::InputError("", "--distances", "expected A:B[:STEP] with A <= B and STEP > 0");
  std::vector<double> out;
  for (double d = parts[0]; d <= parts[1] + 1e-9 * step; d += step)
    out.push_back(d);
  check_distances(out, "--distances");
  return out;
}

// Throws InputError unless options.is_valid(): one naming the command's option a field comes
// from ("max_generations: reason" → --max-generations, roll_limit → --roll-limit), or `what` for
// a field the command does not expose.
template <class Options>
void require_valid_for_command(const Options& options, const CLI::App& command,
                               const std::string& what) {
  std::string why;
  if (options.is_valid(&why)) return;
  const std::size_t colon = why.find(':');
  std::string option = "--" + why.substr(0, colon);
  std::replace(option.begin(), option.end(), '_', '-');
  if (colon != std::string::npos && command.get_option_no_throw(option) != nullptr)
    throw floquet::InputError("", option, why.substr(colon + 2));
  throw floquet::InputError("", what, why);
}

// The decision variables from --variables, then the optimization options checked.
void check_optimization(UturnArguments& a, const CLI::App& command) {
  UturnOptimizationOptions& o = a.optimization;
  o.radius = o.speed = o.bank = false;
  std::stringstream in(a.variables);
  for (std::string name; std::getline(in, name, ',');) {
    bool& flag = name == "radius"  ? o.radius
                 : name == "speed" ? o.speed
                 : name == "bank"  ? o.bank
                                   : throw floquet::InputError(
                                         "", "--variables",
                                         "unknown variable '" + name + "' (radius, speed, bank)");
    if (flag) throw floquet::InputError("", "--variables", "'" + name + "' given twice");
    flag = true;
  }
  require_valid_for_command(o, command, "uturn optimization");
}

// The controller flies the turn under UturnGuidance; the PID has the U-turn gains.
std::unique_ptr<Controller> uturn_controller(const UturnArguments& a,
                                             const VehicleParameters& parameters) {
  ControllerSettings settings;
  settings.gains = uturn_pid_gains();
  return make_controller(a.controller, parameters, settings);
}

UturnFlightOptions flight_options(const UturnArguments& a, const CLI::App& command) {
  UturnFlightOptions o;
  o.roll_limit = a.roll_limit;
  require_valid_for_command(o, command, "uturn flight");
  o.loop.simulation.paddle = paddle_options(a.model);
  o.loop.simulation.motor = motor_model(a.model);
  return o;
}

using UturnFlier = std::function<UturnFlight(const UturnDesign&)>;

// The flight of `design`, none when its simulation failed (a design that costs 3000).
std::optional<UturnFlight> try_flight(const UturnFlier& fly, const UturnDesign& design) {
  try {
    return fly(design);
  } catch (const floquet::NumericalError&) {
    return std::nullopt;
  }
}

UturnRow optimize_at(const UturnArguments& a, double distance, const UturnFlightOptions& flight,
                     const UturnFlier& fly, const UturnCost& cost) {
  UturnRow row;
  row.distance = distance;
  UturnOptimizationOptions o = a.optimization;
  char tag[64];
  std::snprintf(tag, sizeof tag, "aqua: D = %g m: ", distance);
  o.progress = [tag = std::string(tag)](const std::string& line) {
    std::cerr << tag << line << "\n";
  };
  const auto start = std::chrono::steady_clock::now();
  row.optimum = optimize_uturn(distance, cost, o);
  row.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.optimum_flight = try_flight(fly, row.optimum.design);
  row.semicircle_flight =
      try_flight(fly, {.distance = distance, .radius = 0.5 * distance, .speed = 0.5});
  row.semicircle = row.semicircle_flight ? uturn_cost(*row.semicircle_flight, flight) : 3000.0;
  if (row.optimum_flight && row.optimum_flight->rolled_over) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the best design's flight rolls to %.3f rad, past --roll-limit %.3f rad",
                  row.optimum_flight->max_roll, flight.roll_limit);
    row.optimum.warnings.push_back(text);
  }
  return row;
}

double settling_or_nan(double cost) {
  return cost < 1000.0 ? cost : std::numeric_limits<double>::quiet_NaN();
}

// "12.34" or "never" (a cost of 1000 or more: no settled design).
std::string seconds_text(double cost) {
  if (cost >= 1000.0) return "never";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", cost);
  return text;
}

void print_text(const UturnArguments& a, const std::vector<UturnRow>& rows) {
  std::printf("aqua uturn: %s, variables %s, controller %s, seed %u\n",
              a.optimization.algorithm.c_str(), a.variables.c_str(), a.controller.c_str(),
              a.optimization.seed);
  std::printf("%8s %9s %10s %10s %13s %15s %8s %9s %15s %11s %9s\n", "D (m)", "R_in (m)",
              "u_in (m/s)", "bank (rad)", "settling (s)", "semicircle (s)", "shorter", "T_min (s)",
              "max roll (rad)", "evaluations", "wall (s)");
  for (const UturnRow& r : rows) {
    const UturnDesign& d = r.optimum.design;
    char shorter[32] = "-";
    if (r.optimum.cost < 1000.0 && r.semicircle < 1000.0)
      std::snprintf(shorter, sizeof shorter, "%.1f%%",
                    100.0 * (1.0 - r.optimum.cost / r.semicircle));
    std::printf("%8.3g %9.4f %10.4f %10.4f %13s %15s %8s %9.2f %15.3f %11d %9.1f\n", r.distance,
                d.radius, d.speed, d.bank, seconds_text(r.optimum.cost).c_str(),
                seconds_text(r.semicircle).c_str(), shorter, uturn_minimum_time(r.distance),
                r.max_roll(), r.optimum.evaluations, r.wall_time);
    for (const std::string& w : r.optimum.warnings)
      std::cerr << "aqua: warning: D = " << r.distance << " m: " << w << "\n";
  }
}

void write_row_json(floquet::cli::JsonWriter& w, const UturnRow& r) {
  const UturnDesign& d = r.optimum.design;
  w.begin_object();
  w.key("distance").value(r.distance);
  w.key("settling_time").value(settling_or_nan(r.optimum.cost));
  w.key("semicircle_settling_time").value(settling_or_nan(r.semicircle));
  w.key("radius").value(d.radius);
  w.key("speed").value(d.speed);
  w.key("bank").value(d.bank);
  w.key("minimum_time").value(uturn_minimum_time(r.distance));
  w.key("max_roll").value(r.max_roll());
  w.key("evaluations").value(r.optimum.evaluations);
  w.key("generations").value(r.optimum.generations);
  w.key("refinement_evaluations").value(r.optimum.refinement_evaluations);
  w.key("wall_time").value(r.wall_time);
  w.key("status").value(floquet::to_string(r.optimum.status));
  w.key("warnings").begin_array();
  for (const std::string& warning : r.optimum.warnings)
    w.value(warning);
  w.end_array();
  w.end_object();
}

void print_json(const UturnArguments& a, const std::vector<UturnRow>& rows) {
  floquet::cli::JsonWriter w;
  if (rows.size() == 1 && a.distances.empty()) {
    write_row_json(w, rows.front());
  } else {
    w.begin_array();
    for (const UturnRow& r : rows)
      write_row_json(w, r);
    w.end_array();
  }
  std::cout << w.str() << "\n";
}

std::string table_csv(const std::vector<UturnRow>& rows) {
  std::ostringstream out;
  out << "distance,radius,speed,bank,settling_time,semicircle_settling_time,minimum_time,"
         "evaluations,wall_time,max_roll\n";
  out.precision(10);
  for (const UturnRow& r : rows) {
    const UturnDesign& d = r.optimum.design;
    out << r.distance << "," << d.radius << "," << d.speed << "," << d.bank << ","
        << settling_or_nan(r.optimum.cost) << "," << settling_or_nan(r.semicircle) << ","
        << uturn_minimum_time(r.distance) << "," << r.optimum.evaluations << "," << r.wall_time
        << "," << r.max_roll() << "\n";
  }
  return out.str();
}

// The flown paths of each optimum and its semicircle (label,distance,radius,X,Y per sample),
// for plot_uturn.py, which draws them over the desired paths (5.1).
std::string paths_csv(const std::vector<UturnRow>& rows) {
  std::ostringstream out;
  out.precision(8);
  out << "label,distance,radius,X,Y\n";
  for (const UturnRow& r : rows)
    for (const auto& [label, flight] :
         {std::pair{"optimum", &r.optimum_flight}, std::pair{"semicircle", &r.semicircle_flight}}) {
      if (!*flight) continue;
      const UturnFlight& f = **flight;
      for (std::size_t k = 0; k < f.run.simulation.samples.size(); k += 5) {
        const TrajectorySample& s = f.run.simulation.samples[k];
        out << label << "," << r.distance << "," << f.design.radius << "," << s.x[0] << ","
            << s.x[1] << "\n";
      }
    }
  return out.str();
}

void plot_paths(const std::string& plot, const std::string& csv) {
  const ScratchFile scratch(".csv");
  floquet::cli::write_outputs({{scratch.path().string(), csv, "--plot"}});
  floquet::cli::run_plot_script("plot_uturn.py", {scratch.path().string(), plot});
}

int run(UturnArguments& a, const CLI::App& command) {
  const std::vector<double> distances = distance_list(a);
  check_optimization(a, command);
  const UturnFlightOptions flight = flight_options(a, command);
  if (!a.plot.empty()) floquet::cli::check_plot_path(a.plot);
  floquet::cli::require_distinct_outputs({{"--out", a.out}, {"--plot", a.plot}});
  const VehicleParameters parameters = load(a.model);
  const std::unique_ptr<Controller> controller = uturn_controller(a, parameters);
  PaddleForceMapOptions map_options;
  map_options.paddle.motor = motor_model(a.model);
  const PaddleForceMap map(parameters, map_options);
  const UturnFlier fly = [&](const UturnDesign& d) {
    return fly_uturn(parameters, map, *controller, d, flight);
  };
  const UturnCost cost = [&](const UturnDesign& d) { return uturn_cost(fly(d), flight); };
  std::vector<UturnRow> rows;
  for (const double d : distances) {
    rows.push_back(optimize_at(a, d, flight, fly, cost));
    std::fprintf(stderr, "aqua: D = %g m: done (%zu of %zu)\n", d, rows.size(), distances.size());
  }
  if (!a.out.empty()) floquet::cli::write_outputs({{a.out, table_csv(rows), "--out"}});
  if (!a.plot.empty()) plot_paths(a.plot, paths_csv(rows));
  if (a.json)
    print_json(a, rows);
  else
    print_text(a, rows);
  return 0;
}

}  // namespace

Action add_uturn_command(CLI::App& app) {
  auto arguments = std::make_shared<UturnArguments>();
  UturnArguments& a = *arguments;
  CLI::App* command = app.add_subcommand(
      "uturn", "optimize the U-turn between track lines (thesis ch. 5, Tables 5-1 and 5-2)");
  add_model_options(*command, a.model);
  command->add_option("--distance", a.distance, "track-line separation D (m)");
  command->add_option("--distances", a.distances, "A:B[:STEP], one optimum per D (m)");
  command->add_option("--variables", a.variables, "comma-separated: radius, speed, bank")
      ->capture_default_str();
  command->add_option("--algorithm", a.optimization.algorithm, "pso | thesis-ga")
      ->capture_default_str();
  command->add_option("--seed", a.optimization.seed, "")->capture_default_str();
  command->add_option("--controller", a.controller, "pid, mbl, mbnl, miac or floquet")
      ->capture_default_str();
  command->add_option("--threads", a.optimization.threads, "for pso's evaluations")
      ->capture_default_str();
  command->add_option("--max-generations", a.optimization.max_generations, "")
      ->capture_default_str();
  command
      ->add_option("--stall-generations", a.optimization.stall_generations,
                   "stop after this many without improvement")
      ->capture_default_str();
  command
      ->add_option("--refine-evaluations", a.optimization.refine_evaluations,
                   "COBYLA evaluations from the best (0: none)")
      ->capture_default_str();
  command
      ->add_option("--restarts", a.optimization.restarts,
                   "new searches (seed moved on) while no design has settled")
      ->capture_default_str();
  command
      ->add_option("--roll-limit", a.roll_limit,
                   "(rad) a flight that rolls further is unsettled (large: no limit)")
      ->capture_default_str();
  command->add_option("--out", a.out, "the table as CSV");
  command->add_flag("--json", a.json, "machine-readable result on standard output");
  command->add_option("--plot", a.plot, "the optimal paths (PNG)");
  return [arguments, command] { return run(*arguments, *command); };
}

}  // namespace aqua::cli
