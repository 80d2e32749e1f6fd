// `floquet exponents --leading K` and the automatic sparse route, end to end on generated models
// with exactly known exponents (make_sparse_model).
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using floquet::testing::CliRun;
using floquet::testing::run_cli;
using floquet::testing::TemporaryFolder;

// The complex list under "key" in a JSON text ([[re, im], ...]).
std::vector<std::complex<double>> complex_list(const std::string& json, const std::string& key) {
  std::vector<std::complex<double>> values;
  const auto start = json.find("\"" + key + "\": [");
  if (start == std::string::npos) return values;
  const auto stop = json.find("]]", start);
  const std::string list = json.substr(start, stop - start + 2);
  const std::regex pair("\\[([-+0-9.eE]+), ([-+0-9.eE]+)\\]");
  for (std::sregex_iterator it(list.begin(), list.end(), pair), end; it != end; ++it)
    values.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return values;
}

// A generated model in a temporary folder.
struct GeneratedModel {
  TemporaryFolder folder;
  std::string model, exact;
  explicit GeneratedModel(int n) {
    const CliRun made = run_cli(MAKE_SPARSE_MODEL, {std::to_string(n), folder.path().string()});
    EXPECT_EQ(made.exit_code, 0) << made.err;
    model = (folder.path() / "model.yaml").string();
    exact = floquet::testing::slurp(folder.path() / "exact.json");
  }
};

TEST(SparseCli, LeadingExponentsMatchTheExactOnesWithTheDocumentedKeys) {
  const GeneratedModel g(3000);
  const CliRun r = run_cli(FLOQUET_CLI, {"exponents", g.model, "--leading", "6", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"n\": 3000", "\"leading\": 6", "\"method\": \"sparse-cf4-arnoldi\"",
                          "\"converged\": true", "\"converged_values\": [", "\"error_estimate\": ",
                          "\"multipliers\": ", "\"absolute_errors\": ", "\"residuals\": "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  std::string flags = r.out.substr(r.out.find("\"converged_values\""));
  flags = flags.substr(0, flags.find(']'));
  EXPECT_EQ(flags.find("false"), std::string::npos) << flags;
  int trues = 0;
  for (auto at = flags.find("true"); at != std::string::npos; at = flags.find("true", at + 1))
    ++trues;
  EXPECT_EQ(trues, 6) << flags;
  const auto got = complex_list(r.out, "exponents");
  const auto exact = complex_list(g.exact, "exponents");
  ASSERT_EQ(got.size(), 6u) << r.out;
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_LT(std::abs(got[i] - exact[i]), 1e-8 * std::abs(exact[i])) << i;
}

TEST(SparseCli, ModelsAboveTwoThousandStatesTakeTheSparseRouteAndSaySo) {
  const GeneratedModel g(2400);
  const CliRun r = run_cli(FLOQUET_CLI, {"exponents", g.model});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("n = 2400: the 10 leading exponents by the sparse route"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("leading 10"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-0.1 + 0.4i"), std::string::npos) << r.out;
}

TEST(SparseCli, BadRequestsAndFilesExitTwoWithOneLineAndNoOutput) {
  const GeneratedModel g(200);
  const std::vector<std::vector<std::string>> requests = {
      {"exponents", g.model, "--leading", "150"},  // more than n/2
      {"exponents", g.model, "--leading", "4", "--plot", "x.png"},
      {"exponents", g.model, "--leading", "4", "--method", "magnus4"},
      {"exponents", g.model, "--leading", "4", "--set", "a=1"}};
  for (const auto& request : requests) {
    const CliRun r = run_cli(FLOQUET_CLI, request);
    EXPECT_EQ(r.exit_code, 2) << request[3] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("floquet: error: ", 0), 0u) << r.err;
  }
  // A broken entry in a Matrix Market file: the model file, the key and the .mtx line.
  {
    const auto mtx = g.folder.path() / "C1.mtx";
    std::string text = floquet::testing::slurp(mtx);
    const auto first_entry = text.find('\n', text.find('\n') + 1) + 1;  // after banner and sizes
    text.replace(first_entry, text.find('\n', first_entry) - first_entry, "1 x 2");
    std::ofstream(mtx) << text;
    const CliRun r = run_cli(FLOQUET_CLI, {"exponents", g.model, "--leading", "4"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("A.harmonics[0].cos.matrix-market"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("C1.mtx:3: bad entry '1 x 2'"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// Above 2000 states the route is chosen from the size line, and the sparse reader's own message
// is the one shown (a dense reader would only say the matrix is too large for it).
TEST(SparseCli, ABrokenFileOnTheAutomaticRouteGivesTheSparseReadersMessage) {
  const GeneratedModel g(2400);
  const auto mtx = g.folder.path() / "A0.mtx";
  std::string text = floquet::testing::slurp(mtx);
  text.replace(text.rfind("\n", text.size() - 2) + 1, std::string::npos, "5 5 nan\n");
  std::ofstream(mtx) << text;
  const CliRun r = run_cli(FLOQUET_CLI, {"exponents", g.model});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("A.constant.matrix-market"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("non-finite entry"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// x' = A(t) x with A = diag(−1e6, −1 + cos t), P = 2π: exponents −1e6 and −1 exactly. P·‖A‖₁ is
// 6e6, so the implicit route is chosen without being asked, and the leading exponent is exact.
TEST(SparseCli, AStiffModelTakesTheImplicitRouteAndSaysSo) {
  TemporaryFolder folder;
  const auto model = folder.path() / "stiff.yaml";
  std::ofstream(model) << "format: floquet-model/1\nname: stiff\nperiod: 6.283185307179586\n"
                          "A:\n  constant: [[-1e6, 0], [0, -1]]\n  harmonics:\n"
                          "    - {order: 1, cos: [[0, 0], [0, 1]], sin: [[0, 0], [0, 0]]}\n";
  const CliRun r = run_cli(FLOQUET_CLI, {"exponents", model.string(), "--leading", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"route\": \"implicit\"", "\"method\": \"sparse-radau5-arnoldi\"",
                          "\"stiffness\": ", "\"linear_solves\": ", "\"factorizations\": "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  const auto got = complex_list(r.out, "exponents");
  ASSERT_EQ(got.size(), 1u) << r.out;
  EXPECT_LT(std::abs(got[0] - std::complex<double>(-1.0, 0.0)), 1e-9) << r.out;
  const CliRun table = run_cli(FLOQUET_CLI, {"exponents", model.string(), "--leading", "1"});
  EXPECT_NE(table.out.find("Radau IIA with KLU"), std::string::npos) << table.out;
}

// --method hill on the shipped unstable Mathieu model: both negative real multipliers (exponents
// ±0.0995 + i, on the strip's edge) and the Hill keys.
TEST(SparseCli, HillMethodGivesTheDenseExponentsWithItsKeys) {
  const std::string model = std::string(FLOQUET_EXAMPLES_DIR) + "/mathieu-unstable.yaml";
  const CliRun hill = run_cli(FLOQUET_CLI, {"exponents", model, "--method", "hill", "--json"});
  ASSERT_EQ(hill.exit_code, 0) << hill.err;
  for (const char* key : {"\"method\": \"hill\"", "\"harmonics\": ", "\"shift\": ",
                          "\"rejected\": ", "\"tail_energy\": ", "\"converged\": true"})
    EXPECT_NE(hill.out.find(key), std::string::npos) << key << "\n" << hill.out;
  const CliRun dense = run_cli(FLOQUET_CLI, {"exponents", model, "--json"});
  ASSERT_EQ(dense.exit_code, 0) << dense.err;
  const auto got = complex_list(hill.out, "exponents");
  const auto expected = complex_list(dense.out, "exponents");
  ASSERT_EQ(got.size(), 2u) << hill.out;
  ASSERT_EQ(expected.size(), 2u) << dense.out;
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LT(std::abs(got[i] - expected[i]), 1e-9) << i << "\n" << hill.out << dense.out;
}

TEST(SparseCli, RouteAndHillOptionsOutOfPlaceExitTwo) {
  const std::string examples = FLOQUET_EXAMPLES_DIR;
  const std::vector<std::pair<std::vector<std::string>, std::string>> requests = {
      {{"exponents", examples + "/mathieu-stable.yaml", "--harmonics", "8"}, "--harmonics"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--shift", "0"}, "--shift"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--route", "implicit"}, "--route"},
      {{"exponents", examples + "/meissner.yaml", "--method", "hill"}, "harmonic form"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--method", "hill", "--steps", "8"},
       "--steps"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--leading", "1", "--route", "fast"},
       "--route"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--method", "hill", "--route", "implicit"},
       "--route"},
      {{"exponents", examples + "/mathieu-stable.yaml", "--method", "hill", "--max-steps", "64"},
       "--max-steps"}};
  for (const auto& [request, expected] : requests) {
    const CliRun r = run_cli(FLOQUET_CLI, request);
    EXPECT_EQ(r.exit_code, 2) << request[2] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("floquet: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
