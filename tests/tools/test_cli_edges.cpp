// The floquet CLI's edges: outputs through symlinks, FIFOs, devices and "-", full disks,
// unwritable folders, interruption, equal output paths, number messages, --version and the
// defaults in --help.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using floquet::testing::CliRun;
using floquet::testing::examples_dir;
using floquet::testing::run_cli;
using floquet::testing::slurp;
using floquet::testing::TemporaryFolder;

CliRun floquet_cli(const std::vector<std::string>& args) {
  return run_cli(FLOQUET_CLI, args);
}

std::string mathieu() {
  return (examples_dir() / "mathieu-stable.yaml").string();
}

std::vector<std::string> factors_to(const std::string& out) {
  return {"factors", mathieu(), "--out", out};
}

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

int entry_count(const fs::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder))
    ++n;
  return n;
}

// One line on stderr, "floquet: error: …" containing `part`.
void expect_one_error_line(const CliRun& r, const std::string& part) {
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("floquet: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

TEST(CliEdges, OutputThroughASymlinkKeepsTheLinkAndTheTargetsMode) {
  TemporaryFolder folder;
  const fs::path target = folder.path() / "factors.json", link = folder.path() / "link.json";
  std::ofstream(target) << "{}\n";
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink(target, link);
  const CliRun r = floquet_cli(factors_to(link.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_NE(slurp(target).find("\"periodicity\""), std::string::npos);
  EXPECT_EQ(fs::status(target).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(CliEdges, DashAndDevStdoutWriteToStandardOutputAndTheReportMovesToStderr) {
  const CliRun dash = floquet_cli(factors_to("-"));
  ASSERT_EQ(dash.exit_code, 0) << dash.err;
  EXPECT_EQ(dash.out.rfind("{", 0), 0u) << dash.out;  // the JSON alone
  EXPECT_NE(dash.err.find("factors of"), std::string::npos) << dash.err;
  // /dev/stdout is a device (here the runner's file): written directly, never replaced.
  TemporaryFolder folder;
  const CliRun dev = floquet_cli(factors_to("/dev/stdout"));
  ASSERT_EQ(dev.exit_code, 0) << dev.err;
  EXPECT_NE(dev.out.find("\"periodicity\""), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status("/dev/stdout")) ||
              fs::is_character_file(fs::status("/dev/stdout")));
}

TEST(CliEdges, AFifoIsWrittenDirectly) {
  TemporaryFolder folder;
  const fs::path fifo = folder.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path copy = folder.path() / "copy.json";
  // A reader in the background, started before the writer opens the FIFO.
  const std::string reader = "cat " + floquet::testing::shell_quote(fifo.string()) + " > " +
                             floquet::testing::shell_quote(copy.string()) + " &";
  ASSERT_EQ(std::system(reader.c_str()), 0);
  const CliRun r = floquet_cli(factors_to(fifo.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));
  for (int i = 0; i < 200 && slurp(copy).find('}') == std::string::npos; ++i)
    ::usleep(10000);
  EXPECT_NE(slurp(copy).find("\"periodicity\""), std::string::npos);
}

TEST(CliEdges, AFullDiskFailsWithOneLineAndNoOutput) {
  const CliRun r = floquet_cli(factors_to("/dev/full"));
  EXPECT_NE(r.exit_code, 0);
  expect_one_error_line(r, "/dev/full: write failed: No space left on device");
  EXPECT_EQ(r.out, "");
  // The report on standard output is checked too.
  const CliRun report =
      run_cli("sh", {"-c", std::string(FLOQUET_CLI) + " exponents " +
                               floquet::testing::shell_quote(mathieu()) + " > /dev/full"});
  EXPECT_EQ(report.exit_code, 1);
  expect_one_error_line(report, "cannot write to standard output: No space left on device");
}

TEST(CliEdges, AnUnwritableFolderFailsWithOneLineAndLeavesNothing) {
  const CliRun proc = floquet_cli(factors_to("/proc/floquet-test.json"));  // even root cannot
  EXPECT_EQ(proc.exit_code, 2);
  expect_one_error_line(proc, "cannot create a file there");
  if (::geteuid() == 0) return;  // permission bits do not stop root; /proc above did
  TemporaryFolder folder;
  const fs::path locked = folder.path() / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const CliRun r = floquet_cli(factors_to((locked / "f.json").string()));
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "Permission denied");
  EXPECT_EQ(entry_count(locked), 0);
}

TEST(CliEdges, SigintAndSigtermStopARunWithOneLineAndNoOutput) {
  // A chart of 200 x 200 models runs for seconds; the signal comes after 0.3 s.
  for (const std::string signal : {"INT", "TERM"}) {
    TemporaryFolder folder;
    const fs::path out = folder.path() / "chart.csv";
    const CliRun r = run_cli(
        "timeout", {"--preserve-status", "-s", signal, "0.3", FLOQUET_CLI, "chart",
                    (examples_dir() / "mathieu-chart.yaml").string(), "--vary", "a=-1:5:200",
                    "--vary", "q=0:5:200", "--threads", "1", "--out", out.string()});
    EXPECT_EQ(r.exit_code, signal == "INT" ? 130 : 143) << r.err;
    EXPECT_EQ(r.err, "floquet: error: interrupted by SIG" + signal + "\n");
    EXPECT_EQ(entry_count(folder.path()), 0);
  }
}

TEST(CliEdges, EqualOutputPathsAreRefusedBeforeTheWork) {
  TemporaryFolder folder;
  const std::string same = (folder.path() / "lin.yaml").string();
  const CliRun r = floquet_cli(
      {"linearize",
       (examples_dir() / "../nonlinear/driven-pendulum.yaml").lexically_normal().string(), "--out",
       same, "--report", same});
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--out/--report: both name the same file");
  EXPECT_EQ(entry_count(folder.path()), 0);
}

TEST(CliEdges, NumbersInMessagesAreReadable) {
  const CliRun huge = floquet_cli({"place", (examples_dir() / "damped-mathieu.yaml").string(),
                                   "--exponents", "-1e400", "--out", "/dev/null"});
  EXPECT_EQ(huge.exit_code, 2);
  expect_one_error_line(huge, "--exponents: -1e400 is out of range");
  const CliRun word = floquet_cli({"exponents", mathieu(), "--tol", "abc"});
  EXPECT_EQ(word.exit_code, 2);
  expect_one_error_line(word, "--tol: 'abc' is not a number");
  const CliRun negative = floquet_cli({"exponents", mathieu(), "--tol", "-5"});
  EXPECT_EQ(negative.exit_code, 2);
  expect_one_error_line(negative, "--tol: -5 is out of range: must be > 0");
  const CliRun fraction = floquet_cli({"exponents", mathieu(), "--steps", "2.5"});
  EXPECT_EQ(fraction.exit_code, 2);
  expect_one_error_line(fraction, "--steps: 2.5 is not a whole number");
  for (const CliRun* r : {&huge, &word, &negative, &fraction})
    EXPECT_LT(r->err.size(), 200u) << r->err;  // no 310-digit bounds
}

TEST(CliEdges, VersionAndDefaultsInHelp) {
  const CliRun version = floquet_cli({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("floquet ", 0), 0u) << version.out;
  const CliRun help = floquet_cli({"exponents", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("=1e-10"), std::string::npos) << help.out;    // --tol
  EXPECT_NE(help.out.find("=magnus6"), std::string::npos) << help.out;  // --method
  EXPECT_NE(help.out.find("=65536"), std::string::npos) << help.out;    // --max-steps
}

}  // namespace

namespace {

TEST(CliEdges, MakeSyntheticModelsTakesHelpAndVersionAsOptionsNotFolders) {
  TemporaryFolder folder;
  const std::string program = MAKE_SYNTHETIC_MODELS;
  const CliRun help =
      run_cli("sh", {"-c", "cd " + floquet::testing::shell_quote(folder.path().string()) + " && " +
                               program + " --help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: make_synthetic_models OUT_FOLDER"), std::string::npos);
  EXPECT_EQ(entry_count(folder.path()), 0);  // no folder named --help
  const CliRun version = run_cli(program, {"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("make_synthetic_models ", 0), 0u) << version.out;
  const CliRun unknown = run_cli(program, {"--frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
}

}  // namespace

namespace {

TEST(CliEdges, TheMarginalBandIsAnOption) {
  const std::string damped = (examples_dir() / "damped-mathieu.yaml").string();
  const CliRun by_default = floquet_cli({"exponents", damped});
  ASSERT_EQ(by_default.exit_code, 0) << by_default.err;
  EXPECT_NE(by_default.out.find("stability: stable"), std::string::npos) << by_default.out;
  // A band as wide as the largest exponent makes every exponent marginal.
  const CliRun wide = floquet_cli({"exponents", damped, "--marginal-tol", "1"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  EXPECT_NE(wide.out.find("stability: marginal"), std::string::npos) << wide.out;
}

}  // namespace

namespace {

TEST(CliEdges, PlaceOnADoubleIntegratorGivesOneReasonAndAHint) {
  TemporaryFolder folder;
  const fs::path model = folder.path() / "double-integrator.yaml";
  std::ofstream(model) << "format: floquet-model/1\nname: double-integrator\nperiod: 1\n"
                          "A: {constant: [[0, 1], [0, 0]]}\nB: [[0], [1]]\n";
  const CliRun r = floquet_cli({"place", model.string(), "--exponents", "-1", "--out",
                                (folder.path() / "gains.csv").string()});
  EXPECT_EQ(r.exit_code, 1);
  expect_one_error_line(r, "monodromy nearly defective (eigenvector condition");
  EXPECT_NE(r.err.find("use LQR instead (periodic_lqr, 'floquet lqr')"), std::string::npos);
  // The diagnosis once came twice in the line.
  EXPECT_EQ(r.err.find("defective"), r.err.rfind("defective")) << r.err;
  EXPECT_FALSE(fs::exists(folder.path() / "gains.csv"));
}

}  // namespace

namespace {

std::string van_der_pol() {
  return (examples_dir().parent_path() / "nonlinear" / "forced-van-der-pol.yaml").string();
}

// The first exponent's real part of `floquet exponents MODEL --json`.
double first_exponent(const std::string& model) {
  const CliRun r = floquet_cli({"exponents", model, "--json"});
  const auto at = r.out.find("\"exponents\": [");
  if (r.exit_code != 0 || at == std::string::npos) return std::nan("");
  const auto open = r.out.find('[', r.out.find('[', at) + 1);
  return std::stod(r.out.substr(open + 1));
}

// The forced van der Pol case of issue 16: 24 phases and 4 harmonics fit A(t) with a residual of
// about 0.2 and an exponent off by 3e-4; the default run now raises both until the residual meets
// --fit-tol and agrees with an explicit 256-phase, 100-harmonic run.
TEST(CliEdges, LinearizeRaisesPhasesAndHarmonicsUntilTheFitMeetsTheTolerance) {
  TemporaryFolder folder;
  const std::string automatic = (folder.path() / "auto.yaml").string();
  const std::string report = (folder.path() / "auto.json").string();
  const CliRun r =
      floquet_cli({"linearize", van_der_pol(), "--out", automatic, "--report", report});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("doubling phases and harmonics"), std::string::npos) << r.err;
  const std::string json = slurp(report);
  EXPECT_EQ(json.find("\"phases\": 24,"), std::string::npos) << json;  // raised
  const auto residual_at = json.find("\"A_fit_residual\": ");
  ASSERT_NE(residual_at, std::string::npos);
  EXPECT_LE(std::stod(json.substr(residual_at + 18)), 1e-3);

  const std::string reference = (folder.path() / "reference.yaml").string();
  const CliRun fine = floquet_cli(
      {"linearize", van_der_pol(), "--out", reference, "--phases", "256", "--harmonics", "100"});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const double exponent = first_exponent(automatic), exact = first_exponent(reference);
  EXPECT_NEAR(exponent, exact, 1e-5);

  // Capped below what the fit needs: one line, exit 1, no file.
  const std::string capped = (folder.path() / "capped.yaml").string();
  const CliRun fail =
      floquet_cli({"linearize", van_der_pol(), "--out", capped, "--max-phases", "24"});
  EXPECT_EQ(fail.exit_code, 1);
  EXPECT_NE(fail.err.find("floquet: error: numerical failure: linearize: the fit residual"),
            std::string::npos)
      << fail.err;
  EXPECT_FALSE(fs::exists(capped));
}

}  // namespace

namespace {

TEST(CliEdges, AFixedStepCountHasACap) {
  const CliRun r = floquet_cli({"exponents", mathieu(), "--steps", "100000000"});
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--steps: 100000000 is out of range: must be from 0 to 4194304");
}

}  // namespace
