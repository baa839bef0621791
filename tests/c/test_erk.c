/* test_erk.c: method "erk" (src/sim/erk.c) without Lua. Every paper run (cases
 * 1-3, Table I and the listing) gives BDF's event sequence (the roots crossed
 * in order, their directions, the mode after each: opts.on_event) with both
 * pairs from rtol 1e-4 to 1e-6, within 10 rtol (in) of BDF at rtol 1e-10 (at
 * 3e-4 bs3 misjudges case 2's last sticking reversal, as BDF does at 1e-3:
 * |FTOTL| there is close to FSTK); the
 * step after a breakaway at the stop no longer holds a dip past the bound as
 * an event; the model's root directions; refusals. Prototypes of erk saw one
 * or two events more than BDF: a frozen x (stuck at its stop) moved by an ulp
 * in the step's interpolant took a side, and a crossing back up through the
 * stop after a dip was taken for reaching it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "events.h"
#include "fixtures.h"

static int run(const hyd_model *m, hyd_signal *cmd, double t_end, int method, int pair,
               double rtol, evlog *l, hyd_result *r)
{
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_sim_defaults(&o);
    o.t_end = t_end;
    o.method = method;
    o.pair = pair;
    o.rtol = rtol;
    hyd_sim_atol_for(rtol, o.atol);
    memset(l, 0, sizeof *l);
    o.on_event = log_event;
    o.event_ctx = l;
    return hyd_simulate(m, &in, &o, r);
}

static double maxdx(const hyd_result *a, const hyd_result *b)
{
    double d = 0.0;
    size_t i;
    for (i = 0; i < a->nrows && i < b->nrows; i++)
        d = fmax(d, fabs(a->data[i * HYD_NCOL + HYD_COL_X] - b->data[i * HYD_NCOL + HYD_COL_X]));
    return a->nrows == b->nrows ? d : HUGE_VAL;
}

static void paper_runs(void)
{
    static const double rtols[] = { 1e-4, 1e-5, 1e-6 };
    int variant, c, pair, k;
    for (variant = 0; variant < 2; variant++)
        for (c = 1; c <= 3; c++) {
            hyd_params p;
            hyd_model m;
            char err[128];
            double t_end;
            hyd_signal *cmd = paper_run(variant, c, &p, &t_end);
            static evlog lb, lr, le;
            hyd_result bdf, ref, r;
            CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
            CHECK(run(&m, cmd, t_end, HYD_METHOD_BDF, 0, 1e-6, &lb, &bdf) == 0);
            CHECK(run(&m, cmd, t_end, HYD_METHOD_BDF, 0, 1e-10, &lr, &ref) == 0);
            /* BDF's sequence is the tight run's (the truth erk is held to) */
            CHECK_INT(lr.n, lb.n);
            k = agree(&lb, &lr, lr.n, 1e-4);
            CHECK_INT(lr.n, k);
            if (k < lr.n && k < lb.n)
                printf("  BDF event #%d at %.9f s, at rtol 1e-10 %.9f s\n", k, lb.ev[k].t, lr.ev[k].t);
            for (pair = 0; pair < HYD_NERK_PAIR; pair++)
                for (k = 0; k < (int)(sizeof rtols / sizeof rtols[0]); k++) {
                    double dx;
                    int same;
                    CHECK(run(&m, cmd, t_end, HYD_METHOD_ERK, pair, rtols[k], &le, &r) == 0);
                    dx = maxdx(&r, &ref);
                    same = le.n == lb.n && agree(&le, &lb, lb.n, 1e-3) == lb.n;
                    CHECK(same);
                    CHECK(dx <= 10 * rtols[k]);
                    if (!same || !(dx <= 10 * rtols[k]))
                        printf("  %s case %d %s rtol %g: %d events (BDF %d), the first "
                               "differing #%d; max |dx| %.3g in\n", variant ? "listing" : "table1",
                               c, hyd_erk_pair_names[pair], rtols[k], le.n, lb.n,
                               agree(&le, &lb, lb.n, 1e-3), dx);
                    CHECK_INT(r.stats.events, le.n);
                    CHECK(r.stats.steps > 0 && r.stats.rhs_evals > r.stats.steps);
                    CHECK(r.stats.root_evals > 0);
                    CHECK_INT(0, r.stats.jac_evals);
                    hyd_result_free(&r);
                }
            hyd_result_free(&bdf);
            hyd_result_free(&ref);
            hyd_signal_release(cmd);
        }
}

/* Table I case 1 at a loose rtol: after breakaway at the lower stop the step's
 * error (up to atol = 1e-3 in) took x below ALL and back; rising back through
 * the stop was an event (x set to ALL, 16 events). Up to 0.95 s (the ringing
 * then drifts in phase at this rtol) the events are BDF's. */
static void dip_after_breakaway(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    static evlog lb, le;
    hyd_result b, r;
    int n = 0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK(run(&m, cmd, 1.0, HYD_METHOD_BDF, 0, 1e-6, &lb, &b) == 0);
    CHECK(run(&m, cmd, 1.0, HYD_METHOD_ERK, HYD_ERK_DP5, 1e-3, &le, &r) == 0);
    while (n < lb.n && lb.ev[n].t < 0.95) n++;
    CHECK(n >= 10);
    CHECK_INT(n, agree(&le, &lb, n, 2e-3));
    hyd_result_free(&b);
    hyd_result_free(&r);
    hyd_signal_release(cmd);
}

/* hyd_model_root_dirs: which crossings are events in a mode. */
static void root_dirs(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    char err[128];
    int dir[HYD_NROOT];
    const int xl = HYD_ROOT_LIM + 2 * HYD_LIM_X, pl = HYD_ROOT_LIM + 2 * HYD_LIM_PCAP;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    memset(&mode, 0, sizeof mode);
    mode.stuck = 1;
    mode.hold[HYD_LIM_PCAP] = -1;
    hyd_model_root_dirs(&m, &mode, dir);
    CHECK_INT(1, dir[HYD_ROOT_FIA]);           /* breakaway: |FTOTL| - FSTK rising */
    CHECK_INT(-1, dir[xl]);                    /* free x reaching ALL: x - ALL falling */
    CHECK_INT(-1, dir[xl + 1]);                /* ... AUL: AUL - x falling */
    CHECK_INT(1, dir[pl]);                     /* held PCAP released as dP/dt turns up */
    CHECK_INT(0, dir[HYD_ROOT_DB_HI]);
    mode.stuck = 0;
    hyd_model_root_dirs(&m, &mode, dir);
    CHECK_INT(0, dir[HYD_ROOT_FIA]);           /* a reversal either way */
    p.end_stop = HYD_STOP_COMPLIANT;
    p.kstop = 1e6;
    if (hyd_model_init(&m, &p, err, sizeof err) == 0) {
        hyd_model_root_dirs(&m, &mode, dir);
        CHECK_INT(0, dir[xl]);                 /* contact enters and leaves */
    }
}

static void refusals(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_result r;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_sim_defaults(&o);
    o.method = HYD_METHOD_ERK;
    o.pair = HYD_NERK_PAIR;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "pair") != NULL);
    hyd_result_free(&r);
    o.pair = HYD_ERK_BS3;
    o.rtol = 0.0;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "rtol") != NULL);
    hyd_result_free(&r);
    /* the step budget stops the run with its rows */
    o.rtol = 1e-6;
    o.max_steps = 50;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "max_steps") != NULL);
    CHECK(r.nrows > 1 && r.nrows < 1001);
    hyd_result_free(&r);
    hyd_signal_release(cmd);
}

int main(void)
{
    paper_runs();
    dip_after_breakaway();
    root_dirs();
    refusals();
    return check_summary();
}
