// The LapackApi table of the routines linked into this object: LAPACKE's column-major wrappers
// and SLICOT's Fortran routines, both calling OpenBLAS (see lapack_api.hpp).
#include <lapacke.h>

#include <cstddef>
#include <type_traits>

#include "lapack_api.hpp"
#include "slicot.hpp"

extern "C" {
// BLAS (OpenBLAS); Fortran interface with the hidden lengths of the two character arguments.
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t transa_len,
            std::size_t transb_len);
}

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

void column_major_dgemm(int m, int n, int k, double alpha, const double* a, int lda,
                        const double* b, int ldb, double beta, double* c, int ldc) {
  const char no_transpose = 'N';
  dgemm_(&no_transpose, &no_transpose, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

// The _work form: LAPACKE_dgesv first scans a and b for NaN (1 % of a dense exponent run at
// n = 50), and its only caller, the Padé solve of expm_into, checks its matrix finite before.
int column_major_dgesv(int n, int nrhs, double* a, int lda, int* ipiv, double* b, int ldb) {
  return LAPACKE_dgesv_work(LAPACK_COL_MAJOR, n, nrhs, a, lda, ipiv, b, ldb);
}

}  // namespace

LapackApi linked_lapack_routines() {
  return {column_major_dgeev,
          column_major_dgees,
          column_major_dgemm,
          column_major_dgesv,
          mb03vd_,
          mb03vy_,
          mb03bd_};
}

}  // namespace floquet::linalg::detail
