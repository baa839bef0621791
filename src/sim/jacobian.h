/* jacobian.h: the model's Jacobian as a sparse structure (from hyd_model_pattern,
 * src/model/pattern.h), a colouring of its columns for finite differences and an
 * ordering that makes it a narrow band: what CVODE's band and sparse linear
 * solvers need (linsol.c). Knows nothing of SUNDIALS' types. */
#ifndef HYD_JACOBIAN_H
#define HYD_JACOBIAN_H

#include "../model/model.h"

typedef struct hyd_jac {
    int n, nnz;
    int *colptr, *rowind;   /* the pattern, compressed columns (n + 1, nnz), rows ascending */
    int *rowptr, *colind;   /* ... and compressed rows, columns ascending */
    int ncolor;             /* columns of one colour share no row: one RHS evaluation each */
    int *cstart, *cols;     /* colour c's columns: cols[cstart[c] .. cstart[c + 1]) */
    int *perm, *iperm;      /* the band's order: position k holds state perm[k], iperm[i] is
                             * state i's position (reverse Cuthill-McKee, or the model's own
                             * layout where that is no wider) */
    int ml, mu;             /* lower and upper bandwidths in that order */
    int ml0, mu0;           /* ... and in the model's layout (measured, bench/linsol.c) */
    double *vals;           /* nnz: the last finite-difference Jacobian, pattern order */
} hyd_jac;

/* The structure of m's Jacobian: 0, or -1 when out of memory (jc then holds
 * nothing to free). */
int hyd_jac_init(hyd_jac *jc, const hyd_model *m);
void hyd_jac_free(hyd_jac *jc);

/* f(ctx, y, f): the right-hand side, SUNDIALS' convention (0, > 0 recoverable,
 * < 0 fatal). */
typedef int (*hyd_jac_rhs)(void *ctx, const double *y, double *f);

/* jc->vals = the Jacobian at y (fy = f(y)) by finite differences, one
 * evaluation per colour: column j's increment is CVODE's difference quotient's,
 * max(sqrt(uround) |y_j|, mininc / ewt_j). ytmp, ftmp: n each, ytmp = y on
 * entry and on return. f's status, or 0. */
int hyd_jac_fd(hyd_jac *jc, hyd_jac_rhs f, void *ctx, const double *y, const double *fy,
               const double *ewt, double mininc, double *ytmp, double *ftmp);

#endif
