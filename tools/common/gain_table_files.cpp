#include "gain_table_files.hpp"
#include "output_files.hpp"

#include <cmath>
#include <sstream>

#include "json_values.hpp"
#include "json_writer.hpp"

namespace floquet::cli {
namespace {

std::string number_text(double x) {
  JsonWriter w;
  w.value(x);
  return w.str();
}

}  // namespace

void write_table_check(JsonWriter& w, const GainTableCheck& check, int phases, bool automatic) {
  w.key("table_check").begin_object();
  w.key("phases").value(phases);
  w.key("phase_choice").value(automatic ? "automatic" : "given");
  w.key("interpolation").value("trigonometric");
  w.key("tolerance").value(check.tolerance);
  w.key("largest_relative_deviation").value(check.largest_relative_deviation);
  w.key("largest_deviation").value(check.largest_deviation);
  w.key("achieved");
  write_complex_list(w, check.achieved);
  w.key("status").value(to_string(check.status));
  w.end_object();
}

std::string gain_table_csv(const Model& model, const PlacementResult& r) {
  return gain_table_csv(model, r.grid_times, r.gains);
}

std::string gain_table_csv(const Model& model, const std::vector<double>& times,
                           const std::vector<Eigen::MatrixXd>& gains) {
  std::ostringstream out;
  out << "phase_rad,t_s";
  const Eigen::Index inputs = gains.front().rows(), states = gains.front().cols();
  for (Eigen::Index i = 0; i < inputs; ++i)
    for (Eigen::Index j = 0; j < states; ++j) {
      const std::string input = model.inputs.empty() ? std::to_string(i) : model.inputs[i];
      const std::string state = model.states.empty() ? std::to_string(j) : model.states[j];
      out << ",K(" << input << "|" << state << ")";
    }
  out << "\n";
  for (std::size_t k = 0; k < gains.size(); ++k) {
    out << number_text(2.0 * std::acos(-1.0) * times[k] / model.period) << ","
        << number_text(times[k]);
    for (Eigen::Index i = 0; i < inputs; ++i)
      for (Eigen::Index j = 0; j < states; ++j)
        out << "," << number_text(gains[k](i, j));
    out << "\n";
  }
  return out.str();
}

std::string gain_table_sidecar_json(const Model& model, const PlacementRequest& request,
                                    const PlacementResult& r) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(model.name);
  w.key("period").value(model.period);
  w.key("control_law").value("u = K_x(t) x (positive feedback: the closed loop is A + B K_x)");
  w.key("controlled_modes").begin_array();
  for (int k : r.controlled_modes)
    w.value(k);
  w.end_array();
  w.key("requested").begin_array();
  for (const auto& z : request.exponents)
    w.value(z);
  w.end_array();
  w.key("expected");
  write_complex_list(w, r.expected);
  w.key("achieved");
  write_complex_list(w, r.achieved);
  w.key("largest_deviation").value(r.largest_deviation);
  write_table_check(w, r.table_check, static_cast<int>(r.gains.size()), r.automatic_grid);
  w.key("Gc_conditioning").value(r.conditioning);
  w.key("Gc_conditioning_t").value(r.conditioning_time);
  w.key("K_harmonics").begin_object();
  w.key("residual").value(r.gain_fit_residual);
  write_harmonic_terms(w, r.gain_fit);
  w.end_object();
  w.key("status").value(to_string(r.status));
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

std::filesystem::path write_gain_table_files(const std::filesystem::path& csv, const Model& model,
                                             const PlacementRequest& request,
                                             const PlacementResult& result) {
  std::filesystem::path json = csv;
  json.replace_extension(".json");
  if (json == csv) json += ".json";
  write_outputs(
      {{csv.string(), gain_table_csv(model, result), "--out"},
       {json.string(), gain_table_sidecar_json(model, request, result), "--out (sidecar)"}});
  return json;
}

}  // namespace floquet::cli
