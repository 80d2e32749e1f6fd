// PID gains from a file (pid_gains_file.hpp): the base preset, lists and per-DOF overrides, and
// bad input naming the file, the line and the field.
#include <gtest/gtest.h>

#include <string>

#include "aqua/controllers/pid_gains_file.hpp"
#include "floquet/errors.hpp"
#include "input_error_cases.hpp"

namespace {

TEST(PidGainsFile, OverridesApplyToTheBaseAndListsReplaceIt) {
  const aqua::PidGains g = aqua::parse_pid_gains(
      "format: aqua-pid-gains/1\nbase: simulation\nKd: {x: 24, yaw: 0.5}\n"
      "Kp: [1, 2, 3, 4, 5, 6]\n",
      "g.yaml");
  const aqua::PidGains table = aqua::thesis_simulation_gains();
  EXPECT_EQ(g.Kd[0], 24.0);
  EXPECT_EQ(g.Kd[5], 0.5);
  for (int i = 1; i < 5; ++i)
    EXPECT_EQ(g.Kd[i], table.Kd[i]) << i;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(g.Kp[i], i + 1.0) << i;
    EXPECT_EQ(g.KI[i], table.KI[i]) << i;
  }
  // Without a base the default controllers' gains are the base.
  const aqua::PidGains m =
      aqua::parse_pid_gains("format: aqua-pid-gains/1\nKI: {x: 0.5}\n", "m.yaml");
  const aqua::PidGains model = aqua::aqua_model_gains();
  EXPECT_EQ(m.KI[0], 0.5);
  EXPECT_EQ(m.Kd, model.Kd);
  EXPECT_EQ(m.Kp, model.Kp);
  EXPECT_EQ(m.KI.tail<5>(), model.KI.tail<5>());
  EXPECT_EQ(aqua::pid_gains_preset("experiment")->Kd, aqua::thesis_experiment_gains().Kd);
  EXPECT_EQ(aqua::pid_gains_preset("model")->Kp, model.Kp);
  EXPECT_FALSE(aqua::pid_gains_preset("table").has_value());
}

// The example of the header and of docs/controllers.md.
TEST(PidGainsFile, TheDocumentedExampleReads) {
  const aqua::PidGains g = aqua::parse_pid_gains(
      "format: aqua-pid-gains/1\n"
      "base: model            # model (the default) | simulation | experiment\n"
      "Kd: {x: 24}            # a mapping by degree of freedom overrides\n"
      "Kp: [6, 0.6, 0.24, 0.8, 1.2, 0.07]  # a list of six replaces all six\n"
      "KI: {x: 0.5}\n",
      "example.yaml");
  const aqua::PidGains model = aqua::aqua_model_gains();
  EXPECT_EQ(g.Kd[0], 24.0);
  EXPECT_EQ(g.Kd.tail<5>(), model.Kd.tail<5>());
  EXPECT_EQ(g.Kp[0], 6.0);  // the model's is 12; the other five are the model's own
  EXPECT_LT((g.Kp.tail<5>() - model.Kp.tail<5>()).norm(), 1e-15);
  EXPECT_EQ(g.KI[0], 0.5);  // the model's is 1
  EXPECT_EQ(g.KI.tail<5>(), model.KI.tail<5>());
}

TEST(PidGainsFile, BadInputNamesFileLineAndField) {
  floquet::testing::expect_refused(
      {
          {"format: aqua-pid-gains/1\nKd: {x: -1}\n", "Kd.x", ">= 0"},
          {"format: aqua-pid-gains/1\nKd: {surge: 1}\n", "Kd.surge", "unknown key"},
          {"format: aqua-pid-gains/1\nKp: [1, 2, 3]\n", "Kp", "six gains"},
          {"format: aqua-pid-gains/1\nKI: [1, 2, 3, 4, .nan, 6]\n", "KI[4]", "finite"},
          {"format: aqua-pid-gains/1\nKI: {yaw: fast}\n", "KI.yaw", "expected a number"},
          {"format: aqua-pid-gains/1\nbase: tuned\n", "base", "unknown preset"},
          {"format: aqua-pid-gains/1\nKd: {x: 1}\nKx: {x: 1}\n", "Kx", "unknown key"},
          {"format: aqua-vehicle/1\n", "format", "unsupported"},
          {"Kd: {x: 1}\n", "format", "missing"},
          {"format: aqua-pid-gains/1\nKd: {x: 1}\nKd: {y: 1}\n", "Kd", "duplicate key"},
          {"format: aqua-pid-gains/1\nKd: {x: 1, x: 2}\n", "Kd.x", "duplicate key"},
          {"format: aqua-pid-gains/1\nKd: 5\n", "Kd", "six gains [x, y, z, roll, pitch, yaw] or a"},
          {"format: aqua-pid-gains/1\nKd:\n", "Kd", "or a mapping by degree of freedom"},
          {"- format: aqua-pid-gains/1\n", "", "expected a mapping"},
      },
      aqua::parse_pid_gains);
  try {
    aqua::load_pid_gains("/nonexistent/gains.yaml");
    ADD_FAILURE() << "read a missing file";
  } catch (const floquet::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gains.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
