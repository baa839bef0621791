/* linsol.c: the choice of CVODE's linear solver and the band/sparse Jacobian
 * (linsol.h). */
#include "linsol.h"
#include "band.h"
#include "dense.h"
#include "nvec.h"
#include "sparse.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

const char *const hyd_linsol_names[HYD_NLINSOL + 1] = { "auto", "dense", "band", "sparse", NULL };

int hyd_linsol_pick(int requested, int n)
{
    if (requested != HYD_LINSOL_AUTO) return requested;
    return n < HYD_LINSOL_AUTO_MIN ? HYD_LINSOL_DENSE : HYD_LINSOL_SPARSE;
}

int hyd_linsol_make(hyd_linsol_ctx *ls, const hyd_model *m, const hyd_sim_opts *o,
                    SUNContext ctx, SUNMatrix *A, SUNLinearSolver *LS, const char **what)
{
    const int n = hyd_sys_nstate(m);
    memset(ls, 0, sizeof *ls);
    ls->kind = hyd_linsol_pick(o->linsol, n);
    if (ls->kind == HYD_LINSOL_DENSE) {
        *what = "SUNDenseMatrix";
        *A = hyd_sim_fault() ? NULL : SUNDenseMatrix(n, n, ctx);
        if (!*A) return -1;
        hyd_dense_matrix_ops(*A);
        *what = "the dense linear solver";
        *LS = hyd_sim_fault() ? NULL : hyd_dense_solver(n, ctx);
        return *LS ? 0 : -1;
    }
    *what = "the Jacobian's structure";
    if (hyd_jac_init(&ls->jac, m)) return -1;
    if (ls->kind == HYD_LINSOL_BAND) {
        *what = "SUNBandMatrix";
        *A = hyd_sim_fault() ? NULL : SUNBandMatrix(n, ls->jac.mu, ls->jac.ml, ctx);
        if (!*A) return -1;
        hyd_band_matrix_ops(*A);
        *what = "the band linear solver";
        *LS = hyd_sim_fault() ? NULL : hyd_band_solver(n, ls->jac.perm, ctx);
        return *LS ? 0 : -1;
    }
    *what = "SUNSparseMatrix";
    *A = hyd_sim_fault() ? NULL : SUNSparseMatrix(n, n, ls->jac.nnz, CSC_MAT, ctx);
    if (!*A) return -1;
    hyd_sparse_matrix_ops(*A);
    {   /* KLU accepts only SUNDIALS' own serial vectors at construction (it keeps
         * none): one for the occasion */
        N_Vector v;
        *what = "SUNLinSol_KLU";
        v = hyd_sim_fault() ? NULL : N_VNew_Serial(n, ctx);
        *LS = v ? SUNLinSol_KLU(v, *A, ctx) : NULL;
        N_VDestroy(v);
        /* AMD: the pattern is symmetric (pattern.h); 4 % fewer instructions than
         * the default COLAMD on 4 lines x 16 segments (callgrind) */
        if (*LS) SUNLinSol_KLUSetOrdering(*LS, 0);
    }
    return *LS ? 0 : -1;
}

/* One right-hand side for the differences, at the Jacobian's time. */
static int jac_rhs(void *ctx, const double *y, double *f)
{
    hyd_linsol_ctx *ls = ctx;
    ls->nfe++;
    return hyd_drive_eval(ls->d, ls->t, y, f, NULL);
}

/* CVODE's Jacobian (CVLsJacFn): J zeroed by CVODE, filled from coloured
 * differences; the increments' floor as CVODE's own difference quotient sets it,
 * 1000 |h| uround n |fy|_WRMS (a zero fy: 1). */
static int jac_fn(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud,
                  N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    hyd_drive *d = ud;
    hyd_linsol_ctx *ls = d->jac;
    hyd_jac *jc = &ls->jac;
    const int n = jc->n;
    double *yd = N_VGetArrayPointer(y), *ewt = N_VGetArrayPointer(tmp3), *ytmp, h = 0.0;
    const double *f0 = N_VGetArrayPointer(fy);
    double fnorm, mininc;
    int st, j, k;
    if (CVodeGetErrWeights(ls->mem, tmp3) != 0) return -1;
    CVodeGetCurrentStep(ls->mem, &h);
    fnorm = N_VWrmsNorm(fy, tmp3);   /* several axes: the largest axis's (nvec.h) */
    mininc = fnorm != 0.0 ? 1000.0 * fabs(h) * DBL_EPSILON * n * fnorm : 1.0;
    ytmp = N_VGetArrayPointer(tmp1);
    memcpy(ytmp, yd, (size_t)n * sizeof *ytmp);
    ls->t = t;
    st = hyd_jac_fd(jc, jac_rhs, ls, yd, f0, ewt, mininc, ytmp, N_VGetArrayPointer(tmp2));
    if (st != 0) return st;
    if (ls->kind == HYD_LINSOL_BAND) {
        for (j = 0; j < n; j++) {
            realtype *col = SM_COLUMN_B(J, jc->iperm[j]);
            for (k = jc->colptr[j]; k < jc->colptr[j + 1]; k++)
                SM_COLUMN_ELEMENT_B(col, jc->iperm[jc->rowind[k]], jc->iperm[j]) = jc->vals[k];
        }
        return 0;
    }
    for (j = 0; j <= n; j++) SM_INDEXPTRS_S(J)[j] = jc->colptr[j];
    for (k = 0; k < jc->nnz; k++) {
        SM_INDEXVALS_S(J)[k] = jc->rowind[k];
        SM_DATA_S(J)[k] = jc->vals[k];
    }
    return 0;
}

/* --- several axes on the dense solver ------------------------------------------
 * Each axis is held to the tolerance a one-axis run would hold it to: the
 * WRMS norm is the largest of the axes' own (nvec.h, content.axes), and the
 * Jacobian is CVODE's difference quotient (cvLsDenseDQJac) with each column's
 * increment the one a one-axis run takes for that entry (the minimum
 * increment 1000 |h| uround n fnorm / w with that axis's length n), so N
 * identical axes step as one axis does, bit for bit; a column of one axis's
 * own entry evaluates that axis alone (hyd_sys_rhs_axis: the others' rows
 * would come out the same), so a Jacobian costs O(N) axes' work, not O(N^2). */
static int axes_jac_fn(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud, N_Vector tmp1,
                 N_Vector tmp2, N_Vector tmp3)
{
    hyd_drive *d = ud;
    const hyd_linsol_ctx *ls = d->jac;
    const hyd_axes *ax = d->m->axes;
    realtype *yd = HYD_NVEC_DATA(y), *f0 = HYD_NVEC_DATA(fy), *ft = HYD_NVEC_DATA(tmp1);
    const realtype *w = HYD_NVEC_DATA(tmp2);
    const realtype srur = sqrt(DBL_EPSILON);
    realtype h, fnorm, u[HYD_AXES_MAX];
    hyd_sys_base base;
    const int n = hyd_sys_nstate(d->m);
    int i, j, st;
    (void)tmp3;
    if (CVodeGetCurrentStep(ls->mem, &h) != 0 || CVodeGetErrWeights(ls->mem, tmp2) != 0) return -1;
    if (hyd_drive_input(d, t, u)) return -1;
    hyd_sys_base_eval(d->m, d->mode, yd, u, &base);
    fnorm = N_VWrmsNorm(fy, tmp2);
    for (j = 0; j < n; j++) {
        int axis;
        const int k = hyd_sys_state_of(d->m, j, &axis);
        const realtype yj = yd[j];
        realtype inc, inv, *col = SUNDenseMatrix_Column(J, j);
        inc = fnorm != 0.0 ? 1000.0 * fabs(h) * DBL_EPSILON * ax->ax[axis < 0 ? 0 : axis].nstate
                             * fnorm : 1.0;
        inc = inc / w[j];
        if (srur * fabs(yj) > inc) inc = srur * fabs(yj);
        yd[j] += inc;
        /* an axis's own entry moves its rows and the supply's only (axes.h); its
         * DELVOL and the shared states move every axis */
        if (axis >= 0 && k != HYD_DELVOL) {
            st = hyd_sys_rhs_axis(d->m, d->mode, yd, u, axis, &base, f0, ft);
            if (st == HYD_RHS_NO_GAS) d->no_gas = 1;
        } else {
            st = hyd_drive_eval(d, t, yd, ft, NULL);
        }
        d->r->stats.lin_rhs_evals++;
        yd[j] = yj;
        if (st != 0) return st;
        inv = 1.0 / inc;
        for (i = 0; i < n; i++) col[i] = inv * (ft[i] - f0[i]);
    }
    return 0;
}

int hyd_linsol_attach(hyd_linsol_ctx *ls, void *mem, hyd_drive *d)
{
    ls->mem = mem;
    ls->d = d;
    d->jac = ls;
    if (ls->kind != HYD_LINSOL_DENSE) return CVodeSetJacFn(mem, jac_fn);
    /* dense: CVODE's own difference quotient for one axis; several axes take each
     * axis's columns as a one-axis run has them */
    return hyd_sys_naxes(d->m) > 1 ? CVodeSetJacFn(mem, axes_jac_fn) : 0;
}

void hyd_linsol_free(hyd_linsol_ctx *ls)
{
    hyd_jac_free(&ls->jac);
}
