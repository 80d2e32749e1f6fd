// The plugin floquet_expressions.so: muParser behind one exported table, opened by `floquet` on
// the first expression it reads (expressions_on_demand.cpp).
#include "expression_api.hpp"

extern "C" __attribute__((visibility("default"))) const floquet::detail::ExpressionApi*
floquet_expression_api_v1() {
  static const floquet::detail::ExpressionApi routines =
      floquet::detail::linked_expression_routines();
  return &routines;
}
