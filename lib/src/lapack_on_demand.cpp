// lapack_api() for the command-line programs: the table of the plugin floquet_lapack.so, loaded on
// the first call, so that a run that needs no LAPACK routine (--help, bad input, a simulation)
// never loads and relocates OpenBLAS, and one that does (the periodic Schur form at the end of
// every exponents run, products from n = 16 on) loads it when it gets there. The plugin is found
// relative to the program, FLOQUET_LAPACK_PLUGIN_FROM_BIN (build/lib/floquet/ beside build/bin/,
// PREFIX/lib/floquet/ when installed). See lapack_api.hpp.
#include <dlfcn.h>

#include <string>

#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/plugin_symbol.hpp"
#include "lapack_api.hpp"

namespace floquet::linalg::detail {
namespace {

// RTLD_LOCAL: nothing else in the program may bind to the plugin's copy of LAPACK.
const LapackApi& load_lapack_plugin() {
  return plugin_table<LapackApi>(FLOQUET_LAPACK_PLUGIN_FROM_BIN, "floquet_lapack_api_v1", "LAPACK",
                                 RTLD_NOW | RTLD_LOCAL);
}

}  // namespace

// A failed load is not cached: the exception propagates from the static's initializer, so the
// next call tries again (and fails with the same message).
const LapackApi& lapack_api() {
  static const LapackApi& routines = load_lapack_plugin();
  return routines;
}

}  // namespace floquet::linalg::detail
