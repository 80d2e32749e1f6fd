#include "plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "floquet/errors.hpp"

#ifndef FLOQUET_PLOT_DIR_FROM_BIN
#error \
    "FLOQUET_PLOT_DIR_FROM_BIN must name the plot scripts' folder relative to the programs' (tools/CMakeLists.txt)"
#endif

extern char** environ;

namespace floquet::cli {
namespace {

constexpr const char* python = "/usr/bin/python3";

// The last non-empty line of the child's output, without surrounding blanks.
std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  std::size_t begin = text.find_last_of('\n', end);
  begin = begin == std::string::npos ? 0 : begin + 1;
  return text.substr(begin, end - begin + 1);
}

// Closes the descriptors it holds when it goes out of scope.
struct Pipe {
  int fd[2] = {-1, -1};
  ~Pipe() {
    for (int f : fd)
      if (f >= 0) ::close(f);
  }
  void close(int i) {
    if (fd[i] >= 0) ::close(fd[i]);
    fd[i] = -1;
  }
};

struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
};

}  // namespace

std::filesystem::path plot_directory() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw InputError("", "plot",
                     "cannot locate the program to find its plot scripts: " + ec.message());
  return (program.parent_path() / FLOQUET_PLOT_DIR_FROM_BIN).lexically_normal();
}

void run_plot_script(const std::string& script_name, const std::vector<std::string>& arguments) {
  const std::filesystem::path script = plot_directory() / script_name;
  if (::access(python, X_OK) != 0)
    throw InputError("", "plot",
                     std::string(python) +
                         " is not installed (Debian packages python3, "
                         "python3-matplotlib)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec))
    throw InputError(script.string(), "plot", "the plot script is missing");

  std::vector<std::string> words{python, script.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words)
    argv.push_back(w.data());
  argv.push_back(nullptr);

  Pipe output;
  if (::pipe2(output.fd, O_CLOEXEC) != 0)
    throw NumericalError(std::string("plot: cannot create a pipe: ") + std::strerror(errno));
  FileActions files;
  posix_spawn_file_actions_addopen(&files.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&files.actions, output.fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&files.actions, output.fd[1], STDERR_FILENO);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, python, &files.actions, nullptr, argv.data(), environ);
  if (spawned != 0)
    throw InputError("", "plot",
                     std::string("cannot run ") + python + ": " + std::strerror(spawned));
  output.close(1);

  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(output.fd[0], buffer, sizeof buffer);
    if (n > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR)
      throw NumericalError(std::string("plot: waitpid failed: ") + std::strerror(errno));
  }

  const std::string detail = last_line(text).empty() ? "" : ": " + last_line(text);
  if (WIFSIGNALED(status))
    throw NumericalError("plot: " + script_name + " killed by signal " +
                         std::to_string(WTERMSIG(status)) + detail);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) return;
  if (code == 3)  // the scripts' exit code for "matplotlib is not installed"
    throw InputError("", "plot",
                     "matplotlib is not installed (Debian package python3-matplotlib)" + detail);
  if (code == 2)  // the script rejected its input (e.g. the output folder does not exist)
    throw InputError("", "plot", script_name + " rejected its input (exit 2)" + detail);
  throw NumericalError("plot: " + script_name + " failed (exit " + std::to_string(code) + ")" +
                       detail);
}

void check_plot_path(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(path, "--plot", "the folder " + folder.string() + " does not exist");
  if (fs::is_directory(fs::path(path), ec)) throw InputError(path, "--plot", "is a folder");
}

}  // namespace floquet::cli
