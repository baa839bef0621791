/* lapack.h: LAPACK, loaded on first use. hydlua and hyd.core do not link it:
 * most processes never linearize, and loading it (with libgfortran and a BLAS)
 * costs every process its start-up time; an OpenBLAS chosen as the system's
 * libblas.so.3 also starts a thread pool at load, which under `ulimit -v` spins
 * at exit retrying its buffers (issue 12 item 5). The loader takes Debian's
 * reference (single-threaded) BLAS and LAPACK from their alternatives'
 * directories first, so a 6x6 eigenproblem never starts a thread pool; failing
 * that, the system's libblas.so.3/liblapack.so.3 with OpenBLAS told to use one
 * thread (OPENBLAS_NUM_THREADS=1, unless the user set it). Knows no Lua. */
#ifndef HYD_LAPACK_H
#define HYD_LAPACK_H

#include <stddef.h>

/* The routines linear.c uses (Fortran calling convention, column-major). */
typedef struct hyd_lapack {
    void (*dgeev)(const char *jobvl, const char *jobvr, const int *n, double *a,
                  const int *lda, double *wr, double *wi, double *vl, const int *ldvl,
                  double *vr, const int *ldvr, double *work, const int *lwork, int *info);
    void (*zgesv)(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv,
                  double *b, const int *ldb, int *info);
    const char *path;      /* the LAPACK library that was loaded */
} hyd_lapack;

/* LAPACK, loaded once (thread-safe); NULL when it cannot be, with the reason
 * in hyd_lapack_error(). */
const hyd_lapack *hyd_lapack_get(void);
const char *hyd_lapack_error(void);

/* 1 once LAPACK has been loaded in this process (for the tests: start-up must
 * not load it). */
int hyd_lapack_loaded(void);

#endif
