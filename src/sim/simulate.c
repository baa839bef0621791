/* simulate.c: CVODE driver for the hybrid model (SUNDIALS 6.4). One segment runs
 * between restarts; a segment ends at a command breakpoint (stop time), at a root
 * of a switching function (event), or at t_end. */
#include "simulate.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>


void hyd_sim_atol_for(double rtol, double *atol)
{
    int i;
    for (i = 0; i < HYD_NSTATE; i++) atol[i] = rtol * hyd_states[i].scale;  /* states.c */
}

void hyd_sim_defaults(hyd_sim_opts *o)
{
    memset(o, 0, sizeof *o);
    o->t_end = 1.0;
    o->output_dt = 1e-3;
    o->method = HYD_METHOD_BDF;
    o->rtol = 1e-6;
    hyd_sim_atol_for(o->rtol, o->atol);
    o->max_steps = 1000000;
    o->max_events = 100000;
}

static void setmsg(hyd_result *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->msg, sizeof r->msg, fmt, ap);
    va_end(ap);
}

static int f_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    hyd_drive *d = ud;
    double u;
    if (hyd_drive_input(d, t, &u)) return -1;
    hyd_model_rhs(d->m, &d->mode, N_VGetArrayPointer(y), u, N_VGetArrayPointer(ydot));
    return 0;
}

static int f_roots(realtype t, N_Vector y, realtype *g, void *ud)
{
    hyd_drive *d = ud;
    double u;
    if (hyd_drive_input(d, t, &u)) return -1;
    hyd_model_roots(d->m, &d->mode, N_VGetArrayPointer(y), u, g);
    return 0;
}

/* CVODE's own words for a failure, kept for the message of the run. */
static void f_err(int code, const char *module, const char *function, char *msg, void *ud)
{
    hyd_result *r = ud;
    (void)module;
    if (code < 0) setmsg(r, "%s: %s", function, msg);
}

int hyd_result_push(hyd_result *r, const hyd_model *m, const hyd_mode *mode, double t,
                    const double *y, double u, double ref)
{
    if (r->nrows == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 1024;
        double *p = realloc(r->data, cap * HYD_NCOL * sizeof *p);
        if (!p) return -1;
        r->data = p;
        if (r->closed) {
            p = realloc(r->xdata, cap * HYD_NXCOL * sizeof *p);
            if (!p) return -1;
            r->xdata = p;
        }
        r->cap = cap;
    }
    hyd_model_outputs(m, mode, t, y, u, r->data + r->nrows * HYD_NCOL);
    if (r->closed) {
        r->xdata[r->nrows * HYD_NXCOL + HYD_XCOL_REF] = ref;
        r->xdata[r->nrows * HYD_NXCOL + HYD_XCOL_U] = u;
    }
    r->nrows++;
    return 0;
}

/* --- the discrete side, shared with rk4.c ---------------------------------- */

static int drive_fail(hyd_drive *d, int why, double t, const char *what)
{
    d->failed = why;
    d->r->t_fail = t;
    setmsg(d->r, "the %s failed at t = %.9g s", what, t);
    return -1;
}

/* The command (open loop) or the reference (closed loop) at t. */
static int drive_signal(hyd_drive *d, double t, double *v)
{
    if (d->cmd->eval(d->cmd->ctx, t, d->ts, v) == 0) return 0;
    return drive_fail(d, 1, t, d->o->ctl ? "reference" : "command");
}

int hyd_drive_input(hyd_drive *d, double t, double *u)
{
    if (d->o->ctl) { *u = d->u; return 0; }
    return drive_signal(d, t, u);
}

static double next_sample(const hyd_drive *d)
{
    return d->o->ctl ? hyd_ctl_sample_time(d->o->ctl->rate_hz, d->kc) : HUGE_VAL;
}

/* The controller's sample at t (state y): a new held output, then the mode made
 * consistent with it. */
static int drive_sample(hyd_drive *d, double t, double *y)
{
    const hyd_controller *c = d->o->ctl;
    hyd_vars v;
    hyd_meas meas;
    double ref;
    if (drive_signal(d, t, &ref)) return -1;
    hyd_model_eval(d->m, &d->mode, y, d->u, &v);
    meas.ref = ref;
    meas.x = y[HYD_X];
    meas.xdot = y[HYD_XDOT];
    meas.pcap = y[HYD_PCAP];
    meas.prod = y[HYD_PROD];
    meas.pacc = v.pacc;
    meas.ftotl = v.ftotl;
    if (c->update(c->ctx, d->cstate, t, &meas, &d->u) != 0)
        return drive_fail(d, 2, t, "controller");
    if (!isfinite(d->u)) {
        drive_fail(d, 2, t, "controller");
        setmsg(d->r, "the controller returned %g at t = %.9g s", d->u, t);
        return -1;
    }
    d->r->stats.samples++;
    d->kc++;
    hyd_model_refresh(d->m, &d->mode, y, d->u);
    return 0;
}

int hyd_drive_begin(hyd_drive *d, const hyd_model *m, const hyd_input *cmd,
                    const hyd_sim_opts *o, hyd_result *r, double *y)
{
    double u0 = 0.0;
    memset(d, 0, sizeof *d);
    d->m = m; d->cmd = cmd; d->o = o; d->r = r;
    d->eps = 1e-12 * o->t_end;
    r->closed = o->ctl != NULL;
    if (o->ctl) {
        if (o->ctl->state_size) {
            d->cstate = calloc(1, o->ctl->state_size);
            if (!d->cstate) { setmsg(r, "controller: out of memory"); return -1; }
        }
        if (o->ctl->start && o->ctl->start(o->ctl->ctx, d->cstate) != 0)
            return drive_fail(d, 2, 0.0, "controller");
    } else if (drive_signal(d, 0.0, &u0)) {
        return -1;
    }
    hyd_model_initial(m, u0, y, &d->mode);
    if (o->ctl && drive_sample(d, 0.0, y)) return -1;
    while (d->ib < o->nbreaks && o->breaks[d->ib] <= d->eps) d->ib++;
    return hyd_drive_push(d, 0.0, y);
}

void hyd_drive_end(hyd_drive *d)
{
    free(d->cstate);
    d->cstate = NULL;
}

double hyd_drive_tstop(const hyd_drive *d)
{
    const hyd_sim_opts *o = d->o;
    double t = o->t_end, ts = next_sample(d);
    if (d->ib < o->nbreaks && o->breaks[d->ib] < t - d->eps) t = o->breaks[d->ib];
    if (ts < t - d->eps) t = ts;
    return t;
}

int hyd_drive_restart(hyd_drive *d, double t, double *y, const int *dir)
{
    const hyd_sim_opts *o = d->o;
    double u;
    d->ts = t;
    if (hyd_drive_input(d, t, &u)) return -1;
    if (dir) {
        hyd_model_event(d->m, &d->mode, y, u, dir);
        if (++d->r->stats.events > o->max_events) {
            d->r->t_fail = t;
            setmsg(d->r, "more than max_events = %ld events (the mode chatters)", o->max_events);
            return -1;
        }
    } else {
        hyd_model_refresh(d->m, &d->mode, y, u);
        /* only a stop passes a breakpoint: a segment restarted by an event just
         * before one must still stop there, to switch the signal's branch */
        while (d->ib < o->nbreaks && o->breaks[d->ib] <= t + d->eps) d->ib++;
    }
    if (o->ctl && next_sample(d) <= t + d->eps && drive_sample(d, t, y)) return -1;
    return 0;
}

int hyd_drive_push(hyd_drive *d, double t, const double *y)
{
    double u, ref = 0.0;
    if (hyd_drive_input(d, t, &u)) return -1;
    if (d->o->ctl && drive_signal(d, t, &ref)) return -1;
    if (hyd_result_push(d->r, d->m, &d->mode, t, y, u, ref) == 0) return 0;
    d->r->t_fail = t;
    setmsg(d->r, "output: out of memory");
    return -1;
}

/* Samples are k * output_dt, and t_end itself when it is not on that grid. */
size_t hyd_sim_sample_count(const hyd_sim_opts *o)
{
    double n = floor(o->t_end / o->output_dt + 1e-9);
    return (size_t)n + (fabs(n * o->output_dt - o->t_end) <= 1e-9 * o->output_dt ? 1 : 2);
}

double hyd_sim_sample_time(const hyd_sim_opts *o, size_t k, size_t nsamp)
{
    return k + 1 == nsamp ? o->t_end : (double)k * o->output_dt;
}

/* Counters restart at each CVodeReInit; fold them into the run's totals. */
static void add_stats(void *mem, hyd_stats *s)
{
    long v;
    if (CVodeGetNumSteps(mem, &v) == 0) s->steps += v;
    if (CVodeGetNumRhsEvals(mem, &v) == 0) s->rhs_evals += v;
    if (CVodeGetNumGEvals(mem, &v) == 0) s->root_evals += v;
    if (CVodeGetNumErrTestFails(mem, &v) == 0) s->err_test_fails += v;
    if (CVodeGetNumNonlinSolvConvFails(mem, &v) == 0) s->conv_fails += v;
    if (CVodeGetNumJacEvals(mem, &v) == 0) s->jac_evals += v;
    if (CVodeGetNumLinRhsEvals(mem, &v) == 0) s->lin_rhs_evals += v;
}

int hyd_simulate(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                 hyd_result *r)
{
    SUNContext ctx = NULL;
    N_Vector y = NULL, tmp = NULL, atol = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    hyd_drive d;
    double t = 0.0, eps;
    size_t nsamp, k = 0;
    int rootdir[HYD_NROOT];
    int flag, i;

    if (o->method == HYD_METHOD_RK4) return hyd_simulate_rk4(m, cmd, o, r);
    memset(r, 0, sizeof *r);
    memset(&d, 0, sizeof d);
    nsamp = hyd_sim_sample_count(o);
    eps = 1e-12 * o->t_end;

#define CHECK(cond, what) do {                               \
        if (!(cond)) {                                           \
            flag = -1;                                           \
            if (!r->msg[0]) setmsg(r, "%s failed", what);        \
            goto fail;                                           \
        }                                                        \
    } while (0)
#define DRIVE(call) do { if ((call) != 0) { flag = -1; goto fail; } } while (0)

    CHECK(SUNContext_Create(NULL, &ctx) == 0, "SUNContext_Create");
    y = N_VNew_Serial(HYD_NSTATE, ctx);
    tmp = N_VNew_Serial(HYD_NSTATE, ctx);
    atol = N_VNew_Serial(HYD_NSTATE, ctx);
    CHECK(y && tmp && atol, "N_VNew_Serial");
    for (i = 0; i < HYD_NSTATE; i++) NV_Ith_S(atol, i) = o->atol[i];

    /* the initial state, the controller's first sample and the row at t = 0 */
    DRIVE(hyd_drive_begin(&d, m, cmd, o, r, N_VGetArrayPointer(y)));

    mem = CVodeCreate(o->method == HYD_METHOD_ADAMS ? CV_ADAMS : CV_BDF, ctx);
    CHECK(mem, "CVodeCreate");
    CVodeSetErrHandlerFn(mem, f_err, r);
    CHECK(CVodeInit(mem, f_rhs, 0.0, y) == 0, "CVodeInit");
    CHECK(CVodeSVtolerances(mem, o->rtol, atol) == 0, "CVodeSVtolerances");
    CHECK(CVodeSetUserData(mem, &d) == 0, "CVodeSetUserData");
    A = SUNDenseMatrix(HYD_NSTATE, HYD_NSTATE, ctx);
    CHECK(A, "SUNDenseMatrix");
    LS = SUNLinSol_Dense(y, A, ctx);
    CHECK(LS, "SUNLinSol_Dense");
    CHECK(CVodeSetLinearSolver(mem, LS, A) == 0, "CVodeSetLinearSolver");
    CHECK(CVodeRootInit(mem, HYD_NROOT, f_roots) == 0, "CVodeRootInit");
    CVodeSetNoInactiveRootWarn(mem);
    CHECK(CVodeSetMaxNumSteps(mem, o->max_steps) == 0, "CVodeSetMaxNumSteps");
    if (o->hmax > 0) CHECK(CVodeSetMaxStep(mem, o->hmax) == 0, "CVodeSetMaxStep");
    if (o->max_order > 0) CHECK(CVodeSetMaxOrd(mem, o->max_order) == 0, "CVodeSetMaxOrd");
    k = 1;

    while (k < nsamp || t < o->t_end - eps) {
        double tstop = hyd_drive_tstop(&d);
        double tret;
        int at_stop, at_root;
        if (o->h0 > 0) CVodeSetInitStep(mem, o->h0);
        CHECK(CVodeSetStopTime(mem, tstop) == 0, "CVodeSetStopTime");
        for (;;) {
            long nst;
            flag = CVode(mem, tstop, y, &tret, CV_ONE_STEP);
            if (flag < 0) {
                r->t_fail = tret;
                /* CVODE's message (f_err) said the RHS failed; ours says why */
                if (d.failed) setmsg(r, "the %s failed at t = %.9g s",
                                     o->ctl ? "reference" : "command", tret);
                goto fail;
            }
            at_root = flag == CV_ROOT_RETURN;
            at_stop = !at_root && tret >= tstop - eps;
            /* Samples strictly inside the step come from the interpolant; one at
             * the step's end waits until the event has been applied. */
            while (k < nsamp) {
                double tk = hyd_sim_sample_time(o, k, nsamp);
                if (tk > tret + eps || ((at_root || at_stop) && tk > tret - eps)) break;
                if (tk > tret) tk = tret;
                CHECK(CVodeGetDky(mem, tk, 0, tmp) == 0, "CVodeGetDky");
                DRIVE(hyd_drive_push(&d, tk, N_VGetArrayPointer(tmp)));
                k++;
            }
            if (at_root || at_stop) break;
            CVodeGetNumSteps(mem, &nst);
            if (r->stats.steps + nst >= o->max_steps) {
                flag = CV_TOO_MUCH_WORK;
                r->t_fail = tret;
                setmsg(r, "more than max_steps = %ld steps", o->max_steps);
                goto fail;
            }
        }
        t = at_root ? tret : tstop;
        if (at_root) CHECK(CVodeGetRootInfo(mem, rootdir) == 0, "CVodeGetRootInfo");
        /* the event or the breakpoint's refresh, and the controller's sample */
        DRIVE(hyd_drive_restart(&d, t, N_VGetArrayPointer(y), at_root ? rootdir : NULL));
        /* the sample at the restart time, after the event */
        while (k < nsamp && hyd_sim_sample_time(o, k, nsamp) <= t + eps) {
            DRIVE(hyd_drive_push(&d, hyd_sim_sample_time(o, k, nsamp), N_VGetArrayPointer(y)));
            k++;
        }
        if (t >= o->t_end - eps) break;
        add_stats(mem, &r->stats);
        r->stats.restarts++;
        CHECK(CVodeReInit(mem, t, y) == 0, "CVodeReInit");
    }
    add_stats(mem, &r->stats);
    flag = 0;
    goto done;

fail:
    if (mem) add_stats(mem, &r->stats);
    r->status = -1;
    r->flag = flag;
    if (!r->msg[0]) setmsg(r, "CVode failed with flag %d", flag);
done:
#undef CHECK
#undef DRIVE
    hyd_drive_end(&d);
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(atol);
    N_VDestroy(tmp);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    return r->status;
}

void hyd_result_free(hyd_result *r)
{
    free(r->data);
    free(r->xdata);
    r->data = NULL;
    r->xdata = NULL;
    r->nrows = r->cap = 0;
}
