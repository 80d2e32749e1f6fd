#include "interrupt_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "floquet/atomic_file.hpp"

namespace floquet::cli {
namespace {

// The program name for the handler's message: a signal handler can reach nothing but globals,
// and this one is written once, before the handlers are installed.
char handler_program[64] = "floquet";

void write_text(const char* text) noexcept {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// Only async-signal-safe calls: unlink (inside remove_staged_files_now), write, _exit.
extern "C" void on_interrupt(int signal_number) {
  remove_staged_files_now();
  write_text(handler_program);
  write_text(": error: interrupted by ");
  write_text(signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "SIGHUP");
  write_text("\n");
  ::_exit(128 + signal_number);
}

}  // namespace

void install_interrupt_cleanup(const char* program) {
  std::strncpy(handler_program, program, sizeof handler_program - 1);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    sigaddset(&action.sa_mask, s);
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    ::sigaction(s, &action, nullptr);
}

}  // namespace floquet::cli
