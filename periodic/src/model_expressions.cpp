#include "model_expressions.hpp"

#include <cmath>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/input_limits.hpp"

namespace floquet::detail {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names)
    out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

void ModelExpressions::set_parameters(std::vector<std::string> names,
                                      std::vector<double> defaults) {
  names_ = std::move(names);
  defaults_ = std::move(defaults);
  variables_ = std::make_unique<double[]>(names_.size());
  for (std::size_t k = 0; k < names_.size(); ++k)
    variables_[k] = defaults_[k];
}

double ModelExpressions::add(const EntryPlace& place, const std::string& field, int line,
                             const std::string& expression) {
  if (expression.find_first_not_of(" \t") == std::string::npos)
    throw InputError(source_, field, "empty expression", line);
  input_limits::check_expression(expression, source_, field, line);
  Entry e{place, field, expression, line, CompiledExpression()};
  double value = 0.0;
  try {
    for (std::size_t k = 0; k < names_.size(); ++k)
      e.compiled.define_variable(names_[k], &variables_[k]);
    e.compiled.define_constant("pi", floquet::pi);
    e.compiled.set(expression);
    for (std::size_t k = 0; k < names_.size(); ++k)
      variables_[k] = defaults_[k];
    value = e.compiled.evaluate();
    if (e.compiled.results() != 1)
      throw InputError(source_, field, "in \"" + expression + "\": expected one value", line);
  } catch (const ExpressionError& error) {
    const std::string why =
        error.unknown_name()
            ? "unknown name '" + error.token() + "' (parameters: " + joined(names_) + "; and pi)"
            : error.what();
    throw InputError(source_, field, "in \"" + expression + "\": " + why, line);
  }
  if (!std::isfinite(value))
    throw InputError(
        source_, field,
        "\"" + expression + "\" is not finite at the defaults (" + values_text(defaults_) + ")",
        line);
  entries_.push_back(std::move(e));
  return value;
}

std::vector<double> ModelExpressions::evaluate(const std::vector<double>& values) const {
  std::vector<double> out(entries_.size());
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t k = 0; k < names_.size(); ++k)
      variables_[k] = values[k];
    for (std::size_t k = 0; k < entries_.size(); ++k)
      out[k] = entries_[k].compiled.evaluate();
  }
  for (std::size_t k = 0; k < entries_.size(); ++k)
    if (!std::isfinite(out[k]))
      throw InputError(source_, entries_[k].field,
                       "\"" + entries_[k].expression + "\" is not finite at " + values_text(values),
                       entries_[k].line);
  return out;
}

std::string ModelExpressions::values_text(const std::vector<double>& values) const {
  std::string out;
  for (std::size_t k = 0; k < names_.size(); ++k)
    out += (k ? ", " : "") + names_[k] + " = " + format_number(values[k]);
  return out;
}

}  // namespace floquet::detail
