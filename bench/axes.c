/* bench/axes.c: several axes on one supply (src/model/axes.c): the paper's case
 * 1 on its accumulator, and on an ideal supply, with 1 axis (legacy, and as a
 * one-axis system) and with N identical axes, BDF and RK4 (dt 1e-4): per
 * system the median time of a run,
 * its ratio to the legacy one, steps, RHS evaluations (the Jacobians' included,
 * CVODE's and ours; one of an axis alone counts one), Jacobians, events,
 * Newton convergence failures, and the time per RHS per axis. The issue's
 * goal: 6 axes in at most 8x one axis's time. Measures and prints; asserts
 * nothing (the load of the machine is the reader's to note: uptime).
 *   build/bench/bench_axes [reps=9 [method]]    (built by bench/CMakeLists.txt) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/axes.h"
#include "model/supply.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "fixtures.h"
#include "timing.h"

static const char *const NAMES[HYD_AXES_MAX] = {
    "a0", "a1", "a2", "a3", "a4", "a5", "a6", "a7",
    "a8", "a9", "a10", "a11", "a12", "a13", "a14", "a15"
};

/* The median of reps runs of m (n inputs in) with method; the last run's stats. */
static double median_run(const hyd_model *m, const hyd_input *in, int method, int reps,
                         hyd_stats *st)
{
    double *t = malloc(sizeof(double) * (size_t)reps), med;
    hyd_sim_opts o;
    int i;
    hyd_sim_defaults(&o);
    o.method = method;
    o.dt = 1e-4;
    for (i = 0; i < reps; i++) {
        hyd_result r;
        double t0 = now();
        if (hyd_simulate(m, in, &o, &r) != 0) fprintf(stderr, "run failed: %s\n", r.msg);
        t[i] = now() - t0;
        *st = r.stats;
        hyd_result_free(&r);
    }
    qsort(t, (size_t)reps, sizeof *t, cmp);
    med = t[reps / 2];
    free(t);
    return med;
}

int main(int argc, char **argv)
{
    const int reps = argc > 1 ? atoi(argv[1]) : 9;
    static const int ns[] = { 1, 2, 3, 6 };
    static const int methods[] = { HYD_METHOD_BDF, HYD_METHOD_RK4 };
    hyd_signal *c1 = case1();
    hyd_input in[HYD_AXES_MAX];
    hyd_params p[HYD_AXES_MAX];
    hyd_axes *ax = malloc(sizeof *ax);
    hyd_model m1, m;
    char err[512];
    int j, k, mi, sk;
    if (!ax) return 1;
    for (sk = 0; sk < 2; sk++) {
    for (k = 0; k < HYD_AXES_MAX; k++) {
        p[k] = table1();
        p[k].supply_kind = sk ? HYD_SUPPLY_IDEAL : HYD_SUPPLY_ACCUMULATOR;
        in[k] = sig_input(c1);
    }
    if (hyd_model_init(&m1, &p[0], err, sizeof err) != 0) { fprintf(stderr, "%s\n", err); return 1; }
    printf("case 1 (Table I, %s supply), %d runs each, median\n", sk ? "ideal" : "accumulator",
           reps);
    printf("%-6s %-8s %10s %7s %7s %7s %5s %5s %5s %12s\n", "method", "system", "ms", "ratio",
           "steps", "rhs", "jac", "ev", "ncf", "us/rhs/axis");
    for (mi = 0; mi < 2; mi++) {
        hyd_stats st;
        double t1;
        if (argc > 2 && strcmp(argv[2], hyd_method_names[methods[mi]]) != 0) continue;
        t1 = median_run(&m1, in, methods[mi], reps, &st);
        printf("%-6s %-8s %10.3f %7.2f %7ld %7ld %5ld %5ld %5ld %12.3f\n",
               hyd_method_names[methods[mi]], "legacy", 1e3 * t1, 1.0, st.steps,
               st.rhs_evals + st.lin_rhs_evals, st.jac_evals, st.events, st.conv_fails,
               1e6 * t1 / (double)(st.rhs_evals + st.lin_rhs_evals));
        for (j = 0; j < (int)(sizeof ns / sizeof ns[0]); j++) {
            char name[16];
            double t;
            if (hyd_model_init_axes(&m, ax, ns[j], p, NAMES, err, sizeof err) != 0) {
                fprintf(stderr, "%s\n", err);
                return 1;
            }
            t = median_run(&m, in, methods[mi], reps, &st);
            snprintf(name, sizeof name, "%d axes", ns[j]);
            printf("%-6s %-8s %10.3f %7.2f %7ld %7ld %5ld %5ld %5ld %12.3f\n",
                   hyd_method_names[methods[mi]], name, 1e3 * t, t / t1, st.steps,
                   st.rhs_evals + st.lin_rhs_evals, st.jac_evals, st.events, st.conv_fails,
                   1e6 * t / (double)(st.rhs_evals + st.lin_rhs_evals) / ns[j]);
        }
    }
    }
    hyd_signal_release(c1);
    free(ax);
    return 0;
}
