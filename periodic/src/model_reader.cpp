#include "model_reader.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/internal/yaml_reader.hpp"

namespace floquet::detail {
namespace {

const std::string format_tag = "floquet-model/1";

// The floquet-model/1 reader.
class ModelReader : public YamlReader {
 public:
  ModelReader(std::string file, std::filesystem::path base, ModelExpressions& expressions)
      : YamlReader(std::move(file), std::move(base)), expressions_(&expressions) {}

  // A periodic matrix in any of the file forms; rows/cols < 0 mean "not yet known".
  PeriodicMatrix periodic(const YAML::Node& node, const std::string& field, double period,
                          Eigen::Index rows, Eigen::Index cols, bool allow_plain) const {
    place_.matrix = field;
    place_.piece = EntryPlace::Piece::constant;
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
      place_.piece = EntryPlace::Piece::sample;
      place_.index = static_cast<int>(j);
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
    place_.piece = EntryPlace::Piece::constant;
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
    Harmonic h;
    h.order = harmonic_order(*this, term, where, k, orders);
    for (const char* part : {"cos", "sin"}) {
      Eigen::MatrixXd& target = std::string(part) == "cos" ? h.cos : h.sin;
      if (term[part]) {
        place_.piece = std::string(part) == "cos" ? EntryPlace::Piece::cos : EntryPlace::Piece::sin;
        place_.index = h.order;
        target = matrix(term[part], where + "." + part);
        require_shape(term[part], where + "." + part, target, mean.rows(), mean.cols());
      } else {
        target = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
      }
    }
    return h;
  }

  Model model(const YAML::Node& root) const {
    require_model_document(*this, root);

    Model m;
    if (root["name"]) m.name = text(root["name"], "name");
    m.period = period(root, m.omega);
    if (root["parameters"]) parameters(root["parameters"]);

    if (!root["A"]) fail(root, "A", "missing");
    m.A = periodic(root["A"], "A", m.period, -1, -1, false);
    if (m.A.rows() != m.A.cols())
      fail(root["A"], "A",
           "must be square, got " + std::to_string(m.A.rows()) + "x" + std::to_string(m.A.cols()));
    const Eigen::Index n = m.A.rows();
    if (root["B"]) m.B = periodic(root["B"], "B", m.period, n, -1, true);
    if (root["C"]) m.C = periodic(root["C"], "C", m.period, -1, n, true);
    if (root["cost"]) m.cost = cost(root["cost"], m);
    signal_names(root, m);
    return m;
  }

 private:
  // cost: {Q: n×n, R: m×m}; R is required exactly when the model has B (m = its columns).
  ModelCost cost(const YAML::Node& node, const Model& m) const {
    if (!node.IsMap()) fail(node, "cost", "expected a mapping with Q and R, got " + kind(node));
    require_keys(node, "cost", {"Q", "R"});
    const Eigen::Index n = m.A.rows();
    if (!node["Q"]) fail(node, "cost.Q", "missing (the state weight, " + shape(n, n) + ")");
    ModelCost c;
    c.Q = periodic(node["Q"], "cost.Q", m.period, n, n, true);
    check_definite(node["Q"], "cost.Q", c.Q, false);
    if (!m.B) {
      if (node["R"]) fail(node["R"], "cost.R", "an input weight needs a B matrix");
      return c;
    }
    const Eigen::Index inputs = m.B->cols();
    if (!node["R"])
      fail(node, "cost.R",
           "missing (the input weight, " + shape(inputs, inputs) + ", as B has " +
               std::to_string(inputs) + " columns)");
    c.R = periodic(node["R"], "cost.R", m.period, inputs, inputs, true);
    check_definite(node["R"], "cost.R", *c.R, true);
    return c;
  }

  static std::string shape(Eigen::Index rows, Eigen::Index cols) {
    return std::to_string(rows) + "x" + std::to_string(cols);
  }

  // A weight must be symmetric and positive (semi)definite at every instant; it is checked at
  // every sample and, for a harmonic series, on a uniform grid of 8 (K + 1) instants (K the
  // highest order), so that the check is exact for the constant and piecewise-constant forms; the
  // message names the instant of the smallest eigenvalue.
  void check_definite(const YAML::Node& at, const std::string& field, const PeriodicMatrix& W,
                      bool strictly) const {
    std::vector<double> times;
    if (!W.samples().empty())
      for (std::size_t j = 0; j < W.samples().size(); ++j)
        times.push_back(W.period() * static_cast<double>(j) / W.samples().size());
    if (W.interpolation() != Interpolation::piecewise_constant || W.samples().empty()) {
      const int count = 8 * (W.highest_order() + 1);
      for (int j = 0; j < (W.highest_order() > 0 ? count : 1); ++j)
        times.push_back(W.period() * j / count);
    }
    double smallest = std::numeric_limits<double>::infinity(), worst_time = 0.0, scale = 0.0;
    for (double t : times) {
      const Eigen::MatrixXd M = W(t);
      const double size = std::max(M.norm(), std::numeric_limits<double>::min());
      if ((M - M.transpose()).norm() > 1e-12 * size)
        fail(at, field, "must be symmetric" + at_time(t, W));
      const double lowest =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly)
              .eigenvalues()
              .minCoeff();
      if (lowest < smallest) smallest = lowest, worst_time = t, scale = size;
    }
    if (strictly ? !(smallest > 0.0) : smallest < -1e-12 * scale)
      fail(at, field,
           std::string("must be positive ") + (strictly ? "definite" : "semidefinite") +
               at_time(worst_time, W) + ": smallest eigenvalue " + format_number(smallest));
  }

  static std::string at_time(double t, const PeriodicMatrix& W) {
    return W.form() == PeriodicMatrix::Form::harmonic && W.highest_order() == 0
               ? std::string()
               : " (at t = " + format_number(t) + " s)";
  }

  // states, inputs, outputs: unique names, one per state, column of B, row of C.
  void signal_names(const YAML::Node& root, Model& m) const {
    const Eigen::Index n = m.A.rows();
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
  }

  // parameters: {name: default, ...}; names are identifiers other than pi, t and the muParser
  // functions, defaults finite numbers.
  void parameters(const YAML::Node& node) const {
    if (!node.IsMap())
      fail(node, "parameters", "expected a mapping of names to default numbers, got " + kind(node));
    if (node.size() == 0) fail(node, "parameters", "empty mapping (give at least one name: value)");
    std::vector<std::string> names;
    std::vector<double> defaults;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) fail(entry.first, "parameters", "keys must be plain names");
      const std::string name = entry.first.Scalar();
      const std::string field = "parameters." + name;
      if (!valid_identifier(name))
        fail(entry.first, field,
             "'" + name +
                 "' is not a valid parameter name (a letter or _, then letters, digits, _)");
      if (reserved_names().count(name))
        fail(entry.first, field, "'" + name + "' is reserved and cannot be a parameter name");
      if (std::find(names.begin(), names.end(), name) != names.end())
        fail(entry.first, field, "duplicate parameter");
      names.push_back(name);
      defaults.push_back(number(entry.second, field));
    }
    expressions_->set_parameters(std::move(names), std::move(defaults));
  }

  static bool valid_identifier(const std::string& name) {
    static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
    return std::regex_match(name, identifier);
  }

  // pi, t (kept for time-dependent expressions) and muParser's built-in functions and constants.
  static const std::set<std::string>& reserved_names() {
    static const std::set<std::string> reserved{
        "pi",   "t",    "_pi",  "_e",    "sin",   "cos",   "tan",  "asin",  "acos", "atan",
        "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "log2", "log10", "log",  "ln",
        "exp",  "sqrt", "sign", "rint",  "abs",   "sum",   "avg",  "min",   "max"};
    return reserved;
  }

  // A plain scalar that reads as a number, or one of YAML's .inf/.nan (which number() rejects).
  static bool numeric_text(const std::string& s) {
    if (is_yaml_special_float(s)) return true;
    const PlainNumber n = read_plain_number(s);
    return !s.empty() && n.whole &&
           (n.error == std::errc() || n.error == std::errc::result_out_of_range);
  }

  // With parameters, a quoted scalar or a plain one that is not a number is an expression.
  double entry(const YAML::Node& node, const std::string& field, Eigen::Index row,
               Eigen::Index col) const override {
    if (!expressions_->has_parameters() || !node.IsScalar() ||
        (node.Tag() != "!" && numeric_text(node.Scalar())))
      return number(node, field);
    EntryPlace place = place_;
    place.row = row;
    place.col = col;
    return expressions_->add(place, field, line_of(node), node.Scalar());
  }

  ModelExpressions* expressions_;
  mutable EntryPlace place_;  // the piece whose matrix is being read
};

}  // namespace

int harmonic_order(const YamlReader& reader, const YAML::Node& term, const std::string& where,
                   std::size_t k, std::map<int, std::size_t>& orders) {
  if (!term["order"]) reader.fail(term, where + ".order", "missing");
  const int order = reader.integer(term["order"], where + ".order");
  if (order <= 0)
    reader.fail(term["order"], where + ".order",
                "must be a positive integer, got " + std::to_string(order));
  if (auto [it, fresh] = orders.emplace(order, k); !fresh)
    reader.fail(term["order"], where + ".order",
                "order " + std::to_string(order) + " already given in harmonics[" +
                    std::to_string(it->second) + "]");
  return order;
}

void require_model_document(const YamlReader& reader, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull())
    throw InputError(reader.file(), "", "empty file (no model)");
  if (!root.IsMap())
    reader.fail(root, "", "expected a mapping at the top level, got " + YamlReader::kind(root));
  if (!root["format"]) reader.fail(root, "format", "missing (must be '" + format_tag + "')");
  const std::string format = reader.text(root["format"], "format");
  if (format != format_tag)
    reader.fail(root["format"], "format", "must be '" + format_tag + "', got '" + format + "'");
  reader.require_keys(root, "",
                      {"format", "name", "period", "omega", "parameters", "states", "inputs",
                       "outputs", "A", "B", "C", "cost"});
}

std::set<std::string, std::less<>> packable_matrix_keys() {
  return {"constant", "cos", "sin"};
}

Model read_model(const YAML::Node& root, const std::string& source,
                 const std::filesystem::path& base_folder, ModelExpressions& expressions,
                 const PackedMatrices* packed) {
  ModelReader reader(source, base_folder, expressions);
  reader.use_packed(packed);
  return reader.model(root);
}

}  // namespace floquet::detail
