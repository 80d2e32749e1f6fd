// expression_api() for `floquet`: the table of the plugin floquet_expressions.so, loaded on the
// first expression, so that the runs that read none (most) never load muParser, libgomp and the
// shared libstdc++. Found relative to the program, FLOQUET_EXPRESSION_PLUGIN_FROM_BIN, as the
// LAPACK plugin (lib/src/lapack_on_demand.cpp). See expression_api.hpp.
#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "expression_api.hpp"
#include "floquet/linalg/errors.hpp"

namespace floquet::detail {
namespace {

const ExpressionApi& load_expression_plugin() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  const fs::path plugin =
      (program.parent_path() / FLOQUET_EXPRESSION_PLUGIN_FROM_BIN).lexically_normal();
  void* handle = error ? nullptr : ::dlopen(plugin.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)  // dlerror() names the file
    throw linalg::MissingComponent(
        "cannot load the expression plugin: " +
        (error ? plugin.string() + ": " + error.message() : std::string(::dlerror())));
  using Entry = const ExpressionApi* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "floquet_expression_api_v1"));
  if (entry == nullptr)
    throw linalg::MissingComponent("cannot load the expression plugin: " + plugin.string() +
                                   ": not a floquet expression plugin of this version");
  return *entry();
}

}  // namespace

// A failed load is not cached (the exception leaves the static uninitialized).
const ExpressionApi& expression_api() {
  static const ExpressionApi& routines = load_expression_plugin();
  return routines;
}

}  // namespace floquet::detail
