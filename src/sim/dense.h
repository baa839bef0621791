/* dense.h: a small dense direct linear solver for CVODE's Newton matrix
 * M = I - gamma J (issue 17): LU with partial pivoting on SUNDIALS' dense
 * SUNMatrix, compiled with the project's flags (Debian's libsundials is not
 * optimised). Same SUNLinearSolver interface as SUNLinSol_Dense, same pivots and
 * roundings (dense.c says why that matters). Plain SUNDIALS 6.4, no Lua. */
#ifndef HYD_DENSE_H
#define HYD_DENSE_H

#include <stddef.h>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

/* The shell of hydlua's direct solvers (this one, band.c's): a SUNLinearSolver
 * whose first member is this header, its operations in it, one allocation. */
typedef struct hyd_direct {
    struct _generic_SUNLinearSolver s;
    struct _generic_SUNLinearSolver_Ops ops;
    sunindextype n;
    long last_flag;
} hyd_direct;
#define HYD_DIRECT(S) ((hyd_direct *)(S))

/* A zeroed solver of size bytes (a struct whose first member is a hyd_direct)
 * for n x n systems with the given setup and solve; NULL when out of memory. */
void *hyd_direct_new(size_t size, sunindextype n, SUNContext ctx,
                     int (*setup)(SUNLinearSolver, SUNMatrix),
                     int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype));

/* The solver for n x n systems (SUNLinSol_Dense's place), NULL when out of
 * memory: the solver, its operations and pivots are one allocation. */
SUNLinearSolver hyd_dense_solver(sunindextype n, SUNContext ctx);

/* Replaces the operations CVODE calls at each Newton matrix set-up (zero, copy,
 * scale-add-identity, matvec) of a SUNDIALS dense matrix A with the ones here. */
void hyd_dense_matrix_ops(SUNMatrix A);

/* LU with partial pivoting of the n x n matrix with columns a[0..n-1], in place:
 * 0, or k + 1 when the k-th pivot is zero (singular). */
long hyd_lu_factor(realtype **a, sunindextype n, sunindextype *piv);
/* Solves A x = b with the factors of hyd_lu_factor, b overwritten by x. */
void hyd_lu_solve(realtype **a, sunindextype n, const sunindextype *piv, realtype *b);

#endif
