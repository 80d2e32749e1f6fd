#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aqua/vehicle_gains.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/model_file.hpp"
#include "floquet/pole_placement.hpp"
#include "gain_table_files.hpp"
#include "placement_arguments.hpp"
#include "vehicle_linear_model.hpp"

namespace aqua::cli {
namespace {

struct GainsArguments {
  LinearModelArguments linear;
  std::string linear_model;
  std::string out;
  std::string exponents;
  std::string modes;
  std::string phases = "auto";
  int gain_harmonics = 8;
};

floquet::Model linear_model(const GainsArguments& a) {
  if (!a.linear_model.empty()) return floquet::load_model(a.linear_model);
  const VehicleLinearization r = linearize_vehicle(a.linear, a.linear.speed, "");
  for (const std::string& warning : r.warnings)
    std::cerr << "aqua: warning: " << warning << "\n";
  return r.model;
}

int run(const GainsArguments& a) {
  if (a.gain_harmonics < 0) throw floquet::InputError("", "--gain-harmonics", "must be >= 0");
  VehicleGainOptions options;
  if (!a.exponents.empty()) options.exponents = floquet::cli::parse_exponents(a.exponents);
  options.modes = floquet::cli::parse_modes(a.modes);
  options.phases = floquet::cli::parse_phases(a.phases, "--gain-phases");
  options.harmonics = a.gain_harmonics;
  const floquet::Model model = linear_model(a);
  const std::string source = a.linear_model.empty() ? "" : a.linear_model;
  // The defaults (the six integrator modes at -1, thesis 4.1.4) filled in once, for the sidecar.
  const floquet::PlacementRequest request = vehicle_placement_request(model, options, source);
  options.modes = request.modes;
  options.exponents = request.exponents;
  const floquet::PlacementResult result = vehicle_gain_table(model, options, source);
  const std::filesystem::path csv = a.out;
  const std::filesystem::path json =
      floquet::cli::write_gain_table_files(csv, model, request, result);
  std::printf("placed %zu exponents on modes", request.exponents.size());
  for (int k : result.controlled_modes)
    std::printf(" %d", k);
  std::printf("; closed-loop check: largest deviation %.2e 1/s; G_c conditioning %.3g\n",
              result.largest_deviation, result.conditioning);
  std::printf("closed-loop exponents:");
  for (Eigen::Index i = 0; i < result.achieved.size(); ++i)
    std::printf(" %s", floquet::format_complex(result.achieved[i], 4).c_str());
  std::printf(
      "\ngain table: %s (%zu phases, %s; rebuilt by trigonometric interpolation: relative "
      "deviation %.2e), sidecar: %s\n",
      csv.c_str(), result.gains.size(), result.automatic_grid ? "automatic" : "given",
      result.table_check.largest_relative_deviation, json.c_str());
  for (Eigen::Index i = 0; i < result.achieved.size(); ++i)
    if (result.achieved[i].real() > 1e-9)
      std::cerr << "aqua: warning: the closed loop keeps the unstable exponent "
                << floquet::format_complex(result.achieved[i], 4)
                << " 1/s of a mode that is not controlled (choose it with --modes)\n";
  for (const std::string& warning : result.warnings)
    std::cerr << "aqua: warning: " << warning << "\n";
  return 0;
}

}  // namespace

Action add_gains_command(CLI::App& app) {
  auto arguments = std::make_shared<GainsArguments>();
  GainsArguments& a = *arguments;
  CLI::App* command = app.add_subcommand(
      "gains", "Floquet gain table K_x(t) (thesis 3.53-3.54) for the straight swim");
  CLI::Option* model = command->add_option("--linear-model", a.linear_model,
                                           "linear model from 'aqua linearize' (floquet-model/1)");
  CLI::Option* speed = command->add_option(
      "--speed", a.linear.speed, "linearize at surge speed U (m/s) first (as 'aqua linearize')");
  model->excludes(speed);
  add_linear_model_options(*command, a.linear);
  command->add_option("--out", a.out, "gain table (CSV); the JSON sidecar goes next to it (.json)")
      ->required();
  command->add_option("--exponents", a.exponents,
                      "desired exponents (1/s), one per input; default: -1 for each of the six "
                      "controlled modes (critically damped, thesis 4.1.4)");
  command->add_option("--modes", a.modes,
                      "modes to control (blocks as 'floquet factors' lists them); default: the "
                      "six zero-exponent modes, the thesis's eta1-eta6 (Table 4-1)");
  command->add_option("--gain-phases", a.phases,
                      "phase points of the gain table: auto (default; the first of 64, 128, ..., "
                      "4096 whose trigonometric interpolant meets the exponents to 1e-6 "
                      "relative, as 'floquet place') or a count N");
  command->add_option("--gain-harmonics", a.gain_harmonics,
                      "highest order of the K_x(t) harmonic fit (default 8)");
  return [arguments, model, speed] {
    if (model->count() + speed->count() != 1)
      throw floquet::InputError("", "--linear-model", "give --linear-model FILE or --speed U");
    return run(*arguments);
  };
}

}  // namespace aqua::cli
