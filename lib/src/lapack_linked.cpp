// lapack_api() for programs that link LAPACK (the default; see lapack_api.hpp). This file must
// define nothing else: a program that links floquet_lapack_on_demand must never need this member
// of the archive.
#include "lapack_api.hpp"

namespace floquet::linalg::detail {

const LapackApi& lapack_api() {
  static const LapackApi routines = linked_lapack_routines();
  return routines;
}

}  // namespace floquet::linalg::detail
