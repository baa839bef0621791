/* bench/handrk4.c: issue 17's goal "case 1 at <= 1e-3 in with the fastest
 * method <= 0.4x a hand-written C RK4 of the same model", measured side by side
 * in one process. The baseline is what a C programmer writes against
 * src/model alone: classical RK4 at a fixed dt, steps cut at the command's two
 * corners, the switching functions evaluated with k1 at each step's start
 * (hyd_model_rhs_roots: one model evaluation), a crossing located by redoing
 * the step shorter (secant on its length), then hyd_model_event; no driver, no
 * output rows, no signal tree (the command is 0.3 between 0.2 and 0.7 s). Its
 * dt is the largest of a list that keeps max |dx| <= 1e-3 in. Against it:
 * hyd_simulate (no Lua) with erk, rk4 and BDF, output only at the ends for the
 * time, max |dx| from the same settings sampled every 1 ms; both against BDF at
 * rtol 1e-11 (linear interpolation of its 10 us samples). Runs interleave
 * round by round, so load on the machine hits all alike; medians. Measures and
 * prints; asserts nothing.
 *   build/bench/bench_handrk4 [rounds=200] [listing]     (bench/CMakeLists.txt) */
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

#define N HYD_NSTATE
#define MAXPTS 200000


/* --- the hand-written RK4 ---------------------------------------------------- */

static int crossed(double ga, double gb, int dir)
{
    return (dir >= 0 && ga < 0 && gb >= 0) || (dir <= 0 && ga > 0 && gb <= 0);
}

/* One RK4 step over the system's n states (the model reads and writes no more;
 * ys: scratch, zeroed once by the caller). */
static void rk4_step(const hyd_model *m, const hyd_mode *mode, double u, const double *y,
                     const double *k1, double h, double *y1, int n, double *ys)
{
    double k2[N], k3[N], k4[N];
    int i;
    for (i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * k1[i];
    hyd_model_rhs(m, mode, ys, u, k2);
    for (i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * k2[i];
    hyd_model_rhs(m, mode, ys, u, k3);
    for (i = 0; i < n; i++) ys[i] = y[i] + h * k3[i];
    hyd_model_rhs(m, mode, ys, u, k4);
    for (i = 0; i < n; i++) y1[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/* Case 1 to t_end at dt; x at each step's end into tx/xx (*np points) when not
 * NULL. Returns the model evaluations made. */
static long hand_rk4(const hyd_model *m, double dt, double t_end, double *tx, double *xx,
                     size_t *np)
{
    static const double corners[] = { 0.2, 0.7 };
    hyd_mode mode;
    double y[N], k1[N], g[HYD_NROOT], y1[N], k1n[N], g1[HYD_NROOT], ys[N], t = 0.0, u = 0.0;
    int dir[HYD_NROOT], ev[HYD_NROOT], i, c = 0;
    const int ns = hyd_model_nstate(m);
    const size_t bytes = sizeof(double) * (size_t)ns;
    long evals = 0;
    size_t n = 0;

    memset(y, 0, sizeof y); memset(k1, 0, sizeof k1);
    memset(y1, 0, sizeof y1); memset(k1n, 0, sizeof k1n); memset(ys, 0, sizeof ys);
    memset(&mode, 0, sizeof mode);
    hyd_model_initial(m, u, y, &mode);
    hyd_model_root_dirs(m, &mode, dir);
    hyd_model_rhs_roots(m, &mode, y, u, k1, g);
    evals++;
    while (t < t_end - 1e-12) {
        double tb = c < 2 ? corners[c] : t_end, h = dt, lo = 0.0, hi = 0.0, glo = 0.0, ghi = 0.0;
        int any = 0, k = -1, it;
        if (t + h > tb - 1e-12) h = tb - t;
        rk4_step(m, &mode, u, y, k1, h, y1, ns, ys);
        hyd_model_rhs_roots(m, &mode, y1, u, k1n, g1);
        evals += 4;
        for (i = 0; i < HYD_NROOT; i++)
            if (crossed(g[i], g1[i], dir[i])) {
                double frac = g[i] / (g[i] - g1[i]);   /* the earliest linear estimate */
                if (!any || frac * h < hi) { hi = frac * h; k = i; }
                any = 1;
            }
        if (any) {
            /* secant on the step length for component k, bracketed in [lo, h] */
            double hs = h;
            lo = 0.0; glo = g[k]; hi = h; ghi = g1[k];
            for (it = 0; it < 6; it++) {
                hs = hi - ghi * (hi - lo) / (ghi - glo);
                if (!(hs > lo && hs < hi)) hs = 0.5 * (lo + hi);
                rk4_step(m, &mode, u, y, k1, hs, y1, ns, ys);
                hyd_model_rhs_roots(m, &mode, y1, u, k1n, g1);
                evals += 4;
                if (crossed(g[k], g1[k], dir[k])) { hi = hs; ghi = g1[k]; }
                else { lo = hs; glo = g1[k]; }
                if (hi - lo < 1e-9) break;
            }
            if (!crossed(g[k], g1[k], dir[k])) {   /* end just past the root */
                hs = hi;
                rk4_step(m, &mode, u, y, k1, hs, y1, ns, ys);
                hyd_model_rhs_roots(m, &mode, y1, u, k1n, g1);
                evals += 4;
            }
            for (i = 0; i < HYD_NROOT; i++)       /* every root crossed there */
                ev[i] = crossed(g[i], g1[i], dir[i]) ? (g1[i] > g[i] ? 1 : -1) : 0;
            t += hs;
            memcpy(y, y1, bytes);
            hyd_model_event(m, &mode, y, u, ev);
        } else {
            t += h;
            memcpy(y, y1, bytes);
            if (t >= tb - 1e-12 && c < 2) {     /* a corner: the command's new value */
                t = tb;
                u = c == 0 ? 0.3 : 0.0;
                c++;
                hyd_model_refresh(m, &mode, y, u);
            } else {
                memcpy(k1, k1n, bytes);
                memcpy(g, g1, sizeof g);
                goto row;
            }
        }
        hyd_model_root_dirs(m, &mode, dir);
        hyd_model_rhs_roots(m, &mode, y, u, k1, g);
        evals++;
    row:
        if (tx && n < MAXPTS) { tx[n] = t; xx[n] = y[HYD_X]; n++; }
    }
    if (np) *np = n;
    return evals;
}

/* --- accuracy ------------------------------------------------------------------ */

static hyd_result ref;      /* BDF at rtol 1e-11, every 10 us */

static double ref_x(double t)
{
    const double dt = 1e-5;
    size_t i = (size_t)(t / dt);
    double a;
    if (i + 1 >= ref.nrows) return ref.data[(ref.nrows - 1) * HYD_NCOL + HYD_COL_X];
    a = (t - ref.data[i * HYD_NCOL + HYD_COL_T]) / dt;
    return (1 - a) * ref.data[i * HYD_NCOL + HYD_COL_X] + a * ref.data[(i + 1) * HYD_NCOL + HYD_COL_X];
}

static double maxdx_pts(const double *tx, const double *xx, size_t n)
{
    double d = 0.0;
    size_t i;
    for (i = 0; i < n; i++) d = fmax(d, fabs(xx[i] - ref_x(tx[i])));
    return d;
}

static double maxdx_run(const hyd_result *r)
{
    double d = 0.0;
    size_t i;
    for (i = 0; i < r->nrows; i++)
        d = fmax(d, fabs(r->data[i * HYD_NCOL + HYD_COL_X] - ref_x(r->data[i * HYD_NCOL + HYD_COL_T])));
    return d;
}

/* --- the runs ------------------------------------------------------------------ */

typedef struct conf {
    const char *name;
    int method, pair;
    double v;             /* rtol, or dt for the RK4s */
    int hand;             /* 1: the hand-written RK4 */
    double dx, *times;
    long evals, events;
} conf;

static void sim_opts(const conf *c, hyd_sim_opts *o, double out)
{
    hyd_sim_defaults(o);
    o->method = c->method;
    o->pair = c->pair;
    if (c->method == HYD_METHOD_RK4) { o->dt = c->v; o->max_steps = 10000000; }
    else { o->rtol = c->v; hyd_sim_atol_for(o->rtol, o->atol); }
    o->output_dt = out;
}

int main(int argc, char **argv)
{
    const int rounds = argc > 1 ? atoi(argv[1]) : 200;
    const int listing_preset = argc > 2 && strcmp(argv[2], "listing") == 0;
    static conf confs[] = {
        { "hand rk4", 0, 0, 1.4e-3, 1, 0, 0, 0, 0 },
        { "hand rk4", 0, 0, 1.25e-3, 1, 0, 0, 0, 0 },
        { "hand rk4", 0, 0, 1e-3, 1, 0, 0, 0, 0 },
        { "hand rk4", 0, 0, 5e-4, 1, 0, 0, 0, 0 },
        { "rk4", HYD_METHOD_RK4, 0, 1.4e-3, 0, 0, 0, 0, 0 },
        { "rk4", HYD_METHOD_RK4, 0, 1.25e-3, 0, 0, 0, 0, 0 },
        { "rk4", HYD_METHOD_RK4, 0, 1e-3, 0, 0, 0, 0, 0 },
        { "erk bs3", HYD_METHOD_ERK, HYD_ERK_BS3, 1e-3, 0, 0, 0, 0, 0 },
        { "erk bs3", HYD_METHOD_ERK, HYD_ERK_BS3, 6e-4, 0, 0, 0, 0, 0 },
        { "erk bs3", HYD_METHOD_ERK, HYD_ERK_BS3, 3e-4, 0, 0, 0, 0, 0 },
        { "erk bs3", HYD_METHOD_ERK, HYD_ERK_BS3, 1e-4, 0, 0, 0, 0, 0 },
        { "erk dp5", HYD_METHOD_ERK, HYD_ERK_DP5, 1e-3, 0, 0, 0, 0, 0 },
        { "erk dp5", HYD_METHOD_ERK, HYD_ERK_DP5, 3e-4, 0, 0, 0, 0, 0 },
        { "erk dp5", HYD_METHOD_ERK, HYD_ERK_DP5, 1e-4, 0, 0, 0, 0, 0 },
        { "bdf", HYD_METHOD_BDF, 0, 1e-4, 0, 0, 0, 0, 0 },
        { "bdf", HYD_METHOD_BDF, 0, 1e-5, 0, 0, 0, 0, 0 },
    };
    const size_t nc = sizeof confs / sizeof confs[0];
    hyd_params p = listing_preset ? listing() : table1();
    hyd_model m;
    char err[256];
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    double *tx = malloc(MAXPTS * sizeof *tx), *xx = malloc(MAXPTS * sizeof *xx);
    const conf *base = NULL, *best = NULL;
    size_t c, np;
    int k;

    if (!tx || !xx || hyd_model_init(&m, &p, err, sizeof err) != 0) return 1;
    hyd_sim_defaults(&o);
    o.rtol = 1e-11;
    hyd_sim_atol_for(o.rtol, o.atol);
    o.output_dt = 1e-5;
    if (hyd_simulate(&m, &in, &o, &ref) != 0) { fprintf(stderr, "reference: %s\n", ref.msg); return 1; }

    for (c = 0; c < nc; c++) {          /* accuracy and counts */
        conf *f = &confs[c];
        f->times = malloc(rounds * sizeof *f->times);
        if (!f->times) return 1;
        if (f->hand) {
            f->evals = hand_rk4(&m, f->v, 1.0, tx, xx, &np);
            f->dx = maxdx_pts(tx, xx, np);
        } else {
            hyd_result r;
            sim_opts(f, &o, 1e-3);
            hyd_simulate(&m, &in, &o, &r);
            f->dx = r.status == 0 ? maxdx_run(&r) : NAN;
            f->evals = r.stats.rhs_evals + r.stats.root_evals;
            f->events = r.stats.events;
            hyd_result_free(&r);
        }
    }
    for (k = 0; k < rounds; k++)        /* time, interleaved */
        for (c = 0; c < nc; c++) {
            conf *f = &confs[c];
            double t0 = now();
            if (f->hand) {
                hand_rk4(&m, f->v, 1.0, NULL, NULL, NULL);
            } else {
                hyd_result r;
                sim_opts(f, &o, 1.0);
                hyd_simulate(&m, &in, &o, &r);
                hyd_result_free(&r);
            }
            f->times[k] = (now() - t0) * 1e6;
        }
    printf("case 1, %s preset, %d interleaved rounds; max |dx| vs BDF rtol 1e-11\n",
           listing_preset ? "listing" : "Table I", rounds);
    printf("%-9s %-8s %10s %10s %7s %10s\n", "method", "setting", "median us", "min us",
           "evals", "max|dx| in");
    for (c = 0; c < nc; c++) {
        conf *f = &confs[c];
        qsort(f->times, rounds, sizeof *f->times, cmp);
        printf("%-9s %-8g %10.1f %10.1f %7ld %10.2e\n", f->name, f->v, f->times[rounds / 2],
               f->times[0], f->evals, f->dx);
        if (!(f->dx <= 1e-3)) continue;
        if (f->hand) { if (!base || f->v > base->v) base = f; }
        else if (!best || f->times[rounds / 2] < best->times[rounds / 2]) best = f;
    }
    if (base && best)
        printf("\nbaseline: hand rk4 dt = %g s, %.1f us; fastest at <= 1e-3 in: %s %g, %.1f us"
               " = %.2fx the baseline (goal <= 0.4x)\n", base->v, base->times[rounds / 2],
               best->name, best->v, best->times[rounds / 2],
               best->times[rounds / 2] / base->times[rounds / 2]);
    for (c = 0; c < nc; c++) free(confs[c].times);
    free(tx); free(xx);
    hyd_result_free(&ref);
    hyd_signal_release(cmd);
    return 0;
}
