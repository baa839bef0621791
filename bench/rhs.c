/* bench/rhs.c: the cost of one right-hand side evaluation, and of whole runs of
 * case 1 from C (no Lua), so that the overhead factor
 *   total time / (RHS evaluations x one RHS)
 * is known for each method. Measures and prints; asserts nothing.
 *   build/bench/bench_rhs [reps=200]          (built by bench/CMakeLists.txt) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model/model.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "fixtures.h"
#include "timing.h"

static volatile double sink;

/* ns per call of f over n calls, median of 7 batches */
#define TIME_NS(out, n, body) do {                                  \
        double tb_[7]; int b_; long i_;                              \
        for (b_ = 0; b_ < 7; b_++) {                                 \
            double t0_ = now();                                      \
            for (i_ = 0; i_ < (n); i_++) { body; }                   \
            tb_[b_] = (now() - t0_) / (n) * 1e9;                     \
        }                                                            \
        qsort(tb_, 7, sizeof tb_[0], cmp);                           \
        (out) = tb_[3];                                              \
    } while (0)

int main(int argc, char **argv)
{
    const int reps = argc > 1 ? atoi(argv[1]) : 200;
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    char err[256];
    double s[HYD_NSTATE], f[HYD_NSTATE], g[HYD_NROOT], row[HYD_NCOL];
    double t_rhs, t_roots, t_out, t_sig, u = 0.3;
    hyd_signal *c03, *s1, *s2, *d, *cmd;
    static const struct { const char *name; int method; double rtol, dt, out; } runs[] = {
        { "bdf 1e-6", HYD_METHOD_BDF, 1e-6, 0, 1e-3 },
        { "bdf 1e-6", HYD_METHOD_BDF, 1e-6, 0, 1.0 },
        { "adams 1e-6", HYD_METHOD_ADAMS, 1e-6, 0, 1e-3 },
        { "adams 1e-6", HYD_METHOD_ADAMS, 1e-6, 0, 1.0 },
        { "rk4 1e-3", HYD_METHOD_RK4, 0, 1e-3, 1e-3 },
        { "rk4 1e-3", HYD_METHOD_RK4, 0, 1e-3, 1.0 },
        { "rk4 1e-4", HYD_METHOD_RK4, 0, 1e-4, 1.0 },
    };
    size_t r;

    if (hyd_model_init(&m, &p, err, sizeof err) != 0) { fprintf(stderr, "%s\n", err); return 1; }
    /* a representative moving state of case 1: extending, spool open */
    memset(&mode, 0, sizeof mode);
    mode.region = 1;
    mode.fasf = -p.fcol;
    s[HYD_YV] = 0.3; s[HYD_X] = 4.0; s[HYD_XDOT] = 17.0;
    s[HYD_PCAP] = 1500.0; s[HYD_PROD] = 800.0; s[HYD_DELVOL] = 5.0;

    c03 = hyd_signal_const(0.3); s1 = hyd_signal_step(0.2); s2 = hyd_signal_step(0.7);
    d = hyd_signal_sub(s1, s2); cmd = hyd_signal_mul(c03, d);

    TIME_NS(t_rhs, 1000000, (s[HYD_DELVOL] += 1e-12, hyd_model_rhs(&m, &mode, s, u, f), sink = f[2]));
    TIME_NS(t_roots, 1000000, (s[HYD_DELVOL] += 1e-12, hyd_model_roots(&m, &mode, s, u, g), sink = g[0]));
    TIME_NS(t_out, 1000000, (s[HYD_DELVOL] += 1e-12, hyd_model_outputs(&m, &mode, 0.4, s, u, row), sink = row[5]));
    TIME_NS(t_sig, 1000000, (sink = hyd_signal_eval_seg(cmd, 0.4 + 1e-9 * (double)i_, 0.2)));
    printf("one call, ns (median of 7 batches of 1e6)\n");
    printf("  hyd_model_rhs      %7.1f\n  hyd_model_roots    %7.1f\n"
           "  hyd_model_outputs  %7.1f\n  signal (case 1)    %7.1f\n",
           t_rhs, t_roots, t_out, t_sig);

    printf("\ncase 1 from C, %d runs: median ms (min-max), counts, overhead factor\n", reps);
    printf("%-11s %-6s %8s %8s %8s %6s %6s %6s %5s %7s\n", "method", "output", "median",
           "min", "max", "steps", "rhs", "roots", "jac", "factor");
    for (r = 0; r < sizeof runs / sizeof runs[0]; r++) {
        hyd_sim_opts o;
        hyd_input in = sig_input(cmd);
        hyd_result res;
        double *tt = malloc(reps * sizeof *tt), med;
        int i;
        hyd_sim_defaults(&o);
        o.method = runs[r].method;
        if (runs[r].rtol > 0) { o.rtol = runs[r].rtol; hyd_sim_atol_for(o.rtol, o.atol); }
        o.dt = runs[r].dt;
        o.output_dt = runs[r].out;
        for (i = 0; i < reps; i++) {
            double t0 = now();
            hyd_simulate(&m, &in, &o, &res);
            tt[i] = (now() - t0) * 1e3;
            if (i + 1 < reps) hyd_result_free(&res);
        }
        qsort(tt, reps, sizeof *tt, cmp);
        med = tt[reps / 2];
        /* a root evaluation costs about one RHS (both evaluate the model once) */
        printf("%-11s %-6s %8.4f %8.4f %8.4f %6ld %6ld %6ld %5ld %7.2f%s\n", runs[r].name,
               runs[r].out < 1.0 ? "1 ms" : "ends", med, tt[0], tt[reps - 1],
               res.stats.steps, res.stats.rhs_evals, res.stats.root_evals, res.stats.jac_evals,
               med * 1e6 / ((double)res.stats.rhs_evals * t_rhs),
               res.status ? " FAILED" : "");
        hyd_result_free(&res);
        free(tt);
    }
    hyd_signal_release(cmd); hyd_signal_release(d); hyd_signal_release(s2);
    hyd_signal_release(s1); hyd_signal_release(c03);
    return 0;
}
