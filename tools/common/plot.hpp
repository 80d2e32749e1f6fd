// Runs the matplotlib plot scripts of tools/plot/ (plot_chart.py, plot_multipliers.py) as child
// processes of the command-line programs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace floquet::cli {

// The folder of the plot scripts, relative to the running program (/proc/self/exe): the compile
// definition FLOQUET_PLOT_DIR_FROM_BIN, e.g. ../share/floquet/plot, which holds in the build tree
// (build/bin/ and build/share/floquet/plot/) and in an installed prefix alike.
std::filesystem::path plot_directory();

// Runs `/usr/bin/python3 <plot_directory()>/<script_name> arguments...` (posix_spawn, no shell),
// with its standard output and error captured, and waits for it. Throws InputError when
// /usr/bin/python3 or the script cannot be run, when matplotlib is missing (the scripts exit 3)
// or when the script rejects its input (exit 2); NumericalError "plot: <script> failed (exit N):
// <its last line>" on any other failure. The scripts write their PNG atomically, so a failure
// leaves no partial file.
void run_plot_script(const std::string& script_name, const std::vector<std::string>& arguments);

// The --plot path must be in an existing folder and not be a folder itself (InputError naming
// --plot otherwise); checked before any computation so that a long run does not fail at the end.
void check_plot_path(const std::string& path);

}  // namespace floquet::cli
