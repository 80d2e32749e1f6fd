#include "floquet/model_file.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/parametric_model.hpp"

namespace floquet {
namespace {

const std::string format_tag = "floquet-model/1";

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

// `key:` and the matrix's file form, indented by `indent` (the cost block's Q and R by two).
void write_periodic(std::ostringstream& out, const std::string& key, const PeriodicMatrix& P,
                    const std::string& indent = "") {
  if (P.form() == PeriodicMatrix::Form::callable)
    throw InputError("", key, "a callable matrix has no file form and cannot be saved");
  out << indent << key << ":\n";
  if (P.form() == PeriodicMatrix::Form::sampled) {
    out << indent << "  samples:\n";
    for (const auto& s : P.samples())
      out << indent << "    - " << matrix_text(s) << "\n";
    out << indent << "  interpolation: "
        << (P.interpolation() == Interpolation::trigonometric ? "trigonometric"
                                                              : "piecewise-constant")
        << "\n";
    return;
  }
  out << indent << "  constant: " << matrix_text(P.constant_term()) << "\n";
  if (!P.harmonics().empty()) {
    out << indent << "  harmonics:\n";
    for (const Harmonic& h : P.harmonics()) {
      out << indent << "    - order: " << h.order << "\n";
      out << indent << "      cos: " << matrix_text(h.cos) << "\n";
      out << indent << "      sin: " << matrix_text(h.sin) << "\n";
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
  const ParametricModel model = parse_parametric_model(text, source, base_folder);
  return model.instantiate(model.default_values());
}

Model load_model(const std::filesystem::path& path) {
  const ParametricModel model = load_parametric_model(path);
  return model.instantiate(model.default_values());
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
  if (model.cost) {
    out << "cost:\n";
    write_periodic(out, "Q", model.cost->Q, "  ");
    if (model.cost->R) write_periodic(out, "R", *model.cost->R, "  ");
  }
  return out.str();
}

void save_model(const Model& model, const std::filesystem::path& path) {
  write_file_atomically(path, format_model(model));
}

}  // namespace floquet
