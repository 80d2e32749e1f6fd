#include "trajectory_sidecar.hpp"

#include <vector>

#include "json_writer.hpp"

namespace aqua::cli {
namespace {

struct Column {
  std::string name, unit, meaning;
};

// In the order of aqua::trajectory_csv.
std::vector<Column> trajectory_columns() {
  std::vector<Column> c{{"t", "s", "time"},
                        {"X", "m", "position, earth frame"},
                        {"Y", "m", "position, earth frame"},
                        {"Z", "m", "position, earth frame (down)"},
                        {"phi", "rad", "roll"},
                        {"theta", "rad", "pitch"},
                        {"psi", "rad", "yaw"},
                        {"u", "m/s", "surge velocity, body frame"},
                        {"v", "m/s", "sway velocity, body frame"},
                        {"w", "m/s", "heave velocity, body frame"},
                        {"p", "rad/s", "roll rate, body frame"},
                        {"q", "rad/s", "pitch rate, body frame"},
                        {"r", "rad/s", "yaw rate, body frame"}};
  for (const char* name : paddle_names)
    c.push_back({std::string("angle_") + name, "rad", "paddle angle"});
  for (const char* name : {"Fx", "Fy", "Fz"})
    c.push_back({name, "N", "paddle force on the body, body frame"});
  for (const char* name : {"Mx", "My", "Mz"})
    c.push_back({name, "N m", "paddle moment on the body about the CG, body frame"});
  return c;
}

void write_gait(floquet::cli::JsonWriter& w, const Gait& gait) {
  w.begin_array();
  for (int i = 0; i < paddle_count; ++i) {
    w.begin_object();
    w.key("paddle").value(paddle_names[i]);
    w.key("amplitude_rad").value(gait[i].amplitude);
    w.key("period_s").value(gait[i].period);
    w.key("offset_rad").value(gait[i].offset);
    w.key("phase_rad").value(gait[i].phase);
    w.end_object();
  }
  w.end_array();
}

}  // namespace

std::string trajectory_columns_help() {
  std::string text;
  for (const Column& c : trajectory_columns())
    text.append(text.empty() ? "" : ", ").append(c.name).append(" (").append(c.unit).append(")");
  return text;
}

std::filesystem::path trajectory_sidecar_path(const std::filesystem::path& csv) {
  std::filesystem::path json = csv;
  json.replace_extension(".json");
  if (json == csv) json += ".json";
  return json;
}

std::string trajectory_sidecar_json(const SimulationResult& result, const std::string& csv_name) {
  floquet::cli::JsonWriter w;
  w.begin_object();
  w.key("csv").value(csv_name);
  w.key("columns").begin_array();
  for (const Column& c : trajectory_columns()) {
    w.begin_object();
    w.key("name").value(c.name);
    w.key("unit").value(c.unit);
    w.key("meaning").value(c.meaning);
    w.end_object();
  }
  w.end_array();
  // The commanded gait: amplitude A (full sweep), period P, offset lambda, phase delta per paddle,
  // from time t on (one entry per command update).
  w.key("commands").begin_array();
  for (const auto& [t, gait] : result.commands) {
    w.begin_object();
    w.key("t").value(t);
    w.key("gait");
    write_gait(w, gait);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str() + "\n";
}

}  // namespace aqua::cli
