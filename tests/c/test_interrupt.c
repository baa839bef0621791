/* test_interrupt.c: the interrupt flag (src/sim/interrupt.h) stops the solver
 * loops and the sweep workers. The command raises the flag itself once t passes
 * 0.5 s, as a signal handler would: each method must return
 * HYD_STATUS_INTERRUPTED with the rows up to there (and none past), and a sweep
 * must leave the jobs after it unrun and marked. Parameters: Table I by hand. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "sim/interrupt.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "sim/sweep.h"
#include "fixtures.h"

#define T_SIGNAL 0.5

/* The case 1 command as a callback, raising the flag from T_SIGNAL on. */
static int eval_raise(void *ctx, double t, double *v)
{
    (void)ctx;
    if (t > T_SIGNAL) hyd_interrupt_raise(2);
    *v = t >= 0.2 && t < 0.7 ? 0.3 : 0.0;
    return 0;
}

static void check_method(const hyd_model *m, const hyd_input *in, int method)
{
    hyd_sim_opts o;
    hyd_result r;
    double tlast;
    hyd_sim_defaults(&o);
    o.method = method;
    o.dt = 1e-4;
    o.t_end = 100.0;        /* the flag must stop it long before */
    o.output_dt = 1e-3;
    CHECK_INT(HYD_STATUS_INTERRUPTED, hyd_simulate(m, in, &o, &r));
    CHECK_INT(HYD_STATUS_INTERRUPTED, r.status);
    CHECK(strstr(r.msg, "interrupted at t = ") != NULL);
    tlast = r.data[(r.nrows - 1) * HYD_NCOL + HYD_COL_T];
    /* the rows up to the step that saw the flag: past 0.49 s, short of 0.6 s */
    CHECK(tlast > T_SIGNAL - 0.01 && tlast < T_SIGNAL + 0.1);
    CHECK_INT((long)floor(tlast / o.output_dt + 0.5) + 1, (long)r.nrows);
    CHECK_INT(2, hyd_interrupt_take());
    CHECK_INT(0, hyd_interrupted());
    hyd_result_free(&r);
}

int main(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    hyd_input in, plain = sig_input(cmd);
    static const double breaks[2] = { 0.2, 0.7 };
    double values[8];
    size_t k;
    hyd_sim_opts o;
    hyd_sweep s;
    hyd_sweep_job jobs[8];
    hyd_reduction red;

    memset(&red, 0, sizeof red);
    red.op = HYD_RED_MAX;
    red.col = HYD_COL_X;
    red.scale = 1.0;
    memset(&in, 0, sizeof in);
    in.fn = eval_raise;
    in.breaks = breaks;
    in.nbreaks = 2;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);

    CHECK_INT(0, hyd_interrupted());
    hyd_interrupt_raise(15);
    CHECK_INT(15, hyd_interrupted());
    CHECK_INT(15, hyd_interrupt_take());
    CHECK_INT(0, hyd_interrupted());

    check_method(&m, &in, HYD_METHOD_BDF);
    check_method(&m, &in, HYD_METHOD_ADAMS);
    check_method(&m, &in, HYD_METHOD_RK4);
    check_method(&m, &in, HYD_METHOD_ERK);

    /* A sweep on 2 workers whose runs all raise the flag: the two running stop
     * interrupted, the other six never start. */
    hyd_sim_defaults(&o);
    o.t_end = 100.0;
    memset(jobs, 0, sizeof jobs);
    for (k = 0; k < 8; k++) { jobs[k].m = m; jobs[k].values = &values[k]; }
    memset(&s, 0, sizeof s);
    s.cmd = &in;
    s.opts = &o;
    s.red = &red;
    s.nred = 1;
    s.jobs = jobs;
    s.njobs = 8;
    s.workers = 2;
    hyd_sweep_run(&s);
    CHECK_INT(1, s.interrupted);
    for (k = 0; k < 8; k++) CHECK_INT(HYD_STATUS_INTERRUPTED, jobs[k].status);
    CHECK(jobs[7].nrows == 0);
    CHECK(strstr(jobs[7].msg, "interrupted") != NULL);
    CHECK_INT(2, hyd_interrupt_take());

    /* with the flag clear, the same sweep runs whole */
    memset(jobs, 0, sizeof jobs);
    for (k = 0; k < 8; k++) { jobs[k].m = m; jobs[k].values = &values[k]; }
    s.cmd = &plain;
    o.t_end = 1.0;
    hyd_sweep_run(&s);
    CHECK_INT(0, s.interrupted);
    for (k = 0; k < 8; k++) CHECK_INT(0, jobs[k].status);
    CHECK(values[0] > 1.0);

    hyd_signal_release(cmd);
    return check_summary();
}
