// The one way the command-line programs write their output files (--out, --report, sidecars,
// folders of files): floquet::write_files_atomically (symlinks followed, modes kept, FIFOs and
// devices written directly, nothing partial on failure), plus the CLI conventions on top:
//  - "-" means standard output; the program's own report, which would go there, then goes to
//    standard error so that the data on standard output stays clean;
//  - two outputs that reach the same file are refused (they would silently overwrite each other).
#pragma once

#include <string>
#include <vector>

namespace floquet::cli {

struct OutputFile {
  std::string path;     // as given; "-" = standard output
  std::string content;  // the whole file
  std::string option;   // the option that named it ("--out"), for messages
};

// Throws InputError naming both options when two of the named paths (option, path) reach the same
// file (through symbolic links too) or both are "-". Empty paths are skipped. Called before the
// computation so that a long run is not wasted.
void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Writes every file, or none of them (InputError naming the file and the system's reason).
void write_outputs(const std::vector<OutputFile>& files);

}  // namespace floquet::cli
