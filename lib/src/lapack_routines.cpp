// The LapackApi table of the routines linked into this object: LAPACKE's column-major wrappers
// and SLICOT's Fortran routines, both calling OpenBLAS (see lapack_api.hpp).
#include <lapacke.h>

#include <type_traits>

#include "lapack_api.hpp"
#include "slicot.hpp"

namespace floquet::linalg::detail {
namespace {

static_assert(std::is_same_v<lapack_int, int>,
              "the LapackApi table assumes 32-bit LAPACK integers");

int column_major_dgeev(char jobvl, char jobvr, int n, double* a, int lda, double* wr, double* wi,
                       double* vl, int ldvl, double* vr, int ldvr) {
  return LAPACKE_dgeev(LAPACK_COL_MAJOR, jobvl, jobvr, n, a, lda, wr, wi, vl, ldvl, vr, ldvr);
}

int column_major_dgees(char jobvs, int n, double* a, int lda, double* wr, double* wi, double* vs,
                       int ldvs) {
  lapack_int sorted = 0;
  return LAPACKE_dgees(LAPACK_COL_MAJOR, jobvs, 'N', nullptr, n, a, lda, &sorted, wr, wi, vs, ldvs);
}

}  // namespace

LapackApi linked_lapack_routines() {
  return {column_major_dgeev, column_major_dgees, mb03vd_, mb03vy_, mb03bd_};
}

}  // namespace floquet::linalg::detail
