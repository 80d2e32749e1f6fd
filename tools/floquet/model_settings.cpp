#include "model_settings.hpp"

#include "floquet/parametric_model.hpp"

namespace floquet::cli {

void add_set_option(CLI::App& command, std::vector<std::string>& settings) {
  command
      .add_option("--set", settings,
                  "NAME=VALUE: set a parameter of a parametric model (repeatable; the file's "
                  "'parameters' give the defaults)")
      ->type_size(1)
      ->allow_extra_args(false);
}

Model load_model_with_settings(const std::string& path, const std::vector<std::string>& settings) {
  const ParametricModel model = load_parametric_model(path);
  return model.instantiate(apply_settings(model, settings));
}

}  // namespace floquet::cli
