/* test_events.c: every paper run (cases 1-3, Table I and the listing) gives
 * BDF's event sequence (the roots crossed in order, their directions, the mode
 * after each) with Adams at the default rtol and RK4 at the regression
 * fixture's dt = 1e-3, as test_erk.c holds erk to it. Both showed one or two
 * events more (issue 17): RK4's interpolant, written as a sum of y0 and y1,
 * moved a frozen x (stuck at its stop) by an ulp, so x - ALL, exactly 0 at a
 * restart, took a side and "crossed"; and a crossing in the direction the mode
 * ignores (x back up through its stop just after breakaway; Adams on the
 * listing's cases 1 and 2) was taken for an event. The Hermite interpolant now
 * keeps a frozen state exact, and CVODE and RK4 count only the crossings
 * hyd_model_root_dirs gives. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "sim/explicit.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "events.h"
#include "fixtures.h"

static const char *const method_name[] = { "bdf", "adams", "rk4" };

static int run(const hyd_model *m, hyd_signal *cmd, double t_end, int method, evlog *l,
               hyd_result *r)
{
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_sim_defaults(&o);
    o.t_end = t_end;
    o.method = method;
    o.dt = 1e-3;                     /* RK4: the fixture's step */
    memset(l, 0, sizeof *l);
    o.on_event = log_event;
    o.event_ctx = l;
    return hyd_simulate(m, &in, &o, r);
}

/* Paper run (variant, c): Adams and RK4 against BDF. */
static void paper_run_events(int variant, int c)
{
    static const int methods[] = { HYD_METHOD_ADAMS, HYD_METHOD_RK4 };
    static evlog lb, lm;
    char err[128];
    hyd_params p;
    double t_end;
    hyd_signal *cmd = paper_run(variant, c, &p, &t_end);
    hyd_result bdf, r;
    hyd_model m;
    size_t k;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK(run(&m, cmd, t_end, HYD_METHOD_BDF, &lb, &bdf) == 0);
    CHECK(lb.n > 0 && lb.n <= MAXEV);
    for (k = 0; k < sizeof methods / sizeof methods[0]; k++) {
        int first, same;
        CHECK(run(&m, cmd, t_end, methods[k], &lm, &r) == 0);
        first = agree(&lm, &lb, lb.n, 1e-3);
        same = lm.n == lb.n && first == lb.n;
        CHECK(same);
        if (!same)
            printf("  %s case %d %s: %d events (BDF %d), the first differing #%d at %.9f s\n",
                   variant ? "listing" : "table1", c, method_name[methods[k]], lm.n, lb.n,
                   first, first < lm.n && first < MAXEV ? lm.ev[first].t : -1.0);
        CHECK_INT(r.stats.events, lm.n);
        hyd_result_free(&r);
    }
    hyd_result_free(&bdf);
    hyd_signal_release(cmd);
}

/* The step's Hermite interpolant (explicit.c) of a frozen state (y1 = y0,
 * f0 = f1 = 0: x held at its stop, a stuck piston's x) is that state exactly,
 * everywhere in the step: the listing's stops ALL = 0.5, AUL = 16.5 and values
 * whose Hermite weights h00 + h01 round away from 1 in a sum form. */
static void frozen_state_exact(void)
{
    static const double vals[] = { 0.5, 16.5, 0.1, 9.166512345678901, 2872.0123456789, -7.63 };
    double y0[HYD_NSTATE], f[HYD_NSTATE], y[HYD_NSTATE];
    hyd_hermite s;
    int i, j, off = 0;
    memset(f, 0, sizeof f);
    for (i = 0; i < HYD_NSTATE; i++) y0[i] = vals[i % (int)(sizeof vals / sizeof vals[0])];
    s.t0 = 0.2137; s.h = 1e-3; s.y0 = s.y1 = y0; s.f0 = s.f1 = f; s.r5 = NULL;
    s.n = HYD_NSTATE;
    for (j = 1; j < 1000; j++) {
        hyd_hermite_at(&s, s.t0 + j * 1e-6, y);
        for (i = 0; i < HYD_NSTATE; i++) off += y[i] != y0[i];
    }
    CHECK_INT(0, off);
}

int main(void)
{
    int i;
    for (i = 0; i < 6; i++) paper_run_events(i / 3, i % 3 + 1);
    frozen_state_exact();
    return check_summary();
}
