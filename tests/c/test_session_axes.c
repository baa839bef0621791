/* test_session_axes.c: the stepping session (src/sim/session.c) of a system with
 * several axes on one supply (axes.h): two axes of different bores on the
 * paper's accumulator, each with its own command and load held over 1 ms steps,
 * equal hyd_simulate of the same set and inputs to solver tolerance, per axis
 * and in the shared pressure; N identical axes on an ideal supply step as the
 * one-axis session does; an axis out of range and a model with other axes are
 * refused with a message. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/supply.h"
#include "sim/session.h"

#define NSTEP 1000
#define DT 1e-3

static const char *const NAMES[HYD_AXES_MAX] = { "aileron", "elevator", "rudder", "flap" };

/* The per-axis columns compared, and the state whose absolute tolerance each
 * is held to (states.c's scales x rtol). */
static const int cols[] = { HYD_COL_YV, HYD_COL_X, HYD_COL_XDOT, HYD_COL_PCAP, HYD_COL_PROD };
static const int scale_of[] = { HYD_YV, HYD_X, HYD_XDOT, HYD_PCAP, HYD_PROD };
static const char *const col_names[] = { "yv", "x", "xdot", "pcap", "prod" };
#define NC ((int)(sizeof cols / sizeof *cols))

static hyd_axes *build(hyd_model *m, int n, const hyd_params *p)
{
    hyd_axes *ax = axes_new(m, n, p, NAMES);
    CHECK(ax != NULL);
    return ax;
}

/* Steps s to 1 s, axis k's command and load those of cmd[k], load[k] (NULL: 0)
 * at each step's start; the rows (hyd_sys_stride of m each) into out. */
static int step_run(hyd_session *s, const hyd_model *m, const hyd_signal *const *cmd,
                    const hyd_signal *const *load, double *out)
{
    const int na = hyd_sys_naxes(m), stride = hyd_sys_stride(m);
    int k, a;
    hyd_session_outputs(s, out);
    for (k = 1; k <= NSTEP; k++) {
        for (a = 0; a < na; a++) {
            if (hyd_session_set_command(s, a, hyd_signal_eval(cmd[a], (k - 1) * DT))) return -1;
            if (load[a] && hyd_session_set_load(s, a, hyd_signal_eval(load[a], (k - 1) * DT)))
                return -1;
        }
        if (hyd_session_advance(s, k * DT)) return -1;
        hyd_session_outputs(s, out + (size_t)k * stride);
    }
    return 0;
}

/* max over the rows of |a - b| at offsets oa (stride sa) and ob (stride sb) */
static double max_diff(const double *a, int sa, int oa, const double *b, int sb, int ob)
{
    double m = 0;
    int k;
    for (k = 0; k <= NSTEP; k++) {
        double d = fabs(a[k * sa + oa] - b[k * sb + ob]);
        if (!(d <= m)) m = d;
    }
    return m;
}

/* Two axes, each its own bore, command and load, on the accumulator: the session
 * = hyd_simulate to solver tolerance, at rtol 1e-6 and 1e-9, the difference
 * shrinking with the tolerance (the solver's error, not another model). */
static void test_vs_simulate(void)
{
    hyd_params ps[2];
    hyd_model m;
    hyd_axes *ax;
    hyd_signal *c0 = case1(), *c1 = hyd_signal_pulse(0.3, 0.4, 0.2),
               *l1 = hyd_signal_pulse(0.5, 0.5, -400.0);
    const hyd_signal *cmd[2] = { c0, c1 }, *load[2] = { NULL, l1 };
    hyd_input in[2], ld[2];
    double *a, d6[2][NC + 1];
    int k, c, i, stride;
    char err[256];
    ps[0] = ps[1] = table1();
    ps[1].cydia = 2.5;   /* a larger piston: it draws more from the accumulator */
    if (!(ax = build(&m, 2, ps))) return;
    stride = hyd_sys_stride(&m);
    a = malloc(sizeof(double) * (size_t)stride * (NSTEP + 1));
    in[0] = sig_input(c0);
    in[1] = sig_input(c1);
    memset(ld, 0, sizeof ld);
    ld[1] = sig_input(l1);
    for (k = 0; k < 2; k++) {
        hyd_sim_opts o;
        hyd_result r;
        hyd_session *s;
        hyd_sim_defaults(&o);
        o.linsol = HYD_LINSOL_DENSE;   /* the session's: "auto" is dense there */
        o.rtol = k ? 1e-9 : 1e-6;
        hyd_sim_atol_for(o.rtol, o.atol);
        o.load = ld;
        if (!CHECK(hyd_simulate(&m, in, &o, &r) == 0)) fprintf(stderr, "  %s\n", r.msg);
        CHECK_INT(NSTEP + 1, (long)r.nrows);
        CHECK_INT(stride, r.stride);
        s = hyd_session_new(&m, &o, 0.0, NULL, NULL, err, sizeof err);
        if (!CHECK(s != NULL)) { fprintf(stderr, "  %s\n", err); hyd_result_free(&r); continue; }
        CHECK_INT(2, hyd_session_naxes(s));
        CHECK(step_run(s, &m, cmd, load, a) == 0);
        for (i = 0; i < 2; i++)
            for (c = 0; c <= NC; c++) {   /* NC: the shared pacc */
                const int off = c < NC ? hyd_sys_col(&m, i, cols[c]) : hyd_sys_col(&m, -1, HYD_COL_PACC);
                const double d = max_diff(a, stride, off, r.data, r.stride, off);
                /* 500 of the entry's absolute tolerances, as test_session's:
                 * the session stops at every 1 ms and restarts at every input
                 * change, so its steps are not the run's (global error, not
                 * the local tolerance); events located to CVODE's root
                 * tolerance in both */
                const double tol = 500 * o.atol[c < NC ? scale_of[c] : HYD_PCAP];
                if (c == NC && i) continue;
                printf("rtol %g: %s.%s max |session - simulate| %.3g (tol %.3g)\n", o.rtol,
                       c < NC ? NAMES[i] : "", c < NC ? col_names[c] : "pacc", d, tol);
                CHECK(d <= tol);
                if (k) CHECK(d < d6[i][c] / 100);
                else d6[i][c] = d;
            }
        /* the axes moved their own ways, and the larger one drew the supply down */
        CHECK(a[NSTEP * stride + hyd_sys_col(&m, 0, HYD_COL_X)] > 5.0);
        printf("elevator x: %.4f in at 0.3 s, %.4f in at 0.7 s\n",
               a[300 * stride + hyd_sys_col(&m, 1, HYD_COL_X)],
               a[700 * stride + hyd_sys_col(&m, 1, HYD_COL_X)]);
        CHECK(a[300 * stride + hyd_sys_col(&m, 1, HYD_COL_X)]
              - a[700 * stride + hyd_sys_col(&m, 1, HYD_COL_X)] < -0.1);
        printf("session: %ld steps, %ld events; simulate: %ld steps, %ld events\n",
               hyd_session_stats(s)->steps, hyd_session_stats(s)->events, r.stats.steps,
               r.stats.events);
        CHECK(hyd_session_stats(s)->events > 0);
        if (k) {   /* refusals: an axis out of range; a model with other axes */
            hyd_model m1;
            CHECK(hyd_session_set_command(s, 2, 0.1) == -1);
            CHECK(strstr(hyd_session_message(s), "axis 2") != NULL);
            CHECK(hyd_session_set_load(s, -1, 0.1) == -1);
            CHECK(hyd_model_init(&m1, &ps[0], err, sizeof err) == 0);
            CHECK(hyd_session_set_model(s, &m1) == -1);
            CHECK(strstr(hyd_session_message(s), "1 axes") != NULL);
            printf("refused: %s\n", hyd_session_message(s));
            /* the same model again is taken: the step goes on */
            CHECK(hyd_session_set_model(s, &m) == 0);
            CHECK(hyd_session_advance(s, 1.001) == 0);
        }
        hyd_session_free(s);
        hyd_result_free(&r);
    }
    free(a);
    free(ax);
    hyd_signal_release(c0);
    hyd_signal_release(c1);
    hyd_signal_release(l1);
}

/* N identical axes on an ideal supply, one command: each axis's row is the
 * one-axis session's, bit for bit (the axes' norm and one-axis Jacobian
 * increments: cvode.c's), for N = 1, 2, 4. */
static void test_identical(void)
{
    static const int ns[] = { 1, 2, 4 };
    hyd_params p = table1(), ps[HYD_AXES_MAX];
    hyd_model m1, m;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_signal *c0 = case1(), *l0 = hyd_signal_pulse(0.4, 0.3, 300.0);
    const hyd_signal *cmd[HYD_AXES_MAX], *load[HYD_AXES_MAX];
    double *a1 = malloc(sizeof(double) * HYD_NCOL * (NSTEP + 1)), *a;
    hyd_session *s;
    char err[256];
    int j, k, c;
    p.supply_kind = HYD_SUPPLY_IDEAL;
    hyd_sim_defaults(&o);
    CHECK(hyd_model_init(&m1, &p, err, sizeof err) == 0);
    s = hyd_session_new(&m1, &o, 0.0, NULL, NULL, err, sizeof err);
    for (k = 0; k < HYD_AXES_MAX; k++) { cmd[k] = c0; load[k] = l0; ps[k] = p; }
    CHECK(s && step_run(s, &m1, cmd, load, a1) == 0);
    CHECK(a1[NSTEP * HYD_NCOL + HYD_COL_X] > 5.0);
    hyd_session_free(s);
    for (j = 0; j < (int)(sizeof ns / sizeof *ns); j++) {
        const int n = ns[j];
        double d = 0;
        int stride;
        if (!(ax = build(&m, n, ps))) continue;
        stride = hyd_sys_stride(&m);
        a = malloc(sizeof(double) * (size_t)stride * (NSTEP + 1));
        s = hyd_session_new(&m, &o, 0.0, NULL, NULL, err, sizeof err);
        CHECK(s && step_run(s, &m, cmd, load, a) == 0);
        for (k = 0; k < n; k++)
            for (c = 0; c < HYD_NCOL; c++)
                d = fmax(d, max_diff(a, stride, hyd_sys_col(&m, k, c), a1, HYD_NCOL, c));
        printf("%d identical axes: max |axis - one-axis session| over every column %.3g\n", n, d);
        CHECK(d == 0.0);
        hyd_session_free(s);
        free(a);
        free(ax);
    }
    free(a1);
    hyd_signal_release(c0);
    hyd_signal_release(l0);
}

int main(void)
{
    test_vs_simulate();
    test_identical();
    return check_summary();
}
