// aqua: command-line front end of the Aqua vehicle model. Exit codes: 0 ok, 1 numerical
// failure, 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <new>

#include "commands.hpp"
#include "run_commands.hpp"

// The function try block catches what run_commands cannot: an allocation failure while the
// commands are set up (a tiny `ulimit -v`). fputs does not allocate.
int main(int argc, char** argv) try {
  CLI::App app{"aqua: simulation, thrust and reverse model of the Aqua six-paddle vehicle"};
  app.require_subcommand(1);
  using namespace aqua::cli;
  return floquet::cli::run_commands(app, argc, argv,
                                    {{"simulate", add_simulate_command(app)},
                                     {"thrust", add_thrust_command(app)},
                                     {"reverse", add_reverse_command(app)},
                                     {"validate", add_validate_command(app)},
                                     {"linearize", add_linearize_command(app)},
                                     {"gains", add_gains_command(app)},
                                     {"control", add_control_command(app)},
                                     {"compare-controllers", add_compare_controllers_command(app)},
                                     {"uturn", add_uturn_command(app)}},
                                    "aqua");
} catch (const std::bad_alloc&) {
  std::fputs("aqua: error: out of memory\n", stderr);
  return 1;
}
