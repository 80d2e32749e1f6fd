// End-to-end tests of the aqua CLI: exit codes, JSON keys, no partial output on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "floquet/model_file.hpp"
#include "gain_table_check.hpp"

namespace {

using floquet::testing::CliRun;
using floquet::testing::run_cli;
using floquet::testing::slurp;
using floquet::testing::TemporaryFolder;

CliRun aqua_cli(const std::vector<std::string>& args) {
  return run_cli(AQUA_CLI, args);
}

double json_number(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": *(-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, pattern)) throw std::runtime_error("no key " + key);
  return std::stod(m[1]);
}

TEST(AquaCli, SimulateWritesTrajectoryAndJsonSummary) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "traj.csv").string();
  const CliRun r = aqua_cli({"simulate", "--params", std::string(AQUA_EXAMPLES_DIR) + "/aqua.yaml",
                             "--amplitude-deg", "22.92", "--period", "0.5", "--duration", "10",
                             "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double speed = json_number(r.out, "mean_speed");
  EXPECT_GT(speed, 0.3);
  EXPECT_LT(speed, 0.6);
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.rfind("t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1001);
  // Plain text summary names the mean steady speed.
  const CliRun text =
      aqua_cli({"simulate", "--amplitude-deg", "22.92", "--period", "0.5", "--duration", "3"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("mean steady speed"), std::string::npos);
}

TEST(AquaCli, ThrustAndReverseJson) {
  const CliRun t = aqua_cli({"thrust", "--amplitude-deg", "40.6", "--period", "1.0", "--json"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NEAR(json_number(t.out, "mean_thrust"), 0.130, 0.01);
  EXPECT_NEAR(json_number(t.out, "law_thrust"), 0.1784, 1e-3);
  const CliRun s =
      aqua_cli({"thrust", "--amplitude-deg", "25", "--period", "0.4", "--speed", "0.5"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const CliRun r = aqua_cli({"reverse", "--force", "2,0,0,0,0,0", "--speed", "0.3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, "allocation_residual"), 0.0, 1e-12);
  EXPECT_NE(r.out.find("\"status\": \"optimal\""), std::string::npos);
  EXPECT_NE(r.out.find("\"thrust_model\": \"force-map\""), std::string::npos);
  const CliRun thrust_map = aqua_cli({"reverse", "--force", "2,0,0,0,0,0", "--speed", "0.3",
                                      "--reverse-model", "thrust-map", "--json"});
  ASSERT_EQ(thrust_map.exit_code, 0) << thrust_map.err;
  EXPECT_NE(thrust_map.out.find("\"thrust_model\": \"forward-model-map\""), std::string::npos);
  const CliRun law =
      aqua_cli({"reverse", "--force", "2,0,0,0,0,0", "--speed", "0.3", "--thesis-law", "--json"});
  ASSERT_EQ(law.exit_code, 0) << law.err;
  EXPECT_NE(law.out.find("\"thrust_model\": \"thesis-law-2.29\""), std::string::npos);
}

// A roll-moment command through the paddles at 0.455 m/s: on the force map (the default) the
// vehicle rolls at about M_x / (−I_xx A₄₄) = 0.1 / (0.111 × 31.1) = 0.029 rad/s, what the fins'
// damping allows (measured 0.040 over 2–4 s: the hull's roll changes the paddles' incidence);
// on the thrust map (2.27 on the thrust line) the paddles turn across the stream and the same
// command realises about 30 times the moment (measured 1.06 rad/s).
TEST(AquaCli, ForceCommandsGoThroughTheForceMapByDefault) {
  const std::vector<std::string> roll = {
      "simulate", "--force", "1.09,0,0,0.1,0,0", "--initial-speed", "0.455", "--duration",
      "4",        "--json"};
  const CliRun force_map = aqua_cli(roll);
  ASSERT_EQ(force_map.exit_code, 0) << force_map.err;
  std::vector<std::string> on_thrust_map = roll;
  on_thrust_map.insert(on_thrust_map.end(), {"--reverse-model", "thrust-map"});
  const CliRun thrust_map = aqua_cli(on_thrust_map);
  ASSERT_EQ(thrust_map.exit_code, 0) << thrust_map.err;
  const auto roll_rate = [](const std::string& out) {
    const std::size_t at = out.find("\"mean_velocity\": [");
    std::istringstream in(out.substr(out.find('[', at) + 1));
    double value = 0.0;
    char comma = 0;
    for (int i = 0; i < 4; ++i)
      in >> value >> comma;  // u, v, w, then p
    return value;
  };
  const double p_force_map = roll_rate(force_map.out), p_thrust_map = roll_rate(thrust_map.out);
  std::printf("roll rate under M_x = 0.1 N m: force map %.4f rad/s, thrust map %.4f rad/s\n",
              p_force_map, p_thrust_map);
  EXPECT_GT(p_force_map, 0.029 / 2);
  EXPECT_LT(p_force_map, 0.029 * 2);
  EXPECT_GT(p_thrust_map, 10 * 0.029);
  const CliRun both = aqua_cli({"simulate", "--force", "1,0,0,0,0,0", "--thesis-law",
                                "--reverse-model", "thrust-map", "--duration", "1"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("give at most one"), std::string::npos) << both.err;
  const CliRun unknown = aqua_cli({"reverse", "--force", "1,0,0,0,0,0", "--reverse-model", "law"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--reverse-model"), std::string::npos) << unknown.err;
}

// --miac-law picks the law: on the ideal-force body over 1 s the paddle loop (about the trim,
// surge row) and the thesis's (4.5) (absolute, all six rows) command different forces; the
// default is the paddle loop.
TEST(AquaCli, MiacLawSelectsTheControlLaw) {
  const std::vector<std::string> run = {"control",    "--controller",  "miac",
                                        "--maneuver", "surge-step",    "--duration",
                                        "1",          "--ideal-force", "--json"};
  const auto max_force = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = aqua_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json_number(r.out, "max_force");
  };
  const double by_default = max_force({}), paddles = max_force({"--miac-law", "paddles"}),
               thesis = max_force({"--miac-law", "thesis"});
  EXPECT_EQ(by_default, paddles);
  EXPECT_GT(std::abs(thesis - paddles), 1e-3 * paddles) << thesis << " " << paddles;
}

// Ideal-force mode: the force reaches the body unchanged; 1.5 N against X_u² = −4.2 N s²/m² tends
// to √(1.5/4.2) = 0.5976 m/s (u = U∞ tanh(t/τ), τ = 11.2 s: 0.5967 m/s averaged over 15–30 s).
TEST(AquaCli, IdealForceAppliesTheForceDirectly) {
  const CliRun r = aqua_cli({"simulate", "--force", "1.5,0,0,0,0,0", "--ideal-force", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, "mean_speed"), 0.5967, 2e-3);
  EXPECT_NE(r.out.find("\"mean_force\": [1.5, 0, 0, 0, 0, 0]"), std::string::npos) << r.out;
  const CliRun bad =
      aqua_cli({"simulate", "--amplitude-deg", "20", "--period", "0.5", "--ideal-force"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("needs --force"), std::string::npos) << bad.err;
}

TEST(AquaCli, BadInputExitsTwoWithOneLineAndNoOutputFile) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "traj.csv").string();
  const std::string bad_params = (folder.path() / "bad.yaml").string();
  std::ofstream(bad_params) << "format: aqua-vehicle/1\nbody:\n  mass: -1\n";
  const std::string unknown = (folder.path() / "unknown.yaml").string();
  std::ofstream(unknown) << "format: aqua-vehicle/1\npaddle:\n  lenght: 0.2\n";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"simulate", "--amplitude-deg", "200", "--period", "0.5", "--out", out}, "amplitude"},
      {{"simulate", "--amplitude-deg", "20", "--period", "0.05", "--out", out}, "period"},
      {{"simulate", "--amplitude-deg", "20", "--period", "-1", "--out", out}, "period"},
      {{"simulate", "--amplitude-deg", "20", "--period", "0.5", "--duration", "0", "--out", out},
       "duration"},
      {{"simulate", "--params", bad_params, "--amplitude-deg", "20", "--period", "0.5", "--out",
        out},
       "body.mass"},
      {{"simulate", "--params", unknown, "--amplitude-deg", "20", "--period", "0.5", "--out", out},
       "unknown key"},
      {{"simulate", "--force", "300,0,0,0,0,0", "--out", out}, "cannot produce"},
      {{"simulate", "--amplitude-deg", "20", "--period", "0.5", "--offset-deg", "90,90", "--out",
        out},
       "--offset-deg"},
      {{"thrust", "--amplitude-deg", "nan", "--period", "0.5"}, ""},
      {{"thrust", "--amplitude-deg", "20", "--period", "5"}, "period"},
      {{"reverse", "--force", "100,0,0,0,0,0"}, "cannot produce"},
      {{"reverse", "--force", "1,2,3"}, "six values"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun r = aqua_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "partial output for " << args[1];
  }
  EXPECT_EQ(aqua_cli({"reverse", "--force", "100,0,0,0,0,0", "--allow-fallback"}).exit_code, 0);
}

TEST(AquaCli, LinearizeAndGainsRejectBadInputWithOneLineAndNoFiles) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "lin.yaml").string();
  const std::string gains = (folder.path() / "gains.csv").string();
  const std::string schedule = (folder.path() / "schedule").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"linearize", "--speed", "-0.5", "--out", out}, "--speed"},
      {{"linearize", "--speed", "0", "--out", out}, "--speed"},
      {{"linearize", "--speed", "0.5", "--phases", "2", "--out", out}, "--phases"},
      {{"linearize", "--out", out}, "--speed"},
      {{"linearize", "--speeds", "0.2:0.5", "--out", schedule}, "--speeds"},
      {{"linearize", "--speeds", "0.2:0.5:2.5", "--out", schedule}, "--speeds"},
      {{"linearize", "--speeds", "-0.2:0.5:3", "--out", schedule}, "--speeds"},
      {{"linearize", "--speeds", "0.2:x:3", "--out", schedule}, "--speeds"},
      {{"linearize", "--speed", "0.8", "--out", out}, "does not reach"},  // beyond A_max at P0
      {{"gains", "--out", gains}, "--linear-model"},
      {{"gains", "--speed", "-1", "--out", gains}, "--speed"},
      {{"gains", "--linear-model", (folder.path() / "missing.yaml").string(), "--out", gains},
       "missing.yaml"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun r = aqua_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << args[2] << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    // One error line, the last; only the trim failure (found after work began) has progress
    // lines before it.
    const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
    EXPECT_EQ(last.rfind("aqua: error: ", 0), 0u) << r.err;
    if (expected != "does not reach") {
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out) || std::filesystem::exists(gains) ||
                 std::filesystem::exists(schedule))
        << "partial output for " << args[1] << " " << args[2];
  }
}

// The acceptance of issue 10: `aqua linearize --speed 0.5` gives a 12-state, 6-input model whose
// integrator exponents are zero; `aqua gains` places the requested exponents, verified by a
// closed-loop monodromy built from the CSV alone (gain_table_check.hpp) to 1e-6.
TEST(AquaCli, LinearizeThenGainsPlaceTheRequestedExponents) {
  TemporaryFolder folder;
  const std::string model_path = (folder.path() / "lin.yaml").string();
  const std::string report = (folder.path() / "lin.json").string();
  const std::string gains = (folder.path() / "gains.csv").string();
  const CliRun lin = aqua_cli({"linearize", "--speed", "0.5", "--phases", "24", "--harmonics", "4",
                               "--out", model_path, "--report", report});
  ASSERT_EQ(lin.exit_code, 0) << lin.err;
  EXPECT_NE(slurp(report).find("\"quoted_entries\""), std::string::npos);
  EXPECT_NEAR(json_number(slurp(report), "mean_speed"), 0.5, 1e-6);
  const floquet::Model model = floquet::load_model(model_path);
  ASSERT_EQ(model.A.rows(), 12);
  ASSERT_TRUE(model.B.has_value());
  ASSERT_EQ(model.B->cols(), 6);
  EXPECT_EQ(model.states.front(), "u");
  EXPECT_EQ(model.inputs.back(), "Mz");

  const CliRun g = aqua_cli({"gains", "--linear-model", model_path, "--out", gains});
  ASSERT_EQ(g.exit_code, 0) << g.err;
  ASSERT_TRUE(std::filesystem::exists(folder.path() / "gains.json"));
  EXPECT_NE(slurp(folder.path() / "gains.json").find("\"requested\""), std::string::npos);

  const Eigen::VectorXcd open = floquet::testing::rk4_exponents(model, {}, 4000);
  const auto K = floquet::testing::gain_table_rows(slurp(gains), 6, 12);
  const Eigen::VectorXcd closed = floquet::testing::rk4_exponents(model, K, 4000);
  // Open loop: six zero exponents (the integrators X, Y, Z, φ, θ, ψ).
  std::vector<std::complex<double>> uncontrolled;
  for (Eigen::Index i = 0; i < open.size(); ++i)
    if (std::abs(open[i]) > 1e-6) uncontrolled.push_back(open[i]);
  ASSERT_EQ(uncontrolled.size(), 6u) << open.transpose();
  // Closed loop: the six requested −1 and the uncontrolled modes unchanged.
  int placed = 0;
  for (Eigen::Index i = 0; i < closed.size(); ++i)
    placed += std::abs(closed[i] - (-1.0)) < 1e-6;
  EXPECT_EQ(placed, 6) << closed.transpose();
  for (const std::complex<double>& e : uncontrolled) {
    double nearest = INFINITY;
    for (Eigen::Index i = 0; i < closed.size(); ++i)
      nearest = std::min(nearest, std::abs(closed[i] - e));
    EXPECT_LT(nearest, 1e-6) << e;
  }
  // The check is sharp: gains 0.1 % off move the placed exponents by more than 1e-6.
  std::vector<Eigen::MatrixXd> scaled = K;
  for (Eigen::MatrixXd& k : scaled)
    k *= 1.001;
  const Eigen::VectorXcd off = floquet::testing::rk4_exponents(model, scaled, 4000);
  int still_placed = 0;
  for (Eigen::Index i = 0; i < off.size(); ++i)
    still_placed += std::abs(off[i] - (-1.0)) < 1e-6;
  EXPECT_LT(still_placed, 6) << off.transpose();
}

TEST(AquaCli, LinearizeSpeedsWritesOneModelPerSpeedAndAnIndex) {
  TemporaryFolder folder;
  const std::string schedule = (folder.path() / "schedule").string();
  const CliRun r = aqua_cli({"linearize", "--speeds", "0.45:0.5:2", "--phases", "12", "--harmonics",
                             "2", "--out", schedule});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string index = slurp(folder.path() / "schedule" / "index.csv");
  EXPECT_EQ(index.rfind(
                "speed,file,amplitude,surge_force,mean_speed,A_fit_residual,aliasing_change\n", 0),
            0u);
  EXPECT_NE(index.find("\n0.45,speed_0.4500.yaml,"), std::string::npos) << index;
  EXPECT_NE(index.find("\n0.5,speed_0.5000.yaml,"), std::string::npos) << index;
  for (const char* file : {"speed_0.4500.yaml", "speed_0.5000.yaml"})
    EXPECT_EQ(floquet::load_model(folder.path() / "schedule" / file).A.rows(), 12);
}

// ---- aqua control and aqua compare-controllers (short runs; ideal-force mode needs no map) ----

// The mean of column `name` over the last `rows` rows of a run CSV.
double mean_of_last_rows(const std::string& csv, const std::string& name, int rows) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  int column = 0;
  for (std::string cell; std::getline(header, cell, ',') && cell != name;)
    ++column;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (int c = 0; c <= column; ++c)
      std::getline(row, cell, ',');
    values.push_back(std::stod(cell));
  }
  double sum = 0.0;
  for (int i = 0; i < rows; ++i)
    sum += values[values.size() - 1 - i];
  return sum / rows;
}

TEST(AquaCli, ControlWritesTheRunCsvAndTheMetricsAsJson) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "run.csv").string();
  const CliRun r = aqua_cli({"control", "--controller", "mbnl", "--maneuver", "surge-step",
                             "--duration", "2", "--ideal-force", "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"controller\": \"mbnl\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"maneuver\": \"surge-step\""), std::string::npos);
  EXPECT_NE(r.out.find("\"status\": \"converged\""), std::string::npos);
  // The step 0.3 -> 0.5 m/s has not settled within 2 s.
  EXPECT_NE(r.out.find("\"settling_time\": null"), std::string::npos);
  EXPECT_NE(r.out.find("\"recovery_time\": null"), std::string::npos);
  for (const char* key : {"overshoot", "rms_error", "max_force", "max_heading_error"})
    EXPECT_GE(json_number(r.out, key), 0.0) << key;
  EXPECT_NE(r.err.find("aqua: t = 1 s of 2"), std::string::npos) << r.err;
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.rfind("t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,u_d,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 201);
  // final_error is the last paddle period's mean of u − u_d: the CSV's last 0.5 s (51 rows of
  // 10 ms; no ripple in ideal-force mode, so the row mean is that period mean to O(Δt)).
  EXPECT_NEAR(json_number(r.out, "final_error"), mean_of_last_rows(csv, "u", 51) - 0.5, 2e-3);
  // Text mode, a reference file.
  const CliRun text = aqua_cli({"control", "--controller", "pid", "--reference",
                                std::string(AQUA_EXAMPLES_DIR) + "/../references/surge-ramp.csv",
                                "--duration", "2", "--ideal-force"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("pid on reference from"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("settling -"), std::string::npos) << text.out;  // no step
}

// --pid-gains FILE: a file naming a preset as its base flies as the preset, an override moves
// the run.
TEST(AquaCli, PidGainsFromAFileOverrideThePreset) {
  TemporaryFolder folder;
  const std::string same = (folder.path() / "same.yaml").string();
  std::ofstream(same) << "format: aqua-pid-gains/1\nbase: simulation\n";
  const std::string stiffer = (folder.path() / "stiffer.yaml").string();
  std::ofstream(stiffer) << "format: aqua-pid-gains/1\nbase: simulation\nKd: {x: 24}\n";
  const auto run = [](const std::string& gains) {
    return aqua_cli({"control", "--controller", "pid", "--maneuver", "surge-step", "--duration",
                     "2", "--ideal-force", "--json", "--pid-gains", gains});
  };
  const CliRun preset = run("simulation"), file = run(same), other = run(stiffer);
  ASSERT_EQ(preset.exit_code, 0) << preset.err;
  ASSERT_EQ(file.exit_code, 0) << file.err;
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(json_number(file.out, "rms_error"), json_number(preset.out, "rms_error"));
  // Twice the surge damping gain closes the 0.2 m/s speed error faster.
  EXPECT_LT(json_number(other.out, "rms_error"), 0.9 * json_number(preset.out, "rms_error"));
}

// The full loop: controller, reverse model on the thrust map, paddles.
TEST(AquaCli, ControlThroughThePaddles) {
  const CliRun r = aqua_cli(
      {"control", "--controller", "pid", "--maneuver", "surge-current", "--duration", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("aqua control: pid on hold 0.455 m/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("current: peak deviation"), std::string::npos) << r.out;
}

TEST(AquaCli, ControlAndCompareRejectBadInputWithOneLineAndNoFiles) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "run.csv").string();
  const std::string plot = (folder.path() / "run.png").string();
  const std::string dir = (folder.path() / "runs").string();
  const std::string ragged = (folder.path() / "ragged.csv").string();
  std::ofstream(ragged) << "t,u_d\n0,0.5\n1\n";
  const std::string file = (folder.path() / "file").string();
  std::ofstream(file) << "x";
  const std::string gains = (folder.path() / "gains.yaml").string();
  std::ofstream(gains) << "format: aqua-pid-gains/1\nKd: {x: -12}\n";
  const std::vector<std::string> ideal = {"--duration", "1", "--ideal-force", "--out", out,
                                          "--plot",     plot};
  const auto control = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "control");
    args.insert(args.end(), ideal.begin(), ideal.end());
    return args;
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {control({"--controller", "pid", "--maneuver", "barrel-roll"}), "--maneuver: unknown"},
      {control({"--controller", "pid"}), "exactly one"},
      {control({"--controller", "pid", "--maneuver", "surge-step", "--reference", ragged}),
       "exactly one"},
      {control({"--controller", "pid", "--reference", ragged}), "ragged.csv:3: u_d: expected 2"},
      {control({"--controller", "pid", "--maneuver", "surge-step", "--pid-gains", "table"}),
       "--pid-gains"},
      {control({"--controller", "pid", "--maneuver", "surge-step", "--pid-gains", gains}),
       "gains.yaml:2: Kd.x: must be a finite number >= 0"},
      {control({"--controller", "miac", "--maneuver", "surge-step", "--miac-law", "fast"}),
       "--miac-law"},
      {control({"--controller", "pid", "--maneuver", "surge-step", "--update-interval", "0"}),
       "--update-interval"},
      {control({"--controller", "pid", "--maneuver", "surge-step", "--duration", "-1"}),
       "--duration"},
      {control({"--controller", "lqr", "--maneuver", "surge-step"}), "--controller"},
      {{"control", "--controller", "pid", "--maneuver", "surge-step", "--plot",
        (folder.path() / "missing" / "x.png").string(), "--out", out},
       "--plot"},
      {{"compare-controllers", "--maneuver", "surge-step", "--controllers", "pid,lqr",
        "--ideal-force", "--out-dir", dir},
       "unknown controller 'lqr'"},
      {{"compare-controllers", "--maneuver", "surge-step", "--controllers", "pid,pid",
        "--ideal-force", "--out-dir", dir},
       "twice"},
      {{"compare-controllers", "--maneuver", "surge-step", "--controllers", "pid", "--ideal-force",
        "--out-dir", file},
       "not a folder"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun r = aqua_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << args[2] << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(out)) << "partial output for " << args[2];
    EXPECT_FALSE(std::filesystem::exists(plot)) << "partial output for " << args[2];
    EXPECT_FALSE(std::filesystem::exists(dir)) << "partial output for " << args[2];
  }
}

TEST(AquaCli, CompareControllersTabulatesBesideTheThesis) {
  TemporaryFolder folder;
  const std::string dir = (folder.path() / "runs").string();
  const CliRun r =
      aqua_cli({"compare-controllers", "--maneuver", "surge-step", "--controllers", "pid,mbl,mbnl",
                "--duration", "2", "--ideal-force", "--out-dir", dir, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"controller\": \"pid\""), std::string::npos) << r.out;
  // Table 4-3: PID and MBNL 15 s; MBL is not in the table.
  EXPECT_EQ(json_number(r.out, "thesis_settling_time"), 15.0);
  EXPECT_NE(r.out.find("\"controller\": \"mbl\",\n      \"status\": \"converged\",\n      "
                       "\"failure\": \"\",\n      \"thesis_settling_time\": null"),
            std::string::npos)
      << r.out;
  for (const char* name : {"pid", "mbl", "mbnl"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / (std::string(name) + ".csv")));
  const CliRun text = aqua_cli({"compare-controllers", "--maneuver", "surge-step", "--controllers",
                                "mbnl", "--duration", "2", "--ideal-force"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("thesis (s)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("mbnl"), std::string::npos) << text.out;
}

TEST(AquaCli, ControlAndComparePlotsArePngFiles) {
  TemporaryFolder folder;
  const std::string plot = (folder.path() / "run.png").string();
  const CliRun r = aqua_cli({"control", "--controller", "pid", "--maneuver", "roll-step",
                             "--duration", "2", "--ideal-force", "--plot", plot});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = slurp(plot);
  EXPECT_EQ(png.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
  const std::string overlay = (folder.path() / "compare.png").string();
  const CliRun c = aqua_cli({"compare-controllers", "--maneuver", "pitch-sine", "--controllers",
                             "pid,mbnl", "--duration", "2", "--ideal-force", "--plot", overlay});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(slurp(overlay).rfind("\x89PNG\r\n\x1a\n", 0), 0u);
  // Nothing but the two plots is left in the folder.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()),
                          std::filesystem::directory_iterator{}),
            2);
}

}  // namespace

namespace {

int folder_entries(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder))
    ++n;
  return n;
}

TEST(AquaCli, SigtermStopsALongSimulationWithOneLineAndNoOutput) {
  TemporaryFolder folder;
  const std::string out = (folder.path() / "run.csv").string();
  const CliRun r = run_cli(
      "timeout", {"--preserve-status", "-s", "TERM", "0.3", AQUA_CLI, "simulate", "--amplitude-deg",
                  "40", "--period", "1", "--duration", "8000", "--out", out});
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_EQ(r.err, "aqua: error: interrupted by SIGTERM\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(folder_entries(folder.path()), 0);
}

TEST(AquaCli, AFullDiskFailsWithOneLine) {
  const CliRun r = aqua_cli({"simulate", "--amplitude-deg", "40", "--period", "1", "--duration",
                             "1", "--out", "/dev/full"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.err, "aqua: error: /dev/full: write failed: No space left on device\n");
  EXPECT_EQ(r.out, "");
}

TEST(AquaCli, VersionDefaultsAndReadableNumbers) {
  const CliRun version = aqua_cli({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("aqua ", 0), 0u) << version.out;
  const CliRun help = aqua_cli({"simulate", "--help"});
  EXPECT_NE(help.out.find("=30"), std::string::npos) << help.out;  // --duration
  EXPECT_EQ(help.out.find("=nan"), std::string::npos) << help.out;
  const CliRun negative =
      aqua_cli({"simulate", "--amplitude-deg", "40", "--period", "1", "--duration", "-1"});
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_EQ(negative.err, "aqua: error: duration: must be > 0 (s), got -1\n");
  const CliRun word =
      aqua_cli({"simulate", "--amplitude-deg", "40", "--period", "1", "--duration", "abc"});
  EXPECT_EQ(word.exit_code, 2);
  EXPECT_NE(word.err.find("aqua: error: --duration: 'abc' is not a number"), std::string::npos)
      << word.err;
}

}  // namespace

namespace {

TEST(AquaCli, SimulateWritesAUnitsAndGaitSidecarBesideTheCsv) {
  TemporaryFolder folder;
  const std::filesystem::path csv = folder.path() / "run.csv";
  const CliRun r = aqua_cli({"simulate", "--amplitude-deg", "40", "--period", "0.5", "--duration",
                             "1", "--out", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(csv).rfind("t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,", 0), 0u);  // names unchanged
  const std::string json = slurp(folder.path() / "run.json");
  EXPECT_NE(json.find("\"name\": \"t\",\n      \"unit\": \"s\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\": \"Mz\",\n      \"unit\": \"N m\""), std::string::npos);
  // The commanded gait: A = 40 deg = 0.6981317007977318 rad, P = 0.5 s for every paddle.
  EXPECT_NE(json.find("\"amplitude_rad\": 0.69813170079773"), std::string::npos) << json;
  EXPECT_NE(json.find("\"period_s\": 0.5"), std::string::npos);
  const CliRun help = aqua_cli({"simulate", "--help"});
  EXPECT_NE(help.out.find("psi (rad)"), std::string::npos) << help.out;
}

}  // namespace

namespace {

TEST(AquaCli, DurationAndStepCapsSayWhatTheCapIs) {
  const CliRun r = aqua_cli(
      {"simulate", "--amplitude-deg", "40", "--period", "1", "--duration", "1e9", "--out", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "aqua: error: --duration: 1e+09 s is above the cap of 100000 s; split the run\n");
  EXPECT_EQ(r.out, "");
}

}  // namespace

// `aqua uturn`: one short optimization (one generation of the swarm, no refinement) at D = 3 m,
// its JSON keys and bounds, the table CSV and the paths plot.
TEST(AquaCli, UturnOptimizesWritesTheTableAndPlotsThePaths) {
  TemporaryFolder folder;
  const std::string table = (folder.path() / "table.csv").string(),
                    plot = (folder.path() / "paths.png").string();
  const CliRun r =
      aqua_cli({"uturn", "--distance", "3", "--max-generations", "1", "--refine-evaluations", "0",
                "--restarts", "0", "--json", "--out", table, "--plot", plot});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"settling_time", "semicircle_settling_time", "radius", "speed", "bank",
                          "evaluations", "wall_time", "minimum_time", "max_roll"}) {
    std::string quoted = "\"";
    quoted.append(key).append("\":");
    EXPECT_NE(r.out.find(quoted), std::string::npos) << key;
  }
  const double radius = json_number(r.out, "radius");
  EXPECT_GE(radius, 0.05);
  EXPECT_LE(radius, 1.5);
  EXPECT_EQ(json_number(r.out, "speed"), 0.5);  // one variable: the thesis's fixed values
  EXPECT_EQ(json_number(r.out, "bank"), 0.0);
  EXPECT_EQ(json_number(r.out, "evaluations"), 16.0);  // 8 to start, 8 in the generation
  EXPECT_EQ(json_number(r.out, "minimum_time"), 5.0);
  // A level one-variable turn at D = 3 m rolls a little, and never over.
  EXPECT_GE(json_number(r.out, "max_roll"), 0.0);
  EXPECT_LT(json_number(r.out, "max_roll"), 1.0);
  EXPECT_NE(r.err.find("aqua: D = 3 m: generation 1: best"), std::string::npos) << r.err;
  std::ifstream csv(table);
  std::string header, row, extra;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header.rfind("distance,radius,speed,bank,settling_time", 0), 0u) << header;
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "max_roll") << header;
  EXPECT_EQ(row.rfind("3,", 0), 0u) << row;
  EXPECT_FALSE(std::getline(csv, extra));
  std::ifstream png(plot, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// --roll-limit reaches the cost: below any roll a flight has, no design settles, and the row
// says why.
TEST(AquaCli, UturnRollLimitBelowEveryFlightsRollLeavesNothingSettled) {
  const CliRun r =
      aqua_cli({"uturn", "--distance", "5", "--max-generations", "1", "--refine-evaluations", "0",
                "--restarts", "0", "--roll-limit", "1e-4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"settling_time\": null"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"semicircle_settling_time\": null"), std::string::npos) << r.out;
  EXPECT_GT(json_number(r.out, "max_roll"), 1e-4);
  EXPECT_NE(r.out.find("past --roll-limit 0.000 rad"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no design settled"), std::string::npos) << r.out;
}

TEST(AquaCli, UturnRejectsBadInputWithOneLineAndNoFiles) {
  TemporaryFolder folder;
  const std::string table = (folder.path() / "table.csv").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--distance", "3", "--variables", "radius,depth"}, "--variables"},
      {{"--distance", "3", "--variables", "speed,speed"}, "--variables"},
      {{"--distance", "3", "--distances", "1:4"}, "--distance"},
      {{}, "--distance"},
      {{"--distances", "5:2"}, "--distances"},
      {{"--distances", "1:x"}, "--distances"},
      {{"--distance", "3", "--algorithm", "ga"}, "--algorithm"},
      {{"--distance", "3", "--threads", "0"}, "--threads"},
      {{"--distance", "3", "--restarts", "-1"}, "--restarts"},
      {{"--distance", "3", "--controller", "lqr"}, "--controller"},
      {{"--distance", "3", "--roll-limit", "0"}, "--roll-limit"},
      {{"--distance", "3", "--roll-limit", "nan"}, "--roll-limit"},
  };
  for (const auto& [extra, option] : cases) {
    std::vector<std::string> args = {"uturn", "--out", table};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = aqua_cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(table));
  }
}
