// expression_api() with muParser linked into the program (see expression_api.hpp).
#include "expression_api.hpp"

namespace floquet::detail {

const ExpressionApi& expression_api() {
  static const ExpressionApi routines = linked_expression_routines();
  return routines;
}

}  // namespace floquet::detail
