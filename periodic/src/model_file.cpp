#include "floquet/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/internal/yaml_reader.hpp"
#include "floquet/matrix_market.hpp"

namespace floquet {
namespace {

const std::string format_tag = "floquet-model/1";

// The floquet-model/1 reader.
class ModelReader : public detail::YamlReader {
 public:
  using YamlReader::YamlReader;

  // A periodic matrix in any of the file forms; rows/cols < 0 mean "not yet known".
  PeriodicMatrix periodic(const YAML::Node& node, const std::string& field, double period,
                          Eigen::Index rows, Eigen::Index cols, bool allow_plain) const {
    if (node.IsSequence() && allow_plain) {
      Eigen::MatrixXd M = matrix(node, field);
      require_shape(node, field, M, rows, cols);
      return PeriodicMatrix::constant(period, std::move(M));
    }
    if (!node.IsMap())
      fail(node, field,
           std::string("expected a mapping with 'constant' or 'samples'") +
               (allow_plain ? " or a matrix" : "") + ", got " + kind(node));
    require_keys(node, field, {"constant", "harmonics", "samples", "interpolation"});
    const bool harmonic_form = node["constant"] || node["harmonics"];
    const bool sampled_form = node["samples"] || node["interpolation"];
    if (harmonic_form && sampled_form)
      fail(node, field, "give either constant/harmonics or samples/interpolation, not both");
    if (sampled_form) return sampled(node, field, period, rows, cols);
    return harmonic(node, field, period, rows, cols);
  }

  // samples: [...] with an optional interpolation.
  PeriodicMatrix sampled(const YAML::Node& node, const std::string& field, double period,
                         Eigen::Index rows, Eigen::Index cols) const {
    if (!node["samples"]) fail(node, field + ".samples", "missing (required with interpolation)");
    const YAML::Node list = node["samples"];
    if (!list.IsSequence())
      fail(list, field + ".samples", "expected a list of matrices, got " + kind(list));
    if (list.size() == 0) fail(list, field + ".samples", "needs at least one sample");
    std::vector<Eigen::MatrixXd> samples;
    for (std::size_t j = 0; j < list.size(); ++j) {
      const std::string where = field + ".samples[" + std::to_string(j) + "]";
      Eigen::MatrixXd M = matrix(list[j], where);
      require_shape(list[j], where, M, rows, cols);
      if (j == 0) rows = M.rows(), cols = M.cols();
      samples.push_back(std::move(M));
    }
    Interpolation interpolation = Interpolation::trigonometric;
    if (node["interpolation"]) {
      const std::string how = text(node["interpolation"], field + ".interpolation");
      if (how == "piecewise-constant") {
        interpolation = Interpolation::piecewise_constant;
      } else if (how != "trigonometric") {
        fail(node["interpolation"], field + ".interpolation",
             "must be 'trigonometric' or 'piecewise-constant', got '" + how + "'");
      }
    }
    return PeriodicMatrix::sampled(period, std::move(samples), interpolation);
  }

  // constant: ... with optional harmonics: [{order, cos, sin}, ...].
  PeriodicMatrix harmonic(const YAML::Node& node, const std::string& field, double period,
                          Eigen::Index rows, Eigen::Index cols) const {
    if (!node["constant"])
      fail(node, field + ".constant", "missing (the period average is required)");
    Eigen::MatrixXd mean = matrix(node["constant"], field + ".constant");
    require_shape(node["constant"], field + ".constant", mean, rows, cols);
    std::vector<Harmonic> terms;
    if (node["harmonics"]) {
      const YAML::Node list = node["harmonics"];
      if (!list.IsSequence())
        fail(list, field + ".harmonics", "expected a list, got " + kind(list));
      std::map<int, std::size_t> orders;
      for (std::size_t k = 0; k < list.size(); ++k)
        terms.push_back(harmonic_term(list[k], field + ".harmonics[" + std::to_string(k) + "]",
                                      mean, k, orders));
    }
    return PeriodicMatrix::harmonic(period, std::move(mean), std::move(terms));
  }

  // One harmonic term; `orders` maps the orders seen so far to their list index.
  Harmonic harmonic_term(const YAML::Node& term, const std::string& where,
                         const Eigen::MatrixXd& mean, std::size_t k,
                         std::map<int, std::size_t>& orders) const {
    require_keys(term, where, {"order", "cos", "sin"});
    if (!term["order"]) fail(term, where + ".order", "missing");
    Harmonic h;
    h.order = integer(term["order"], where + ".order");
    if (h.order <= 0)
      fail(term["order"], where + ".order",
           "must be a positive integer, got " + std::to_string(h.order));
    if (auto [it, fresh] = orders.emplace(h.order, k); !fresh)
      fail(term["order"], where + ".order",
           "order " + std::to_string(h.order) + " already given in harmonics[" +
               std::to_string(it->second) + "]");
    for (const char* part : {"cos", "sin"}) {
      Eigen::MatrixXd& target = std::string(part) == "cos" ? h.cos : h.sin;
      if (term[part]) {
        target = matrix(term[part], where + "." + part);
        require_shape(term[part], where + "." + part, target, mean.rows(), mean.cols());
      } else {
        target = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
      }
    }
    return h;
  }

  Model model(const YAML::Node& root) const {
    if (!root.IsDefined() || root.IsNull()) throw InputError(file_, "", "empty file (no model)");
    if (!root.IsMap()) fail(root, "", "expected a mapping at the top level, got " + kind(root));
    if (!root["format"]) fail(root, "format", "missing (must be '" + format_tag + "')");
    const std::string format = text(root["format"], "format");
    if (format != format_tag)
      fail(root["format"], "format", "must be '" + format_tag + "', got '" + format + "'");
    require_keys(
        root, "",
        {"format", "name", "period", "omega", "states", "inputs", "outputs", "A", "B", "C"});

    Model m;
    if (root["name"]) m.name = text(root["name"], "name");
    m.period = period(root, m.omega);

    if (!root["A"]) fail(root, "A", "missing");
    m.A = periodic(root["A"], "A", m.period, -1, -1, false);
    if (m.A.rows() != m.A.cols())
      fail(root["A"], "A",
           "must be square, got " + std::to_string(m.A.rows()) + "x" + std::to_string(m.A.cols()));
    const Eigen::Index n = m.A.rows();
    if (root["B"]) m.B = periodic(root["B"], "B", m.period, n, -1, true);
    if (root["C"]) m.C = periodic(root["C"], "C", m.period, -1, n, true);

    if (root["states"]) {
      m.states = names(root["states"], "states");
      if (static_cast<Eigen::Index>(m.states.size()) != n)
        fail(root["states"], "states",
             std::to_string(m.states.size()) + " names for " + std::to_string(n) + " states");
    }
    if (root["inputs"]) {
      m.inputs = names(root["inputs"], "inputs");
      if (!m.B) fail(root["inputs"], "inputs", "named inputs need a B matrix");
      if (static_cast<Eigen::Index>(m.inputs.size()) != m.B->cols())
        fail(root["inputs"], "inputs",
             std::to_string(m.inputs.size()) + " names for " + std::to_string(m.B->cols()) +
                 " inputs (columns of B)");
    }
    if (root["outputs"]) {
      m.outputs = names(root["outputs"], "outputs");
      if (!m.C) fail(root["outputs"], "outputs", "named outputs need a C matrix");
      if (static_cast<Eigen::Index>(m.outputs.size()) != m.C->rows())
        fail(root["outputs"], "outputs",
             std::to_string(m.outputs.size()) + " names for " + std::to_string(m.C->rows()) +
                 " outputs (rows of C)");
    }
    return m;
  }
};

// ---- writing ---------------------------------------------------------------------------------

std::string number_text(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
          out += hex;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string matrix_text(const Eigen::MatrixXd& M) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out += i ? ", [" : "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out += (j ? ", " : "") + number_text(M(i, j));
    out += "]";
  }
  return out + "]";
}

void write_periodic(std::ostringstream& out, const std::string& key, const PeriodicMatrix& P) {
  if (P.form() == PeriodicMatrix::Form::callable)
    throw InputError("", key, "a callable matrix has no file form and cannot be saved");
  out << key << ":\n";
  if (P.form() == PeriodicMatrix::Form::sampled) {
    out << "  samples:\n";
    for (const auto& s : P.samples())
      out << "    - " << matrix_text(s) << "\n";
    out << "  interpolation: "
        << (P.interpolation() == Interpolation::trigonometric ? "trigonometric"
                                                              : "piecewise-constant")
        << "\n";
    return;
  }
  out << "  constant: " << matrix_text(P.constant_term()) << "\n";
  if (!P.harmonics().empty()) {
    out << "  harmonics:\n";
    for (const Harmonic& h : P.harmonics()) {
      out << "    - order: " << h.order << "\n";
      out << "      cos: " << matrix_text(h.cos) << "\n";
      out << "      sin: " << matrix_text(h.sin) << "\n";
    }
  }
}

void write_names(std::ostringstream& out, const std::string& key,
                 const std::vector<std::string>& names) {
  if (names.empty()) return;
  out << key << ": [";
  for (std::size_t i = 0; i < names.size(); ++i)
    out << (i ? ", " : "") << quoted(names[i]);
  out << "]\n";
}

}  // namespace

Model parse_model(const std::string& text, const std::string& source,
                  const std::filesystem::path& base_folder) {
  return ModelReader(source, base_folder).model(detail::parse_yaml(text, source));
}

Model load_model(const std::filesystem::path& path) {
  return parse_model(detail::read_input_file(path), path.string(),
                     path.has_parent_path() ? path.parent_path() : ".");
}

std::string format_model(const Model& model) {
  std::ostringstream out;
  out << "format: " << format_tag << "\n";
  if (!model.name.empty()) out << "name: " << quoted(model.name) << "\n";
  if (model.omega)
    out << "omega: " << number_text(*model.omega) << "\n";
  else
    out << "period: " << number_text(model.period) << "\n";
  write_names(out, "states", model.states);
  write_names(out, "inputs", model.inputs);
  write_names(out, "outputs", model.outputs);
  write_periodic(out, "A", model.A);
  if (model.B) write_periodic(out, "B", *model.B);
  if (model.C) write_periodic(out, "C", *model.C);
  return out.str();
}

void save_model(const Model& model, const std::filesystem::path& path) {
  write_file_atomically(path, format_model(model));
}

}  // namespace floquet
