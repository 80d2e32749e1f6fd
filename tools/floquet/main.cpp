// floquet: command-line front end of the library. Exit codes: 0 ok, 1 numerical failure,
// 2 bad input or usage.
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
  CLI::App app{"floquet: Floquet analysis and control of linear time-periodic systems"};
  app.require_subcommand(1);
  const floquet::cli::Action exponents = floquet::cli::add_exponents_command(app);
  const floquet::cli::Action factors = floquet::cli::add_factors_command(app);
  const floquet::cli::Action place = floquet::cli::add_place_command(app);
  const floquet::cli::Action linearize = floquet::cli::add_linearize_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (app.got_subcommand("exponents")) return exponents();
    if (app.got_subcommand("factors")) return factors();
    if (app.got_subcommand("place")) return place();
    if (app.got_subcommand("linearize")) return linearize();
    std::cerr << "floquet: error: no command given (try --help)\n";
    return 2;
  } catch (const floquet::InputError& e) {
    std::cerr << "floquet: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const floquet::NumericalError& e) {
    std::cerr << "floquet: numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "floquet: numerical failure: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "floquet: failure: " << one_line(e.what()) << "\n";
    return 1;
  }
}
