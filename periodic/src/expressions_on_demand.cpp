// expression_api() for `floquet`: the table of the plugin floquet_expressions.so, loaded on the
// first expression, so that the runs that read none (most) never load muParser, libgomp and the
// shared libstdc++. Found relative to the program, FLOQUET_EXPRESSION_PLUGIN_FROM_BIN, as the
// LAPACK plugin (lib/src/lapack_on_demand.cpp). See expression_api.hpp.
#include <dlfcn.h>

#include <string>

#include "expression_api.hpp"
#include "floquet/linalg/errors.hpp"
#include "floquet/linalg/plugin_symbol.hpp"

namespace floquet::detail {
namespace {

const ExpressionApi& load_expression_plugin() {
  return linalg::plugin_table<ExpressionApi>(FLOQUET_EXPRESSION_PLUGIN_FROM_BIN,
                                             "floquet_expression_api_v1", "expression",
                                             RTLD_NOW | RTLD_LOCAL);
}

}  // namespace

// A failed load is not cached (the exception leaves the static uninitialized).
const ExpressionApi& expression_api() {
  static const ExpressionApi& routines = load_expression_plugin();
  return routines;
}

}  // namespace floquet::detail
