// The entry symbol of one of the programs' plugins (LAPACK, muParser, MPI), found relative to the
// running program, so that the build tree and any installed prefix work alike (docs/packaging.md):
//
//   const auto found = floquet::linalg::open_plugin_symbol("../lib/floquet/floquet_lapack.so",
//                                                          "floquet_lapack_api_v1", RTLD_NOW);
//   if (!found.opened) throw ...(found.error);  // the file, and why it did not open
//   if (found.address == nullptr) throw ...(found.file + ": not a plugin of this version");
#pragma once

#include <string>

namespace floquet::linalg {

struct PluginSymbol {
  void* address = nullptr;  // the symbol; nullptr when the file did not open or lacks it
  bool opened = false;      // dlopen succeeded
  std::string file;         // the plugin's path
  std::string error;        // when not opened: dlerror()'s reason (it names the file), or the file
                            // and the reason the program's own path could not be read
};

// dlopen(program folder / path_from_program, dlopen_flags), then dlsym(symbol). The handle is
// never closed: the plugins serve the process to its end.
PluginSymbol open_plugin_symbol(const char* path_from_program, const char* symbol,
                                int dlopen_flags);

}  // namespace floquet::linalg
