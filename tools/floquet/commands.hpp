// Subcommands of the floquet CLI. Each registers its options on the app and returns the action to
// run after parsing; actions return the process exit code.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "run_commands.hpp"

namespace floquet::cli {

// Action: see run_commands.hpp.

// `floquet exponents MODEL [--steps N] [--tol T] [--method M] [--max-steps N] [--json]
//  [--set NAME=VALUE ...]` (factors and place take --set too)
Action add_exponents_command(CLI::App& app);

// `floquet factors MODEL --out FILE.json [--grid N] [--harmonics K] [--steps N] [--tol T] [--method
// M]`
Action add_factors_command(CLI::App& app);

// `floquet place MODEL --exponents LIST [--modes LIST] --out GAINS.csv [--grid N] [--harmonics K]`
Action add_place_command(CLI::App& app);

// `floquet linearize NONLINEAR.yaml --out MODEL.yaml [--phases N] [--harmonics K]
//  [--jacobian central|averaged-perturbation] [--report FILE.json]`
Action add_linearize_command(CLI::App& app);

// `floquet chart MODEL --vary NAME=START:STOP:COUNT [--vary …] [--set NAME=VALUE] [--tol T]
//  [--threads N] --out CHART.csv [--plot CHART.png]` (under mpirun: split across the ranks)
Action add_chart_command(CLI::App& app);

// `floquet lqr MODEL --out GAINS.csv [--phases auto|N] [--steps N] [--method M]`
Action add_lqr_command(CLI::App& app);

// `floquet lyapunov MODEL --out X.json [--form observability|controllability] [--steps N]
//  [--method M]`
Action add_lyapunov_command(CLI::App& app);

// `floquet h2norm MODEL [--json] [--steps N] [--method M]`
Action add_h2norm_command(CLI::App& app);

}  // namespace floquet::cli
