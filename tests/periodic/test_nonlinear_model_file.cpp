#include "floquet/nonlinear_model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "floquet/errors.hpp"
#include "test_support.hpp"

namespace {

using namespace floquet;

std::filesystem::path nonlinear_examples() {
  return floquet::testing::examples_dir().parent_path() / "nonlinear";
}
std::filesystem::path bad(const char* name) {
  return std::filesystem::path(FLOQUET_TEST_DATA_DIR) / "bad_nonlinear" / name;
}

TEST(NonlinearModelFile, LoadsThePendulumAndEvaluatesIt) {
  const NonlinearModel m = load_nonlinear_model(nonlinear_examples() / "driven-pendulum.yaml");
  EXPECT_EQ(m.states, (std::vector<std::string>{"theta", "omega"}));
  EXPECT_EQ(m.inputs, std::vector<std::string>{"u"});
  EXPECT_DOUBLE_EQ(m.parameters.at("drive"), 0.4);
  const Eigen::VectorXd dx =
      m.system.rhs(Eigen::Vector2d(0.3, -0.2), Eigen::VectorXd::Constant(1, 0.1), 0.7);
  EXPECT_DOUBLE_EQ(dx[0], -0.2);
  EXPECT_NEAR(dx[1], -(1.0 - 0.4 * std::cos(1.4)) * std::sin(0.3) + 0.1, 1e-15);
  EXPECT_EQ(m.system.nominal_input(0.3)[0], 0.0);
}

TEST(NonlinearModelFile, OmegaAndDrift) {
  const NonlinearModel m = parse_nonlinear_model(
      "format: floquet-nonlinear/1\nomega: 2\nstates:\n  - {name: x, guess: 1}\n  - {name: X, "
      "drift: true}\n"
      "equations:\n  x: \"-x\"\n  X: \"x\"\n",
      "inline");
  EXPECT_NEAR(m.period, std::numbers::pi, 1e-15);
  EXPECT_EQ(m.system.drift, (std::vector<bool>{false, true}));
  EXPECT_EQ(m.guess[0], 1.0);
}

TEST(NonlinearModelFile, BadFilesNameTheExpressionOrField) {
  const std::vector<std::pair<const char*, std::string>> cases{
      {"unknown-symbol.yaml", "equations.omega: in \"-sin(theta) + zeta\""},
      {"division-by-zero.yaml", "equations.omega: \"1/theta\" is not finite at the guess"},
      {"missing-equation.yaml", "no equation for state 'omega'"},
      {"extra-equation.yaml", "equations.phi: no state is called 'phi'"},
      {"nominal-uses-state.yaml", "inputs[0].nominal: in \"theta\""},
      {"reserved-name.yaml", "already used (or is t)"}};
  for (const auto& [file, words] : cases) {
    SCOPED_TRACE(file);
    try {
      load_nonlinear_model(bad(file));
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

}  // namespace

namespace {

// Copies of one loaded system used from four threads at once give exactly the values of a
// sequential evaluation (the copies once shared one evaluator, whose x, u and t the threads
// overwrote for each other).
TEST(NonlinearModelFile, CopiesEvaluateCorrectlyFromSeveralThreads) {
  const floquet::NonlinearModel model =
      floquet::load_nonlinear_model(nonlinear_examples() / "forced-duffing.yaml");
  constexpr int points = 2000;
  auto state = [](int k) {
    Eigen::VectorXd x(2);
    x << std::sin(0.37 * k), std::cos(0.11 * k);
    return x;
  };
  const Eigen::VectorXd no_input(0);
  std::vector<Eigen::VectorXd> expected;
  for (int k = 0; k < points; ++k)
    expected.push_back(model.system.rhs(state(k), no_input, 0.01 * k));
  std::vector<int> mismatches(4, 0);
  {
    std::vector<std::jthread> threads;
    for (int w = 0; w < 4; ++w)
      threads.emplace_back([&, w, system = model.system] {
        for (int repeat = 0; repeat < 20; ++repeat)
          for (int k = 0; k < points; ++k)
            mismatches[w] += system.rhs(state(k), no_input, 0.01 * k) != expected[k];
      });
  }
  for (int w = 0; w < 4; ++w)
    EXPECT_EQ(mismatches[w], 0) << "thread " << w;
}

}  // namespace
