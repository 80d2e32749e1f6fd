// Internal (CMake target floquet_yaml, not installed): the flow-style numeric matrices of a model
// file, read with std::from_chars before yaml-cpp sees the text.
//
// Why: yaml-cpp's scanner costs about 47 000 instructions per number (callgrind), 61 % of a whole
// `floquet exponents` run on the 16 kB 12-state example and most of the loading time of large
// models. pack() takes every matrix written `KEY: [[…], …]` for the keys it was given (the model
// reader's `constant`, `cos`, `sin`; also with quoted JSON keys) out of the text, keeps it, and
// leaves in its place the tagged scalar `!floquet-packed K` followed by the newlines the matrix
// spanned, so that every node keeps its line. YamlReader::matrix() returns the kept matrix for that
// node.
//
// Only matrices that the reader would accept unchanged are packed: rectangular, at least one row
// and one column, every entry a finite number exactly as YamlReader::number() reads it, only
// blanks and commas between them. Anything else (an expression, a comment inside, a ragged row,
// 1e400, an anchor) stays in the text for yaml-cpp and the reader, so every error message is the
// one it was. Texts with block scalars (`|`, `>`) or the tag itself are not packed at all.
//
//   PackedMatrices packed({"constant", "cos", "sin"});
//   const YAML::Node root = YAML::Load(packed.pack(text));
//   reader.use_packed(&packed);  // reader.matrix(root["A"]["constant"], …) is the kept matrix
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace floquet::detail {

class PackedMatrices {
 public:
  static constexpr const char* tag = "!floquet-packed";

  // `matrix_keys`: the keys whose values the reader reads only through YamlReader::matrix();
  // only their values are packed.
  explicit PackedMatrices(std::set<std::string, std::less<>> matrix_keys)
      : keys_(std::move(matrix_keys)) {}

  // `text` with its packable matrices replaced; `text` itself when nothing may be packed.
  std::string pack(const std::string& text);

  // The matrix `node` stands for, or nullptr when it is not a packed matrix.
  const Eigen::MatrixXd* find(const YAML::Node& node) const;

  std::size_t size() const { return matrices_.size(); }

 private:
  std::set<std::string, std::less<>> keys_;
  std::vector<Eigen::MatrixXd> matrices_;
};

}  // namespace floquet::detail
