// The shared main() of the command-line front ends: parse, run the chosen subcommand, and map
// failures to one-line messages and exit codes (0 ok, 1 numerical failure, 2 bad input or usage).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "process_heap.hpp"

namespace floquet::cli {

using Action = std::function<int()>;

// `commands` pairs each subcommand's name with the action its add_*_command returned; `program`
// prefixes the messages ("floquet: error: …"); `heap` is set up first (process_heap.hpp).
int run_commands(CLI::App& app, int argc, char** argv,
                 const std::vector<std::pair<std::string, Action>>& commands,
                 const std::string& program, const HeapSetup& heap = {});

}  // namespace floquet::cli
