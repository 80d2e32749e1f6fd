#include "run_commands.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <system_error>

#include "cli_conventions.hpp"
#include "floquet/errors.hpp"
#include "floquet/linalg/errors.hpp"
#include "interrupt_cleanup.hpp"

namespace floquet::cli {
namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// The report on standard output is checked too: `floquet exponents M > /dev/full` must not
// succeed silently.
int checked_standard_output(int code, const std::string& program) {
  std::cout.flush();
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout) return code;
  std::cerr << program << ": error: cannot write to standard output: " << std::strerror(errno)
            << "\n";
  return code == 0 ? 1 : code;
}

int run_action(CLI::App& app, const std::vector<std::pair<std::string, Action>>& commands,
               const std::string& program) {
  for (const auto& [name, action] : commands)
    if (app.got_subcommand(name)) return checked_standard_output(action(), program);
  std::cerr << program << ": error: no command given (try --help)\n";
  return 2;
}

}  // namespace

int run_commands(CLI::App& app, int argc, char** argv,
                 const std::vector<std::pair<std::string, Action>>& commands,
                 const std::string& program, const HeapSetup& heap) {
  set_up_heap(heap);
  install_interrupt_cleanup(program.c_str());
  // OpenBLAS, in the LAPACK plugin the programs open on first use, runs on one thread unless the
  // user asks otherwise: the stepping loops are parallel over steps already, and OpenBLAS's idle
  // worker threads would spin beside them on two cores (docs/ARCHITECTURE.md, "Products"). Set
  // here, before any thread exists, because OpenBLAS reads it when the plugin is loaded.
  ::setenv("OPENBLAS_NUM_THREADS", "1", /*overwrite=*/0);
  apply_cli_conventions(app, program);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and its kin print and succeed
    // A usage error is one line like every other error (CLI11 would add a second one).
    std::cerr << program << ": error: " << one_line(e.what()) << " (see --help)\n";
    return 2;
  }
  try {
    return run_action(app, commands, program);
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << program << ": error: numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const linalg::LinalgError& e) {
    // The periodic layer translates kernel errors; this is the last line of defence.
    std::cerr << program << ": error: numerical failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const linalg::MissingComponent& e) {
    std::cerr << program << ": error: incomplete installation: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": error: out of memory\n";
    return 1;
  } catch (const std::system_error& e) {
    // A thread that cannot be started (EAGAIN) is the address space or the process limit.
    const bool resources = e.code() == std::errc::resource_unavailable_try_again;
    std::cerr << program
              << (resources ? ": error: numerical failure: out of resources: "
                            : ": error: failure: ")
              << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: internal failure: " << one_line(e.what()) << "\n";
    return 1;
  }
}

}  // namespace floquet::cli
