/* fixtures.h: what the C tests and benchmarks share: the paper's Table I parameter
 * set (lua/hyd/presets.lua's default: the listing's CONSTANT lines with Kq_act = 0,
 * 2050 lb moving weight as 50 piston + 2000 load, and a 25 Hz valve) and the
 * listing's, a signal as the solver's command input, and the three cases'
 * commands (paper_run: the six runs of the two presets). */
#ifndef HYD_TEST_FIXTURES_H
#define HYD_TEST_FIXTURES_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/axes.h"
#include "model/params.h"
#include "sim/signal.h"
#include "sim/simulate.h"

static inline hyd_params table1(void)
{
    hyd_params p;
    memset(&p, 0, sizeof p);
    p.servfl = 40.0; p.servpr = 1000.0; p.dband = 0.02;
    p.tau = 1.0 / (2.0 * 3.14159265358979323846 * 25.0); p.laminar_dp = 0.0;
    p.vorder = 1.0;   /* first-order spool; wn_hz, zeta, rate_limit 0 */
    p.pump_flow = 12.0; p.node_vol = 20.0;   /* the presets' (unused) pump */
    p.relief_crack = 3000.0; p.relief_full = 3200.0;
    p.pn2chg = 1800.0; p.volacc = 5.0; p.gamm = 1.4;
    p.kqsup = p.kqret = p.kqcap = p.kqrod = 0.0125;
    p.poilcg = 3000.0; p.pret = 25.0; p.bulk = 100000.0;
    p.rho = 7.95e-5; p.nu = 0.0217;   /* the presets' oil (segmented lines only) */
    p.cystk = 17.0; p.cydia = 2.0; p.roddia = 1.375;
    p.wactr = 50.0; p.wload = 2000.0; p.kfv = 50.0;
    p.fstk = 75.0; p.fcol = 50.0; p.kqact = 0.0;
    p.angle = 90.0;   /* vertical; rod_cap, spring and damper 0 as in the paper */
    p.all = 0.5; p.aul = 16.5; p.ix = 0.0; p.end_stop = HYD_STOP_LISTING;
    p.ll = 5.0; p.ul = 5000.0;
    p.atm = 14.7; p.accg = 386.4; p.inpgal = 231.0; p.cnvrt = 3.85;
    return p;
}

/* The listing's CONSTANT lines as printed: Table I but for the three values
 * they disagree in (KQACT = 0.01, WACTR = 500 lb, TAU = 0.006 s). */
static inline hyd_params listing(void)
{
    hyd_params p = table1();
    p.kqact = 0.01; p.wactr = 500.0; p.tau = 0.006;
    return p;
}

/* A system of n axes with the sets p[] and names[] into m, its axes' storage on
 * the heap (the caller frees it); NULL, the reason on stderr, when refused. */
static inline hyd_axes *axes_new(hyd_model *m, int n, const hyd_params *p,
                                 const char *const *names)
{
    hyd_axes *ax = malloc(sizeof *ax);
    char err[512] = "out of memory";
    if (ax && hyd_model_init_axes(m, ax, n, p, names, err, sizeof err) == 0) return ax;
    fprintf(stderr, "  axes_new: %s\n", err);
    free(ax);
    return NULL;
}

/* A signal as the solver's input (the driver finds its breakpoints itself). */
static inline hyd_input sig_input(const hyd_signal *s)
{
    hyd_input in;
    memset(&in, 0, sizeof in);
    in.sig = s;
    return in;
}

/* The paper's case 1 command, 0.3*(step(.2) - step(.7)), built as the Lua sugar
 * builds it; a new reference. */
static inline hyd_signal *case1(void)
{
    hyd_signal *k = hyd_signal_const(0.3), *a = hyd_signal_step(0.2),
               *b = hyd_signal_step(0.7), *d = hyd_signal_sub(a, b),
               *r = hyd_signal_mul(k, d);
    hyd_signal_release(k);
    hyd_signal_release(a);
    hyd_signal_release(b);
    hyd_signal_release(d);
    return r;
}

/* Cases 2 and 3 (ramps): amp * (ramp(a) - ramp(b) - ramp(c) + ramp(d)), new
 * references. */
static inline hyd_signal *ramps(double amp, double a, double b, double c, double d)
{
    hyd_signal *k = hyd_signal_const(amp), *ra = hyd_signal_ramp(a), *rb = hyd_signal_ramp(b),
               *rc = hyd_signal_ramp(c), *rd = hyd_signal_ramp(d);
    hyd_signal *s1 = hyd_signal_sub(ra, rb), *s2 = hyd_signal_sub(s1, rc),
               *s3 = hyd_signal_add(s2, rd), *r = hyd_signal_mul(k, s3);
    hyd_signal_release(k); hyd_signal_release(ra); hyd_signal_release(rb);
    hyd_signal_release(rc); hyd_signal_release(rd); hyd_signal_release(s1);
    hyd_signal_release(s2); hyd_signal_release(s3);
    return r;
}
static inline hyd_signal *case2(void) { return ramps(1.5, 0.2, 0.4, 0.6, 0.8); }
static inline hyd_signal *case3(void) { return ramps(0.6, 0.1, 0.6, 0.7, 1.2); }

/* Paper run `variant` (0 Table I, 1 the listing), case c = 1..3: its parameters, a
 * new reference to its command, and its t_end (case 3: 1.5 s). */
static inline hyd_signal *paper_run(int variant, int c, hyd_params *p, double *t_end)
{
    *p = variant ? listing() : table1();
    *t_end = c == 3 ? 1.5 : 1.0;
    return c == 1 ? case1() : c == 2 ? case2() : case3();
}

#endif
