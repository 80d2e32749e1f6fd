// The JSON sidecar of `aqua simulate --out RUN.csv` (RUN.json, named like the gain tables'
// sidecars): every CSV column's name, unit and meaning, and the commanded gait with the times it
// took effect. The CSV's column names stay plain (t, X, …) so that it loads straight into numpy or
// pandas; the units live here, in --help and in docs/aqua-model.md.
#pragma once

#include <filesystem>
#include <string>

#include "aqua/simulator.hpp"

namespace aqua::cli {

// "t (s), X (m), …": the CSV's columns with their units, for --help.
std::string trajectory_columns_help();

// RUN.csv → RUN.json (RUN → RUN.json when there is no extension).
std::filesystem::path trajectory_sidecar_path(const std::filesystem::path& csv);

std::string trajectory_sidecar_json(const SimulationResult& result, const std::string& csv_name);

}  // namespace aqua::cli
