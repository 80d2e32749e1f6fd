// `floquet chart`: the CSV, determinism over threads and MPI ranks, the scipy cross-check of the
// Mathieu chart, the plot, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using floquet::testing::CliRun;
using floquet::testing::run_cli;
using floquet::testing::slurp;
using floquet::testing::TemporaryFolder;

const std::string model = std::string(FLOQUET_EXAMPLES_DIR) + "/mathieu-chart.yaml";

CliRun floquet_cli(const std::vector<std::string>& args) {
  return run_cli(FLOQUET_CLI, args);
}

TEST(ChartCli, WritesTheDocumentedCsvIdenticalForEveryThreadCount) {
  TemporaryFolder folder;
  const std::string one = (folder.path() / "one.csv").string();
  const std::string two = (folder.path() / "two.csv").string();
  const std::vector<std::string> grid{"--vary", "a=-0.5:4:10", "--vary", "q=0:1.5:6"};
  std::vector<std::string> args{"chart", model};
  args.insert(args.end(), grid.begin(), grid.end());
  std::vector<std::string> a1 = args, a2 = args;
  a1.insert(a1.end(), {"--threads", "1", "--out", one});
  a2.insert(a2.end(), {"--threads", "2", "--out", two});
  const CliRun r1 = floquet_cli(a1), r2 = floquet_cli(a2);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string csv = slurp(one);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "a,q,max_real_exponent,spectral_radius,stability,steps,error_estimate");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 61);
  EXPECT_EQ(slurp(two), csv);
  EXPECT_NE(r1.out.find("60 points (10 x 6)"), std::string::npos) << r1.out;
}

TEST(ChartCli, MpiRunGivesTheSameBytes) {
  const std::string mpirun = FLOQUET_MPIRUN;
  if (mpirun.empty() || !std::filesystem::exists(mpirun))
    GTEST_SKIP() << "mpirun is not installed (openmpi-bin): the MPI chart is not tested";
  TemporaryFolder folder;
  const std::string threaded = (folder.path() / "threaded.csv").string();
  const std::string ranks = (folder.path() / "ranks.csv").string();
  const CliRun t =
      floquet_cli({"chart", model, "--vary", "a=0:6:13", "--vary", "q=0:2:5", "--out", threaded});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  // As root (CI) OpenMPI needs the two variables; --oversubscribe allows 2 ranks on any machine.
  // OpenMPI's own plugins leak at MPI_Finalize, so a sanitizer build checks no leaks in this run
  // (ASAN_OPTIONS is ignored by a normal build).
  const CliRun m =
      run_cli("/usr/bin/env", {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                               "ASAN_OPTIONS=detect_leaks=0", mpirun, "--oversubscribe", "-np", "2",
                               FLOQUET_CLI, "chart", model, "--vary", "a=0:6:13", "--vary",
                               "q=0:2:5", "--threads", "1", "--out", ranks});
  ASSERT_EQ(m.exit_code, 0) << m.out << m.err;
  EXPECT_EQ(slurp(ranks), slurp(threaded));
}

TEST(ChartCli, MathieuChartAgreesWithScipyCharacteristicValues) {
  TemporaryFolder folder;
  const std::string csv = (folder.path() / "mathieu.csv").string();
  const CliRun r =
      floquet_cli({"chart", model, "--vary", "a=-1:10:45", "--vary", "q=0:4:21", "--out", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliRun check = run_cli("/usr/bin/python3", {FLOQUET_CHECK_MATHIEU, csv});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(ChartCli, PlotIsWritten) {
  TemporaryFolder folder;
  const std::string csv = (folder.path() / "c.csv").string();
  const std::string png = (folder.path() / "c.png").string();
  const CliRun r = floquet_cli(
      {"chart", model, "--vary", "a=0:5:21", "--vary", "q=0:2:11", "--out", csv, "--plot", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string image = slurp(png);
  ASSERT_GT(image.size(), 10000u);
  EXPECT_EQ(image.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // A 1-D chart: a line plot.
  const CliRun line = floquet_cli(
      {"chart", model, "--vary", "a=0:5:30", "--set", "q=0.8", "--out", csv, "--plot", png});
  ASSERT_EQ(line.exit_code, 0) << line.err;
  EXPECT_GT(slurp(png).size(), 10000u);
}

TEST(ChartCli, BadInputExitsTwoWithOneLineAndNoOutput) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "never.csv").string();
  const std::vector<std::vector<std::string>> cases{
      {"--vary", "a=0:1"},
      {"--vary", "a=0:1:x"},
      {"--vary", "a=0:1:2.5"},
      {"--vary", "zz=0:1:3"},
      {"--vary", "a=0:nan:3"},
      {"--vary", "a=0:1:3", "--vary", "a=0:1:3"},
      {"--vary", "a=0:1:3", "--set", "nope=1"},
      {"--vary", "a=0:1:3", "--set", "q"},
      {"--vary", "a=0:1:3", "--tol", "-1"},
      {"--vary", "a=0:1:3", "--tol", "abc"},
      {"--vary", "a=0:1:3", "--max-steps", "0"},
      {"--vary", "a=0:1:3", "--threads", "-1"},
  };
  for (const auto& extra : cases) {
    std::vector<std::string> args{"chart", model};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", out});
    const CliRun r = floquet_cli(args);
    std::string joined;
    for (const auto& e : extra)
      joined += e + " ";
    EXPECT_EQ(r.exit_code, 2) << joined << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << r.err;
    EXPECT_EQ(r.err.rfind("floquet: error: ", 0), 0u) << joined << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << joined;
  }
  // A model without parameters cannot be charted.
  const CliRun plain = floquet_cli({"chart", std::string(FLOQUET_EXAMPLES_DIR) + "/meissner.yaml",
                                    "--vary", "a=0:1:3", "--out", out});
  EXPECT_EQ(plain.exit_code, 2) << plain.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
