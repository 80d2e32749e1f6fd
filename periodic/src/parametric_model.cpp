#include "floquet/parametric_model.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/internal/yaml_reader.hpp"
#include "model_expressions.hpp"
#include "model_reader.hpp"

namespace floquet {

// The model at the defaults and the compiled expressions of its string entries.
struct ParametricModel::Implementation {
  explicit Implementation(const std::string& file) : source(file), expressions(file) {}
  std::string source;
  detail::ModelExpressions expressions;
  Model base;
};

namespace {

using detail::EntryPlace;

const ParametricModel::Implementation& checked(
    const std::shared_ptr<const ParametricModel::Implementation>& impl) {
  if (!impl) throw InputError("", "", "empty ParametricModel (load or parse a model file first)");
  return *impl;
}

// `base` with the entries of `matrix` replaced by their values (values[k] for expression k).
PeriodicMatrix with_values(const PeriodicMatrix& base, const std::string& matrix,
                           const detail::ModelExpressions& e, const std::vector<double>& values) {
  if (base.form() == PeriodicMatrix::Form::sampled) {
    std::vector<Eigen::MatrixXd> samples = base.samples();
    for (std::size_t k = 0; k < e.size(); ++k) {
      const EntryPlace& p = e.place(k);
      if (p.matrix == matrix) samples[static_cast<std::size_t>(p.index)](p.row, p.col) = values[k];
    }
    return PeriodicMatrix::sampled(base.period(), std::move(samples), base.interpolation());
  }
  Eigen::MatrixXd mean = base.constant_term();
  std::vector<Harmonic> terms = base.harmonics();  // sorted by order
  for (std::size_t k = 0; k < e.size(); ++k) {
    const EntryPlace& p = e.place(k);
    if (p.matrix != matrix) continue;
    if (p.piece == EntryPlace::Piece::constant) {
      mean(p.row, p.col) = values[k];
      continue;
    }
    for (Harmonic& h : terms)
      if (h.order == p.index)
        (p.piece == EntryPlace::Piece::cos ? h.cos : h.sin)(p.row, p.col) = values[k];
  }
  return PeriodicMatrix::harmonic(base.period(), std::move(mean), std::move(terms));
}

bool has_expressions(const detail::ModelExpressions& e, const std::string& matrix) {
  for (std::size_t k = 0; k < e.size(); ++k)
    if (e.place(k).matrix == matrix) return true;
  return false;
}

void check_values(const ParametricModel::Implementation& impl, const std::vector<double>& values) {
  const std::vector<std::string>& names = impl.expressions.names();
  if (values.size() != names.size())
    throw InputError(impl.source, "parameters",
                     "expected " + std::to_string(names.size()) + " parameter values, got " +
                         std::to_string(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw InputError(impl.source, "parameters." + names[k],
                       "must be finite, got " + format_number(values[k]));
}

std::string known_names(const ParametricModel& model) {
  std::string out;
  for (const std::string& name : model.parameter_names())
    out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

const std::vector<std::string>& ParametricModel::parameter_names() const {
  return checked(impl_).expressions.names();
}

const std::vector<double>& ParametricModel::default_values() const {
  return checked(impl_).expressions.defaults();
}

const std::string& ParametricModel::source() const {
  return checked(impl_).source;
}

std::size_t ParametricModel::index_of(std::string_view name) const {
  const std::vector<std::string>& names = parameter_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  throw InputError(source(), "parameters",
                   "unknown parameter '" + std::string(name) + "' " +
                       (names.empty() ? "(the model has no parameters)"
                                      : "(known: " + known_names(*this) + ")"));
}

Model ParametricModel::instantiate(const std::vector<double>& values) const {
  const Implementation& impl = checked(impl_);
  check_values(impl, values);
  Model m = impl.base;
  if (impl.expressions.size() == 0) return m;
  const std::vector<double> entries = impl.expressions.evaluate(values);
  const detail::ModelExpressions& e = impl.expressions;
  if (has_expressions(e, "A")) m.A = with_values(impl.base.A, "A", e, entries);
  if (m.B && has_expressions(e, "B")) m.B = with_values(*impl.base.B, "B", e, entries);
  if (m.C && has_expressions(e, "C")) m.C = with_values(*impl.base.C, "C", e, entries);
  if (m.cost && has_expressions(e, "cost.Q"))
    m.cost->Q = with_values(impl.base.cost->Q, "cost.Q", e, entries);
  if (m.cost && m.cost->R && has_expressions(e, "cost.R"))
    m.cost->R = with_values(*impl.base.cost->R, "cost.R", e, entries);
  return m;
}

ParametricModel parse_parametric_model(const std::string& text, const std::string& source,
                                       const std::filesystem::path& base_folder) {
  auto impl = std::make_shared<ParametricModel::Implementation>(source);
  // The numeric matrices, read without yaml-cpp's scanner.
  detail::PackedMatrices packed(detail::packable_matrix_keys());
  impl->base = detail::read_model(detail::parse_yaml(text, source, &packed), source, base_folder,
                                  impl->expressions, &packed);
  ParametricModel model;
  model.impl_ = std::move(impl);
  return model;
}

ParametricModel load_parametric_model(const std::filesystem::path& path) {
  return parse_parametric_model(detail::read_input_file(path), path.string(),
                                path.has_parent_path() ? path.parent_path() : ".");
}

std::vector<double> apply_settings(const ParametricModel& model,
                                   const std::vector<std::string>& settings) {
  std::vector<double> values = model.default_values();
  if (!settings.empty() && !model.has_parameters())
    throw InputError(model.source(), "--set",
                     "the model has no parameters (--set needs a 'parameters' mapping)");
  for (const std::string& setting : settings) {
    const std::size_t eq = setting.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == setting.size())
      throw InputError(model.source(), "--set", "expected NAME=VALUE, got '" + setting + "'");
    const std::string name = setting.substr(0, eq);
    std::string text = setting.substr(eq + 1);
    if (text.size() > 1 && text[0] == '+') text.erase(0, 1);
    const auto& names = model.parameter_names();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw InputError(model.source(), "--set",
                       "unknown parameter '" + name + "' (known: " + known_names(model) + ")");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
      throw InputError(model.source(), "--set",
                       "'" + setting + "': the value '" + text + "' is not a number");
    if (!std::isfinite(value))
      throw InputError(model.source(), "--set", "'" + setting + "': the value must be finite");
    values[static_cast<std::size_t>(it - names.begin())] = value;
  }
  return values;
}

}  // namespace floquet
