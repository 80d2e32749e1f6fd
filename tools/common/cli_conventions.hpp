// What every command-line program does the same way, applied once to the whole CLI11 app after
// its subcommands are registered (run_commands calls it):
//  - `--version` prints "PROGRAM VERSION" (the CMake project version);
//  - every option's default value is shown in --help (captured from the bound variable);
//  - every numeric option is checked before CLI11 converts it, with readable messages:
//    "'abc' is not a number", "1e400 is out of range (beyond ±1.8e308)",
//    "2.5 is not a whole number", numbers written short (%g) instead of CLI11's 310 digits.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace floquet::cli {

// Options with a sign requirement use these instead of CLI::PositiveNumber/NonNegativeNumber
// (whose messages print the range bounds in %f: 310 digits).
extern const CLI::Validator positive_number;      // finite and > 0
extern const CLI::Validator non_negative_number;  // finite and >= 0

// A whole number in [lowest, highest] (for counts), with the same messages.
CLI::Validator whole_number_in(long long lowest, long long highest);

// Reads the whole of `text` as a finite double (strtod syntax); on failure `why` says what is
// wrong in words ("'abc' is not a number", "-1e400 is out of range (beyond ±1.8e308)").
bool read_number(const std::string& text, double& value, std::string& why);

void apply_cli_conventions(CLI::App& app, const std::string& program);

// "floquet 0.1.0"-style version text of the project.
std::string version_text(const std::string& program);

}  // namespace floquet::cli
