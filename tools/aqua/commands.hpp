// Subcommands of the aqua CLI (the Aqua vehicle model). Each registers its options on the app and
// returns the action to run after parsing; actions return the exit code (0 ok, 1 numerical
// failure, 2 bad input).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "floquet/constants.hpp"
#include "run_commands.hpp"

#include "aqua/params.hpp"
#include "aqua/single_paddle.hpp"

namespace aqua::cli {

using Action = floquet::cli::Action;

// `aqua simulate [--params FILE] (--amplitude-deg A --period P [--offset-deg L…] | --force F)
//  [--duration T] [--out traj.csv] [--json] …`
Action add_simulate_command(CLI::App& app);
// `aqua thrust --amplitude-deg A --period P [--speed U] [--json]`
Action add_thrust_command(CLI::App& app);
// `aqua reverse --force Fx,Fy,Fz,Mx,My,Mz [--speed U] [--json] [--allow-fallback]`
Action add_reverse_command(CLI::App& app);
// `aqua validate [--params FILE] [--json]`: Tables 2-1 and 2-2 of the thesis against the model.
Action add_validate_command(CLI::App& app);

// `aqua linearize --speed U --out LIN.yaml [--method M] [--phases N] [--harmonics K] [--report R]`
// or `--speeds START:STOP:COUNT --out FOLDER`: the straight swim's linear periodic model.
Action add_linearize_command(CLI::App& app);
// `aqua gains (--linear-model LIN.yaml | --speed U) --out GAINS.csv [--exponents L] [--modes L]`
Action add_gains_command(CLI::App& app);

// `aqua control --controller NAME (--maneuver NAME | --reference FILE) [--out RUN.csv] [--json]
//  [--plot RUN.png] …`: one closed-loop run and its tracking metrics.
Action add_control_command(CLI::App& app);
// `aqua compare-controllers --maneuver NAME [--controllers LIST] [--json] [--plot FILE.png]
//  [--out-dir DIR]`: the controllers side by side (thesis Table 4-3).
Action add_compare_controllers_command(CLI::App& app);
// `aqua uturn --distance D | --distances A:B[:STEP] [--variables radius,speed,bank]
//  [--algorithm pso|thesis-ga] [--seed S] [--json] [--out TABLE.csv] [--plot PATHS.png]`:
// the optimal U-turn (thesis ch. 5).
Action add_uturn_command(CLI::App& app);

// Shared option handling.
struct ModelOptions {
  std::string params;
  std::string paddle_model = "fast";  // fast | elements
  std::string motor = "pd";           // pd | ideal
};
void add_model_options(CLI::App& command, ModelOptions& options);
VehicleParameters load(const ModelOptions& options);
PaddleModelOptions paddle_options(const ModelOptions& options);
MotorModel motor_model(const ModelOptions& options);

// "a,b,c" or repeated values → numbers; throws floquet::InputError naming the option.
std::vector<double> parse_list(const std::vector<std::string>& items, const std::string& option);

constexpr double degrees = floquet::pi / 180.0;

}  // namespace aqua::cli
