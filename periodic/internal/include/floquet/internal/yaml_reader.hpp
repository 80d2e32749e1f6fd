// Internal (CMake target floquet_yaml, not installed, not part of the public API): a validating
// reader for YAML/JSON input files, shared by the periodic layer's model files and the vehicle
// layer's parameter file so that both report errors the same way. Every failure throws InputError
// naming the file, the key path (e.g. "A.harmonics[1].cos") and the line. Uses floquet/errors.hpp
// and floquet/matrix_market.hpp, so it is only for code that also links floquet::periodic.
#pragma once

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/input_limits.hpp"
#include "floquet/internal/packed_matrices.hpp"
#include "floquet/internal/plain_number.hpp"
#include "floquet/matrix_market.hpp"

namespace floquet::detail {

class YamlReader {
 public:
  YamlReader(std::string file, std::filesystem::path base)
      : file_(std::move(file)), base_(std::move(base)) {}
  virtual ~YamlReader() = default;

  // The 1-based line of a node, 0 when unknown.
  static int line_of(const YAML::Node& at) {
    return at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& why) const {
    throw InputError(file_, field, why, line_of(at));
  }

  // Checks that `node` is a mapping whose keys are unique and all allowed.
  void require_keys(const YAML::Node& node, const std::string& field,
                    const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, field, "expected a mapping, got " + kind(node));
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) fail(entry.first, field, "keys must be plain names");
      const std::string key = entry.first.Scalar();
      const std::string where = field.empty() ? key : field + "." + key;
      if (!seen.insert(key).second) fail(entry.first, where, "duplicate key");
      if (!allowed.count(key)) {
        std::string known;
        for (const auto& k : allowed)
          known += (known.empty() ? "" : ", ") + k;
        fail(entry.first, where, "unknown key (allowed here: " + known + ")");
      }
    }
  }

  static std::string kind(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null:
        return "nothing (null)";
      case YAML::NodeType::Scalar:
        return "the scalar '" + node.Scalar() + "'";
      case YAML::NodeType::Sequence:
        return "a list";
      case YAML::NodeType::Map:
        return "a mapping";
      default:
        return "an undefined value";
    }
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number, got " + kind(node));
    const std::string& s = node.Scalar();
    if (node.Tag() == "!")
      fail(node, field, "expected a number, got the quoted string \"" + s + "\"");
    if (is_yaml_special_float(s)) fail(node, field, "must be finite, got " + s);
    const PlainNumber n = read_plain_number(s);
    if (n.error == std::errc::result_out_of_range) fail(node, field, "number out of range: " + s);
    if (!n.ok()) fail(node, field, "expected a number, got '" + s + "'");
    if (!std::isfinite(n.value)) fail(node, field, "must be finite, got " + s);
    return n.value;
  }

  int integer(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      fail(node, field, "expected an integer, got " + node.Scalar());
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a string, got " + kind(node));
    return node.Scalar();
  }

  std::vector<std::string> names(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(node, field, "expected a list of names, got " + kind(node));
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string where = field + "[" + std::to_string(i) + "]";
      std::string name = text(node[i], where);
      if (name.empty()) fail(node[i], where, "empty name");
      if (!seen.insert(name).second) fail(node[i], where, "duplicate name '" + name + "'");
      out.push_back(std::move(name));
    }
    return out;
  }

  // Matrices packed out of the text before parsing (PackedMatrices), which matrix() returns for
  // their nodes; nullptr (the default) when the text was parsed as it is.
  void use_packed(const PackedMatrices* packed) { packed_ = packed; }

  // A row-major nested list, or {matrix-market: FILE}.
  Eigen::MatrixXd matrix(const YAML::Node& node, const std::string& field) const {
    if (packed_)
      if (const Eigen::MatrixXd* kept = packed_->find(node)) return *kept;
    if (node.IsMap()) {
      require_keys(node, field, {"matrix-market"});
      if (!node["matrix-market"]) fail(node, field + ".matrix-market", "missing");
      const std::filesystem::path mtx =
          base_ / text(node["matrix-market"], field + ".matrix-market");
      try {
        return read_matrix_market(mtx);
      } catch (const InputError& e) {
        fail(node["matrix-market"], field + ".matrix-market", e.what());
      }
    }
    if (!node.IsSequence())
      fail(node, field, "expected a matrix (a list of rows), got " + kind(node));
    if (node.size() == 0) fail(node, field, "empty matrix");
    const std::size_t rows = node.size();
    std::size_t cols = 0;
    for (std::size_t i = 0; i < rows; ++i) {
      const std::string where = field + "[" + std::to_string(i) + "]";
      if (!node[i].IsSequence())
        fail(node[i], where, "expected a row (a list of numbers), got " + kind(node[i]));
      if (i == 0) cols = node[i].size();
      if (node[i].size() == 0) fail(node[i], where, "empty row");
      if (node[i].size() != cols)
        fail(node[i], where,
             "row has " + std::to_string(node[i].size()) + " entries, row 0 has " +
                 std::to_string(cols));
    }
    Eigen::MatrixXd M(rows, cols);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < cols; ++j)
        M(i, j) =
            entry(node[i][j], field + "[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                  static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    return M;
  }

  // One entry (row, col) of a nested-list matrix: a number. A derived reader may accept more (the
  // model reader's expressions of parameters).
  virtual double entry(const YAML::Node& node, const std::string& field, Eigen::Index /*row*/,
                       Eigen::Index /*col*/) const {
    return number(node, field);
  }

  void require_shape(const YAML::Node& at, const std::string& field, const Eigen::MatrixXd& m,
                     Eigen::Index rows, Eigen::Index cols) const {
    const std::string got = ", got " + std::to_string(m.rows()) + "x" + std::to_string(m.cols());
    if (rows >= 0 && cols >= 0 && (m.rows() != rows || m.cols() != cols))
      fail(at, field,
           "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix" + got);
    if (rows >= 0 && cols < 0 && m.rows() != rows)
      fail(at, field, "expected " + std::to_string(rows) + " rows (one per state)" + got);
    if (cols >= 0 && rows < 0 && m.cols() != cols)
      fail(at, field, "expected " + std::to_string(cols) + " columns (one per state)" + got);
  }

  // The period (s) from exactly one of `period` (s, > 0) or `omega` (rad/s, > 0; P = 2π/ω);
  // `omega` receives ω when the file gave it.
  double period(const YAML::Node& root, std::optional<double>& omega) const {
    if (root["period"] && root["omega"])
      fail(root["omega"], "omega", "give either period or omega, not both");
    if (root["period"]) {
      const double P = number(root["period"], "period");
      if (P <= 0.0) fail(root["period"], "period", "must be > 0, got " + root["period"].Scalar());
      return P;
    }
    if (root["omega"]) {
      const double w = number(root["omega"], "omega");
      if (w <= 0.0) fail(root["omega"], "omega", "must be > 0, got " + root["omega"].Scalar());
      omega = w;
      return 2.0 * floquet::pi / w;
    }
    fail(root, "period", "missing (give period in s or omega in rad/s)");
  }

  const std::string& file() const { return file_; }
  const std::filesystem::path& base() const { return base_; }

 protected:
  std::string file_;
  std::filesystem::path base_;
  const PackedMatrices* packed_ = nullptr;
};

// YAML (or JSON) text parsed into a node; syntax errors become InputError with the line, and so
// does nesting beyond input_limits::document_nesting (checked first, so that yaml-cpp's recursion
// stays shallow) or beyond yaml-cpp's own depth guard (block nesting by indentation). With
// `packed`, the flow matrices it can take are read by it first (see PackedMatrices) and the reader
// that walks the node must be given it (YamlReader::use_packed).
inline YAML::Node parse_yaml(const std::string& text, const std::string& source,
                             PackedMatrices* packed = nullptr) {
  input_limits::check_document_nesting(text, source);
  try {
    return packed ? YAML::Load(packed->pack(text)) : YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(source, "",
                     "nesting of lists and mappings exceeds yaml-cpp's limit (" +
                         std::to_string(e.depth()) + " levels)",
                     e.mark.line >= 0 ? e.mark.line + 1 : 0);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "", "not valid YAML/JSON: " + e.msg,
                     e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
}

// The text of an input file (`what` names its kind in messages): a regular file within
// input_limits::file_bytes (input_limits::read_file); binary data is an InputError.
inline std::string read_input_file(const std::filesystem::path& path,
                                   const std::string& what = "model file") {
  std::string text = input_limits::read_file(path, what);
  if (text.find('\0') != std::string::npos)
    throw InputError(path.string(), "", "binary data, not a YAML/JSON " + what);
  return text;
}

}  // namespace floquet::detail
