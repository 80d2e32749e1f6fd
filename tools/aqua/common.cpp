#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cli_conventions.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"

namespace aqua::cli {

void add_model_options(CLI::App& command, ModelOptions& options) {
  command.add_option("--params", options.params,
                     "vehicle parameter file (aqua-vehicle/1 YAML); default: the built-in set, "
                     "identical to examples/vehicle/aqua.yaml");
  command
      .add_option("--paddle-model", options.paddle_model,
                  "fast (Gauss-Legendre rigid part + flexible strips) or elements (the "
                  "thesis's 100 strips)")
      ->check(CLI::IsMember({"fast", "elements"}));
  command
      .add_option("--motor", options.motor,
                  "pd (the motor PD loop sets the paddle motion) or ideal (exact tracking)")
      ->check(CLI::IsMember({"pd", "ideal"}));
}

VehicleParameters load(const ModelOptions& options) {
  return options.params.empty() ? default_parameters() : load_parameters(options.params);
}

PaddleModelOptions paddle_options(const ModelOptions& options) {
  PaddleModelOptions o;
  o.quadrature = options.paddle_model == "elements" ? PaddleQuadrature::elements
                                                    : PaddleQuadrature::gauss_legendre;
  return o;
}

MotorModel motor_model(const ModelOptions& options) {
  return options.motor == "ideal" ? MotorModel::ideal : MotorModel::pd_loop;
}

std::vector<double> parse_list(const std::vector<std::string>& items, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : items) {
    std::size_t start = 0;
    while (start <= item.size()) {
      const std::size_t comma = item.find(',', start);
      const std::string token =
          item.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double v = 0.0;
      std::string why;
      if (!floquet::cli::read_number(token, v, why)) throw floquet::InputError("", option, why);
      values.push_back(v);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return values;
}

}  // namespace aqua::cli
