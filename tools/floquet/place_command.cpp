#include <cctype>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/model_file.hpp"
#include "floquet/pole_placement.hpp"
#include "json_values.hpp"
#include "model_settings.hpp"

namespace floquet::cli {
namespace {

struct PlaceArguments {
  std::string model;
  std::vector<std::string> settings;  // --set NAME=VALUE
  std::string exponents;
  std::string modes;
  std::string out;
  int grid = 64;
  int harmonics = 8;
};

// "-1, -2, -0.5+0.3i, -0.5-0.3i" → complex numbers; "3i" and "-2.5" are accepted.
std::vector<std::complex<double>> parse_exponents(const std::string& list) {
  static const std::regex number(
      R"(^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*(?:([+-])\s*((?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*i)?\s*$)");
  static const std::regex pure_imaginary(
      R"(^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*i\s*$)");
  std::vector<std::complex<double>> values;
  std::stringstream in(list);
  std::string token;
  while (std::getline(in, token, ',')) {
    std::smatch m;
    if (std::regex_match(token, m, pure_imaginary)) {
      const std::string b = m[1].str();
      values.emplace_back(0.0, b.empty() || b == "+" ? 1.0 : (b == "-" ? -1.0 : std::stod(b)));
    } else if (std::regex_match(token, m, number) && (m[1].matched || m[2].matched)) {
      const double re = m[1].matched ? std::stod(m[1].str()) : 0.0;
      double im = 0.0;
      if (m[2].matched)
        im = (m[2].str() == "-" ? -1.0 : 1.0) * (m[3].matched ? std::stod(m[3].str()) : 1.0);
      values.emplace_back(re, im);
    } else {
      throw InputError("", "--exponents",
                       "cannot read '" + token + "' as a real or complex number (like -0.5+0.3i)");
    }
  }
  if (values.empty()) throw InputError("", "--exponents", "no exponents given");
  return values;
}

std::vector<int> parse_modes(const std::string& list) {
  std::vector<int> modes;
  if (list.empty()) return modes;
  std::stringstream in(list);
  std::string token;
  while (std::getline(in, token, ',')) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < token.size() && std::isspace(static_cast<unsigned char>(token[used])))
      ++used;
    if (used != token.size() || token.empty())
      throw InputError("", "--modes", "cannot read '" + token + "' as a mode index");
    modes.push_back(value);
  }
  return modes;
}

std::string number_text(double x) {
  JsonWriter w;
  w.value(x);
  return w.str();
}

std::string gain_csv(const Model& model, const PlacementResult& r) {
  std::ostringstream out;
  out << "phase_rad,t_s";
  const Eigen::Index inputs = r.gains.front().rows(), states = r.gains.front().cols();
  for (Eigen::Index i = 0; i < inputs; ++i)
    for (Eigen::Index j = 0; j < states; ++j) {
      const std::string input = model.inputs.empty() ? std::to_string(i) : model.inputs[i];
      const std::string state = model.states.empty() ? std::to_string(j) : model.states[j];
      out << ",K(" << input << "|" << state << ")";
    }
  out << "\n";
  for (std::size_t k = 0; k < r.gains.size(); ++k) {
    out << number_text(2.0 * std::acos(-1.0) * r.grid_times[k] / model.period) << ","
        << number_text(r.grid_times[k]);
    for (Eigen::Index i = 0; i < inputs; ++i)
      for (Eigen::Index j = 0; j < states; ++j)
        out << "," << number_text(r.gains[k](i, j));
    out << "\n";
  }
  return out.str();
}

std::string sidecar_json(const Model& model, const PlacementRequest& request,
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
  w.key("Gc_conditioning").value(r.conditioning);
  w.key("Gc_conditioning_t").value(r.conditioning_time);
  w.key("K_harmonics").begin_object();
  w.key("residual").value(r.gain_fit_residual);
  write_harmonic_terms(w, r.gain_fit);
  w.end_object();
  w.key("warnings");
  write_string_list(w, r.warnings);
  w.end_object();
  return w.str() + "\n";
}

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
  sub->add_option("--grid", args->grid, "phase points of the gain table")
      ->check(CLI::PositiveNumber);
  sub->add_option("--harmonics", args->harmonics, "highest order of the K_x(t) harmonic fit")
      ->check(CLI::NonNegativeNumber);
  add_set_option(*sub, args->settings);
  return [args]() {
    const Model model = load_model_with_settings(args->model, args->settings);
    if (!model.B)
      throw InputError(args->model, "B", "the model has no B matrix: placement needs inputs");
    PlacementRequest request;
    request.exponents = parse_exponents(args->exponents);
    request.modes = parse_modes(args->modes);
    PlacementOptions options;
    options.grid = args->grid;
    options.harmonics = args->harmonics;
    const PlacementResult result = place_exponents(model.A, *model.B, request, options);

    const std::filesystem::path csv = args->out;
    std::filesystem::path json = csv;
    json.replace_extension(".json");
    if (json == csv) json += ".json";
    write_files_atomically(csv.string(), gain_csv(model, result), json.string(),
                           sidecar_json(model, request, result));
    std::printf("placed %zu exponents on modes", request.exponents.size());
    for (int k : result.controlled_modes)
      std::printf(" %d", k);
    std::printf("; closed-loop check: largest deviation %.2e 1/s; G_c conditioning %.3g\n",
                result.largest_deviation, result.conditioning);
    std::printf("gain table: %s (%zu phases), sidecar: %s\n", csv.c_str(), result.gains.size(),
                json.c_str());
    for (const std::string& warning : result.warnings)
      std::cerr << "floquet: warning: " << warning << "\n";
    return 0;
  };
}

}  // namespace floquet::cli
