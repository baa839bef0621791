/* bench/linsol.c: CVODE's linear solvers (solver.linear_solver: dense, band,
 * sparse; src/sim/linsol.c) on systems with segmented lines, from the paper's
 * (no line) to four lines of 16 segments (137 states): the Jacobian's
 * structure (nonzeros, colours, bandwidths in the model's layout and after
 * reordering), then per solver the median time of a case 1 BDF run, its steps,
 * RHS, Jacobians and the RHS those took, and x(1 s) against dense's. The
 * crossover sets HYD_LINSOL_AUTO_MIN (simulate.h). Then several axes on the
 * accumulator (axes.h), with and without lines (x(1 s) of the first axis).
 * Measures and prints; asserts nothing.
 *   build/bench/bench_linsol [reps=7]          (built by bench/CMakeLists.txt) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/axes.h"
#include "model/model.h"
#include "sim/jacobian.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "fixtures.h"
#include "timing.h"

/* A system with nl lines (supply, return, cap, rod in that order) of nseg
 * segments, 240 in long, 0.5 in bore. */
static int system_of(hyd_model *m, int nl, int nseg)
{
    hyd_params p = table1();
    char err[256];
    int l;
    for (l = 0; l < nl; l++) {
        p.line[l].length = 240.0;
        p.line[l].diameter = 0.5;
        p.line[l].segments = nseg;
    }
    if (hyd_model_init(m, &p, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}

/* The machine's load, printed with the numbers (the benches take medians under it). */
static void print_load(const char *when)
{
    char buf[128] = "?";
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (!fgets(buf, sizeof buf, f)) buf[0] = 0;
        fclose(f);
    }
    buf[strcspn(buf, "\n")] = 0;
    printf("load average %s: %s\n", when, buf);
}

/* One system: its structure, then each solver's median run. */
static void measure(const char *name, const hyd_model *m, const hyd_input *in, int reps)
{
    hyd_jac jc;
    double x_dense = 0.0;
    int ls;
    if (hyd_jac_init(&jc, m)) return;
    for (ls = HYD_LINSOL_DENSE; ls < HYD_NLINSOL; ls++) {
        hyd_sim_opts o;
        hyd_result r;
        double *t = malloc((size_t)reps * sizeof *t), x1 = 0.0;
        int k;
        hyd_sim_defaults(&o);
        o.linsol = ls;
        for (k = 0; k < reps; k++) {
            double t0 = now();
            hyd_simulate(m, in, &o, &r);
            t[k] = now() - t0;
            /* x(1 s) of the (first) axis */
            x1 = r.data[(r.nrows - 1) * (size_t)r.stride + hyd_sys_col(m, 0, HYD_COL_X)];
            if (k + 1 < reps) hyd_result_free(&r);
        }
        qsort(t, (size_t)reps, sizeof *t, cmp);
        if (ls == HYD_LINSOL_DENSE) {
            x_dense = x1;
            printf("%-13s %4d %5d %4d %6d %8d | ", name, jc.n, jc.nnz, jc.ncolor, jc.ml + jc.mu,
                   jc.ml0 + jc.mu0);
        } else {
            printf("%-13s %4s %5s %4s %6s %8s | ", "", "", "", "", "", "");
        }
        printf("%-6s %9.3f %6ld %6ld %4ld %7ld %10.2e%s\n", hyd_linsol_names[ls],
               t[reps / 2] * 1e3, r.stats.steps, r.stats.rhs_evals, r.stats.jac_evals,
               r.stats.lin_rhs_evals, x1 - x_dense, r.status ? " FAILED" : "");
        hyd_result_free(&r);
        free(t);
    }
    printf("%-13s auto picks %s\n", "", hyd_linsol_names[hyd_linsol_pick(HYD_LINSOL_AUTO, jc.n)]);
    hyd_jac_free(&jc);
}

int main(int argc, char **argv)
{
    const int reps = argc > 1 ? atoi(argv[1]) : 7;
    static const struct { int nl, nseg; } sys[] = {
        { 0, 0 }, { 1, 1 }, { 1, 2 }, { 4, 1 }, { 1, 4 }, { 2, 4 }, { 1, 8 }, { 4, 2 },
        { 1, 12 }, { 4, 3 }, { 1, 16 }, { 2, 8 }, { 4, 4 }, { 2, 16 }, { 4, 8 }, { 3, 16 },
        { 4, 12 }, { 4, 16 },
    };
    /* several axes on the accumulator (axes.h), each with nl lines of nseg */
    static const struct { int naxes, nl, nseg; } multi[] = {
        { 2, 0, 0 }, { 6, 0, 0 }, { 2, 4, 4 }, { 6, 4, 2 }, { 6, 4, 4 }, { 3, 4, 16 },
    };
    static const char *const names[HYD_AXES_MAX] = { "a0", "a1", "a2", "a3", "a4", "a5" };
    hyd_signal *c1 = case1();
    hyd_input in[HYD_AXES_MAX];
    hyd_axes *ax = malloc(sizeof *ax);
    size_t s;
    int k;
    for (k = 0; k < HYD_AXES_MAX; k++) in[k] = sig_input(c1);
    print_load("before");
    printf("case 1, BDF rtol 1e-6, output_dt 1e-3, median of %d runs per solver\n", reps);
    printf("%-13s %4s %5s %4s %6s %8s | %-6s %9s %6s %6s %4s %7s %10s\n", "lines", "n", "nnz",
           "col", "ml+mu", "(layout)", "solver", "ms", "steps", "rhs", "jac", "jac-rhs",
           "dx(1 s)");
    for (s = 0; s < sizeof sys / sizeof sys[0]; s++) {
        hyd_model m;
        char name[32];
        if (system_of(&m, sys[s].nl, sys[s].nseg)) return 1;
        snprintf(name, sizeof name, "%d x %d", sys[s].nl, sys[s].nseg);
        measure(name, &m, in, reps);
    }
    for (s = 0; ax && s < sizeof multi / sizeof multi[0]; s++) {
        hyd_model m1, m;
        hyd_params p[HYD_AXES_MAX];
        char name[32], err[512];
        if (system_of(&m1, multi[s].nl, multi[s].nseg)) return 1;
        for (k = 0; k < multi[s].naxes; k++) p[k] = m1.p;
        if (hyd_model_init_axes(&m, ax, multi[s].naxes, p, names, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            return 1;
        }
        snprintf(name, sizeof name, "%d axes %dx%d", multi[s].naxes, multi[s].nl, multi[s].nseg);
        measure(name, &m, in, reps);
    }
    print_load("after");
    free(ax);
    hyd_signal_release(c1);
    return 0;
}
