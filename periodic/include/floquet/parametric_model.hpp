// Parametric model files: a floquet-model/1 file with a `parameters:` mapping (name → default
// number), whose matrix entries may be strings holding muParser expressions of the parameters (and
// pi). The file is read and every expression compiled once; instantiate() then builds the Model for
// any parameter values quickly (a stability chart instantiates it at every grid point).
//
//   const floquet::ParametricModel pm = floquet::load_parametric_model("mathieu-chart.yaml");
//   std::vector<double> values = pm.default_values();       // in parameter_names() order
//   values[pm.index_of("q")] = 0.4;
//   const floquet::Model m = pm.instantiate(values);         // thread-safe
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "floquet/model_file.hpp"

namespace floquet {

class ParametricModel {
 public:
  // The parameters in file order, and their defaults. Empty for a file without `parameters`.
  const std::vector<std::string>& parameter_names() const;
  const std::vector<double>& default_values() const;
  bool has_parameters() const { return !parameter_names().empty(); }
  const std::string& source() const;  // the file name, for messages

  // Position of a parameter in parameter_names(); throws InputError(source, "parameters",
  // "unknown parameter 'x' (known: a, q)") when there is none.
  std::size_t index_of(std::string_view name) const;

  // The model at `values` (one per parameter, in parameter_names() order). Throws InputError when
  // the count is wrong or a value is not finite, and InputError naming the file, the key path and
  // the expression when an expression is not finite at these values. Thread-safe.
  Model instantiate(const std::vector<double>& values) const;

  struct Implementation;  // opaque: the parsed file and the compiled expressions

 private:
  friend ParametricModel parse_parametric_model(const std::string&, const std::string&,
                                                const std::filesystem::path&);
  std::shared_ptr<const Implementation> impl_;
};

// Loads a model file (with or without `parameters`); load_model(path) is
// load_parametric_model(path).instantiate(default_values()). Errors as load_model's, and for
// expressions: the file, the key path of the entry (e.g. "A.harmonics[0].cos[1][0]"), the
// expression and muParser's reason (e.g. an unknown name).
ParametricModel load_parametric_model(const std::filesystem::path& path);
ParametricModel parse_parametric_model(const std::string& text,
                                       const std::string& source = "<input>",
                                       const std::filesystem::path& base_folder = ".");

// The defaults with "NAME=VALUE" settings applied (the CLI's --set). Throws InputError (field
// "--set") for a malformed setting, an unknown name, a non-finite value, or any --set on a model
// without parameters.
std::vector<double> apply_settings(const ParametricModel& model,
                                   const std::vector<std::string>& settings);

}  // namespace floquet
