#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "floquet/pole_placement.hpp"
#include "gain_table_files.hpp"
#include "model_settings.hpp"
#include "placement_arguments.hpp"
#include "unconverged.hpp"

namespace floquet::cli {
namespace {

struct PlaceArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string exponents;
  std::string modes;
  std::string out;
  std::string phases = "auto";
  int grid = 0;  // --grid N, the older spelling of --phases N
  int harmonics = 8;
  bool allow_unconverged = false;
};

}  // namespace

Action add_place_command(CLI::App& app) {
  auto args = std::make_shared<PlaceArguments>();
  CLI::App* sub = app.add_subcommand(
      "place",
      "modal pole placement: a gain table K_x(t) for u = K_x(t) x placing the given exponents");
  sub->add_option("MODEL", args->model, "model file with A and B (floquet-model/1)")->required();
  sub->add_option("--exponents", args->exponents,
                  "desired exponents (1/s), one per input, complex ones with their conjugates: "
                  "\"-1,-2,-0.5+0.3i,-0.5-0.3i\"")
      ->required();
  sub->add_option("--modes", args->modes,
                  "indices of the modes to control (as listed by 'floquet factors', blocks sorted "
                  "by decreasing "
                  "real part); default: the least stable ones");
  sub->add_option("--out", args->out,
                  "gain table (CSV); the JSON sidecar is written next to it with .json")
      ->required();
  CLI::Option* phases =
      sub->add_option("--phases", args->phases,
                      "phase points of the gain table: auto (default; the first of 64, 128, ..., "
                      "4096 whose trigonometric interpolant meets the exponents to 1e-6 "
                      "relative) or a count N");
  sub->add_option("--grid", args->grid, "phase points of the gain table (same as --phases N)")
      ->check(floquet::cli::positive_number)
      ->excludes(phases);
  sub->add_option("--harmonics", args->harmonics, "highest order of the K_x(t) harmonic fit")
      ->check(floquet::cli::non_negative_number);
  add_set_option(*sub, args->settings);
  add_allow_unconverged_flag(*sub, args->allow_unconverged);
  return [args]() {
    const Model model = load_model_with_settings(args->model, args->settings);
    if (!model.B)
      throw InputError(args->model, "B", "the model has no B matrix: placement needs inputs");
    PlacementRequest request;
    request.exponents = parse_exponents(args->exponents);
    request.modes = parse_modes(args->modes);
    PlacementOptions options;
    options.grid = args->grid > 0 ? args->grid : parse_phases(args->phases);
    options.harmonics = args->harmonics;
    const PlacementResult result = place_exponents(model.A, *model.B, request, options);

    // A table that misses its tolerance is not written unless --allow-unconverged accepts it.
    const bool accepted = result.converged() || args->allow_unconverged;
    const std::filesystem::path csv = args->out;
    std::filesystem::path json;
    if (accepted) json = write_gain_table_files(csv, model, request, result);
    std::printf("placed %zu exponents on modes", request.exponents.size());
    for (int k : result.controlled_modes)
      std::printf(" %d", k);
    std::printf("; closed-loop check: largest deviation %.2e 1/s; G_c conditioning %.3g\n",
                result.largest_deviation, result.conditioning);
    if (accepted)
      std::printf(
          "gain table: %s (%zu phases, %s; rebuilt by trigonometric interpolation: relative "
          "deviation %.2e), sidecar: %s\n",
          csv.c_str(), result.gains.size(), result.automatic_grid ? "automatic" : "given",
          result.table_check.largest_relative_deviation, json.c_str());
    for (const std::string& warning : result.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return unconverged_exit_code(result, args->allow_unconverged, "floquet", "the placement");
  };
}

}  // namespace floquet::cli
