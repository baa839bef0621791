/* test_lsq.c: src/sim/lsq.c (cminpack's lmder behind the bounds transform, the
 * covariance from qrfac + covar1) and src/sim/optim.c (NLopt) without Lua:
 * an exponential decay fitted back exactly, the covariance of a straight-line fit
 * against its closed form, a bound that holds, a failing callback that stops
 * lmder and NLopt through their return values. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sim/lsq.h"
#include "sim/optim.h"

#define M 40

typedef struct {
    double t[M], y[M];
    int calls, fail_at, progress;
} data;

/* y = a exp(-b t) */
static int decay(void *ctx, int call, int iter, const double *p, double *fvec, double *fjac)
{
    data *d = ctx;
    int i;
    (void)iter;
    if (call == HYD_LSQ_PROGRESS) { d->progress++; return 0; }
    if (++d->calls == d->fail_at) return -1;
    for (i = 0; i < M; i++) {
        double e = exp(-p[1] * d->t[i]);
        if (call == HYD_LSQ_RESIDUALS) fvec[i] = p[0] * e - d->y[i];
        else { fjac[i] = e; fjac[i + M] = -p[0] * d->t[i] * e; }
    }
    return 0;
}

static void test_decay(void)
{
    data d;
    double lo[2] = { 0.1, 0.01 }, hi[2] = { 10, 20 }, p[2] = { 1, 1 };
    double fvec[M], fjac[2 * M], cov[4];
    hyd_lsq_problem pr;
    hyd_lsq_result r;
    int i;
    memset(&d, 0, sizeof d);
    for (i = 0; i < M; i++) { d.t[i] = 0.05 * i; d.y[i] = 2.5 * exp(-3.0 * d.t[i]); }
    memset(&pr, 0, sizeof pr);
    pr.m = M; pr.n = 2; pr.lo = lo; pr.hi = hi; pr.fn = decay; pr.ctx = &d;
    pr.ftol = pr.xtol = 1e-12; pr.max_evals = 200;
    CHECK_INT(0, hyd_lsq(&pr, p, fvec, fjac, cov, &r));
    CHECK_REL(2.5, p[0], 1e-10);
    CHECK_REL(3.0, p[1], 1e-10);
    CHECK(r.ok && r.rank == 2 && r.iterations > 1);
    CHECK_INT(r.iterations, d.progress);
    CHECK(r.ssr < 1e-20);

    /* the true decay rate is beyond the upper bound: the estimate stays inside */
    hi[1] = 2.0; p[0] = 1; p[1] = 1;
    hyd_lsq(&pr, p, fvec, fjac, cov, &r);
    CHECK(p[1] <= 2.0 && p[1] > 1.99);

    /* a failing callback stops lmder; the call count stops there */
    hi[1] = 20; p[0] = 1; p[1] = 1; d.calls = 0; d.fail_at = 3;
    CHECK_INT(-1, hyd_lsq(&pr, p, fvec, fjac, cov, &r));
    CHECK(r.failed && !r.ok);
    CHECK_INT(3, d.calls);
}

/* y = a + b t with fixed pseudo-noise: cov = s^2 (X^T X)^-1 in closed form */
static int line(void *ctx, int call, int iter, const double *p, double *fvec, double *fjac)
{
    data *d = ctx;
    int i;
    (void)iter;
    for (i = 0; i < M && call != HYD_LSQ_PROGRESS; i++) {
        if (call == HYD_LSQ_RESIDUALS) fvec[i] = p[0] + p[1] * d->t[i] - d->y[i];
        else { fjac[i] = 1; fjac[i + M] = d->t[i]; }
    }
    return 0;
}

static void test_line_covariance(void)
{
    data d;
    double lo[2] = { -10, -10 }, hi[2] = { 10, 10 }, p[2] = { 0, 0 };
    double fvec[M], fjac[2 * M], cov[4], st = 0, stt = 0, det, s2;
    hyd_lsq_problem pr;
    hyd_lsq_result r;
    int i;
    memset(&d, 0, sizeof d);
    for (i = 0; i < M; i++) {
        d.t[i] = i / (M - 1.0);
        d.y[i] = 2 - 3 * d.t[i] + 0.01 * sin(17.0 * i);
        st += d.t[i]; stt += d.t[i] * d.t[i];
    }
    memset(&pr, 0, sizeof pr);
    pr.m = M; pr.n = 2; pr.lo = lo; pr.hi = hi; pr.fn = line; pr.ctx = &d;
    pr.ftol = pr.xtol = 1e-12; pr.max_evals = 200;
    hyd_lsq(&pr, p, fvec, fjac, cov, &r);
    det = M * stt - st * st;
    s2 = r.ssr / (M - 2);
    CHECK_REL(s2 * stt / det, cov[0], 1e-9);
    CHECK_REL(-s2 * st / det, cov[2], 1e-9);
    CHECK_REL(cov[1], cov[2], 1e-15);
    CHECK_REL(s2 * M / det, cov[3], 1e-9);
    /* two identical columns: rank 1 */
    for (i = 0; i < M; i++) fjac[i + M] = 2 * fjac[i];
    CHECK_INT(1, hyd_lsq_covariance(M, 2, fjac, r.ssr, cov));
}

static int bowl(void *ctx, const double *x, double *v)
{
    int *calls = ctx;
    if (++*calls == 9) return -1;
    *v = (x[0] - 1) * (x[0] - 1) + (x[1] + 2) * (x[1] + 2);
    return 0;
}

static void test_optimize_stops(void)
{
    double lo[2] = { -5, -5 }, hi[2] = { 5, 5 }, x[2] = { 0, 0 };
    hyd_opt_problem p;
    hyd_opt_result r;
    int calls = 0;
    memset(&p, 0, sizeof p);
    p.method = HYD_OPT_NELDERMEAD; p.n = 2; p.lo = lo; p.hi = hi; p.f = bowl; p.ctx = &calls;
    p.max_evals = 500; p.xtol_rel = 1e-8;
    CHECK_INT(-1, hyd_optimize(&p, x, &r));
    CHECK(r.failed && !r.ok);
    CHECK_INT(9, calls);                 /* never called after the failure */
    calls = -1000000;                    /* no failure this time */
    x[0] = x[1] = 0;
    CHECK_INT(0, hyd_optimize(&p, x, &r));
    CHECK_NEAR(1, x[0], 1e-6);
    CHECK_NEAR(-2, x[1], 1e-6);
}

int main(void)
{
    test_decay();
    test_line_covariance();
    test_optimize_stops();
    return check_summary();
}
