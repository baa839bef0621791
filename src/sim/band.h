/* band.h: a band direct linear solver for CVODE's Newton matrix M = I - gamma J
 * whose band is held in a permuted order (jacobian.c's, which makes it narrow):
 * the SUNDIALS band matrix holds M(perm, perm); the solver permutes the
 * right-hand side in and the solution out. LU with partial pivoting within the
 * band (SUNDIALS' algorithm, compiled here). Plain SUNDIALS 6.4, no Lua. */
#ifndef HYD_BAND_H
#define HYD_BAND_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

/* The solver for n x n band matrices (SUNBandMatrix(n, mu, ml)) in the order
 * perm (position k holds state perm[k]; copied), NULL when out of memory. */
SUNLinearSolver hyd_band_solver(sunindextype n, const int *perm, SUNContext ctx);

/* Replaces the operations CVODE calls at each Newton matrix set-up (zero, copy,
 * scale-add-identity) of a SUNDIALS band matrix A with the ones here. */
void hyd_band_matrix_ops(SUNMatrix A);

/* The LU underneath (band.c says whose), for tests: a holds the band's columns
 * (element (i, j) at a[j][i - j + smu]), smu >= mu + ml. 0, or k + 1 when the
 * k-th pivot is zero; *ub: U's upper bandwidth, which the solve takes. */
long hyd_band_factor(realtype **a, sunindextype n, sunindextype mu, sunindextype ml,
                     sunindextype smu, sunindextype *piv, sunindextype *ub);
void hyd_band_solve(realtype **a, sunindextype n, sunindextype ml, sunindextype smu,
                    sunindextype ub, const sunindextype *piv, realtype *b);

#endif
