#include "unconverged.hpp"

#include <iostream>

namespace floquet::cli {

void add_allow_unconverged_flag(CLI::App& command, bool& allowed) {
  command.add_flag("--allow-unconverged", allowed,
                   "exit 0 even when the result misses its tolerance (it is printed either way; "
                   "without this flag such a run exits 1)");
}

int unconverged_exit_code(const Outcome& result, bool allowed, const std::string& program,
                          const std::string& what) {
  if (result.converged() || allowed) return 0;
  std::cerr << program << ": error: " << what << " did not converge ("
            << (result.warnings.empty() ? to_string(result.status) : result.warnings.back())
            << "); pass --allow-unconverged to accept it\n";
  return 1;
}

}  // namespace floquet::cli
