// End-to-end tests of the floquet CLI: exit codes, messages and output formats.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace {

using floquet::testing::bad_model_cases;
using floquet::testing::bad_models_dir;
using floquet::testing::CliRun;
using floquet::testing::examples_dir;
using floquet::testing::run_cli;
using floquet::testing::slurp;
using floquet::testing::TemporaryFolder;
using floquet::testing::test_data_dir;

CliRun floquet_cli(const std::vector<std::string>& args) {
  return run_cli(FLOQUET_CLI, args);
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

// The first exponent's real part in a --json output.
double first_exponent_real(const std::string& json) {
  const std::regex pattern("\"exponents\": \\[\\s*\\[([-+0-9.eE]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern)) return std::nan("");
  return std::stod(match[1]);
}

TEST(Cli, ExponentsTableOnEveryExample) {
  for (const auto& entry : std::filesystem::directory_iterator(examples_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const CliRun r = floquet_cli({"exponents", entry.path().string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("multiplier"), std::string::npos);
    EXPECT_NE(r.out.find("Liouville check"), std::string::npos);
    EXPECT_NE(r.out.find("stability: "), std::string::npos);
    EXPECT_NE(r.out.find("error estimate"), std::string::npos);
  }
}

TEST(Cli, JsonHasTheDocumentedKeys) {
  const CliRun r =
      floquet_cli({"exponents", (examples_dir() / "markus-yamabe.yaml").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"model\": \"markus-yamabe\"", "\"n\": 2", "\"period\": ",
                          "\"method\": \"magnus6\"", "\"steps\": ", "\"error_estimate\": ",
                          "\"multipliers\": ", "\"exponents\": ", "\"stability\": \"unstable\"",
                          "\"liouville\": ", "\"sum_exponents\": ", "\"mean_trace\": "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  EXPECT_NEAR(first_exponent_real(r.out), 0.5, 1e-9);
}

TEST(Cli, FixedStepsAreReported) {
  const CliRun r = floquet_cli(
      {"exponents", (examples_dir() / "damped-mathieu.yaml").string(), "--steps", "100", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"steps\": 100,"), std::string::npos) << r.out;
}

TEST(Cli, StiffExampleWithDefaults) {
  const CliRun r =
      floquet_cli({"exponents", (examples_dir() / "colaneri-stiff.yaml").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex second("\"exponents\": \\[\\s*\\[[^\\]]*\\],\\s*\\[([-+0-9.eE]+)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.out, match, second)) << r.out;
  EXPECT_NEAR(std::stod(match[1]), -24.0, 1e-8);
}

TEST(Cli, StepCapWarnsOnStderr) {
  const CliRun r = floquet_cli({"exponents", (examples_dir() / "colaneri-stiff.yaml").string(),
                                "--tol", "1e-15", "--max-steps", "128"});
  // Not converged: the table is printed, the run fails (exit 1) with one line saying how to
  // accept it; --allow-unconverged accepts it.
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("warning: step cap reached"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("floquet: error: the exponents did not converge"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("NOT CONVERGED"), std::string::npos);
  const CliRun allowed =
      floquet_cli({"exponents", (examples_dir() / "colaneri-stiff.yaml").string(), "--tol", "1e-15",
                   "--max-steps", "128", "--allow-unconverged"});
  EXPECT_EQ(allowed.exit_code, 0);
  EXPECT_EQ(allowed.out, r.out);
  EXPECT_EQ(allowed.err.find("error:"), std::string::npos) << allowed.err;
}

TEST(Cli, EveryBadModelExitsTwoWithOneLineNamingFileAndKey) {
  const auto cases = bad_model_cases();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = (bad_models_dir() / c.file).string();
    const CliRun r = floquet_cli({"exponents", path});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("floquet: error: " + path, 0), 0u) << r.err;
    if (!c.field.empty()) {
      EXPECT_NE(r.err.find(": " + c.field + ": "), std::string::npos) << r.err;
    }
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
  }
}

TEST(Cli, MissingFileAndFolder) {
  const CliRun missing = floquet_cli({"exponents", "/nonexistent/model.yaml"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/model.yaml: no such file"), std::string::npos)
      << missing.err;
  const CliRun folder = floquet_cli({"exponents", examples_dir().string()});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("is a folder"), std::string::npos) << folder.err;
}

TEST(Cli, UsageErrorsExitTwo) {
  const std::string model = (examples_dir() / "damped-mathieu.yaml").string();
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{},
                                             {"exponents"},
                                             {"no-such-command"},
                                             {"exponents", model, "--steps", "-1"},
                                             {"exponents", model, "--steps", "ten"},
                                             {"exponents", model, "--tol", "0"},
                                             {"exponents", model, "--no-such-flag"},
                                             {"exponents", model, "--method", "rk4-bogus"}}) {
    const CliRun r = floquet_cli(args);
    EXPECT_EQ(r.exit_code, 2) << "args: " << ::testing::PrintToString(args) << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST(Cli, EveryMethodRunsFromTheCommandLine) {
  const std::string model = (examples_dir() / "damped-mathieu.yaml").string();
  for (const char* method : {"pim", "pim-richardson", "midpoint", "magnus4", "magnus6", "npass"}) {
    const CliRun r =
        floquet_cli({"exponents", model, "--method", method, "--steps", "64", "--json",
                     "--allow-unconverged"});  // 64 steps miss the default --tol for most rules
    EXPECT_EQ(r.exit_code, 0) << method << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("\"method\": \"") + method + "\""), std::string::npos)
        << r.out;
  }
  // pim needs a harmonic series: piecewise-constant samples are rejected with exit code 2.
  const CliRun r =
      floquet_cli({"exponents", (examples_dir() / "meissner.yaml").string(), "--method", "pim"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pim needs A as a harmonic series"), std::string::npos) << r.err;
}

TEST(Cli, FactorsWritesTheDocumentedKeys) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "factors.json").string();
  const CliRun r = floquet_cli({"factors", (examples_dir() / "mathieu-unstable.yaml").string(),
                                "--out", out, "--grid", "8", "--harmonics", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = slurp(out);
  for (const char* key :
       {"\"J\": ", "\"F0\": ", "\"grid\": ", "\"t\": ", "\"F\": ", "\"Finv_harmonics\": ",
        "\"periodicity\": \"antiperiodic\"", "\"exponents\": ", "\"residual\": "})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  // Eight grid matrices of two rows each follow "F".
  const std::string grid = json.substr(json.find("\"F\": "));
  EXPECT_NE(grid.find("\"Finv_harmonics\""), std::string::npos);
  EXPECT_EQ(std::filesystem::directory_iterator(folder.path())->path().filename(), "factors.json");
}

TEST(Cli, FactorsBadInputLeavesNoFile) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "factors.json").string();
  const std::string model = (examples_dir() / "damped-mathieu.yaml").string();
  const std::vector<std::vector<std::string>> cases{
      {"factors", model},                                     // no --out
      {"factors", model, "--out", out, "--grid", "0"},        // grid must be positive
      {"factors", model, "--out", out, "--harmonics", "-1"},  // negative order
      {"factors", (bad_models_dir() / "nan-entry.yaml").string(), "--out", out},  // bad model
      {"factors", (examples_dir() / "meissner.yaml").string(), "--out", out, "--method", "pim"},
      {"factors", model, "--out", (folder.path() / "missing" / "f.json").string()}};
  for (const auto& args : cases) {
    const CliRun r = floquet_cli(args);
    EXPECT_EQ(r.exit_code, 2) << ::testing::PrintToString(args) << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err) >= 1, true);
    EXPECT_TRUE(std::filesystem::is_empty(folder.path())) << ::testing::PrintToString(args);
  }
}

TEST(Cli, PlaceWritesGainTableAndSidecar) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "gains.csv").string();
  const CliRun r =
      floquet_cli({"place", (examples_dir() / "synthetic-12-state.yaml").string(), "--exponents",
                   "-1,-1.5,-2,-2.5,-3,-3.5", "--out", out, "--grid", "16"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.rfind("phase_rad,t_s,K(X_force|u),", 0), 0u);
  EXPECT_EQ(count_lines(csv), 17);  // header + 16 phases
  const std::string json = slurp((folder.path() / "gains.json").string());
  for (const char* key : {"\"requested\": ", "\"achieved\": ", "\"Gc_conditioning\": ",
                          "\"K_harmonics\": ", "\"largest_deviation\": "})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::regex deviation("\"largest_deviation\": ([0-9.eE+-]+)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(json, match, deviation));
  EXPECT_LT(std::stod(match[1]), 1e-8);
  // --grid 16 is a given phase count: the table check reports on those 16 phases.
  const std::regex table_check(
      "\"table_check\": \\{\\s*\"phases\": 16,\\s*\"phase_choice\": \"given\",\\s*"
      "\"interpolation\": \"trigonometric\",\\s*\"tolerance\": 1e-06,\\s*"
      "\"largest_relative_deviation\": ([0-9.eE+-]+)");
  ASSERT_TRUE(std::regex_search(json, match, table_check)) << json;
  EXPECT_LT(std::stod(match[1]), 1e-6);
}

// The acceptance test of verified gain tables: an independent program (numpy/scipy, not floquet's
// code) rebuilds the closed loop from the model file and the CSV alone and finds the expected
// exponents to 1e-6 for the automatic table, and not for a 64-phase table of the same model
// (G_c min/max 2e-4; tests/data/placement/random-6x2-seed226.yaml).
TEST(Cli, PlaceGainTableRebuiltFromTheCsvAloneMeetsTheRequest) {
  TemporaryFolder folder;
  const std::string model = (test_data_dir() / "placement" / "random-6x2-seed226.yaml").string();
  const std::string automatic = (folder.path() / "auto.csv").string();
  const CliRun r = floquet_cli({"place", model, "--exponents", "-1,-2", "--out", automatic});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("automatic; rebuilt by trigonometric interpolation"), std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("warning: the harmonic fit of K_x(t)"), std::string::npos) << r.err;
  const std::string json = slurp((folder.path() / "auto.json").string());
  EXPECT_NE(json.find("\"phase_choice\": \"automatic\""), std::string::npos);
  EXPECT_TRUE(std::regex_search(json, std::regex("\"status\": \"converged\"\\s*\\}")))
      << json;  // the table check's status, the last key of its object
  const CliRun check = run_cli("/usr/bin/python3", {FLOQUET_CHECK_GAIN_TABLE, model, automatic});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;

  const std::string sixty_four = (folder.path() / "64.csv").string();
  // The 64-phase table misses its tolerance: refused (exit 1, no file) unless accepted.
  const CliRun refused =
      floquet_cli({"place", model, "--exponents", "-1,-2", "--out", sixty_four, "--phases", "64"});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_NE(refused.err.find("floquet: error: the placement did not converge"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(sixty_four));
  const CliRun fixed = floquet_cli({"place", model, "--exponents", "-1,-2", "--out", sixty_four,
                                    "--phases", "64", "--allow-unconverged"});
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  EXPECT_NE(fixed.err.find("64-phase gain table misses"), std::string::npos) << fixed.err;
  const CliRun missed = run_cli("/usr/bin/python3", {FLOQUET_CHECK_GAIN_TABLE, model, sixty_four});
  EXPECT_EQ(missed.exit_code, 1) << missed.out << missed.err;
}

TEST(Cli, PlaceBadInputExitsNonZeroAndLeavesNoFile) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "gains.csv").string();
  // A damped Mathieu whose only input fades out twice a period: G_c is singular there.
  const std::string singular = (folder.path() / "singular.yaml").string();
  {
    std::ofstream model(singular);
    model << "format: floquet-model/1\nperiod: 3.141592653589793\nA:\n  constant: [[0, 1], [-1, "
             "-0.1]]\n"
             "  harmonics:\n    - {order: 1, cos: [[0, 0], [0.4, 0]]}\n"
             "B:\n  constant: [[0], [0]]\n  harmonics:\n    - {order: 1, cos: [[0], [1]]}\n";
  }
  const std::string synthetic = (examples_dir() / "synthetic-12-state.yaml").string();
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string words;
  };
  const std::vector<Case> cases{
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6", "--modes", "0,1,2,3,4,99", "--out",
        out},
       2,
       "mode 99 does not exist"},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6,-7", "--out", out},
       2,
       "7 exponents requested for 6 inputs"},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-0.5+0.3i", "--out", out},
       2,
       "needs its conjugate"},
      {{"place", synthetic, "--exponents", "-1,-2,x,-4,-5,-6", "--out", out}, 2, "cannot read 'x'"},
      {{"place", (examples_dir() / "markus-yamabe.yaml").string(), "--exponents", "-1", "--out",
        out},
       2,
       "no B matrix"},
      {{"place", singular, "--exponents", "-0.5", "--out", out}, 1, "singular near t ="},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6"}, 2, "--out is required"},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6", "--out", out, "--phases", "many"},
       2,
       "neither 'auto' nor a phase count"},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6", "--out", out, "--phases", "0"},
       2,
       "neither 'auto' nor a phase count"},
      {{"place", synthetic, "--exponents", "-1,-2,-3,-4,-5,-6", "--out", out, "--phases", "64",
        "--grid", "64"},
       2,
       "excludes"}};
  for (const Case& c : cases) {
    const CliRun r = floquet_cli(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << ::testing::PrintToString(c.args) << "\n" << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << ::testing::PrintToString(c.args);
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "gains.json"));
  }
}

TEST(Cli, LinearizeThePendulumGivesTheMathieuExponents) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "pendulum.yaml").string();
  const std::string report = (folder.path() / "report.json").string();
  const std::string nonlinear =
      (examples_dir().parent_path() / "nonlinear" / "driven-pendulum.yaml").string();
  const CliRun r = floquet_cli({"linearize", nonlinear, "--phases", "12", "--harmonics", "2",
                                "--out", out, "--report", report});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliRun linear = floquet_cli({"exponents", out, "--json"});
  const CliRun direct =
      floquet_cli({"exponents", (examples_dir() / "mathieu-unstable.yaml").string(), "--json"});
  ASSERT_EQ(linear.exit_code, 0) << linear.err;
  EXPECT_NEAR(first_exponent_real(linear.out), first_exponent_real(direct.out), 1e-9);
  const std::string json = slurp(report);
  for (const char* key : {"\"steady_state\": ", "\"residual\": ", "\"A_mean\": ", "\"A_rms\": ",
                          "\"A_fit_residual\": ", "\"aliasing_change\": "})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(json.find("\"jacobian\": \"central\""), std::string::npos) << json;
  EXPECT_NE(slurp(out).find("inputs: [\"u\"]"), std::string::npos);
}

TEST(Cli, LinearizeWithTheAveragedPerturbationJacobian) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "pendulum.yaml").string();
  const std::string report = (folder.path() / "report.json").string();
  const std::string nonlinear =
      (examples_dir().parent_path() / "nonlinear" / "driven-pendulum.yaml").string();
  const CliRun r =
      floquet_cli({"linearize", nonlinear, "--phases", "12", "--harmonics", "2", "--jacobian",
                   "averaged-perturbation", "--out", out, "--report", report});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"jacobian\": \"averaged-perturbation\""), std::string::npos) << json;
  EXPECT_EQ(json.find("\"method\""), std::string::npos) << json;
}

TEST(Cli, LinearizeBadInputExitsNonZeroAndLeavesNoFile) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "model.yaml").string();
  const auto bad = [](const char* name) {
    return (std::filesystem::path(FLOQUET_TEST_DATA_DIR) / "bad_nonlinear" / name).string();
  };
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string words;
  };
  const std::vector<Case> cases{
      {{"linearize", bad("unknown-symbol.yaml"), "--out", out},
       2,
       "equations.omega: in \"-sin(theta) + zeta\""},
      {{"linearize", bad("division-by-zero.yaml"), "--out", out},
       2,
       "\"1/theta\" is not finite at the guess"},
      {{"linearize", bad("missing-equation.yaml"), "--out", out},
       2,
       "no equation for state 'omega'"},
      {{"linearize", bad("drift-not-marked.yaml"), "--out", out}, 1, "linearize: shooting"},
      {{"linearize", bad("unknown-symbol.yaml"), "--out", out, "--jacobian", "forward"},
       2,
       "--jacobian"},
      // The Jacobian option was `--method central|thesis` before; --method is the step rule.
      {{"linearize", bad("unknown-symbol.yaml"), "--out", out, "--method", "central"},
       2,
       "--method"},
      {{"linearize", bad("unknown-symbol.yaml"), "--out", out, "--jacobian", "thesis"},
       2,
       "--jacobian"},
      {{"linearize", (examples_dir() / "damped-mathieu.yaml").string(), "--out", out},
       2,
       "floquet-nonlinear/1"}};
  for (const Case& c : cases) {
    const CliRun r = floquet_cli(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << ::testing::PrintToString(c.args) << "\n" << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << ::testing::PrintToString(c.args);
  }
}

// The 8-byte PNG signature.
bool has_png_signature(const std::string& bytes) {
  return bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(Cli, ExponentsPlotWritesAPngAndKeepsStdout) {
  TemporaryFolder folder;
  const std::string model = (examples_dir() / "damped-mathieu.yaml").string();
  const std::string png = (folder.path() / "multipliers.png").string();
  const CliRun plain = floquet_cli({"exponents", model, "--json"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliRun r = floquet_cli({"exponents", model, "--json", "--plot", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, plain.out);  // --plot adds nothing to standard output
  EXPECT_EQ(r.err, "");
  const std::string bytes = slurp(png);
  EXPECT_TRUE(has_png_signature(bytes));
  EXPECT_GT(bytes.size(), 10000u);
  // Nothing else in the folder: no temporary file left beside the PNG.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder.path()))
    ++files;
  EXPECT_EQ(files, 1);

  const CliRun table = floquet_cli({"exponents", model, "--plot", png});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("stability: stable"), std::string::npos) << table.out;
}

TEST(Cli, ExponentsPlotIntoAMissingFolderLeavesNothing) {
  TemporaryFolder folder;
  const std::string model = (examples_dir() / "damped-mathieu.yaml").string();
  const std::string png = (folder.path() / "missing" / "multipliers.png").string();
  const CliRun r = floquet_cli({"exponents", model, "--plot", png});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
  // A folder as the PNG path is bad input too.
  const CliRun into_folder = floquet_cli({"exponents", model, "--plot", folder.path().string()});
  EXPECT_EQ(into_folder.exit_code, 2) << into_folder.err;
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(Cli, HelpExitsZero) {
  const CliRun r = floquet_cli({"exponents", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--steps"), std::string::npos);
}

}  // namespace

namespace {

// A --json output without its "model" line (the only line naming the file's model).
std::string without_model_name(const std::string& json) {
  return std::regex_replace(json, std::regex("\"model\": \"[^\"]*\""), "\"model\": \"\"");
}

}  // namespace

TEST(Cli, SetGivesTheOutputOfTheEquivalentPlainFile) {
  const std::string chart = (examples_dir() / "mathieu-chart.yaml").string();
  // mathieu-stable.yaml is the Mathieu equation at (a, q) = (2.5, 0.5) written out by hand.
  const CliRun set =
      floquet_cli({"exponents", chart, "--set", "a=2.5", "--set", "q=0.5", "--json"});
  const CliRun plain =
      floquet_cli({"exponents", (examples_dir() / "mathieu-stable.yaml").string(), "--json"});
  ASSERT_EQ(set.exit_code, 0) << set.err;
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(without_model_name(set.out), without_model_name(plain.out));
  const CliRun defaults = floquet_cli({"exponents", chart, "--json"});
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_NE(defaults.out, set.out);
  // The defaults (a, q) = (1, 0.2) written out by hand.
  TemporaryFolder folder;
  const std::filesystem::path by_hand = folder.path() / "mathieu-1-0.2.yaml";
  std::ofstream(by_hand) << "format: floquet-model/1\nname: mathieu-chart\nomega: 2\n"
                            "A:\n  constant: [[0, 1], [-1, 0]]\n  harmonics:\n"
                            "    - order: 1\n      cos: [[0, 0], [0.4, 0]]\n";
  const CliRun hand = floquet_cli({"exponents", by_hand.string(), "--json"});
  ASSERT_EQ(hand.exit_code, 0) << hand.err;
  EXPECT_EQ(defaults.out, hand.out);
}

TEST(Cli, FactorsAndPlaceAcceptSet) {
  TemporaryFolder folder;
  const std::string chart = (examples_dir() / "mathieu-chart.yaml").string();
  const std::string out = (folder.path() / "f.json").string();
  const CliRun factors = floquet_cli({"factors", chart, "--set", "q=0.1", "--out", out});
  EXPECT_EQ(factors.exit_code, 0) << factors.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  // place reads the model (with --set) before it looks for B.
  const CliRun place = floquet_cli({"place", chart, "--set", "q=0.1", "--exponents", "-1", "--out",
                                    (folder.path() / "g.csv").string()});
  EXPECT_EQ(place.exit_code, 2);
  EXPECT_NE(place.err.find("no B matrix"), std::string::npos) << place.err;
}

TEST(Cli, EverySetErrorExitsTwoWithOneLine) {
  const std::string chart = (examples_dir() / "mathieu-chart.yaml").string();
  const std::string plain = (examples_dir() / "damped-mathieu.yaml").string();
  struct Case {
    std::string command, model, setting, words;
  };
  for (const Case& c : std::vector<Case>{
           {"exponents", plain, "a=1", "the model has no parameters"},
           {"exponents", chart, "x=1", "unknown parameter 'x' (known: a, q)"},
           {"exponents", chart, "q", "expected NAME=VALUE, got 'q'"},
           {"exponents", chart, "=1", "expected NAME=VALUE"},
           {"exponents", chart, "q=abc", "is not a number"},
           {"exponents", chart, "q=inf", "must be finite"},
           {"exponents", chart, "q=nan", "must be finite"},
           {"factors", plain, "a=1", "the model has no parameters"},
           {"factors", chart, "x=1", "unknown parameter"},
           {"place", chart, "q=1e999", "is not a number"},
       }) {
    SCOPED_TRACE(c.command + " --set " + c.setting);
    std::vector<std::string> args{c.command, c.model, "--set", c.setting};
    if (c.command == "factors") args.insert(args.end(), {"--out", "/tmp/never-written.json"});
    if (c.command == "place")
      args.insert(args.end(), {"--exponents", "-1", "--out", "/tmp/never-written.csv"});
    const CliRun r = floquet_cli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("floquet: error: " + c.model + ": --set: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
  }
}
