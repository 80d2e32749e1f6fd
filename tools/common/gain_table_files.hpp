// The gain table a placement produces, as files: the CSV of K_x(t) at the table's N phases
// t_j = j P / N (columns phase_rad, t_s, then K(input|state) row-major), to be rebuilt between
// them by the table's trigonometric interpolant (floquet/gain_table.hpp), and its JSON sidecar
// (the request, the expected and achieved exponents, `table_check`: the closed loop rebuilt from
// the table, the G_c conditioning, the harmonic fit, the status and the warnings). Shared by
// `floquet place` and `aqua gains`, so both write the same format.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "floquet/gain_table.hpp"
#include "floquet/model_file.hpp"
#include "floquet/pole_placement.hpp"
#include "json_writer.hpp"

namespace floquet::cli {

std::string gain_table_csv(const Model& model, const PlacementResult& result);
// The same CSV from any table: gains[k] = K(times[k]) (inputs × states), times in s (`floquet
// lqr`).
std::string gain_table_csv(const Model& model, const std::vector<double>& times,
                           const std::vector<Eigen::MatrixXd>& gains);
// The sidecar's `table_check` object: the closed loop rebuilt from a table of `phases` phases
// (`automatic`: chosen by the 64…4096 search) as a consumer rebuilds it.
void write_table_check(JsonWriter& w, const GainTableCheck& check, int phases, bool automatic);

std::string gain_table_sidecar_json(const Model& model, const PlacementRequest& request,
                                    const PlacementResult& result);

// Writes the CSV to `csv` and the sidecar next to it (extension .json), both or neither; returns
// the sidecar's path.
std::filesystem::path write_gain_table_files(const std::filesystem::path& csv, const Model& model,
                                             const PlacementRequest& request,
                                             const PlacementResult& result);

}  // namespace floquet::cli
