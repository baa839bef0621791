/* dense.c: the dense direct linear solver and matrix operations of dense.h.
 *
 * The factorisation is the column-oriented Gaussian elimination SUNDIALS'
 * SUNLinSol_Dense uses (SUNDlsMat_denseGETRF/GETRS): the first row of largest
 * |a(i,k)| is the pivot, the multipliers are a(i,k) * (1 / a(k,k)) (a product
 * by the reciprocal, not a division: the two round differently), a column whose
 * a(k,j) is zero is left untouched, and the triangular solves run in the same
 * order. The regression fixture holds x to 1e-9 in, but a different rounding of
 * one Newton correction can move a step size and, through it, an event time: so
 * the same operations in the same order, which gives the same bits (tests/c/
 * test_dense.c compares against SUNLinSol_Dense). */
#include "dense.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sunmatrix/sunmatrix_dense.h>

/* hyd_lu_factor and hyd_lu_solve for n states, inlined with n a constant where
 * they pick one (the paper's systems: 6 states, 7 with a second-order valve):
 * the loops then unroll (a solve of 6 states is 30 products, each b[i] in a
 * register), the same operations in the same order. */
#if defined(__GNUC__)
#define UNROLLED static inline __attribute__((always_inline))
#define UNROLL _Pragma("GCC unroll 8")
#else
#define UNROLLED static
#define UNROLL
#endif
UNROLLED long lu_factor_n(realtype **a, sunindextype n, sunindextype *piv)
{
    sunindextype i, j, k;
    UNROLL
    for (k = 0; k < n; k++) {
        realtype *ck = a[k], r;
        sunindextype l = k;
        UNROLL
        for (i = k + 1; i < n; i++)
            if (fabs(ck[i]) > fabs(ck[l])) l = i;
        piv[k] = l;
        if (ck[l] == 0.0) return (long)k + 1;
        if (l != k) {
            UNROLL
            for (j = 0; j < n; j++) {
                realtype t = a[j][l];
                a[j][l] = a[j][k];
                a[j][k] = t;
            }
        }
        r = 1.0 / ck[k];
        UNROLL
        for (i = k + 1; i < n; i++) ck[i] *= r;
        UNROLL
        for (j = k + 1; j < n; j++) {
            realtype *cj = a[j], akj = cj[k];
            if (akj != 0.0) {
                UNROLL
                for (i = k + 1; i < n; i++) cj[i] -= akj * ck[i];
            }
        }
    }
    return 0;
}

long hyd_lu_factor(realtype **a, sunindextype n, sunindextype *piv)
{
    switch (n) {
    case 6: return lu_factor_n(a, 6, piv);
    case 7: return lu_factor_n(a, 7, piv);
    default: return lu_factor_n(a, n, piv);
    }
}

/* b and the columns do not overlap (restrict). */
UNROLLED void lu_solve_n(realtype **a, sunindextype n, const sunindextype *piv,
                         realtype *restrict b)
{
    sunindextype i, k;
    UNROLL
    for (k = 0; k < n; k++)
        if (piv[k] != k) {
            realtype t = b[k];
            b[k] = b[piv[k]];
            b[piv[k]] = t;
        }
    UNROLL
    for (k = 0; k + 1 < n; k++) {   /* L y = P b, L unit lower */
        const realtype *restrict ck = a[k];
        const realtype bk = b[k];
        UNROLL
        for (i = k + 1; i < n; i++) b[i] -= ck[i] * bk;
    }
    UNROLL
    for (k = n - 1; k > 0; k--) {   /* U x = y */
        const realtype *restrict ck = a[k];
        const realtype bk = b[k] /= ck[k];
        UNROLL
        for (i = 0; i < k; i++) b[i] -= ck[i] * bk;
    }
    if (n > 0) b[0] /= a[0][0];
}

void hyd_lu_solve(realtype **a, sunindextype n, const sunindextype *piv, realtype *restrict b)
{
    switch (n) {
    case 6: lu_solve_n(a, 6, piv, b); break;
    case 7: lu_solve_n(a, 7, piv, b); break;
    default: lu_solve_n(a, n, piv, b); break;
    }
}

/* --- the SUNLinearSolver ------------------------------------------------------
 * The shell hydlua's direct solvers share (dense.h; band.c's too). */

static SUNLinearSolver_Type ls_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID ls_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int ls_initialize(SUNLinearSolver S)
{
    HYD_DIRECT(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static sunindextype ls_lastflag(SUNLinearSolver S) { return HYD_DIRECT(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long *lrw, long *liw)   /* the pivots */
{
    *lrw = 0;
    *liw = 2 + (long)HYD_DIRECT(S)->n;
    return SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S)
{
    free(S);
    return SUNLS_SUCCESS;
}

void *hyd_direct_new(size_t size, sunindextype n, SUNContext ctx,
                     int (*setup)(SUNLinearSolver, SUNMatrix),
                     int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype))
{
    hyd_direct *s;
    if (n < 1 || !ctx || size < sizeof *s) return NULL;
    s = calloc(1, size);
    if (!s) return NULL;
    s->ops.gettype = ls_type;
    s->ops.getid = ls_id;
    s->ops.initialize = ls_initialize;
    s->ops.setup = setup;
    s->ops.solve = solve;
    s->ops.lastflag = ls_lastflag;
    s->ops.space = ls_space;
    s->ops.free = ls_free;
    s->s.ops = &s->ops;
    s->s.content = &s->n;
    s->s.sunctx = ctx;
    s->n = n;
    return s;
}

typedef struct lu_solver {
    hyd_direct h;
    sunindextype piv[];
} lu_solver;

#define LU(S) ((lu_solver *)(S))

/* A is CVODE's M = I - gamma J, factored in place (CVODE copies J afresh). */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    if (!A || SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != LU(S)->h.n
        || SM_COLUMNS_D(A) != LU(S)->h.n) {
        LU(S)->h.last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    LU(S)->h.last_flag = hyd_lu_factor(SM_COLS_D(A), LU(S)->h.n, LU(S)->piv);
    return LU(S)->h.last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol)
{
    realtype *xd = x->ops->nvgetarraypointer(x);
    const realtype *bd = b->ops->nvgetarraypointer(b);
    (void)tol;
    if (xd != bd) memcpy(xd, bd, (size_t)LU(S)->h.n * sizeof *xd);
    hyd_lu_solve(SM_COLS_D(A), LU(S)->h.n, LU(S)->piv, xd);
    LU(S)->h.last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

SUNLinearSolver hyd_dense_solver(sunindextype n, SUNContext ctx)
{
    lu_solver *s = hyd_direct_new(sizeof *s + (size_t)(n > 0 ? n : 0) * sizeof s->piv[0], n,
                                  ctx, ls_setup, ls_solve);
    return s ? &s->h.s : NULL;
}

/* --- the matrix operations CVODE's Newton set-up calls ------------------------ */

static int same_shape(SUNMatrix A, SUNMatrix B)
{
    return SUNMatGetID(B) == SUNMATRIX_DENSE && SM_ROWS_D(A) == SM_ROWS_D(B)
        && SM_COLUMNS_D(A) == SM_COLUMNS_D(B);
}

static int mat_zero(SUNMatrix A)
{
    memset(SM_DATA_D(A), 0, (size_t)SM_LDATA_D(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)   /* B = A */
{
    if (!same_shape(A, B)) return SUNMAT_ILL_INPUT;
    memcpy(SM_DATA_D(B), SM_DATA_D(A), (size_t)SM_LDATA_D(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_scaleaddi(realtype c, SUNMatrix A)   /* A = c A + I */
{
    sunindextype i, j, m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    for (j = 0; j < n; j++) {
        realtype *col = SM_COLUMN_D(A, j);
        for (i = 0; i < m; i++) col[i] *= c;
        if (j < m) col[j] += 1.0;
    }
    return SUNMAT_SUCCESS;
}

static int mat_matvec(SUNMatrix A, N_Vector x, N_Vector y)   /* y = A x */
{
    sunindextype i, j, m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    const realtype *xd = x->ops->nvgetarraypointer(x);
    realtype *yd = y->ops->nvgetarraypointer(y);
    if (!xd || !yd || xd == yd) return SUNMAT_ILL_INPUT;
    for (i = 0; i < m; i++) yd[i] = 0.0;
    for (j = 0; j < n; j++) {
        const realtype *col = SM_COLUMN_D(A, j);
        for (i = 0; i < m; i++) yd[i] += col[i] * xd[j];
    }
    return SUNMAT_SUCCESS;
}

void hyd_dense_matrix_ops(SUNMatrix A)
{
    A->ops->zero = mat_zero;
    A->ops->copy = mat_copy;
    A->ops->scaleaddi = mat_scaleaddi;
    A->ops->matvec = mat_matvec;
}
