/* lsq.c: hyd_lsq over cminpack's lmder and hyd_lsq_covariance over its qrfac and
 * covar1. The bounds transform (lsq.h) is applied here, between lmder's u and the
 * callback's p. */
#include "lsq.h"
#include "dynlib.h"
#include "interrupt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const hyd_lsq_problem *pr;
    hyd_lsq_result *r;
    double *p;               /* n: the callback's point */
} lm_ctx;

static void to_p(const hyd_lsq_problem *pr, const double *u, double *p)
{
    int j;
    for (j = 0; j < pr->n; j++) {
        double v = pr->lo[j] + (pr->hi[j] - pr->lo[j]) * (1 + sin(u[j])) / 2;
        /* rounding may step past a bound by an ulp */
        p[j] = v < pr->lo[j] ? pr->lo[j] : v > pr->hi[j] ? pr->hi[j] : v;
    }
}

static int lm_fcn(void *data, int m, int n, const double *u, double *fvec, double *fjac,
                  int ldfjac, int iflag)
{
    lm_ctx *c = data;
    const hyd_lsq_problem *pr = c->pr;
    int i, j, call = iflag == 0 ? HYD_LSQ_PROGRESS : iflag == 1 ? HYD_LSQ_RESIDUALS
                                                                : HYD_LSQ_JACOBIAN;
    (void)ldfjac;            /* == m: lmder is called with ldfjac = m */
    if (hyd_interrupted()) { c->r->interrupted = 1; return -1; }
    to_p(pr, u, c->p);
    if (call == HYD_LSQ_PROGRESS) c->r->iterations++;
    if (pr->fn(pr->ctx, call, c->r->iterations, c->p, fvec,
               call == HYD_LSQ_JACOBIAN ? fjac : NULL) != 0) {
        c->r->failed = 1;
        return -1;
    }
    if (call == HYD_LSQ_JACOBIAN)
        for (j = 0; j < n; j++) {
            double dpdu = (pr->hi[j] - pr->lo[j]) * cos(u[j]) / 2;
            for (i = 0; i < m; i++) fjac[i + (size_t)j * m] *= dpdu;
        }
    return 0;
}

int hyd_lsq_covariance(int m, int n, const double *fjac, double ssr, double *cov)
{
    const hyd_cminpack *mp = hyd_cminpack_get();
    double *a, *scale, *rdiag, *acnorm, *wa;
    int *ipvt, i, j, rank;
    if (!mp) return -1;
    a = malloc(((size_t)m * n + 4 * (size_t)n) * sizeof *a);
    ipvt = malloc((size_t)n * sizeof *ipvt);
    if (!a || !ipvt) { free(a); free(ipvt); return -1; }
    scale = a + (size_t)m * n; rdiag = scale + n; acnorm = rdiag + n; wa = acnorm + n;
    for (j = 0; j < n; j++) {
        double s = 0;
        for (i = 0; i < m; i++) s += fjac[i + (size_t)j * m] * fjac[i + (size_t)j * m];
        scale[j] = s > 0 ? 1 / sqrt(s) : 1;
        for (i = 0; i < m; i++) a[i + (size_t)j * m] = fjac[i + (size_t)j * m] * scale[j];
    }
    mp->qrfac(m, n, a, m, 1, ipvt, n, rdiag, acnorm, wa);
    for (j = 0; j < n; j++) a[j + (size_t)j * m] = rdiag[j];   /* R's diagonal, as lmder does */
    rank = mp->covar1(m, n, ssr, a, m, ipvt, 1e-12, wa);
    if (rank == 0) rank = n;
    /* covar1 leaves the symmetric covariance of the scaled problem in a's first n
     * rows; undo the column scaling. m == rank leaves no residual variance. */
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++)
            cov[i + (size_t)j * n] = m > rank ? a[i + (size_t)j * m] * scale[i] * scale[j] : NAN;
    free(a);
    free(ipvt);
    return rank;
}

static const char *info_text(int info)
{
    switch (info) {
    case 1: return "converged: the sum of squares changed by less than ftol";
    case 2: return "converged: the estimate changed by less than xtol";
    case 3: return "converged: the sum of squares and the estimate changed by less than ftol, xtol";
    case 4: return "converged: the residuals are orthogonal to the Jacobian's columns (gtol)";
    case 5: return "max_evals reached";
    case 6: return "ftol is too small: no further reduction of the sum of squares is possible";
    case 7: return "xtol is too small: no further improvement of the estimate is possible";
    case 8: return "gtol is too small: the residuals are orthogonal to the Jacobian";
    default: return "improper input to lmder";
    }
}

int hyd_lsq(const hyd_lsq_problem *pr, double *p, double *fvec, double *fjac, double *cov,
            hyd_lsq_result *r)
{
    int m = pr->m, n = pr->n, j, *ipvt;
    double *u, *diag, *qtf, *wa, *pp, ssr = 0;
    const hyd_cminpack *mp;
    lm_ctx c;
    memset(r, 0, sizeof *r);
    r->ssr = NAN;
    if (n < 1 || m < n) {
        snprintf(r->msg, sizeof r->msg, "%d residuals for %d unknowns: need at least as many", m, n);
        return -1;
    }
    mp = hyd_cminpack_get();
    if (!mp) {
        r->unavailable = 1;
        snprintf(r->msg, sizeof r->msg, "%s", hyd_cminpack_error());
        return -1;
    }
    u = malloc((7 * (size_t)n + (size_t)m) * sizeof *u);
    ipvt = malloc((size_t)n * sizeof *ipvt);
    if (!u || !ipvt) {
        free(u); free(ipvt);
        snprintf(r->msg, sizeof r->msg, "out of memory");
        return -1;
    }
    diag = u + n; qtf = diag + n; pp = qtf + n; wa = pp + n;   /* wa: 3n + m (wa1..wa4) */
    for (j = 0; j < n; j++) {
        double s = 2 * (p[j] - pr->lo[j]) / (pr->hi[j] - pr->lo[j]) - 1;
        u[j] = asin(s < -1 ? -1 : s > 1 ? 1 : s);
    }
    c.pr = pr; c.r = r; c.p = pp;
    /* mode 1: lmder scales u by the Jacobian's column norms; nprint 1: a progress
     * call per iteration */
    r->info = mp->lmder(lm_fcn, &c, m, n, u, fvec, fjac, m, pr->ftol, pr->xtol, pr->gtol,
                    pr->max_evals, diag, 1, 100.0, 1, &r->nfev, &r->njev, ipvt, qtf,
                    wa, wa + n, wa + 2 * n, wa + 3 * n);
    to_p(pr, u, p);
    free(u);
    free(ipvt);
    if (r->failed || r->interrupted) {
        snprintf(r->msg, sizeof r->msg, r->interrupted ? "interrupted" : "stopped: a callback failed");
        return -1;
    }
    /* The Jacobian with respect to p at the estimate, for the covariance; fvec
     * already holds the estimate's residuals (lmder leaves them). */
    if (pr->fn(pr->ctx, HYD_LSQ_JACOBIAN, r->iterations, p, fvec, fjac) != 0) {
        r->failed = 1;
        snprintf(r->msg, sizeof r->msg, "stopped: a callback failed");
        return -1;
    }
    r->njev++;
    for (j = 0; j < m; j++) ssr += fvec[j] * fvec[j];
    r->ssr = ssr;
    r->rank = hyd_lsq_covariance(m, n, fjac, ssr, cov);
    if (r->rank < 0) {
        snprintf(r->msg, sizeof r->msg, "out of memory");   /* cminpack is loaded by now */
        return -1;
    }
    r->ok = r->info >= 1 && r->info <= 4;
    snprintf(r->msg, sizeof r->msg, "%s", info_text(r->info));
    return r->ok ? 0 : -1;
}
