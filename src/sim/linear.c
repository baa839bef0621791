/* linear.c: Jacobian, eigenvalues and frequency response. */
#include "linear.h"
#include "lapack.h"   /* loaded on first use */
#include "../model/axes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


void hyd_jacobian(const hyd_model *m, const hyd_mode *mode, const double *s, double u,
                  double *A, double *B)
{
    double sp[HYD_NSTATE], fp[HYD_NSTATE], fm[HYD_NSTATE];
    const int n = hyd_model_nstate(m);   /* rows/columns beyond it are 0 */
    int i, j;
    memset(A, 0, sizeof(double) * HYD_NSTATE * HYD_NSTATE);
    memset(B, 0, sizeof(double) * HYD_NSTATE);
    memset(fp, 0, sizeof fp);
    memset(fm, 0, sizeof fm);
    for (j = 0; j < n; j++) {
        /* Central differences: error O(h^2); h ~ eps^(1/3) of the state's size. */
        const double scale = hyd_states[hyd_model_state_of(m, j)].scale;   /* states.c */
        double h = 6e-6 * (fabs(s[j]) > scale ? fabs(s[j]) : scale);
        memcpy(sp, s, sizeof sp);
        sp[j] = s[j] + h;
        hyd_model_rhs(m, mode, sp, u, fp);
        sp[j] = s[j] - h;
        hyd_model_rhs(m, mode, sp, u, fm);
        for (i = 0; i < n; i++) A[i * HYD_NSTATE + j] = (fp[i] - fm[i]) / (2 * h);
    }
    {
        const double h = 1e-6;
        hyd_model_rhs(m, mode, s, u + h, fp);
        hyd_model_rhs(m, mode, s, u - h, fm);
        for (i = 0; i < n; i++) B[i] = (fp[i] - fm[i]) / (2 * h);
    }
}

/* Column j of a central difference in x (a state, or an input: x points into
 * sp or up, which the RHS reads) with step h: (f(x + h) - f(x - h)) / 2h into
 * out[i * stride + j]. */
static void central(const hyd_model *m, const hyd_mode *mode, const double *sp,
                    const double *up, double *x, double h, double *fp, double *fm,
                    double *out, int stride, int j)
{
    const double x0 = *x;
    const int n = hyd_sys_nstate(m);
    int i;
    *x = x0 + h;
    hyd_sys_rhs(m, mode, sp, up, fp);
    *x = x0 - h;
    hyd_sys_rhs(m, mode, sp, up, fm);
    *x = x0;
    for (i = 0; i < n; i++) out[i * stride + j] = (fp[i] - fm[i]) / (2 * h);
}

void hyd_sys_jacobian(const hyd_model *m, const hyd_mode *mode, const double *s,
                      const double *u, double *A, double *B)
{
    double sp[HYD_SYS_NSTATE], fp[HYD_SYS_NSTATE], fm[HYD_SYS_NSTATE], up[HYD_AXES_MAX];
    const int n = hyd_sys_nstate(m), na = hyd_sys_naxes(m);
    int j, axis;
    memset(fp, 0, sizeof fp);
    memset(fm, 0, sizeof fm);
    memcpy(sp, s, sizeof(double) * (size_t)n);
    memcpy(up, u, sizeof(double) * (size_t)na);
    for (j = 0; j < n; j++) {   /* the steps of hyd_jacobian */
        const double scale = hyd_states[hyd_sys_state_of(m, j, &axis)].scale;
        central(m, mode, sp, up, &sp[j], 6e-6 * (fabs(s[j]) > scale ? fabs(s[j]) : scale),
                fp, fm, A, n, j);
    }
    for (j = 0; j < na; j++) central(m, mode, sp, up, &up[j], 1e-6, fp, fm, B, na, j);
}

int hyd_eig(int n, const double *A, double *wr, double *wi)
{
    int i, j, info = 0, lwork = 8 * n + 16, one = 1;
    const hyd_lapack *la = hyd_lapack_get();
    double *a, *work, dummy = 0;
    if (!la) return HYD_NO_LAPACK;
    a = malloc((size_t)(n * n + lwork) * sizeof *a);
    if (!a) return -100;
    work = a + n * n;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) a[j * n + i] = A[i * n + j];   /* to column-major */
    la->dgeev("N", "N", &n, a, &n, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info);
    free(a);
    return info;
}

int hyd_freqresp(int n, const double *A, const double *B, int ny, const double *C,
                 const double *D, double w, double *G)
{
    int i, j, info = 0, one = 1;
    const hyd_lapack *la = hyd_lapack_get();
    double *a, *b;
    int *ipiv;
    if (!la) return HYD_NO_LAPACK;
    a = malloc((size_t)(2 * n * n + 2 * n) * sizeof *a);
    ipiv = malloc((size_t)n * sizeof *ipiv);
    if (!a || !ipiv) { free(a); free(ipiv); return -100; }
    b = a + 2 * n * n;
    /* (jw I - A) in column-major complex, right-hand side B */
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            a[2 * (j * n + i)] = -A[i * n + j];
            a[2 * (j * n + i) + 1] = i == j ? w : 0.0;
        }
        b[2 * i] = B[i];
        b[2 * i + 1] = 0.0;
    }
    la->zgesv(&n, &one, a, &n, ipiv, b, &n, &info);
    if (info == 0) {
        for (i = 0; i < ny; i++) {
            double re = D ? D[i] : 0.0, im = 0.0;
            for (j = 0; j < n; j++) {
                re += C[i * n + j] * b[2 * j];
                im += C[i * n + j] * b[2 * j + 1];
            }
            G[2 * i] = re;
            G[2 * i + 1] = im;
        }
    }
    free(a);
    free(ipiv);
    return info;
}
