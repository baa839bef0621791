/* test_dynlib.c: src/sim/dynlib.c when cminpack and NLopt cannot be loaded (this
 * file compiles the loader itself with sonames that do not exist): the getters
 * return NULL with a message naming the file, dlopen's reason and the Debian
 * package to install; hyd_lsq, hyd_lsq_covariance and hyd_optimize fail with it,
 * before any callback, marked unavailable. (The libraries' working paths are
 * test_lsq's; that start-up maps neither is tests/spec/dynlib_spec.lua's.) */
#define HYD_CMINPACK_LIB "libhyd-test-no-cminpack.so.1"
#define HYD_NLOPT_LIB "libhyd-test-no-nlopt.so.0"
#include "sim/dynlib.c"

#include <string.h>

#include "check.h"
#include "sim/lsq.h"
#include "sim/optim.h"

static int calls;

static int residuals(void *ctx, int call, int iter, const double *p, double *fvec, double *fjac)
{
    (void)ctx; (void)call; (void)iter; (void)p; (void)fvec; (void)fjac;
    calls++;
    return 0;
}

static int objective_fn(void *ctx, const double *x, double *v)
{
    (void)ctx; (void)x;
    calls++;
    *v = 0;
    return 0;
}

int main(void)
{
    double lo[1] = { 0 }, hi[1] = { 1 }, p[1] = { 0.5 }, fvec[2], fjac[2], cov[1];
    hyd_lsq_problem pr;
    hyd_lsq_result r;
    hyd_opt_problem op;
    hyd_opt_result orr;

    CHECK(hyd_cminpack_get() == NULL);
    CHECK(strstr(hyd_cminpack_error(), "libhyd-test-no-cminpack.so.1 could not be loaded (") != NULL);
    CHECK(strstr(hyd_cminpack_error(), "); install libcminpack1") != NULL);
    CHECK(hyd_nlopt_get() == NULL);
    CHECK(strstr(hyd_nlopt_error(), "libhyd-test-no-nlopt.so.0 could not be loaded (") != NULL);
    CHECK(strstr(hyd_nlopt_error(), "); install libnlopt0") != NULL);

    memset(&pr, 0, sizeof pr);
    pr.m = 2; pr.n = 1; pr.lo = lo; pr.hi = hi; pr.fn = residuals;
    pr.ftol = pr.xtol = 1e-10; pr.max_evals = 10;
    CHECK_INT(-1, hyd_lsq(&pr, p, fvec, fjac, cov, &r));
    CHECK_INT(1, r.unavailable);
    CHECK_STR(hyd_cminpack_error(), r.msg);
    CHECK_INT(-1, hyd_lsq_covariance(2, 1, fjac, 0, cov));

    memset(&op, 0, sizeof op);
    op.method = HYD_OPT_NELDERMEAD; op.n = 1; op.lo = lo; op.hi = hi; op.f = objective_fn;
    op.max_evals = 10;
    CHECK_INT(-1, hyd_optimize(&op, p, &orr));
    CHECK_INT(1, orr.unavailable);
    CHECK_STR(hyd_nlopt_error(), orr.msg);
    CHECK_INT(0, calls);
    return check_summary();
}
