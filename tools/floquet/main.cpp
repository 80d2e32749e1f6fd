// floquet: command-line front end of the library. Exit codes: 0 ok, 1 numerical failure,
// 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdio>
#include <new>

#include "commands.hpp"
#include "run_commands.hpp"

// The dense routes' matrices on huge pages: 3–6 % of `floquet exponents` at n = 200, 3 % of a
// Mathieu chart (docs/dense-performance.md, "Memory").
constexpr floquet::cli::HeapSetup dense_run_heap{.huge_page_heap = std::size_t{64} << 20};

// The function try block catches what run_commands cannot: an allocation failure while the
// commands are set up (a tiny `ulimit -v`). fputs does not allocate.
int main(int argc, char** argv) try {
  CLI::App app{"floquet: Floquet analysis and control of linear time-periodic systems"};
  app.require_subcommand(1);
  using namespace floquet::cli;
  return run_commands(app, argc, argv,
                      {{"exponents", add_exponents_command(app)},
                       {"factors", add_factors_command(app)},
                       {"place", add_place_command(app)},
                       {"linearize", add_linearize_command(app)},
                       {"chart", add_chart_command(app)},
                       {"lqr", add_lqr_command(app)},
                       {"lyapunov", add_lyapunov_command(app)},
                       {"h2norm", add_h2norm_command(app)}},
                      "floquet", dense_run_heap);
} catch (const std::bad_alloc&) {
  std::fputs("floquet: error: out of memory\n", stderr);
  return 1;
}
