// The LAPACK and SLICOT routines the kernels call, as a table of function pointers, so that a
// program can defer loading OpenBLAS until a kernel first needs it (docs/packaging.md,
// "Start-up").
//
// Two definitions of lapack_api() exist and a program links exactly one:
//  - lapack_linked.cpp, in the floquet_linalg archive: the routines linked into the program (the
//    default, for the tests, the Python module and every program that uses the installed library);
//  - lapack_on_demand.cpp, the object library floquet_lapack_on_demand that the command-line
//    programs link: the table of the plugin floquet_lapack.so, opened with dlopen on the first
//    call. An object file given to the linker defines the symbol before the archive is searched, so
//    the archive's member (and with it LAPACKE, SLICOT and OpenBLAS) is then never pulled in.
#pragma once

#include <cstddef>

namespace floquet::linalg::detail {

// Column-major, 32-bit integers (Debian's LAPACK and SLICOT); each returns LAPACK's info.
struct LapackApi {
  // dgeev: eigenvalues (wr + i wi) and, for jobvr = 'V', right eigenvectors of a (overwritten).
  int (*dgeev)(char jobvl, char jobvr, int n, double* a, int lda, double* wr, double* wi,
               double* vl, int ldvl, double* vr, int ldvr);
  // dgees without eigenvalue ordering: a = Z T Zᵀ, T quasi-triangular (overwrites a), Z in vs.
  int (*dgees)(char jobvs, int n, double* a, int lda, double* wr, double* wi, double* vs, int ldvs);
  // C = alpha A B + beta C, no transposes (BLAS dgemm; m×k times k×n, leading dimensions lda,
  // ldb, ldc).
  void (*dgemm)(int m, int n, int k, double alpha, const double* a, int lda, const double* b,
                int ldb, double beta, double* c, int ldc);
  // dgesv: solves a x = b in place (b ← x, a ← its LU factors, ipiv the pivots); a and b must be
  // finite (not checked).
  int (*dgesv)(int n, int nrhs, double* a, int lda, int* ipiv, double* b, int ldb);
  // SLICOT MB03VD (periodic Hessenberg), MB03VY (its orthogonal factors), MB03BD (periodic QZ),
  // with the Fortran interfaces of lib/src/slicot.hpp.
  void (*mb03vd)(const int* n, const int* p, const int* ilo, const int* ihi, double* a,
                 const int* lda1, const int* lda2, double* tau, const int* ldtau, double* dwork,
                 int* info);
  void (*mb03vy)(const int* n, const int* p, const int* ilo, const int* ihi, double* a,
                 const int* lda1, const int* lda2, const double* tau, const int* ldtau,
                 double* dwork, const int* ldwork, int* info);
  void (*mb03bd)(const char* job, const char* defl, const char* compq, const int* qind,
                 const int* k, const int* n, const int* h, const int* ilo, const int* ihi,
                 const int* s, double* a, const int* lda1, const int* lda2, double* q,
                 const int* ldq1, const int* ldq2, double* alphar, double* alphai, double* beta,
                 int* scal, int* iwork, const int* liwork, double* dwork, const int* ldwork,
                 int* iwarn, int* info, std::size_t job_len, std::size_t defl_len,
                 std::size_t compq_len);
};

// The routines of this program (see above). Throws linalg::MissingComponent when the plugin cannot
// be loaded.
const LapackApi& lapack_api();

// Whether an m×k times k×n product (or an n×n Padé solve, m = n = k) of the stepping loops goes
// to OpenBLAS (floquet/linalg/product.hpp): from m·n·k = blas_product_threshold on, and not when
// the address space is limited (ulimit -v). OpenBLAS then may not get its 128 MB work buffers, and
// its allocator retries forever instead of failing: a run that should end "out of memory" would
// hang (its worker thread loops, and the exit waits for it). Eigen's products fail cleanly. The
// limit is read once per process, without loading the plugin.
bool blas_product(std::ptrdiff_t m, std::ptrdiff_t n, std::ptrdiff_t k);  // Eigen::Index sizes

// The table of the routines linked into the calling object (lapack_routines.cpp): what
// lapack_linked.cpp returns and what the plugin hands out.
LapackApi linked_lapack_routines();

}  // namespace floquet::linalg::detail

// The plugin's one exported symbol: its table, in the version of this header.
extern "C" const floquet::linalg::detail::LapackApi* floquet_lapack_api_v1();
