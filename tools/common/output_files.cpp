#include "output_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <utility>

#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"

namespace floquet::cli {
namespace {

// The file a path reaches, for comparing two outputs: links followed, then made absolute and
// normal (the folder part through its own links, as far as it exists).
std::string identity(const std::string& path) {
  if (path == "-") return "-";
  return std::filesystem::weakly_canonical(std::filesystem::absolute(resolve_output_path(path)))
      .string();
}

// The data on standard output, then the report that would follow it sent to standard error.
void write_standard_output(const std::string& content) {
  std::cout << content;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw InputError("-", "", "cannot write to standard output");
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
}

}  // namespace

void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].second.empty()) continue;
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      if (outputs[j].second.empty()) continue;
      if (identity(outputs[i].second) == identity(outputs[j].second))
        throw InputError(outputs[j].second, outputs[i].first + "/" + outputs[j].first,
                         "both name the same file; give two different files");
    }
  }
}

void write_outputs(const std::vector<OutputFile>& files) {
  std::vector<std::pair<std::string, std::string>> named;
  for (const OutputFile& f : files)
    named.emplace_back(f.option, f.path);
  require_distinct_outputs(named);
  std::vector<std::pair<std::filesystem::path, std::string>> regular;
  const OutputFile* to_standard_output = nullptr;
  for (const OutputFile& f : files) {
    if (f.path == "-")
      to_standard_output = &f;
    else
      regular.emplace_back(f.path, f.content);
  }
  write_files_atomically(regular);
  if (to_standard_output) write_standard_output(to_standard_output->content);
}

}  // namespace floquet::cli
