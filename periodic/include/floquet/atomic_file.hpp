// Writing output files so that readers never see a partial file.
#pragma once

#include <filesystem>
#include <string_view>

namespace floquet {

// Writes content to a temporary file in the destination folder, then renames it over path.
// Throws InputError naming the path if the folder is not writable or the write fails; no
// temporary file is left behind.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace floquet
