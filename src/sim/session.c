/* session.c: the stepping session (session.h): one CVODE instance driven step
 * by step, the inputs held by callbacks that drive.c reads as it reads a Lua
 * function command (hyd_input.fn), so the mode, the events, the restarts and
 * the failure messages are drive.c's, as in hyd_simulate. A sibling of
 * cvode.c: both only call drive.c. A step whose inputs (or model) are those of
 * the step before continues the integration (its stop time only ends it
 * there); a change restarts it at the step's start, as a breakpoint does in
 * hyd_simulate. A system with several axes (axes.h) runs as cvode.c runs it:
 * the hyd_sys_* maps (drive.c), the axes' error norm on the vectors (nvec.h)
 * and the linear solver of linsol.c (dense unless asked: each axis's Jacobian
 * columns as a one-axis run has them), one held command and load per axis. */
#include "session.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <sundials/sundials_context.h>

#include "drive.h"
#include "linsol.h"
#include "nvec.h"

struct hyd_session {
    hyd_model m;
    hyd_axes *axes;        /* several axes: the session's copy (m.axes points to it) */
    int naxes;             /* hyd_sys_naxes */
    hyd_sim_opts o;        /* the caller's, with the horizon below */
    /* per axis: callbacks giving the held values ustep[k], fstep[k] (a one-axis
     * model's are entry 0, drive.c's cmd and o->load) */
    hyd_input cmd[HYD_AXES_MAX], load[HYD_AXES_MAX];
    double u[HYD_AXES_MAX], f[HYD_AXES_MAX];          /* the inputs set for the next step */
    double ustep[HYD_AXES_MAX], fstep[HYD_AXES_MAX];  /* those of the segment under way */
    long max_events;       /* per step (o.max_events is moved on each step) */
    hyd_result r;          /* message and counters; drive.c's row at t0 */
    hyd_drive d;
    int begun;             /* d set up: hyd_drive_end owed */
    int dirty;             /* restart at the next step's start */
    int failed;
    double t;
    int n;
    SUNContext ctx;
    N_Vector y, atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    hyd_linsol_ctx lsol;
    void *mem;
};

/* an input held over the step: ctx is its entry of ustep or fstep */
static int held(void *ctx, double t, double *v)
{
    (void)t;
    *v = *(const double *)ctx;
    return 0;
}

static int f_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    return hyd_drive_eval(ud, t, HYD_NVEC_DATA(y), HYD_NVEC_DATA(ydot), NULL);
}

/* the live switching functions only, as cvode.c gives CVODE (hyd_sys_live_roots) */
static int f_roots(realtype t, N_Vector y, realtype *g, void *ud)
{
    return hyd_drive_live_roots(ud, t, HYD_NVEC_DATA(y), g);
}

/* the crossings that are events in the current mode (hyd_sys_root_dirs) */
static int set_dirs(hyd_session *s)
{
    int dir[HYD_SYS_NROOT];
    hyd_drive_live_dirs(&s->d, dir);
    return CVodeSetRootDirection(s->mem, dir);
}

/* CVODE's counters restart at each CVodeReInit: folded into the totals first. */
static void fold_stats(hyd_session *s)
{
    long v;
    hyd_stats *st = &s->r.stats;
    if (CVodeGetNumSteps(s->mem, &v) == 0) st->steps += v;
    if (CVodeGetNumRhsEvals(s->mem, &v) == 0) st->rhs_evals += v;
    if (CVodeGetNumGEvals(s->mem, &v) == 0) st->root_evals += v;
    if (CVodeGetNumJacEvals(s->mem, &v) == 0) st->jac_evals += v;
}

/* The time tolerance of drive.c (1e-12 t_end in a run) for a session with no
 * end: 1e-12 of the time reached. The horizon t_end is DBL_MAX, so that the
 * driver's step budget and interrupt checks (t < t_end) always apply. */
static void set_eps(hyd_session *s, double t)
{
    s->d.eps = 1e-12 * fmax(1.0, fabs(t));
}

static int fail(hyd_session *s, double t, const char *fmt, const char *what)
{
    s->failed = 1;
    s->r.status = -1;
    s->r.t_fail = t;
    if (!s->r.msg[0] || fmt) hyd_sim_setmsg(&s->r, fmt ? fmt : "%s failed", what);
    return -1;
}

/* The inputs set become those of the segment that starts. */
static void hold_inputs(hyd_session *s)
{
    memcpy(s->ustep, s->u, sizeof s->u);
    memcpy(s->fstep, s->f, sizeof s->f);
}

/* drive.c's start: the INITIAL state with the held inputs, the row at t0. */
static int begin(hyd_session *s, double t0)
{
    hold_inputs(s);
    s->begun = 1;
    if (hyd_drive_begin(&s->d, &s->m, s->cmd, &s->o, &s->r, HYD_NVEC_DATA(s->y)) != 0)
        return fail(s, t0, NULL, "the start");
    s->d.jac = &s->lsol;   /* hyd_drive_begin cleared d: linsol.c's Jacobian reads it */
    set_eps(s, t0);
    s->t = t0;
    s->dirty = 0;
    return 0;
}

hyd_session *hyd_session_new(const hyd_model *m, const hyd_sim_opts *o, double t0,
                             const double *u0, const double *f0, char *err, size_t n)
{
    hyd_session *s = calloc(1, sizeof *s);
    const char *what = "";
    int k;
    if (!s) {
        snprintf(err, n, "out of memory (the session)");
        return NULL;
    }
    s->m = *m;
    if (m->axes) {   /* the caller's axes may go: the session keeps its own */
        s->axes = malloc(sizeof *s->axes);
        if (!s->axes) {
            free(s);
            snprintf(err, n, "out of memory (the session's axes)");
            return NULL;
        }
        *s->axes = *m->axes;
        s->m.axes = s->axes;
    }
    s->naxes = hyd_sys_naxes(m);
    s->o = *o;
    s->o.t_end = s->o.output_dt = DBL_MAX;
    s->o.ctl = NULL;
    s->o.load = s->load;
    s->o.atol_at = NULL;   /* the caller's, read below only */
    /* dense unless asked, as sys:sensitivity: N identical axes then step as one */
    if (s->o.linsol == HYD_LINSOL_AUTO) s->o.linsol = HYD_LINSOL_DENSE;
    s->max_events = o->max_events;
    for (k = 0; k < s->naxes; k++) {
        s->cmd[k].fn = s->load[k].fn = held;
        s->cmd[k].ctx = &s->ustep[k];
        s->load[k].ctx = &s->fstep[k];
        s->cmd[k].max_step = s->load[k].max_step = DBL_MAX;
        s->u[k] = u0 ? u0[k] : 0.0;
        s->f[k] = f0 ? f0[k] : 0.0;
    }
    s->n = hyd_sys_nstate(m);

#define NEW(var, call) do { what = #call; if (!((var) = (call))) goto oom; } while (0)
#define OK(call) do { what = #call; if ((call) < 0) goto bad; } while (0)
    if (SUNContext_Create(NULL, &s->ctx) != 0) { what = "SUNContext_Create"; goto oom; }
    NEW(s->y, hyd_nvec_new(s->n, s->ctx));
    NEW(s->atol, hyd_nvec_new(s->n, s->ctx));
    if (s->naxes > 1)   /* the axes' norm (nvec.h): CVODE clones y */
        ((hyd_nvec_content *)s->y->content)->axes = s->axes;
    hyd_drive_atol(m, o, HYD_NVEC_DATA(s->atol));
    if (begin(s, t0)) goto bad;
    NEW(s->mem, CVodeCreate(o->method == HYD_METHOD_ADAMS ? CV_ADAMS : CV_BDF, s->ctx));
    CVodeSetErrHandlerFn(s->mem, hyd_sim_cvode_err, &s->r);
    OK(CVodeInit(s->mem, f_rhs, t0, s->y));
    OK(CVodeSVtolerances(s->mem, o->rtol, s->atol));
    OK(CVodeSetUserData(s->mem, &s->d));
    if (hyd_linsol_make(&s->lsol, &s->m, &s->o, s->ctx, &s->A, &s->LS, &what)) goto oom;
    OK(CVodeSetLinearSolver(s->mem, s->LS, s->A));
    OK(hyd_linsol_attach(&s->lsol, s->mem, &s->d));
    OK(CVodeRootInit(s->mem, s->d.nlive, f_roots));
    CVodeSetNoInactiveRootWarn(s->mem);
    OK(set_dirs(s));   /* and again after every restart, as cvode.c does */
    if (o->hmax > 0) OK(CVodeSetMaxStep(s->mem, o->hmax));
    if (o->max_order > 0) OK(CVodeSetMaxOrd(s->mem, o->max_order));
    if (o->h0 > 0) OK(CVodeSetInitStep(s->mem, o->h0));
    return s;
#undef NEW
#undef OK
oom:
    snprintf(err, n, "out of memory (%s)", what);
    hyd_session_free(s);
    return NULL;
bad:
    snprintf(err, n, "%s", s->r.msg[0] ? s->r.msg : what);
    hyd_session_free(s);
    return NULL;
}

void hyd_session_free(hyd_session *s)
{
    if (!s) return;
    if (s->begun) hyd_drive_end(&s->d);
    hyd_result_free(&s->r);
    CVodeFree(&s->mem);
    SUNLinSolFree(s->LS);
    SUNMatDestroy(s->A);
    hyd_linsol_free(&s->lsol);
    N_VDestroy(s->atol);
    N_VDestroy(s->y);
    SUNContext_Free(&s->ctx);
    free(s->axes);
    free(s);
}

/* 1 when k is one of s's axes, else 0 and the message */
static int axis_ok(hyd_session *s, int k, const char *what)
{
    if (k >= 0 && k < s->naxes) return 1;
    hyd_sim_setmsg(&s->r, "the %s of axis %d: the session has axes 0 to %d", what, k,
                   s->naxes - 1);
    return 0;
}

int hyd_session_set_command(hyd_session *s, int k, double u)
{
    if (!axis_ok(s, k, "command")) return -1;
    if (u != s->u[k]) s->dirty = 1;
    s->u[k] = u;
    return 0;
}

int hyd_session_set_load(hyd_session *s, int k, double f)
{
    if (!axis_ok(s, k, "load")) return -1;
    if (f != s->f[k]) s->dirty = 1;
    s->f[k] = f;
    return 0;
}

double hyd_session_command(const hyd_session *s, int k)
{
    return k >= 0 && k < s->naxes ? s->u[k] : 0.0;
}

double hyd_session_load(const hyd_session *s, int k)
{
    return k >= 0 && k < s->naxes ? s->f[k] : 0.0;
}

int hyd_session_naxes(const hyd_session *s) { return s->naxes; }

int hyd_session_set_model(hyd_session *s, const hyd_model *m)
{
    double fext = s->d.mload.fext;
    if (hyd_sys_naxes(m) != s->naxes || !m->axes != !s->axes) {
        hyd_sim_setmsg(&s->r, "the new parameters give %d axes%s, the session has %d%s",
                       hyd_sys_naxes(m), m->axes ? "" : " (no axes table)", s->naxes,
                       s->axes ? "" : " (no axes table)");
        return -1;
    }
    if (hyd_sys_nstate(m) != s->n) {
        hyd_sim_setmsg(&s->r, "the new parameters give %d states, the session has %d "
                       "(a change of valve.order or supply.kind needs a new session)",
                       hyd_sys_nstate(m), s->n);
        return -1;
    }
    s->m = *m;
    if (s->axes) {   /* the session's axes, and drive.c's copy whose fext the loads set */
        *s->axes = *m->axes;
        s->m.axes = s->axes;
        *s->d.axload = *m->axes;
        s->d.mload = *m;
        s->d.mload.axes = s->d.axload;
    } else {
        s->d.mload = *m;        /* the copy drive.c evaluates (its fext: the load) */
        s->d.mload.fext = fext;
    }
    s->dirty = 1;
    return 0;
}

/* A restart at the session's time with the inputs now set: the mode made
 * consistent with them (drive.c's refresh at a stop time), CVODE restarted. */
static int restart(hyd_session *s)
{
    hold_inputs(s);
    if (hyd_drive_restart(&s->d, s->t, HYD_NVEC_DATA(s->y), NULL) != 0)
        return fail(s, s->t, NULL, "the restart");
    fold_stats(s);
    s->r.stats.restarts++;
    if (CVodeReInit(s->mem, s->t, s->y) < 0) return fail(s, s->t, NULL, "CVodeReInit");
    if (set_dirs(s) < 0)
        return fail(s, s->t, NULL, "CVodeSetRootDirection");
    s->dirty = 0;
    return 0;
}

int hyd_session_advance(hyd_session *s, double tout)
{
    double eps = 1e-12 * fmax(1.0, fabs(tout));
    long steps = 0;
    if (s->failed) return -1;
    if (!(tout >= s->t - eps)) {
        hyd_sim_setmsg(&s->r, "cannot step back from t = %.17g s to %.17g s", s->t, tout);
        return -1;
    }
    if (tout <= s->t + eps) return 0;          /* nothing to integrate */
    set_eps(s, tout);
    if (s->dirty && restart(s)) return -1;
    /* the event budget is per step: a long co-simulation meets many */
    s->o.max_events = s->r.stats.events + s->max_events;
    if (CVodeSetStopTime(s->mem, tout) < 0) return fail(s, s->t, NULL, "CVodeSetStopTime");
    for (;;) {
        double tret = s->t;
        int flag = CVode(s->mem, tout, s->y, &tret, CV_ONE_STEP);
        if (flag < 0) {
            hyd_drive_failure(&s->d, tret);
            if (!s->r.msg[0]) hyd_sim_setmsg(&s->r, "CVode failed with flag %d", flag);
            s->r.flag = flag;
            return fail(s, s->t, NULL, "CVode");
        }
        if (hyd_drive_poll(&s->d, tret, ++steps)) return fail(s, s->t, NULL, "the step");
        if (flag == CV_ROOT_RETURN) {
            int live[HYD_SYS_NROOT], dir[HYD_SYS_NROOT];
            if (CVodeGetRootInfo(s->mem, live) < 0) return fail(s, tret, NULL, "CVodeGetRootInfo");
            hyd_drive_full_dirs(&s->d, live, dir);
            s->t = tret;
            if (hyd_drive_restart(&s->d, tret, HYD_NVEC_DATA(s->y), dir) != 0)
                return fail(s, tret, NULL, "the event");
            fold_stats(s);
            s->r.stats.restarts++;
            if (CVodeReInit(s->mem, tret, s->y) < 0) return fail(s, tret, NULL, "CVodeReInit");
            if (set_dirs(s) < 0)
                return fail(s, tret, NULL, "CVodeSetRootDirection");
            if (tret >= tout - eps) break;
            if (CVodeSetStopTime(s->mem, tout) < 0) return fail(s, tret, NULL, "CVodeSetStopTime");
            continue;
        }
        s->t = tret;
        if (tret >= tout - eps) break;
    }
    s->t = tout;
    return 0;
}

int hyd_session_reset(hyd_session *s, double t0)
{
    if (s->begun) hyd_drive_end(&s->d);
    s->begun = 0;
    hyd_result_free(&s->r);
    memset(&s->r, 0, sizeof s->r);
    s->failed = 0;
    s->o.max_events = s->max_events;
    if (begin(s, t0)) return -1;
    if (CVodeReInit(s->mem, t0, s->y) < 0) return fail(s, t0, NULL, "CVodeReInit");
    if (set_dirs(s) < 0)
        return fail(s, t0, NULL, "CVodeSetRootDirection");
    return 0;
}

double hyd_session_time(const hyd_session *s) { return s->t; }

void hyd_session_outputs(hyd_session *s, double *row)
{
    hyd_model m = s->d.mload;   /* with the loads now set: one axis's in its copy's */
    int k;
    if (s->axes)   /* drive.c's axes, whose fext every evaluation sets from fstep */
        for (k = 0; k < s->naxes; k++) s->d.axload->ax[k].fext = s->f[k];
    else
        m.fext = s->f[0];
    hyd_sys_outputs(&m, s->d.mode, s->t, HYD_NVEC_DATA(s->y), s->u, row);
}

const char *hyd_session_message(const hyd_session *s) { return s->r.msg; }

const hyd_stats *hyd_session_stats(const hyd_session *s) { return &s->r.stats; }
