/* test_controller.c: the sampled controllers without Lua: the PID's difference
 * equations by hand (proportional, integral, derivative on the measurement, its
 * filter, clamping, anti-windup), the configuration checks, and closed loops on
 * the Table I model with CVODE and RK4: the output is held between sample
 * instants, the loop settles, and a failing controller stops the run with its
 * time and frees everything (run under HYD_SANITIZE for the latter). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/model.h"
#include "sim/controller.h"
#include "sim/signal.h"
#include "sim/simulate.h"

static hyd_signal *lift(void)   /* 0.5 + 8*step(0.1) */
{
    hyd_signal *a = hyd_signal_const(0.5), *k = hyd_signal_const(8.0),
               *s = hyd_signal_step(0.1), *ks = hyd_signal_mul(k, s),
               *r = hyd_signal_add(a, ks);
    hyd_signal_release(a);
    hyd_signal_release(k);
    hyd_signal_release(s);
    hyd_signal_release(ks);
    return r;
}

static void test_pid_equations(void)
{
    hyd_pid_cfg c;
    hyd_pid_state s;
    double u;
    int i;

    CHECK(hyd_ctl_sample_time(1000.0, 100) == 0.1);
    CHECK(hyd_ctl_sample_time(1000.0, 0) == 0.0);

    /* T = 0.01 s, wide limits: the raw sums */
    hyd_pid_defaults(&c);
    c.kp = 2.0; c.ki = 10.0; c.kd = 0.1; c.rate_hz = 100.0;
    c.out_min = -10.0; c.out_max = 10.0;
    memset(&s, 0, sizeof s);
    u = hyd_pid_step(&c, &s, 1.0, 0.0);          /* P 2, I 0.1, no D on the first sample */
    CHECK_NEAR(2.1, u, 1e-15);
    u = hyd_pid_step(&c, &s, 0.5, 0.5);          /* P 1, I 0.15, D -0.1*0.5/0.01 = -5 */
    CHECK_NEAR(-3.85, u, 1e-13);
    CHECK_NEAR(0.15, s.integ, 1e-15);

    /* the derivative filter: Tf = T gives a = 1/2, D = -kd (x - xprev) / (Tf + T) */
    c.d_filter_hz = 1.0 / (2.0 * 3.14159265358979323846 * 0.01);
    memset(&s, 0, sizeof s);
    hyd_pid_step(&c, &s, 1.0, 0.0);
    u = hyd_pid_step(&c, &s, 0.5, 0.5);          /* 1 + 0.15 - 2.5 */
    CHECK_NEAR(-1.35, u, 1e-12);
    u = hyd_pid_step(&c, &s, 0.5, 0.5);          /* D decays by a: -1.25; I 0.2 */
    CHECK_NEAR(1.0 + 0.2 - 1.25, u, 1e-12);

    /* clamping and anti-windup: saturated samples do not integrate */
    hyd_pid_defaults(&c);
    c.kp = 2.0; c.ki = 10.0; c.rate_hz = 100.0;
    memset(&s, 0, sizeof s);
    for (i = 0; i < 10; i++) u = hyd_pid_step(&c, &s, 1.0, 0.0);
    CHECK(u == 1.0);
    CHECK(s.integ == 0.0);
    u = hyd_pid_step(&c, &s, -0.1, 0.0);         /* recovers at once: -0.2 - 0.01 */
    CHECK_NEAR(-0.21, u, 1e-15);
    c.anti_windup = 0;
    memset(&s, 0, sizeof s);
    for (i = 0; i < 10; i++) u = hyd_pid_step(&c, &s, 1.0, 0.0);
    CHECK_NEAR(1.0, s.integ, 1e-14);               /* wound up */
    u = hyd_pid_step(&c, &s, -0.1, 0.0);         /* -0.2 + 0.99 */
    CHECK_NEAR(0.79, u, 1e-14);
    c.out_min = -0.5;
    memset(&s, 0, sizeof s);
    CHECK(hyd_pid_step(&c, &s, -1.0, 0.0) == -0.5);
}

/* hyd_pid_step_sens: the derivative of a run of samples (a measurement x_k(p)
 * = p x_k, with a filter and each gain) against central differences of
 * hyd_pid_step, and 0 while the output is clamped. */
static void test_pid_sens(void)
{
    static const double xs[] = { 0.0, 0.1, 0.25, 0.3, 0.28, 0.35, 0.5, 0.45 };
    const int ns = (int)(sizeof xs / sizeof xs[0]);
    int gain;
    for (gain = 0; gain <= HYD_PID_KD; gain++) {
        hyd_pid_cfg c, cp, cm;
        hyd_pid_state s, sp, sm;
        hyd_pid_dstate ds = { 0, 0, 0 };
        const double p = 1.3, h = 1e-6, ref = 0.6;
        int k;
        hyd_pid_defaults(&c);
        c.kp = 2.0; c.ki = 5.0; c.kd = 0.02; c.rate_hz = 100.0; c.d_filter_hz = 20.0;
        c.out_min = -10; c.out_max = 10;
        memset(&s, 0, sizeof s);
        sp = sm = s;
        for (k = 0; k < ns; k++) {
            /* the parameter: a gain (moved by h in cp, cm), else the measurement's factor */
            const double x = p * xs[k], dx = gain ? 0.0 : xs[k];
            const double xp = gain ? x : (p + h) * xs[k], xm = gain ? x : (p - h) * xs[k];
            double du, fd;
            cp = cm = c;
            if (gain == HYD_PID_KP) { cp.kp += h; cm.kp -= h; }
            if (gain == HYD_PID_KI) { cp.ki += h; cm.ki -= h; }
            if (gain == HYD_PID_KD) { cp.kd += h; cm.kd -= h; }
            du = hyd_pid_step_sens(&c, &s, &ds, ref - x, x, -dx, dx, gain);
            hyd_pid_step(&c, &s, ref - x, x);
            fd = (hyd_pid_step(&cp, &sp, ref - xp, xp) - hyd_pid_step(&cm, &sm, ref - xm, xm)) / (2 * h);
            CHECK(fabs(du - fd) <= 1e-7 * (1 + fabs(fd)));
        }
    }
    {   /* clamped: no derivative */
        hyd_pid_cfg c;
        hyd_pid_state s;
        hyd_pid_dstate ds = { 0, 0, 0 };
        hyd_pid_defaults(&c);
        c.kp = 100.0;
        memset(&s, 0, sizeof s);
        CHECK(hyd_pid_step_sens(&c, &s, &ds, 1.0, 0.0, -1.0, 1.0, HYD_PID_KP) == 0.0);
    }
}

static void test_pid_check(void)
{
    hyd_pid_cfg c;
    char err[128];
    hyd_pid_defaults(&c);
    CHECK(c.rate_hz == 1000.0 && c.out_min == -1.0 && c.out_max == 1.0 && c.anti_windup == 1);
    CHECK(hyd_pid_check(&c, err, sizeof err) == 0);
    c.kd = -1.0;
    CHECK(hyd_pid_check(&c, err, sizeof err) == -1);
    CHECK(strstr(err, "kd = -1") != NULL);
    hyd_pid_defaults(&c);
    c.rate_hz = 0.0;
    CHECK(hyd_pid_check(&c, err, sizeof err) == -1);
    CHECK(strstr(err, "rate_hz") != NULL);
    hyd_pid_defaults(&c);
    c.out_min = 1.0;
    CHECK(hyd_pid_check(&c, err, sizeof err) == -1);
    CHECK(strstr(err, "out_min") != NULL);
    hyd_pid_defaults(&c);
    c.ki = NAN;
    CHECK(hyd_pid_check(&c, err, sizeof err) == -1);
}

/* A controller that fails at its sample at or after 0.05 s. */
static int failing_update(const void *ctx, void *state, double t, const hyd_meas *m, double *u)
{
    (void)ctx; (void)state; (void)m;
    *u = 0.1;
    return t >= 0.05 ? -1 : 0;
}

static double col(const hyd_result *r, size_t i, int c) { return r->data[i * HYD_NCOL + c]; }
static double xcol(const hyd_result *r, size_t i, int c) { return r->xdata[i * HYD_NXCOL + c]; }

static void test_closed_loop(const hyd_model *m)
{
    hyd_signal *ref = lift();
    hyd_input in = sig_input(ref);
    hyd_pid_cfg c;
    hyd_controller ctl, bad;
    hyd_sim_opts o;
    hyd_result r, rk;
    double last_u = 0.0, dx = 0.0;
    size_t i;
    int held = 1, mirrored = 1;

    hyd_pid_defaults(&c);
    c.kp = 0.45; c.ki = 0.6; c.kd = 0.001;
    hyd_pid_controller(&c, &ctl);

    hyd_sim_defaults(&o);
    o.t_end = 5.0;
    o.output_dt = 2e-4;                 /* five rows per sample period */
    o.ctl = &ctl;
    CHECK(hyd_simulate(m, &in, &o, &r) == 0);
    CHECK(r.closed == 1 && r.xdata != NULL);
    CHECK_INT(5001, r.stats.samples);
    CHECK_INT(25001, (long)r.nrows);
    /* rows at sample instants show the new output; the rows between repeat it */
    for (i = 0; i < r.nrows; i++) {
        if (i % 5 == 0) last_u = xcol(&r, i, HYD_XCOL_U);
        else if (xcol(&r, i, HYD_XCOL_U) != last_u) held = 0;
        if (col(&r, i, HYD_COL_YCMD) != xcol(&r, i, HYD_XCOL_U)) mirrored = 0;
    }
    CHECK(held);
    CHECK(mirrored);
    CHECK(xcol(&r, 0, HYD_XCOL_REF) == 0.5 && xcol(&r, 500, HYD_XCOL_REF) == 8.5);
    CHECK(xcol(&r, 500, HYD_XCOL_U) == 1.0);    /* t = 0.1: 8 in of error saturates */
    CHECK_NEAR(8.5, col(&r, r.nrows - 1, HYD_COL_X), 0.08);   /* within 1 % of the move */

    /* RK4 splits its steps at the samples too: the same rise */
    o.method = HYD_METHOD_RK4;
    o.dt = 1e-4;
    o.t_end = 0.3;
    CHECK(hyd_simulate(m, &in, &o, &rk) == 0);
    CHECK_INT(301, rk.stats.samples);
    for (i = 0; i < rk.nrows; i++)
        dx = fmax(dx, fabs(col(&rk, i, HYD_COL_X) - col(&r, i, HYD_COL_X)));
    CHECK(dx < 1e-3);
    hyd_result_free(&rk);
    hyd_result_free(&r);

    /* a failing controller: the run stops at its sample, rows before it kept */
    memset(&bad, 0, sizeof bad);
    bad.rate_hz = 100.0;
    bad.state_size = 64;
    bad.update = failing_update;
    o.ctl = &bad;
    o.t_end = 0.2;
    o.output_dt = 1e-3;
    o.method = HYD_METHOD_BDF;
    CHECK(hyd_simulate(m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "controller failed at t = 0.05") != NULL);
    CHECK_NEAR(0.05, r.t_fail, 1e-15);
    CHECK_INT(50, (long)r.nrows);
    hyd_result_free(&r);
    o.method = HYD_METHOD_RK4;
    CHECK(hyd_simulate(m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "controller failed at t = 0.05") != NULL);
    CHECK_INT(50, (long)r.nrows);
    hyd_result_free(&r);

    /* open loop keeps no loop columns */
    o.ctl = NULL;
    o.method = HYD_METHOD_BDF;
    CHECK(hyd_simulate(m, &in, &o, &r) == 0);
    CHECK(r.closed == 0 && r.xdata == NULL);
    hyd_result_free(&r);
    hyd_signal_release(ref);
}

int main(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    test_pid_equations();
    test_pid_check();
    test_pid_sens();
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    test_closed_loop(&m);
    return check_summary();
}
