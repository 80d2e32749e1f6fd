#include "floquet/linalg/plugin_symbol.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace floquet::linalg {

PluginSymbol open_plugin_symbol(const char* path_from_program, const char* symbol,
                                int dlopen_flags) {
  namespace fs = std::filesystem;
  PluginSymbol found;
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  found.file = (program.parent_path() / path_from_program).lexically_normal().string();
  if (error) {
    found.error = found.file + ": " + error.message();
    return found;
  }
  void* handle = ::dlopen(found.file.c_str(), dlopen_flags);
  if (handle == nullptr) {
    found.error = ::dlerror();
    return found;
  }
  found.opened = true;
  found.address = ::dlsym(handle, symbol);
  return found;
}

}  // namespace floquet::linalg
