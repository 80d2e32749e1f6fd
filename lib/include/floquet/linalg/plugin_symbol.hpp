// The entry symbol of one of the programs' plugins (LAPACK, muParser, MPI), found relative to the
// running program, so that the build tree and any installed prefix work alike (docs/packaging.md):
//
//   const auto found = floquet::linalg::open_plugin_symbol("../lib/floquet/floquet_lapack.so",
//                                                          "floquet_lapack_api_v1", RTLD_NOW);
//   if (!found.opened) throw ...(found.error);  // the file, and why it did not open
//   if (found.address == nullptr) throw ...(found.file + ": not a plugin of this version");
//
// or, for a plugin whose entry returns its table, plugin_table<Table>(...) below.
#pragma once

#include <string>

#include "floquet/linalg/errors.hpp"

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

// The table a plugin's entry `symbol` (a function `const Table* ()`) hands out, or
// MissingComponent "cannot load the WHAT plugin: …" naming the file and the reason.
template <class Table>
const Table& plugin_table(const char* path_from_program, const char* symbol, const char* what,
                          int dlopen_flags) {
  const PluginSymbol found = open_plugin_symbol(path_from_program, symbol, dlopen_flags);
  const std::string prefix = std::string("cannot load the ") + what + " plugin: ";
  if (!found.opened) throw MissingComponent(prefix + found.error);
  if (found.address == nullptr)
    throw MissingComponent(prefix + found.file + ": not a floquet " + what +
                           " plugin of this version");
  using Entry = const Table* (*)();
  return *reinterpret_cast<Entry>(found.address)();
}

}  // namespace floquet::linalg
