// PackedMatrices (the model reader's fast path for flow matrices): a packed text parses to the
// same document as the original — every node the same kind, value and line — except that each
// packed matrix is a tagged scalar whose kept matrix equals, bit for bit, what the reader reads
// from the original node; and matrices the reader would reject or read otherwise stay in the text.
#include "floquet/internal/packed_matrices.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "floquet/internal/yaml_reader.hpp"
#include "floquet/model_file.hpp"
#include "test_support.hpp"

namespace {

using floquet::detail::PackedMatrices;
using floquet::detail::YamlReader;
using floquet::testing::examples_dir;

// The keys the model reader hands to PackedMatrices.
std::set<std::string, std::less<>> model_matrix_keys() {
  return {"constant", "cos", "sin"};
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Walks the original and the packed document together; returns the number of packed matrices met.
int expect_same_document(const YAML::Node& original, const YAML::Node& packed,
                         const PackedMatrices& kept, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_EQ(YamlReader::line_of(original), YamlReader::line_of(packed));
  if (const Eigen::MatrixXd* matrix = kept.find(packed)) {
    const YamlReader reader("model.yaml", ".");
    const Eigen::MatrixXd read = reader.matrix(original, where);
    EXPECT_EQ(read.rows(), matrix->rows());
    EXPECT_EQ(read.cols(), matrix->cols());
    if (read.rows() == matrix->rows() && read.cols() == matrix->cols()) {
      EXPECT_TRUE((read.array() == matrix->array()).all()) << "values differ";
    }
    return 1;
  }
  EXPECT_EQ(original.Type(), packed.Type());
  if (original.Type() != packed.Type()) return 0;
  int count = 0;
  if (original.IsScalar()) {
    EXPECT_EQ(original.Scalar(), packed.Scalar());
    EXPECT_EQ(original.Tag(), packed.Tag());
  } else if (original.IsSequence()) {
    EXPECT_EQ(original.size(), packed.size());
    for (std::size_t i = 0; i < original.size() && i < packed.size(); ++i)
      count +=
          expect_same_document(original[i], packed[i], kept, where + "[" + std::to_string(i) + "]");
  } else if (original.IsMap()) {
    EXPECT_EQ(original.size(), packed.size());
    for (const auto& entry : original) {
      const std::string key = entry.first.Scalar();
      count += expect_same_document(entry.second, packed[key], kept, where + "." + key);
    }
  }
  return count;
}

// Packs `text`, checks the documents agree and returns how many matrices were packed.
int packed_count(const std::string& text) {
  PackedMatrices kept(model_matrix_keys());
  const std::string packed_text = kept.pack(text);
  const int met = expect_same_document(YAML::Load(text), YAML::Load(packed_text), kept, "root");
  EXPECT_EQ(met, static_cast<int>(kept.size())) << packed_text;
  return met;
}

TEST(PackedMatrices, ShippedModelsParseToTheSameDocumentWithTheSameMatrices) {
  int packed = 0;
  for (const auto& file : std::filesystem::directory_iterator(examples_dir())) {
    if (file.path().extension() != ".yaml") continue;
    SCOPED_TRACE(file.path().filename().string());
    packed += packed_count(floquet::detail::read_input_file(file.path()));
  }
  // The two 12-state examples alone hold 13 such matrices (A's and B's constant parts, the cos
  // and sin of A's harmonics).
  EXPECT_GE(packed, 13);
}

TEST(PackedMatrices, YamlAndJsonKeysFlowAndBlockPlacesAndLinesAreKept) {
  // Plain keys in block mappings, in a flow mapping inside a list, quoted JSON keys, a matrix over
  // three lines followed by more keys, a comment after a matrix, signed and exponent forms.
  EXPECT_EQ(packed_count("format: floquet-model/1\n"
                         "period: 1\n"
                         "A:\n"
                         "  constant: [[-1, +2.5e-1],\n"
                         "             [3., .5]]   # the mean\n"
                         "  harmonics:\n"
                         "    - {order: 1, cos: [[1, 0], [0, 1]], sin: [[0, 1], [1, 0]]}\n"
                         "    - order: 2\n"
                         "      cos: [[1e-300, -0.0], [7, 8]]\n"),
            4);
  EXPECT_EQ(packed_count("{\"format\": \"floquet-model/1\", \"period\": 2,\n"
                         " \"A\": {\"constant\": [[0, 1],\n"
                         "                      [-2, -0.1]],\n"
                         "       \"harmonics\": [{\"order\": 1, \"cos\": [[0, 0], [1, 0]]}]}}\n"),
            2);
}

TEST(PackedMatrices, WhatTheReaderWouldRejectOrReadOtherwiseStaysInTheText) {
  const std::vector<std::string> unpacked = {
      "constant: [[1, 2], [3]]\n",                      // ragged: the reader names the row
      "constant: [[1, 2], []]\n",                       // empty row
      "constant: [[1, 2,], [3, 4]]\n",                  // trailing comma
      "constant: [[1, 1e400]]\n",                       // out of range
      "constant: [[1, .inf]]\n",                        // not finite
      "constant: [[1, nan]]\n",                         // not finite
      "constant: [[1, 0x10]]\n",                        // not a number as the reader reads one
      "constant: [[1, \"2\"]]\n",                       // a quoted string
      "constant: [[1, k * 2]]\n",                       // an expression of parameters
      "constant: [[1, 2], # why\n  [3, 4]]\n",          // a comment inside
      "constant: &m [[1, 2]]\ncos: *m\n",               // an anchor
      "constant: [[1, 2]] extra\n",                     // not where a value ends
      "xcos: [[1, 2]]\nmy_sin: [[1, 2]]\n",             // other keys
      "B: [[1, 2]]\n",                                  // plain matrices of other keys stay
      "constant:\n  [[1, 2]]\n",                        // the value on the next line
      "name: \"cos: [[1, 2]]\"\n",                      // inside a quoted string
      "name: 'a, cos: [[1, 2]]'\n",                     // inside a single-quoted string
      "# constant: [[1, 2]]\nperiod: 1\n",              // inside a comment
      "note: |\n  cos: [[1, 2]]\nsin: [[1, 2]]\n",      // a block scalar anywhere: nothing packed
      "constant: !floquet-packed 0\ncos: [[1, 2]]\n"};  // the tag in the text: nothing packed
  for (const std::string& text : unpacked) {
    SCOPED_TRACE(text);
    PackedMatrices kept(model_matrix_keys());
    EXPECT_EQ(kept.pack(text), text);
    EXPECT_EQ(kept.size(), 0u);
  }
}

// The message and line of the InputError that loading `tail` after a two-line packed constant
// part throws.
std::pair<std::string, int> load_error(const std::string& tail) {
  const floquet::testing::TemporaryFolder folder;
  const std::filesystem::path path = folder.path() / "model.yaml";
  write_text(path,
             "format: floquet-model/1\n"
             "period: 1\n"
             "A:\n"
             "  constant: [[0, 1],\n"
             "             [-2, -0.1]]\n"
             "  harmonics:\n"
             "    - order: 1\n" +
                 tail);
  try {
    floquet::load_model(path);
  } catch (const floquet::InputError& e) {
    return {e.what(), e.line()};
  }
  ADD_FAILURE() << "no error";
  return {"", 0};
}

TEST(PackedMatrices, ModelErrorsAfterAPackedMatrixKeepTheirLine) {
  const auto [unknown_key, unknown_key_line] = load_error(
      "      cos: [[0, 0],\n"
      "            [1, 0]]\n"
      "      sine: [[0, 0], [1, 0]]\n");
  EXPECT_EQ(unknown_key_line, 10) << unknown_key;
  EXPECT_NE(unknown_key.find("A.harmonics[0].sine"), std::string::npos) << unknown_key;
  const auto [shape, shape_line] = load_error(
      "      cos: [[0, 0, 0],\n"
      "            [1, 0, 0]]\n");
  EXPECT_EQ(shape_line, 8) << shape;
  EXPECT_NE(shape.find("expected a 2x2 matrix, got 2x3"), std::string::npos) << shape;
}

}  // namespace
