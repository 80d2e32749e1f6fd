#include "run_commands.hpp"

#include <iostream>
#include <new>
#include <system_error>

#include "floquet/errors.hpp"
#include "floquet/linalg/errors.hpp"

namespace floquet::cli {
namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

int run_commands(CLI::App& app, int argc, char** argv,
                 const std::vector<std::pair<std::string, Action>>& commands,
                 const std::string& program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and its kin print and succeed
    // A usage error is one line like every other error (CLI11 would add a second one).
    std::cerr << program << ": error: " << one_line(e.what()) << " (see --help)\n";
    return 2;
  }
  try {
    for (const auto& [name, action] : commands)
      if (app.got_subcommand(name)) return action();
    std::cerr << program << ": error: no command given (try --help)\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << program << ": numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const linalg::LinalgError& e) {
    // The periodic layer translates kernel errors; this is the last line of defence.
    std::cerr << program << ": numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": numerical failure: out of memory\n";
    return 1;
  } catch (const std::system_error& e) {
    // A thread that cannot be started (EAGAIN) is the address space or the process limit.
    const bool resources = e.code() == std::errc::resource_unavailable_try_again;
    std::cerr << program << (resources ? ": numerical failure: out of resources: " : ": failure: ")
              << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << program << ": failure: " << one_line(e.what()) << "\n";
    return 1;
  }
}

}  // namespace floquet::cli
