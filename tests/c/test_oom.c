/* test_oom.c: running out of memory anywhere in a run (issue 12 item 5). Every
 * allocation the driver makes (SUNContext, N_Vectors, CVodeCreate, CVodeInit's
 * and the other allocating CVODE calls, the dense matrix and solver, the output
 * rows, a controller's state) is made to fail in turn through drive.h's fault
 * injection: the run fails with status -1 and "out of memory (...)", keeps the
 * rows it had, and frees everything (the ASan and valgrind stages see a leak or a
 * double free); a sweep fails that row only. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/model.h"
#include "sim/controller.h"
#include "sim/drive.h"
#include "sim/simulate.h"
#include "sim/sweep.h"

/* Allocations one run makes: counted with a fault that never comes. */
static long count_allocs(const hyd_model *m, const hyd_input *in, const hyd_sim_opts *o)
{
    hyd_result r;
    hyd_sim_fault_at = LONG_MAX;
    hyd_sim_fault_n = 0;
    CHECK(hyd_simulate(m, in, o, &r) == 0);
    hyd_sim_fault_at = 0;
    hyd_result_free(&r);
    return hyd_sim_fault_n;
}

static int rows_finite(const hyd_result *r)
{
    size_t i;
    for (i = 0; i < r->nrows * HYD_NCOL; i++)
        if (!isfinite(r->data[i])) return 0;
    return 1;
}

/* Fails each allocation of the run in turn. */
static void fail_each(const char *what, const hyd_model *m, const hyd_input *in,
                      const hyd_sim_opts *o, long min_allocs)
{
    long n = count_allocs(m, in, o), i, mid_run = 0;
    if (!CHECK(n >= min_allocs))
        fprintf(stderr, "  %s: %ld allocations, expected at least %ld\n", what, n, min_allocs);
    for (i = 1; i <= n; i++) {
        hyd_result r;
        hyd_sim_fault_at = i;
        hyd_sim_fault_n = 0;
        if (!CHECK(hyd_simulate(m, in, o, &r) == -1 && r.status == -1 && r.flag < 0 &&
                   strncmp(r.msg, "out of memory (", 15) == 0))
            fprintf(stderr, "  %s, allocation %ld of %ld: status %d, %s\n", what, i, n,
                    r.status, r.msg);
        CHECK(rows_finite(&r));
        if (r.nrows > 0) {   /* the rows before it stay, up to the failure */
            mid_run++;
            CHECK(r.data[(r.nrows - 1) * HYD_NCOL + HYD_COL_T] <= r.t_fail + 1e-12);
        }
        hyd_result_free(&r);
    }
    hyd_sim_fault_at = 0;
    /* rows are allocated at once for the run's samples (drive.c result_begin):
     * the failures after it (the solver's set-up) keep the row at t = 0; RK4 has
     * that one allocation alone */
    CHECK(mid_run >= 1 || n == 1);
}

static void test_runs(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_pid_cfg c;
    hyd_controller ctl;

    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_sim_defaults(&o);
    o.output_dt = 2e-4;           /* 5001 rows, in one buffer sized up front */
    /* SUNContext, 3 N_Vectors, the pool (32 + 1), CVodeCreate, CVodeInit,
     * CVodeSVtolerances, the matrix and its clone, the solver, CVodeSetLinearSolver,
     * CVodeRootInit; the row buffer */
    fail_each("bdf", &m, &in, &o, 12 + 33 + 1);
    o.method = HYD_METHOD_ADAMS;
    fail_each("adams", &m, &in, &o, 12 + 33 + 1);
    o.method = HYD_METHOD_RK4;
    o.dt = 1e-3;
    fail_each("rk4", &m, &in, &o, 1);   /* rows only: RK4 allocates nothing else */
    o.method = HYD_METHOD_ERK;
    fail_each("erk", &m, &in, &o, 1);   /* and erk neither */

    /* the vectors CVODE clones come from the run's pool, which never runs dry
     * (past it SUNDIALS clones unchecked): Adams at order 12 needs the most */
    CHECK(hyd_cvode_pool_peak >= 20 && hyd_cvode_pool_peak < 32);
    CHECK_INT(0, hyd_cvode_pool_misses);
    fprintf(stderr, "  pool: at most %ld vectors of 32 taken\n", hyd_cvode_pool_peak);

    /* closed loop: the controller's state and the reference's extra columns too */
    hyd_pid_defaults(&c);
    c.kp = 0.45; c.ki = 0.6;
    hyd_pid_controller(&c, &ctl);
    o.method = HYD_METHOD_BDF;
    o.t_end = 0.5;
    o.ctl = &ctl;
    fail_each("bdf closed loop", &m, &in, &o, 12 + 33 + 1 + 2);   /* + the state, xdata */

    /* band and sparse (linsol.c): the Jacobian's structure (the pattern, then
     * its arrays) before their matrix and solver (KLU: a serial vector, made for it) */
    p.line[HYD_LINE_SUPPLY].length = p.line[HYD_LINE_CAP].length = 120.0;
    p.line[HYD_LINE_SUPPLY].diameter = p.line[HYD_LINE_CAP].diameter = 0.5;
    p.line[HYD_LINE_SUPPLY].segments = p.line[HYD_LINE_CAP].segments = 3;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_sim_defaults(&o);
    o.t_end = 0.3;
    o.linsol = HYD_LINSOL_BAND;
    fail_each("bdf band", &m, &in, &o, 12 + 33 + 1 + 2);
    o.linsol = HYD_LINSOL_SPARSE;
    fail_each("bdf sparse", &m, &in, &o, 12 + 33 + 1 + 2);
    {   /* and on two axes of that system (the structure is the system's) */
        static const char *const names[] = { "a0", "a1" };
        hyd_params pa[2];
        hyd_input ins[2];
        hyd_model m2;
        hyd_axes *ax = malloc(sizeof *ax);
        pa[0] = pa[1] = p;
        ins[0] = ins[1] = in;
        if (CHECK(ax && hyd_model_init_axes(&m2, ax, 2, pa, names, err, sizeof err) == 0)) {
            fail_each("bdf sparse, two axes", &m2, ins, &o, 12 + 33 + 1 + 2);
            o.linsol = HYD_LINSOL_BAND;
            fail_each("bdf band, two axes", &m2, ins, &o, 12 + 33 + 1 + 2);
        }
        free(ax);
    }
    CHECK_INT(0, hyd_cvode_pool_misses);
    hyd_signal_release(cmd);
}

/* A sweep: the run that meets the fault fails its row, the others go on. */
static void test_sweep(void)
{
    hyd_params p = table1();
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_reduction red = { HYD_RED_FINAL, HYD_COL_X, 1.0, 0, 0, 0 };
    hyd_sweep_job jobs[3];
    double values[3];
    hyd_sweep s;
    char err[128];
    long n;
    int k;

    hyd_sim_defaults(&o);
    memset(jobs, 0, sizeof jobs);
    for (k = 0; k < 3; k++) {
        CHECK(hyd_model_init(&jobs[k].m, &p, err, sizeof err) == 0);
        jobs[k].values = &values[k];
    }
    n = count_allocs(&jobs[0].m, &in, &o);
    memset(&s, 0, sizeof s);
    s.cmd = &in;
    s.opts = &o;
    s.red = &red;
    s.nred = 1;
    s.jobs = jobs;
    s.njobs = 3;
    s.workers = 1;                /* in order, so the fault lands in the second run */
    hyd_sim_fault_at = n + 3;
    hyd_sim_fault_n = 0;
    hyd_sweep_run(&s);
    hyd_sim_fault_at = 0;
    CHECK(jobs[0].status == 0 && jobs[2].status == 0);
    CHECK(jobs[1].status == -1 && strncmp(jobs[1].msg, "out of memory (", 15) == 0);
    CHECK_NEAR(values[0], values[2], 0.0);
    CHECK(values[0] > 9);         /* case 1 ends near 9.17 in */
    hyd_signal_release(cmd);
}

int main(void)
{
    test_runs();
    test_sweep();
    return check_summary();
}
