// aqua: command-line front end of the Aqua vehicle model. Exit codes: 0 ok, 1 numerical
// failure, 2 bad input or usage.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "floquet/errors.hpp"

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aqua: simulation, thrust and reverse model of the Aqua six-paddle vehicle"};
  app.require_subcommand(1);
  const aqua::cli::Action simulate = aqua::cli::add_simulate_command(app);
  const aqua::cli::Action thrust = aqua::cli::add_thrust_command(app);
  const aqua::cli::Action reverse = aqua::cli::add_reverse_command(app);
  const aqua::cli::Action validate = aqua::cli::add_validate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("thrust")) return thrust();
    if (app.got_subcommand("reverse")) return reverse();
    if (app.got_subcommand("validate")) return validate();
    std::cerr << "aqua: error: no command given (try --help)\n";
    return 2;
  } catch (const floquet::InputError& e) {
    std::cerr << "aqua: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const floquet::NumericalError& e) {
    std::cerr << "aqua: numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "aqua: failure: " << one_line(e.what()) << "\n";
    return 1;
  }
}
