// SIGINT, SIGTERM and SIGHUP in the command-line programs: an interrupted run leaves no temporary
// or partial output file (floquet::remove_staged_files_now), prints one line
// "PROGRAM: error: interrupted by SIGINT" on standard error and exits 128 + the signal number
// (130 for SIGINT, 143 for SIGTERM, as a shell reports a death by that signal).
#pragma once

namespace floquet::cli {

// Copies `program` (up to 63 characters) for the handler's message.
void install_interrupt_cleanup(const char* program);

}  // namespace floquet::cli
