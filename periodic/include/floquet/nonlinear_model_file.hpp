// Nonlinear model files `floquet-nonlinear/1` (docs/nonlinear-model-format.md): x' = f(x, u, t)
// with f given as muParser expressions of the states, inputs, parameters and t.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/linearize.hpp"

namespace floquet {

struct NonlinearModel {
  std::string name;
  double period = 1.0;          // P (s)
  std::optional<double> omega;  // set when the file gave omega (rad/s)
  std::vector<std::string> states, inputs;
  std::map<std::string, double> parameters;
  Eigen::VectorXd guess;                    // initial guess of the periodic steady state
  std::vector<std::string> equations;       // per state, the expression of its derivative
  std::vector<std::string> nominal_inputs;  // per input, the expression of u*(t)
  NonlinearSystem system;                   // f and u* compiled from the expressions
};

// Loads and validates the file; every expression is compiled and evaluated once at the guess and
// t = 0, so unknown names and non-finite values there are InputErrors naming the expression.
NonlinearModel load_nonlinear_model(const std::filesystem::path& path);
NonlinearModel parse_nonlinear_model(const std::string& text,
                                     const std::string& source = "<input>");

}  // namespace floquet
