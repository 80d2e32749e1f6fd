// Private to periodic/: the floquet-model/1 reader. It validates a parsed document key by key;
// `parameters` go to a ModelExpressions, where every string matrix entry is compiled (the model
// returned holds the entries' values at the defaults).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "floquet/internal/packed_matrices.hpp"
#include "floquet/internal/yaml_reader.hpp"
#include "floquet/model_file.hpp"
#include "model_expressions.hpp"

namespace floquet::detail {

// The keys of floquet-model/1 whose values read_model reads only as matrices (constant, cos, sin):
// those PackedMatrices may take out of the text.
std::set<std::string, std::less<>> packable_matrix_keys();

// Throws InputError naming the file, the key path and the line for every problem. `packed`: the
// matrices parse_yaml packed out of the text, if it was given a PackedMatrices.
// The top level of a floquet-model/1 document: a mapping with `format: floquet-model/1` and only
// the format's keys (the dense and the sparse reader share it). Throws InputError.
void require_model_document(const YamlReader& reader, const YAML::Node& root);

// The `order` of harmonics[k] (`where` its key path): present, a positive integer, not given
// before (`orders` maps the orders seen so far to their list index; both readers share it).
int harmonic_order(const YamlReader& reader, const YAML::Node& term, const std::string& where,
                   std::size_t k, std::map<int, std::size_t>& orders);

Model read_model(const YAML::Node& root, const std::string& source,
                 const std::filesystem::path& base_folder, ModelExpressions& expressions,
                 const PackedMatrices* packed = nullptr);

}  // namespace floquet::detail
