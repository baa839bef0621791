/* test_robust.c: the C core's own guards, without Lua (issue 7). hyd_model_init
 * refuses every non-finite field and parameters whose derived constants overflow;
 * the right-hand side turns an exhausted accumulator into a refused step, never a
 * NaN sample; the solver drivers report failure with the rows so far and can be
 * freed on every path (ASan/valgrind in .ci/run watch this binary too).
 * Parameters: Table I, by hand (as test_model.c). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "model/schema.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "fixtures.h"


/* Every double of hyd_params the schema stores as is; the message must carry the
 * field's name (section.key). */
static void test_nonfinite_fields(void)
{
    const double bad[] = { NAN, INFINITY, -INFINITY };
    size_t i, k;
    char name[64];
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        if (f->store != HYD_STORE_DOUBLE) continue;
        snprintf(name, sizeof name, "%s.%s", f->section, f->key);
        for (k = 0; k < 3; k++) {
            hyd_params p = table1();
            hyd_model m;
            char err[256] = "";
            *(double *)((char *)&p + f->off) = bad[k];
            if (!CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1))
                fprintf(stderr, "  %s = %g accepted\n", name, bad[k]);
            else if (!CHECK(strstr(err, name) != NULL))
                fprintf(stderr, "  %s: message \"%s\"\n", name, err);
        }
    }
}

static void test_out_of_range(void)
{
    hyd_params p;
    hyd_model m;
    char err[256];
    p = table1(); p.bulk = 0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "fluid.bulk_modulus"));
    p = table1(); p.accg = 0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "constants.g"));
    p = table1(); p.dband = 1.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "valve.deadband"));
    p = table1(); p.gamm = 1.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "accumulator.gamma"));
    p = table1(); p.ll = 6000.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "p_min"));
    /* the upper stroke limit at the cylinder's end leaves the rod chamber no volume */
    p = table1(); p.aul = p.cystk;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "stroke"));
    /* finite fields whose derived constants overflow */
    p = table1(); p.volacc = 1e300;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "KACCM"));
    p = table1(); p.accg = 1e-320;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "moving mass"));
    p = table1(); p.cydia = 1e200; p.roddia = 1.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "area"));
    p = table1();
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
}

/* Eq. (18) with no gas left: the status says so (and the derivative is NaN). */
static void test_exhausted_accumulator(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    double s[HYD_NSTATE], dydt[HYD_NSTATE];
    char err[128];
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_model_initial(&m, 0.0, s, &mode);
    CHECK_INT(HYD_RHS_OK, hyd_model_rhs(&m, &mode, s, 0.0, dydt));
    CHECK(isfinite(dydt[HYD_DELVOL]));
    s[HYD_DELVOL] = -m.d.vln20 - 1.0;
    CHECK_INT(HYD_RHS_NO_GAS, hyd_model_rhs(&m, &mode, s, 0.0, dydt));
    CHECK(isnan(dydt[HYD_DELVOL]));
}

/* A command that fails after t_bad: the driver stops and says so. */
static double t_bad;
static int eval_failing(void *ctx, double t, double *v)
{
    if (t > t_bad) return -1;
    *v = hyd_signal_eval(ctx, t);
    return 0;
}

static int all_finite(const hyd_result *r)
{
    size_t i;
    for (i = 0; i < r->nrows * HYD_NCOL; i++)
        if (!isfinite(r->data[i])) return 0;
    return 1;
}

static void test_failures(int method)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *k = hyd_signal_const(0.3), *a = hyd_signal_step(0.2),
               *b = hyd_signal_step(0.7), *d = hyd_signal_sub(a, b),
               *cmd = hyd_signal_mul(k, d);
    hyd_input in;
    hyd_sim_opts o;
    hyd_result r;
    in = sig_input(cmd);
    hyd_sim_defaults(&o);
    o.method = method;
    o.dt = 1e-4;

    /* Coulomb friction far above the breakaway force: the schema's cross-field
     * rule refuses it, so the model is built here from INITIAL alone, as a C
     * caller could. The piston is flung back, oil returns to the accumulator
     * until no gas is left at t = 0.2533 s. Every method fails there with the
     * same words (it said "corrector convergence test failed", "more than
     * max_steps" or "dt too large for stability?"), without a NaN row. */
    p.fcol = 1e6;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "actuator.coulomb"));
    m.p = p;
    hyd_params_initial(&m.p, &m.d);
    o.max_steps = 20000;          /* Adams crept up to the end of the gas for all of it */
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(r.status == -1 && r.flag < 0);
    if (!CHECK(strncmp(r.msg, "accumulator gas exhausted at t = 0.2533", 39) == 0))
        fprintf(stderr, "  method %d: %s\n", method, r.msg);
    CHECK_NEAR(0.2533, r.t_fail, 1e-4);
    CHECK(r.stats.steps < 5000);  /* at once, not after the step budget */
    CHECK(all_finite(&r));
    CHECK(r.nrows >= 1);
    hyd_result_free(&r);

    /* a tiny step budget: failed, rows up to t_fail, a message */
    p = table1();
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    o.max_steps = 10;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(r.status == -1 && r.flag < 0 && r.t_fail > 0);
    CHECK(strstr(r.msg, "max_steps") != NULL);
    CHECK(r.nrows >= 1 && r.data[(r.nrows - 1) * HYD_NCOL + HYD_COL_T] <= r.t_fail + 1e-12);
    CHECK(all_finite(&r));
    hyd_result_free(&r);
    hyd_result_free(&r);                      /* idempotent */
    CHECK(r.data == NULL && r.nrows == 0);

    /* the command fails mid-run: failed at that time, everything freed */
    o.max_steps = 1000000;
    t_bad = 0.3;
    in.sig = NULL;              /* a callback, as a Lua function command is */
    in.fn = eval_failing;
    in.ctx = cmd;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    /* t_fail is the solver's time when it gave up: the step that tried t > 0.3 */
    if (!CHECK(r.t_fail > 0.25 && r.t_fail <= 0.31))
        fprintf(stderr, "  method %d: t_fail %.9g, %s\n", method, r.t_fail, r.msg);
    CHECK(all_finite(&r));
    hyd_result_free(&r);
    t_bad = -1.0;                             /* ... and at once */
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    hyd_result_free(&r);

    hyd_signal_release(k);
    hyd_signal_release(a);
    hyd_signal_release(b);
    hyd_signal_release(d);
    hyd_signal_release(cmd);
}

int main(void)
{
    test_nonfinite_fields();
    test_out_of_range();
    test_exhausted_accumulator();
    test_failures(HYD_METHOD_BDF);
    test_failures(HYD_METHOD_ADAMS);
    test_failures(HYD_METHOD_RK4);
    test_failures(HYD_METHOD_ERK);
    return check_summary();
}
