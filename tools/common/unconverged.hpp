// Results that missed their accuracy (Status::not_converged): the commands print their report as
// usual but write no output file, then exit 1 with one line saying so, unless
// --allow-unconverged accepts them (files written, exit 0).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "floquet/status.hpp"

namespace floquet::cli {

void add_allow_unconverged_flag(CLI::App& command, bool& allowed);

// 0 when `result` converged or `allowed`; otherwise writes
// "PROGRAM: error: WHAT did not converge (…); pass --allow-unconverged to accept it" to stderr
// and returns 1.
int unconverged_exit_code(const Outcome& result, bool allowed, const std::string& program,
                          const std::string& what);

}  // namespace floquet::cli
