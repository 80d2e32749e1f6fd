#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include "aqua/allocation.hpp"
#include "aqua/simulator.hpp"
#include "aqua/thrust_map.hpp"
#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "json_writer.hpp"
#include "output_files.hpp"
#include "progress_bar.hpp"
#include "reverse_choice.hpp"
#include "trajectory_sidecar.hpp"

namespace aqua::cli {
namespace {

struct SimulateArguments {
  ModelOptions model;
  double amplitude_deg = std::numeric_limits<double>::quiet_NaN();
  double period = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> offsets_deg;
  std::vector<std::string> force;
  bool ideal_force = false;  // --force applied directly to the body (no paddles)
  bool thesis_law = false;   // --force through the thesis's law (2.29): --reverse-model thesis-law
  std::string reverse_model = "force-map";  // reverse_choice.hpp
  double update_interval = 0.0;
  double duration = 30.0;
  double output_interval = 0.01;
  double initial_speed = 0.0;
  double current_speed = 0.0, current_direction_deg = 0.0, current_start = 0.0;
  double current_end = std::numeric_limits<double>::infinity();
  double relative_tolerance = 1e-7;
  std::string out;
  bool json = false;
};

constexpr double max_duration = 1e5;  // (s)

void write_vector(floquet::cli::JsonWriter& w, const char* key, const double* v, int n) {
  w.key(key).inline_array(v, static_cast<std::size_t>(n));
}

SimulationOptions simulation_options(const SimulateArguments& a) {
  using floquet::InputError;
  SimulationOptions options;
  // Issue 16 measured 24 s of computing for 8000 s simulated: the cap keeps a typo (an extra zero)
  // from running for hours.
  if (a.duration > max_duration)
    throw InputError("", "--duration",
                     floquet::format_number(a.duration, 6) + " s is above the cap of " +
                         floquet::format_number(max_duration, 6) + " s; split the run");
  options.duration = a.duration;
  options.output_interval = a.output_interval;
  options.paddle = paddle_options(a.model);
  options.motor = motor_model(a.model);
  options.relative_tolerance = a.relative_tolerance;
  options.absolute_tolerance = a.relative_tolerance * 1e-2;
  options.current.speed = a.current_speed;
  options.current.direction = a.current_direction_deg * degrees;
  options.current.start = a.current_start;
  options.current.end = a.current_end;
  if (!std::isfinite(a.current_speed) || a.current_speed < 0.0)
    throw InputError("", "--current-speed", "must be >= 0 (m/s)");
  return options;
}

// --amplitude-deg, --period and --offset-deg as a symmetric gait.
Gait commanded_gait(const SimulateArguments& a, const CLI::App& command,
                    const VehicleParameters& parameters) {
  using floquet::InputError;
  if (command.count("--amplitude-deg") == 0 || command.count("--period") == 0)
    throw InputError("", "--amplitude-deg/--period", "give both");
  if (!std::isfinite(a.amplitude_deg) || a.amplitude_deg < 0.0)
    throw InputError("", "--amplitude-deg", "must be >= 0 (full sweep, degrees)");
  std::array<double, paddle_count> offsets;
  offsets.fill(90.0 * degrees);
  if (!a.offsets_deg.empty()) {
    const std::vector<double> v = parse_list(a.offsets_deg, "--offset-deg");
    if (v.size() != 1 && v.size() != paddle_count)
      throw InputError("", "--offset-deg",
                       "give one offset for all paddles or six (front_left, front_right, "
                       "middle_left, middle_right, back_left, back_right), got " +
                           std::to_string(v.size()));
    for (int i = 0; i < paddle_count; ++i)
      offsets[i] = v[v.size() == 1 ? 0 : i] * degrees;
  }
  return symmetric_gait(parameters, a.amplitude_deg * degrees, a.period, offsets);
}

// --force applied directly to the body (ideal-force mode): no paddles.
SimulationResult simulate_ideal_force(const Vector6& force, const VehicleParameters& parameters,
                                      const InitialConditions& initial,
                                      const SimulationOptions& options, std::string& description) {
  ForceSchedule schedule;
  schedule.force = [force](double, const VehicleState&) { return force; };
  description = "force applied directly to the body (ideal-force mode, no paddles)";
  return simulate(parameters, schedule, initial, options);
}

// --force through the reverse model, re-solved at every update with the current surge speed:
// by default on the map of the forward model's mean thrust (what the simulated paddles realise),
// with --thesis-law on (2.29).
SimulationResult simulate_force_command(const SimulateArguments& a,
                                        const VehicleParameters& parameters,
                                        const InitialConditions& initial,
                                        const SimulationOptions& options,
                                        std::string& description) {
  using floquet::InputError;
  const std::vector<double> f = parse_list(a.force, "--force");
  if (f.size() != 6)
    throw InputError("", "--force", "expected six values Fx,Fy,Fz,Mx,My,Mz (N, N m)");
  const Vector6 force = Eigen::Map<const Vector6>(f.data());
  if (a.ideal_force) return simulate_ideal_force(force, parameters, initial, options, description);
  const ReverseModelChoice reverse(parameters, a.thesis_law ? "thesis-law" : a.reverse_model,
                                   options.motor);
  const auto solve = [&](double speed) { return reverse.solve(force, speed); };
  const ReverseSolution at_start = solve(a.initial_speed);
  if (!at_start.converged())
    for (const PaddleMotion& m : at_start.paddles)
      if (m.status == PaddleMotionStatus::fallback || !m.reason.empty())
        throw InputError("", "--force", "the paddles cannot produce this force: " + m.reason);
  warn_if_yaw_limited(at_start.allocation);
  CommandSchedule schedule;
  schedule.interval = a.update_interval > 0.0 ? a.update_interval : parameters.gait.P0;
  schedule.update = [&](double, const VehicleState& x) {
    return solve(surge_speed(x)).gait(parameters);
  };
  description = "force command through the reverse model (" + reverse.description() +
                "), updated every " + floquet::format_number(schedule.interval, 6) + " s";
  return simulate(parameters, schedule, initial, options);
}

void print_json(const SimulateArguments& a, const VehicleParameters& parameters,
                const SimulationResult& result) {
  const MotionSummary& s = result.summary;
  const TrajectorySample& last = result.samples.back();
  floquet::cli::JsonWriter w;
  w.begin_object();
  w.key("params").value(parameters.source);
  w.key("duration").value(a.duration);
  w.key("mean_speed").value(s.mean_speed);
  w.key("window_start").value(s.window_start);
  w.key("window_end").value(s.window_end);
  w.key("periods").value(s.periods);
  w.key("period").value(s.period);
  w.key("speed_drift").value(s.speed_drift);
  write_vector(w, "mean_velocity", s.mean_velocity.data(), 6);
  write_vector(w, "velocity_amplitude", s.velocity_amplitude.data(), 6);
  write_vector(w, "angle_amplitude", s.angle_amplitude.data(), 3);
  write_vector(w, "mean_force", s.mean_force.data(), 6);
  write_vector(w, "final_eta", eta(last.x).data(), 6);
  write_vector(w, "final_nu", nu(last.x).data(), 6);
  w.key("max_tip_deflection").value(s.max_tip_deflection);
  w.key("steps").value(result.steps);
  w.key("evaluations").value(result.evaluations);
  w.key("rows").value(static_cast<long long>(result.samples.size()));
  w.key("out").value(a.out);
  w.end_object();
  std::cout << w.str() << "\n";
}

void print_text(const SimulateArguments& a, const VehicleParameters& parameters,
                const SimulationResult& result, const std::string& description) {
  const MotionSummary& s = result.summary;
  const TrajectorySample& last = result.samples.back();
  std::printf("aqua simulate: %.6g s, %s (parameters: %s)\n", a.duration, description.c_str(),
              parameters.source.c_str());
  std::printf(
      "mean steady speed: %.6f m/s (surge averaged over %d whole periods of %.4g s, "
      "t = %.4g-%.4g s; drift %.2e m/s)\n",
      s.mean_speed, s.periods, s.period, s.window_start, s.window_end, s.speed_drift);
  std::printf("oscillation amplitudes at steady state (half peak-to-peak):\n");
  std::printf("  u %.3e  v %.3e  w %.3e m/s;  p %.3e  q %.3e  r %.3e rad/s\n",
              s.velocity_amplitude[0], s.velocity_amplitude[1], s.velocity_amplitude[2],
              s.velocity_amplitude[3], s.velocity_amplitude[4], s.velocity_amplitude[5]);
  std::printf("  roll %.3e  pitch %.3e  yaw %.3e deg\n", s.angle_amplitude[0] / degrees,
              s.angle_amplitude[1] / degrees, s.angle_amplitude[2] / degrees);
  const Eigen::Vector3d position_m = position(last.x), angles = euler_angles(last.x) / degrees;
  std::printf("final position X %.4f  Y %.4f  Z %.4f m; roll %.4f  pitch %.4f  yaw %.4f deg\n",
              position_m[0], position_m[1], position_m[2], angles[0], angles[1], angles[2]);
  std::printf("integrator: %lld steps, %lld model evaluations; largest tip deflection %.3f deg\n",
              result.steps, result.evaluations, s.max_tip_deflection / degrees);
  if (!a.out.empty())
    std::printf("trajectory: %s (%zu rows)\n", a.out.c_str(), result.samples.size());
}

int run(const SimulateArguments& a, const CLI::App& command) {
  using floquet::InputError;
  const VehicleParameters parameters = load(a.model);
  const bool gait_mode = command.count("--amplitude-deg") > 0 || command.count("--period") > 0;
  const bool force_mode = !a.force.empty();
  if (gait_mode == force_mode)
    throw InputError("", "--amplitude-deg/--period/--force",
                     "give either --amplitude-deg and --period, or --force");
  if ((a.ideal_force || a.thesis_law) && !force_mode)
    throw InputError("", a.ideal_force ? "--ideal-force" : "--thesis-law", "needs --force");
  const bool reverse_given = command.count("--reverse-model") > 0;
  if (reverse_given && !force_mode) throw InputError("", "--reverse-model", "needs --force");
  if (a.ideal_force + a.thesis_law + reverse_given > 1)
    throw InputError("", "--ideal-force/--thesis-law/--reverse-model", "give at most one");
  SimulationOptions options = simulation_options(a);
  // Past 2 s of computing, the simulated time on a terminal (a pipe or file stays clean).
  floquet::cli::ProgressBar progress("aqua simulate", "s simulated", 2.0, true);
  options.progress = [&progress](double t, double duration) {
    progress.update(static_cast<std::size_t>(t), static_cast<std::size_t>(std::ceil(duration)));
  };
  InitialConditions initial;
  if (!std::isfinite(a.initial_speed)) throw InputError("", "--initial-speed", "must be finite");
  initial.nu[state_index::u - state_index::nu] = a.initial_speed;

  SimulationResult result;
  std::string description;
  if (gait_mode) {
    result = simulate(parameters, commanded_gait(a, command, parameters), initial, options);
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "paddle motion A = %.4g deg, P = %.4g s", a.amplitude_deg,
                  a.period);
    description = buffer;
  } else {
    result = simulate_force_command(a, parameters, initial, options, description);
  }
  if (!a.out.empty()) {
    std::vector<floquet::cli::OutputFile> outputs{{a.out, trajectory_csv(result), "--out"}};
    if (a.out != "-")
      outputs.push_back(
          {trajectory_sidecar_path(a.out).string(),
           trajectory_sidecar_json(result, std::filesystem::path(a.out).filename().string()),
           "--out (sidecar)"});
    floquet::cli::write_outputs(outputs);
  }
  if (a.json)
    print_json(a, parameters, result);
  else
    print_text(a, parameters, result, description);
  return 0;
}

}  // namespace

Action add_simulate_command(CLI::App& app) {
  auto arguments = std::make_shared<SimulateArguments>();
  CLI::App* command =
      app.add_subcommand("simulate", "simulate the vehicle from paddle motion or a force command");
  SimulateArguments& a = *arguments;
  add_model_options(*command, a.model);
  command->add_option("--amplitude-deg", a.amplitude_deg, "full sweep A of every paddle (degrees)");
  command->add_option("--period", a.period, "paddle period P (s)");
  command
      ->add_option("--offset-deg", a.offsets_deg,
                   "offset lambda (degrees): one for all paddles or six (front_left, "
                   "front_right, middle_left, middle_right, back_left, back_right); "
                   "90 = straight ahead (default)")
      ->delimiter(',');
  command
      ->add_option("--force", a.force,
                   "Fx,Fy,Fz,Mx,My,Mz (N, N m): command through the reverse model instead of "
                   "paddle motion")
      ->delimiter(',');
  command->add_flag("--ideal-force", a.ideal_force,
                    "with --force: apply the force directly to the body (no paddles; for "
                    "controller debugging)");
  command
      ->add_option("--reverse-model", a.reverse_model,
                   std::string("with --force: the reverse model, ") + reverse_model_help)
      ->check(CLI::IsMember({"force-map", "thrust-map", "thesis-law"}));
  command->add_flag("--thesis-law", a.thesis_law,
                    "with --force: --reverse-model thesis-law (the thesis's thrust law 2.29; "
                    "realises a different force)");
  command->add_option("--update-interval", a.update_interval,
                      "reverse-model update interval for --force (s; default P0)");
  command->add_option("--duration", a.duration, "simulated time (s)")->capture_default_str();
  command->add_option("--output-interval", a.output_interval, "trajectory sample spacing (s)")
      ->capture_default_str();
  command->add_option("--initial-speed", a.initial_speed, "initial surge speed (m/s)");
  command->add_option("--current-speed", a.current_speed, "steady current speed (m/s)");
  command->add_option("--current-direction-deg", a.current_direction_deg,
                      "direction the current flows towards, from X towards Y (degrees)");
  command->add_option("--current-start", a.current_start, "current starts (s)");
  command->add_option("--current-end", a.current_end, "current stops (s)");
  command->add_option("--rtol", a.relative_tolerance, "integrator relative tolerance")
      ->capture_default_str();
  command->add_option("--out", a.out,
                      "trajectory CSV, columns " + trajectory_columns_help() +
                          "; beside it RUN.json: the columns' units and the commanded gait; "
                          "'-' = standard output (no sidecar)");
  command->add_flag("--json", a.json, "machine-readable summary on standard output");
  return [arguments, command] { return run(*arguments, *command); };
}

}  // namespace aqua::cli
