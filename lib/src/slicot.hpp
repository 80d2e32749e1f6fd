// Declarations of the SLICOT (Fortran 77) routines used by the project. Debian's libslicot ships
// no headers. INTEGER is 32-bit in Debian's build; character arguments carry hidden lengths.
#pragma once

#include <cstddef>

extern "C" {
void mb03vd_(const int* n, const int* p, const int* ilo, const int* ihi, double* a, const int* lda1,
             const int* lda2, double* tau, const int* ldtau, double* dwork, int* info);
void mb03vy_(const int* n, const int* p, const int* ilo, const int* ihi, double* a, const int* lda1,
             const int* lda2, const double* tau, const int* ldtau, double* dwork, const int* ldwork,
             int* info);
// Kressner's periodic QZ (SLICOT 5.0 interface, identical in later releases).
void mb03bd_(const char* job, const char* defl, const char* compq, const int* qind, const int* k,
             const int* n, const int* h, const int* ilo, const int* ihi, const int* s, double* a,
             const int* lda1, const int* lda2, double* q, const int* ldq1, const int* ldq2,
             double* alphar, double* alphai, double* beta, int* scal, int* iwork, const int* liwork,
             double* dwork, const int* ldwork, int* iwarn, int* info, std::size_t job_len,
             std::size_t defl_len, std::size_t compq_len);
}
