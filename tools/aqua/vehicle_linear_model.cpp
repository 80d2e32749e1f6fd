#include "vehicle_linear_model.hpp"
#include "output_files.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"

namespace aqua::cli {

void add_linear_model_options(CLI::App& command, LinearModelArguments& a) {
  add_model_options(command, a.model);
  command
      .add_option("--method", a.method,
                  "Jacobian: central (exact periodic Jacobian by central differences, default) or "
                  "averaged-perturbation (the thesis's 10 % one-sided perturbation, 2.35-2.36)")
      ->check(CLI::IsMember({"central", "averaged-perturbation"}));
  command.add_option("--phases", a.phases, "Jacobians at N phases over one period (default 96)");
  command.add_option("--harmonics", a.harmonics,
                     "highest harmonic order kept in A(t) and B(t) (default 16)");
  command.add_flag("--paddle-states", a.paddle_states,
                   "18 states: the six paddle angles under the motor loop as states (default: "
                   "prescribed on their periodic orbit, the thesis's 12 states)");
  command
      .add_option("--position-rows", a.position_rows,
                  "thesis (dη/dt = J(η*(t)) ν: ∂η'/∂η = 0 as in the thesis's 4.3, default) or "
                  "exact (the full Jacobian of J(η)ν: Jordan blocks in the zero exponents)")
      ->check(CLI::IsMember({"thesis", "exact"}));
}

void check_linear_model_arguments(const LinearModelArguments& a) {
  if (a.phases < 3) throw floquet::InputError("", "--phases", "must be >= 3");
  if (a.harmonics < 0) throw floquet::InputError("", "--harmonics", "must be >= 0");
}

VehicleLinearization linearize_vehicle(const LinearModelArguments& a, double speed,
                                       const std::string& tag) {
  check_linear_model_arguments(a);
  if (!std::isfinite(speed) || speed <= 0.0)
    throw floquet::InputError("", "--speed", "must be a finite number > 0 (m/s)");
  const VehicleParameters parameters = load(a.model);
  auto progress = [tag](const std::string& line) { std::cerr << "aqua: " << tag << line << "\n"; };
  StraightSwimOptions swim;
  swim.speed = speed;
  swim.paddle = paddle_options(a.model);
  swim.motor = motor_model(a.model);
  swim.progress = progress;
  floquet::LinearizationOptions options;
  options.method = a.method == "averaged-perturbation"
                       ? floquet::JacobianMethod::averaged_perturbation
                       : floquet::JacobianMethod::central;
  options.phases = a.phases;
  options.harmonics = a.harmonics;
  options.progress = progress;
  // As the trim's (straight_swim.hpp): the shooting's noise floor is 1e-11 to 1e-10.
  options.steady_state.tolerance = swim.steady_state.tolerance;
  PeriodicVehicleOptions vehicle;
  vehicle.paddle_states = a.paddle_states;
  vehicle.position_rows = a.position_rows == "exact" ? PositionRows::exact : PositionRows::thesis;
  return linearize_straight_swim(parameters, swim, options, vehicle);
}

std::string schedule_file_name(double speed) {
  char name[64];
  std::snprintf(name, sizeof name, "speed_%.4f.yaml", speed);
  return name;
}

void write_schedule(const std::filesystem::path& folder, const std::vector<double>& speeds,
                    const std::vector<VehicleLinearization>& results) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw floquet::InputError(folder.string(), "--out", "cannot create the folder");
  std::vector<floquet::cli::OutputFile> files;
  std::ostringstream index;
  index << "speed,file,amplitude,surge_force,mean_speed,A_fit_residual,aliasing_change\n";
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const VehicleLinearization& r = results[i];
    files.push_back({(folder / schedule_file_name(speeds[i])).string(),
                     floquet::format_model(r.model), "--out"});
    index << floquet::format_number(speeds[i], 10) << "," << schedule_file_name(speeds[i]) << ","
          << floquet::format_number(r.swim.amplitude, 10) << ","
          << floquet::format_number(r.swim.surge_force, 10) << ","
          << floquet::format_number(r.swim.mean_speed, 10) << ","
          << floquet::format_number(r.linearization.A_fit_residual) << ","
          << floquet::format_number(r.linearization.aliasing_change) << "\n";
  }
  files.push_back({(folder / "index.csv").string(), index.str(), "--out"});
  floquet::cli::write_outputs(files);  // every file of the schedule, or none of them
}

}  // namespace aqua::cli
