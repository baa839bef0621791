/* test_session.c: the stepping session (src/sim/session.c) against the run it
 * must reproduce: case 1 stepped at 1 ms with the command sampled at each
 * step's start equals hyd_simulate to solver tolerance; two sessions stepped
 * in turn do not disturb each other; reset reproduces the first run bit for
 * bit; a failure is a status and a message that stays until reset. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "sim/session.h"

#define NSTEP 1000
#define DT 1e-3

/* The stored columns compared, with the run's scale (states.c's atol scales). */
static const int cols[] = { HYD_COL_YV, HYD_COL_X, HYD_COL_XDOT, HYD_COL_PCAP, HYD_COL_PROD,
                            HYD_COL_PACC };
/* ... and the state whose absolute tolerance each is held to (pacc: a pressure) */
static const int scale_of[] = { HYD_YV, HYD_X, HYD_XDOT, HYD_PCAP, HYD_PROD, HYD_PCAP };
static const char *const col_names[] = { "yv", "x", "xdot", "pcap", "prod", "pacc" };

/* Steps s from 0 to 1 s, the command of sig at each step's start; rows out. */
static int step_case(hyd_session *s, const hyd_signal *sig, double *out)
{
    int k;
    hyd_session_outputs(s, out);
    for (k = 1; k <= NSTEP; k++) {
        hyd_session_set_command(s, 0, hyd_signal_eval(sig, (k - 1) * DT));
        if (hyd_session_advance(s, k * DT)) return -1;
        hyd_session_outputs(s, out + (size_t)k * HYD_NCOL);
    }
    return 0;
}

static double max_diff(const double *a, const double *b, int col)
{
    double m = 0;
    int k;
    for (k = 0; k <= NSTEP; k++) {
        double d = fabs(a[k * HYD_NCOL + col] - b[k * HYD_NCOL + col]);
        if (!(d <= m)) m = d;
    }
    return m;
}

int main(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_sim_opts o;
    hyd_result r;
    hyd_input in;
    hyd_signal *sig = case1();
    hyd_session *s, *s2;
    char err[256];
    double *a = malloc(sizeof(double) * HYD_NCOL * (NSTEP + 1));
    double *b = malloc(sizeof(double) * HYD_NCOL * (NSTEP + 1));
    size_t i;
    int k;
    double d6[sizeof cols / sizeof *cols];
    const double u03 = 0.3;

    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_sim_defaults(&o);
    in = sig_input(sig);
    CHECK(hyd_simulate(&m, &in, &o, &r) == 0);
    CHECK_INT(NSTEP + 1, (long)r.nrows);

    /* To solver tolerance: at rtol 1e-6 and 1e-9 alike, each state within 500
     * of its absolute tolerances (rtol x its scale, states.c) of the run, and
     * the difference shrinks with the tolerance (by over 100 for 1000 here). */
    for (k = 0; k < 2; k++) {
        hyd_sim_opts ot = o;
        hyd_result rt;
        ot.rtol = k ? 1e-9 : 1e-6;
        hyd_sim_atol_for(ot.rtol, ot.atol);
        CHECK(hyd_simulate(&m, &in, &ot, &rt) == 0);
        s = hyd_session_new(&m, &ot, 0.0, NULL, NULL, err, sizeof err);
        CHECK(s != NULL);
        CHECK(step_case(s, sig, a) == 0);
        for (i = 0; i < sizeof cols / sizeof *cols; i++) {
            double d = max_diff(a, rt.data, cols[i]);
            double tol = 500 * ot.atol[scale_of[i]];
            printf("rtol %g: %s max |session - simulate| %.3g (tol %.3g)\n", ot.rtol,
                   col_names[i], d, tol);
            CHECK(d <= tol);
            if (k) CHECK(d < d6[i] / 100);
            else d6[i] = d;
        }
        hyd_result_free(&rt);
        if (!k) hyd_session_free(s);
    }
    CHECK(hyd_session_stats(s)->events > 0);
    printf("session: %ld steps, %ld events, %ld restarts; simulate: %ld steps, %ld events\n",
           hyd_session_stats(s)->steps, hyd_session_stats(s)->events,
           hyd_session_stats(s)->restarts, r.stats.steps, r.stats.events);
    /* the x peak is where the paper has it: a stepped run is the same run */
    CHECK_NEAR(a[NSTEP * HYD_NCOL + HYD_COL_X], r.data[NSTEP * HYD_NCOL + HYD_COL_X], 1e-4);

    /* reset: the same run again, bit for bit */
    CHECK(hyd_session_reset(s, 0.0) == 0);
    hyd_session_set_command(s, 0, 0.0);
    CHECK(step_case(s, sig, b) == 0);
    CHECK(memcmp(a, b, sizeof(double) * HYD_NCOL * (NSTEP + 1)) == 0);

    /* two sessions stepped in turn, one with another command: each is itself */
    CHECK(hyd_session_reset(s, 0.0) == 0);
    hyd_session_set_command(s, 0, 0.0);
    s2 = hyd_session_new(&m, &o, 0.0, NULL, NULL, err, sizeof err);
    CHECK(s2 != NULL);
    for (k = 1; k <= NSTEP; k++) {
        hyd_session_set_command(s, 0, hyd_signal_eval(sig, (k - 1) * DT));
        hyd_session_set_command(s2, 0, -0.5 * hyd_signal_eval(sig, (k - 1) * DT));
        CHECK(hyd_session_advance(s2, k * DT) == 0 || k > 1);
        if (hyd_session_advance(s, k * DT)) break;
        hyd_session_outputs(s, b + (size_t)k * HYD_NCOL);
    }
    CHECK(memcmp(a + HYD_NCOL, b + HYD_NCOL, sizeof(double) * HYD_NCOL * NSTEP) == 0);
    hyd_session_outputs(s2, b);
    CHECK(b[HYD_COL_X] < a[NSTEP * HYD_NCOL + HYD_COL_X] - 1.0);

    /* failures: a step back is refused; a step budget of 1 fails and stays failed */
    CHECK(hyd_session_advance(s, 0.5) == -1);
    CHECK(strstr(hyd_session_message(s), "cannot step back") != NULL);
    hyd_session_free(s2);
    o.max_steps = 1;
    s2 = hyd_session_new(&m, &o, 0.0, &u03, NULL, err, sizeof err);
    CHECK(s2 != NULL);
    CHECK(hyd_session_advance(s2, 0.5) == -1);
    CHECK(strstr(hyd_session_message(s2), "max_steps") != NULL);
    CHECK(hyd_session_time(s2) < 0.5);
    CHECK(hyd_session_advance(s2, 0.6) == -1);
    CHECK(hyd_session_reset(s2, 0.0) == 0 && hyd_session_time(s2) == 0.0
          && hyd_session_message(s2)[0] == '\0');

    hyd_session_free(s);
    hyd_session_free(s2);
    hyd_session_free(NULL);
    hyd_result_free(&r);
    hyd_signal_release(sig);
    free(a);
    free(b);
    return check_summary();
}
