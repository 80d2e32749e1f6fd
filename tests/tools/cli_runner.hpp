// Runs a command-line program for the end-to-end tests and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace floquet::testing {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `program args…` with standard input empty; standard output and error captured.
inline CliRun run_cli(const std::string& program, const std::vector<std::string>& args) {
  TemporaryFolder folder;
  std::string command = shell_quote(program);
  // append() rather than chained operator+: GCC 12 reports a false -Wrestrict on the latter.
  for (const auto& a : args)
    command.append(" ").append(shell_quote(a));
  command.append(" >").append(shell_quote((folder.path() / "out").string()));
  command.append(" 2>").append(shell_quote((folder.path() / "err").string())).append(" </dev/null");
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(folder.path() / "out");
  r.err = slurp(folder.path() / "err");
  return r;
}

}  // namespace floquet::testing
