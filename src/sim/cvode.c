/* cvode.c: the CVODE loop (BDF/Adams, SUNDIALS 6.4) behind hyd_simulate. One
 * segment runs between restarts; a segment ends at a stop time (a command
 * breakpoint or a controller sample, from drive.c), at a root of a switching
 * function (an event), or at t_end. Outputs come from CVODE's interpolant. */
#include "drive.h"

#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

static int f_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    return hyd_drive_eval(ud, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
}

static int f_roots(realtype t, N_Vector y, realtype *g, void *ud)
{
    return hyd_drive_eval(ud, t, N_VGetArrayPointer(y), NULL, g);
}

/* CVODE's own words for a failure, kept for the message of the run. */
static void f_err(int code, const char *module, const char *function, char *msg, void *ud)
{
    (void)module;
    if (code < 0) hyd_sim_setmsg(ud, "%s: %s", function, msg);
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

int hyd_cvode_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                  hyd_result *r)
{
    SUNContext ctx = NULL;
    N_Vector y = NULL, tmp = NULL, atol = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    hyd_drive d;
    double t = 0.0;
    const double eps = 1e-12 * o->t_end;
    const size_t nsamp = hyd_sim_sample_count(o);
    size_t k = 0;
    int rootdir[HYD_NROOT];
    int flag, i;

    memset(&d, 0, sizeof d);

#define CHECK(cond, what) do {                                   \
        if (!(cond)) {                                           \
            flag = -1;                                           \
            if (!r->msg[0]) hyd_sim_setmsg(r, "%s failed", what); \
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
    if (hyd_drive_hmax(&d) > 0)
        CHECK(CVodeSetMaxStep(mem, hyd_drive_hmax(&d)) == 0, "CVodeSetMaxStep");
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
                if (d.failed) hyd_sim_setmsg(r, "the %s failed at t = %.9g s",
                                             o->ctl ? "reference" : "command", tret);
                hyd_drive_failure(&d, tret);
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
            CVodeGetNumSteps(mem, &nst);
            if (hyd_drive_poll(&d, tret, r->stats.steps + nst)) {
                flag = CV_TOO_MUCH_WORK;
                goto fail;
            }
            if (at_root || at_stop) break;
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
    if (!r->msg[0]) hyd_sim_setmsg(r, "CVode failed with flag %d", flag);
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
