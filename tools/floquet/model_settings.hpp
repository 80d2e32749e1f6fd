// The `--set NAME=VALUE` option of the commands that read a floquet-model/1 file, and the model
// loaded with those settings applied to its parameters.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "floquet/model_file.hpp"

namespace floquet::cli {

// Adds the repeatable `--set NAME=VALUE` option to `command`.
void add_set_option(CLI::App& command, std::vector<std::string>& settings);

// load_parametric_model(path) instantiated at its defaults with `settings` applied (InputError for
// a malformed setting, an unknown name, a non-finite value, or --set on a model without
// parameters).
Model load_model_with_settings(const std::string& path, const std::vector<std::string>& settings);

}  // namespace floquet::cli
