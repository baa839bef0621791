/* drive.c: the discrete side of a run, shared by cvode.c and rk4.c (drive.h):
 * the initial state, the command or reference, the controller's samples, the
 * breakpoints still ahead, events and refreshes at restarts, output rows and
 * the run's message. */
#include "drive.h"
#include "rowbuf.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void vsetmsg(hyd_result *r, const char *fmt, va_list ap)
{
    vsnprintf(r->msg, sizeof r->msg, fmt, ap);
    r->cvode_said = 0;   /* our words; cvode.c's error handler sets it after */
}

void hyd_sim_setmsg(hyd_result *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsetmsg(r, fmt, ap);
    va_end(ap);
}

void hyd_sim_cvode_err(int code, const char *module, const char *function, char *msg,
                       void *ud)
{
    (void)module;
    if (code < 0) {
        hyd_sim_setmsg(ud, "%s: %s", function, msg);
        ((hyd_result *)ud)->cvode_said = 1;
    }
}

int hyd_sim_fail(hyd_result *r, int flag, double t, const char *fmt, ...)
{
    r->status = -1;
    r->flag = flag;
    r->t_fail = t;
    if (fmt && !r->msg[0]) {
        va_list ap;
        va_start(ap, fmt);
        vsetmsg(r, fmt, ap);
        va_end(ap);
    }
    return -1;
}

/* --- fault injection (tests) ---------------------------------------------- */

long hyd_sim_fault_at, hyd_sim_fault_n;

int hyd_sim_fault(void)
{
    if (hyd_sim_fault_at <= 0) return 0;     /* reads only: runs share nothing */
    return ++hyd_sim_fault_n == hyd_sim_fault_at;
}

/* --- rows and samples ------------------------------------------------------ */

/* Room for cap rows in all. -1 when out of memory (what was there stays). */
static int result_reserve(hyd_result *r, size_t cap)
{
    double *p;
    if (cap <= r->cap) return 0;
    if (cap > (size_t)-1 / ((size_t)r->stride * sizeof *p)) return -1;
    /* the first rows in a buffer an earlier run handed back where one fits,
     * later ones by resizing; fresh memory comes mapped (rowbuf.h: fresh pages
     * cost more than the rows) */
    p = hyd_sim_fault() ? NULL
        : r->data ? hyd_rowbuf_resize(r->data, cap * (size_t)r->stride * sizeof *p)
        : hyd_rowbuf_get(cap * (size_t)r->stride * sizeof *p);
    if (!p) return -1;
    r->data = p;
    if (r->closed) {
        p = hyd_sim_fault() ? NULL : realloc(r->xdata, cap * (size_t)r->xstride * sizeof *p);
        if (!p) return -1;
        r->xdata = p;
    }
    r->cap = cap;
    return 0;
}

/* The rows of a whole run at once (a run has one per output sample), so a run
 * holds what it needs and no doubling slack (issue 12 item 9), and a run that
 * cannot have them fails here, before the solver starts (in a sweep under
 * `ulimit -v`: the row, not the process). */
static int result_begin(hyd_result *r, const hyd_sim_opts *o)
{
    size_t n = hyd_sim_sample_count(o);
    if (result_reserve(r, n) == 0) return 0;
    hyd_sim_setmsg(r, "out of memory (the run's %zu output rows, %.0f MB)", n,
                   (double)n * (r->stride + (r->closed ? r->xstride : 0)) * sizeof(double) / 1e6);
    return -1;
}

/* Appends one output row (state y, commands u, the current modes; with
 * r->closed, each axis's ref and u also go to xdata). -1 when out of memory. */
static int result_push(hyd_result *r, const hyd_model *m, const hyd_mode *mode, double t,
                       const double *y, const double *u, const double *ref)
{
    int k;
    if (r->nrows == r->cap && result_reserve(r, r->cap ? 2 * r->cap : 1024)) return -1;
    hyd_sys_outputs(m, mode, t, y, u, r->data + r->nrows * (size_t)r->stride);
    for (k = 0; r->closed && k < hyd_sys_naxes(m); k++) {
        r->xdata[r->nrows * (size_t)r->xstride + k * HYD_NXCOL + HYD_XCOL_REF] = ref[k];
        r->xdata[r->nrows * (size_t)r->xstride + k * HYD_NXCOL + HYD_XCOL_U] = u[k];
    }
    r->nrows++;
    return 0;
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

/* --- the command, the controller ------------------------------------------- */

static int drive_fail(hyd_drive *d, int why, double t, const char *what)
{
    d->failed = why;
    d->r->t_fail = t;
    hyd_sim_setmsg(d->r, "the %s failed at t = %.9g s", what, t);
    return -1;
}

static const char *input_name(const hyd_drive *d)
{
    return d->o->ctl ? "reference" : "command";
}

/* Input in's value at t. A segment ends at the input's next breakpoint bnext
 * at the latest and sees the left limit there: a signal by its segment start
 * (hyd_signal_eval_seg), a callback by being asked just before it, so the
 * right-hand side stays smooth up to the stop time. */
static int input_value(const hyd_drive *d, const hyd_input *in, double bnext, double t,
                       double *v)
{
    if (in->sig) {
        *v = hyd_signal_eval_seg(in->sig, t, d->ts);
        return 0;
    }
    if (t >= bnext) t = nextafter(bnext, -HUGE_VAL);
    return in->fn(in->ctx, t, v);
}

/* The command (open loop) or the reference (closed loop) at t. */
static int drive_signal(hyd_drive *d, double t, double *v)
{
    if (d->in_const) { *v = d->in_value; return 0; }
    if (d->cmd->sig && d->in_t == t) { *v = d->in_value; return 0; }
    if (d->in_seg.n) {
        *v = d->in_value = hyd_signal_seg_eval(&d->in_seg, t);
        d->in_t = t;
        return 0;
    }
    if (input_value(d, d->cmd, d->bnext, t, v) == 0) {
        if (d->cmd->sig) { d->in_t = t; d->in_value = *v; }
        return 0;
    }
    return drive_fail(d, 1, t, input_name(d));
}

/* A new segment from d->ts: a piecewise-constant signal input has one value in
 * it, another signal its program there (hyd_signal_seg). */
static void drive_segment(hyd_drive *d)
{
    d->in_t = NAN;
    d->in_const = d->cmd->sig && hyd_signal_piecewise_constant(d->cmd->sig);
    d->in_seg.n = 0;
    if (d->in_const) d->in_value = hyd_signal_eval_seg(d->cmd->sig, d->ts, d->ts);
    else if (d->cmd->sig) hyd_signal_seg_make(d->cmd->sig, d->ts, &d->in_seg);
}

/* The load force at t into the run's model (nothing without one). */
static int drive_load(hyd_drive *d, double t)
{
    if (!d->o->load || input_value(d, d->o->load, d->lnext, t, &d->mload.fext) == 0) return 0;
    return drive_fail(d, 1, t, "load_force");
}

/* The input's first breakpoint after `after` (HUGE_VAL: none): the signal's,
 * or the first declared one. */
static double next_break(const hyd_input *in, double after)
{
    double b = HUGE_VAL;
    size_t lo = 0, hi = in->nbreaks;
    if (in->sig) {
        if (!hyd_signal_next_breakpoint(in->sig, after, &b)) b = HUGE_VAL;
        return b;
    }
    while (lo < hi) {           /* the first declared breakpoint > after */
        size_t mid = lo + (hi - lo) / 2;
        if (in->breaks[mid] > after) hi = mid; else lo = mid + 1;
    }
    return lo < in->nbreaks ? in->breaks[lo] : HUGE_VAL;
}

/* Before the run: every breakpoint is a stop time, which costs a step at
 * least, and two closer than the time tolerance merge into one. A signal with
 * more than max_steps of them before t_end, or with edges below that
 * tolerance, fails here, from its tree alone, instead of after max_steps
 * restarts (or never: issue 12, a square wave at 1e300 Hz). */
static int check_signal(hyd_drive *d, const hyd_input *in, const char *name)
{
    const hyd_signal *s = in->sig;
    char expr[120];
    double gap, n;
    if (!s) return 0;
    n = hyd_signal_breakpoint_bound(s, 0.0, d->o->t_end, &gap);
    if (gap >= d->eps && n <= (double)d->o->max_steps) return 0;
    if (hyd_signal_format(s, expr, sizeof expr) >= sizeof expr)
        memcpy(expr + sizeof expr - 4, "...", 4);
    d->r->t_fail = 0.0;
    if (gap < d->eps)
        hyd_sim_setmsg(d->r, "the %s %s has edges %.3g s apart, below the solver's time "
                       "resolution (1e-12 t_end = %.3g s): lower its frequency",
                       name, expr, gap, d->eps);
    else
        hyd_sim_setmsg(d->r, "the %s %s has up to %.3g breakpoints before t_end = %g s, "
                       "more than max_steps = %ld (the solver stops at each): lower its "
                       "frequency or raise solver.max_steps", name, expr, n,
                       d->o->t_end, d->o->max_steps);
    return -1;
}

/* --- several axes: one command and one load force per axis ----------------- */

/* A slot's value at t; an absent input (neither sig nor fn) is 0: a valve at
 * neutral, no load. */
static int slot_value(const hyd_drive *d, const hyd_drive_in *s, double t, double *v)
{
    if (!s->in || (!s->in->sig && !s->in->fn)) { *v = 0.0; return 0; }
    if (s->is_const) { *v = s->value; return 0; }
    return input_value(d, s->in, s->bnext, t, v);
}

static int slot_fail(hyd_drive *d, int i, double t)
{
    char what[HYD_AXIS_NAME_MAX + 32];
    snprintf(what, sizeof what, "%s of axis %s", i < d->naxes ? "command" : "load_force",
             hyd_sys_axis_name(d->m, i % d->naxes));
    return drive_fail(d, 1, t, what);
}

/* Axis k is in closed loop: its input is a reference, its command the
 * controller's held output. */
static int ax_closed(const hyd_drive *d, int k)
{
    return d->o->ctl && d->o->ctl[k].update;
}

/* Out of line: a one-axis run's every evaluation asks drive_input, which the
 * compiler then inlines (callgrind: RK4 on case 1 paid 2 % for the call). */
#if defined(__GNUC__)
#define NOINLINE __attribute__((noinline))
#else
#define NOINLINE
#endif

/* Each axis's command into u and load force into the run's copy of the axes. */
NOINLINE static int axes_input(hyd_drive *d, double t, double *u)
{
    int k;
    for (k = 0; k < d->naxes; k++) {
        if (ax_closed(d, k)) u[k] = d->ax_u[k];
        else if (slot_value(d, &d->ax_in[k], t, &u[k])) return slot_fail(d, k, t);
        if (d->axload && slot_value(d, &d->ax_in[d->naxes + k], t, &d->axload->ax[k].fext))
            return slot_fail(d, d->naxes + k, t);
    }
    return 0;
}

/* A new segment from d->ts: each piecewise-constant signal has one value in it;
 * when every axis is open, its command constant or absent and no load force
 * acts, the commands are one vector for the whole segment (ax_fixed), as a
 * legacy run's in_const (callgrind: RK4 on case 1 as a one-axis set paid 4 %
 * for asking each slot at every evaluation). */
static void axes_segment(hyd_drive *d)
{
    int i;
    for (i = 0; i < 2 * d->naxes; i++) {
        hyd_drive_in *s = &d->ax_in[i];
        s->is_const = s->in && s->in->sig && hyd_signal_piecewise_constant(s->in->sig);
        if (s->is_const) s->value = hyd_signal_eval_seg(s->in->sig, d->ts, d->ts);
    }
    d->ax_fixed = !d->axload;
    for (i = 0; i < d->naxes && d->ax_fixed; i++) {
        const hyd_drive_in *s = &d->ax_in[i];
        d->ax_fixed = !ax_closed(d, i) && (s->is_const || !s->in || (!s->in->sig && !s->in->fn));
        d->ax_fixed_u[i] = s->is_const ? s->value : 0.0;   /* slot_value's */
    }
}

/* The valve commands at t in the current segment (u[0] alone for a legacy
 * model), and the load forces. Inlined into every evaluation, as it was before
 * the axes (callgrind: a call cost RK4 on case 1 2 %). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int drive_input(hyd_drive *d, double t, double *u)
{
    if (d->naxes) {
        int k;
        if (!d->ax_fixed) return axes_input(d, t, u);
        for (k = 0; k < d->naxes; k++) u[k] = d->ax_fixed_u[k];   /* no call (callgrind) */
        return 0;
    }
    if (drive_load(d, t)) return -1;
    if (d->o->ctl) { *u = d->u; return 0; }
    return drive_signal(d, t, u);
}

int hyd_drive_input(hyd_drive *d, double t, double *u)
{
    return drive_input(d, t, u);
}

int hyd_drive_reference(hyd_drive *d, double t, int axis, double *ref)
{
    if (!d->naxes) return drive_signal(d, t, ref);
    return slot_value(d, &d->ax_in[axis], t, ref) ? slot_fail(d, axis, t) : 0;
}

/* What a controller sees of one axis at state s (its one-axis view) with the
 * command u held, and the reference ref. */
static void measure(const hyd_model *m, const hyd_mode *mode, const double *s, double u,
                    double ref, hyd_meas *meas)
{
    hyd_vars v;
    hyd_model_eval(m, mode, s, u, &v);
    meas->ref = ref;
    meas->x = s[HYD_X];
    meas->xdot = s[HYD_XDOT];
    meas->pcap = s[HYD_PCAP];
    meas->prod = s[HYD_PROD];
    meas->pacc = v.pacc;
    meas->ftotl = v.ftotl;
}

NOINLINE static double axes_next_sample(const hyd_drive *d)
{
    double t = HUGE_VAL;
    int k;
    if (!d->o->ctl) return t;   /* open loop: no samples (asked at every step) */
    for (k = 0; k < d->naxes; k++)
        if (ax_closed(d, k) && hyd_ctl_sample_time(d->o->ctl[k].rate_hz, d->ax_kc[k]) < t)
            t = hyd_ctl_sample_time(d->o->ctl[k].rate_hz, d->ax_kc[k]);
    return t;
}

static double next_sample(const hyd_drive *d)
{
    if (d->naxes) return axes_next_sample(d);
    return d->o->ctl ? hyd_ctl_sample_time(d->o->ctl->rate_hz, d->kc) : HUGE_VAL;
}

/* Several axes: the samples due at t (each closed axis's controller at its own
 * rate), then the modes made consistent with the new outputs. */
static int axes_sample(hyd_drive *d, double t, double *y)
{
    double s[HYD_NSTATE];
    int k;
    for (k = 0; k < d->naxes; k++) {
        const hyd_controller *c = &d->o->ctl[k];
        const hyd_model *mk = hyd_sys_axis(d->m, k);
        hyd_meas meas;
        double ref;
        if (!ax_closed(d, k) || hyd_ctl_sample_time(c->rate_hz, d->ax_kc[k]) > t + d->eps) continue;
        if (slot_value(d, &d->ax_in[k], t, &ref)) return slot_fail(d, k, t);
        hyd_sys_axis_state(d->m, k, y, s);
        measure(mk, &d->mode[k], s, d->ax_u[k], ref, &meas);
        if (c->update(c->ctx, d->ax_cstate[k], t, &meas, &d->ax_u[k]) != 0 || !isfinite(d->ax_u[k])) {
            drive_fail(d, 2, t, "controller");
            hyd_sim_setmsg(d->r, "the controller of axis %s failed at t = %.9g s (output %g)",
                           hyd_sys_axis_name(d->m, k), t, d->ax_u[k]);
            return -1;
        }
        d->r->stats.samples++;
        d->ax_kc[k]++;
    }
    {
        double u[HYD_AXES_MAX];
        if (axes_input(d, t, u)) return -1;
        hyd_sys_refresh(d->m, d->mode, y, u);
    }
    return 0;
}

/* The controller's sample at t (state y): a new held output, then the mode made
 * consistent with it. */
static int drive_sample(hyd_drive *d, double t, double *y)
{
    const hyd_controller *c = d->o->ctl;
    hyd_meas meas;
    double ref;
    if (drive_signal(d, t, &ref)) return -1;
    measure(d->m, d->mode, y, d->u, ref, &meas);
    if (c->update(c->ctx, d->cstate, t, &meas, &d->u) != 0)
        return drive_fail(d, 2, t, "controller");
    if (!isfinite(d->u)) {
        drive_fail(d, 2, t, "controller");
        hyd_sim_setmsg(d->r, "the controller returned %g at t = %.9g s", d->u, t);
        return -1;
    }
    d->r->stats.samples++;
    d->kc++;
    hyd_model_refresh(d->m, d->mode, y, d->u);
    return 0;
}

/* --- the run ------------------------------------------------------------------ */

void hyd_drive_atol(const hyd_model *m, const hyd_sim_opts *o, double *atol)
{
    int i, axis;
    const int n = hyd_sys_nstate(m);
    for (i = 0; i < n; i++) {
        const int k = hyd_sys_state_of(m, i, &axis);
        atol[i] = o->atol_at ? o->atol_at[i] : o->atol[k];
    }
}

/* The model hyd_drive_eval evaluates, once d->m is the run's. */
static void set_meval(hyd_drive *d)
{
    d->meval = hyd_sys_one_axis(d->m) ? hyd_sys_one_axis(d->m) : d->m;
}

/* hyd_drive_begin for a model with axes: each axis's command and load. */
static int axes_begin(hyd_drive *d, double *y)
{
    const hyd_model *m = d->m;
    const hyd_sim_opts *o = d->o;
    double u0[HYD_AXES_MAX];
    int i, n = m->axes->n;
    d->naxes = n;
    d->bnext = d->lnext = HUGE_VAL;   /* the legacy input's: none */
    for (i = 0; i < 2 * n; i++) {
        hyd_drive_in *s = &d->ax_in[i];
        s->in = i < n ? &d->cmd[i] : o->load ? &o->load[i - n] : NULL;
        s->bnext = s->in ? next_break(s->in, d->eps) : HUGE_VAL;
        if (s->in && check_signal(d, s->in, i < n ? "command" : "load_force")) return -1;
    }
    if (o->load) {              /* the run's own axes: their fext are the load forces */
        d->axload = hyd_sim_fault() ? NULL : malloc(sizeof *d->axload);
        if (!d->axload) {
            hyd_sim_setmsg(d->r, "out of memory (the run's copy of the axes)");
            return -1;
        }
        *d->axload = *m->axes;
        d->mload = *m;
        d->mload.axes = d->axload;
        d->m = &d->mload;
    }
    for (i = 0; i < n; i++) {   /* each closed axis's controller state */
        const hyd_controller *c = ax_closed(d, i) ? &o->ctl[i] : NULL;
        if (c && c->state_size) {
            d->ax_cstate[i] = hyd_sim_fault() ? NULL : calloc(1, c->state_size);
            if (!d->ax_cstate[i]) {
                hyd_sim_setmsg(d->r, "out of memory (the controller's state)");
                return -1;
            }
        }
        if (c && c->start && c->start(c->ctx, d->ax_cstate[i]) != 0)
            return drive_fail(d, 2, 0.0, "controller");
    }
    set_meval(d);
    axes_segment(d);
    if (axes_input(d, 0.0, u0)) return -1;
    hyd_sys_initial(d->m, u0, y, d->mode);   /* balances each axis's load at t = 0 */
    if (o->ctl && axes_sample(d, 0.0, y)) return -1;
    hyd_sys_root_dirs(d->m, d->mode, d->rootdir);
    return hyd_drive_push(d, 0.0, y);
}

int hyd_drive_begin(hyd_drive *d, const hyd_model *m, const hyd_input *cmd,
                    const hyd_sim_opts *o, hyd_result *r, double *y)
{
    double u0 = 0.0;
    memset(d, 0, sizeof *d);
    d->m = m; d->cmd = cmd; d->o = o; d->r = r;
    d->eps = 1e-12 * o->t_end;
    d->nroot = hyd_sys_nroot(m);
    d->nlive = hyd_sys_live_roots(m, d->live);
    r->stride = hyd_sys_stride(m);
    r->xstride = HYD_NXCOL * hyd_sys_naxes(m);
    r->closed = o->ctl != NULL;
    if (m->axes) {
        if (result_begin(r, o)) return -1;
        return axes_begin(d, y);
    }
    drive_segment(d);
    if (result_begin(r, o)) return -1;
    d->bnext = next_break(cmd, d->eps);
    d->lnext = o->load ? next_break(o->load, d->eps) : HUGE_VAL;
    if (check_signal(d, cmd, input_name(d)) || (o->load && check_signal(d, o->load, "load_force")))
        return -1;
    if (o->load) {              /* the run's own model: its fext is the load force */
        d->mload = *m;
        d->m = &d->mload;
        if (drive_load(d, 0.0)) return -1;
    }
    set_meval(d);
    if (o->ctl) {
        if (o->ctl->state_size) {
            d->cstate = hyd_sim_fault() ? NULL : calloc(1, o->ctl->state_size);
            if (!d->cstate) {
                hyd_sim_setmsg(r, "out of memory (the controller's state)");
                return -1;
            }
        }
        if (o->ctl->start && o->ctl->start(o->ctl->ctx, d->cstate) != 0)
            return drive_fail(d, 2, 0.0, "controller");
    } else if (drive_signal(d, 0.0, &u0)) {
        return -1;
    }
    hyd_model_initial(d->m, u0, y, d->mode);   /* balances the load at t = 0 */
    if (o->ctl && drive_sample(d, 0.0, y)) return -1;
    hyd_model_root_dirs(d->m, d->mode, d->rootdir);
    return hyd_drive_push(d, 0.0, y);
}

void hyd_drive_end(hyd_drive *d)
{
    int i;
    free(d->cstate);
    d->cstate = NULL;
    free(d->axload);
    d->axload = NULL;
    for (i = 0; i < HYD_AXES_MAX; i++) {
        free(d->ax_cstate[i]);
        d->ax_cstate[i] = NULL;
    }

}

double hyd_drive_tstop(const hyd_drive *d)
{
    const hyd_sim_opts *o = d->o;
    double t = o->t_end, ts = next_sample(d);
    int i;
    for (i = 0; i < 2 * d->naxes; i++)
        if (d->ax_in[i].bnext < t - d->eps) t = d->ax_in[i].bnext;
    if (d->bnext < t - d->eps) t = d->bnext;
    if (d->lnext < t - d->eps) t = d->lnext;
    if (ts < t - d->eps) t = ts;
    return t;
}

double hyd_drive_hmax(const hyd_drive *d)
{
    double h = d->o->hmax;
    int i;
    for (i = 0; i < 2 * d->naxes; i++) {   /* a callback input, as below */
        const hyd_input *in = d->ax_in[i].in;
        double cap;
        if (!in || in->sig || !in->fn || (i < d->naxes && ax_closed(d, i))) continue;
        cap = in->max_step > 0 ? in->max_step : d->o->output_dt;
        if (!(h > 0) || cap < h) h = cap;
    }
    if (d->naxes) return h;
    if (!d->cmd->sig && !d->o->ctl) {   /* a reference only counts at the samples */
        double cap = d->cmd->max_step > 0 ? d->cmd->max_step : d->o->output_dt;
        if (!(h > 0) || cap < h) h = cap;
    }
    if (d->o->load && !d->o->load->sig) {   /* a callback load force, likewise */
        const hyd_input *l = d->o->load;
        double cap = l->max_step > 0 ? l->max_step : d->o->output_dt;
        if (!(h > 0) || cap < h) h = cap;
    }
    return h;
}

int hyd_drive_eval(hyd_drive *d, double t, const double *y, double *f, double *g)
{
    double u[HYD_AXES_MAX];
    int status;
    if (drive_input(d, t, u)) return -1;
    if (f && g) status = hyd_sys_rhs_roots(d->meval, d->mode, y, u, f, g);
    else if (f) status = hyd_sys_rhs(d->meval, d->mode, y, u, f);
    else status = hyd_sys_roots(d->meval, d->mode, y, u, g);
    if (status == HYD_RHS_NO_GAS) d->no_gas = 1;
    return status;
}

int hyd_drive_live_roots(hyd_drive *d, double t, const double *y, double *g)
{
    double all[HYD_SYS_NROOT];
    int i, status = hyd_drive_eval(d, t, y, NULL, all);
    for (i = 0; i < d->nlive; i++) g[i] = all[d->live[i]];
    return status;
}

void hyd_drive_live_dirs(const hyd_drive *d, int *dir)
{
    int i;
    for (i = 0; i < d->nlive; i++) dir[i] = d->rootdir[d->live[i]];
}

void hyd_drive_full_dirs(const hyd_drive *d, const int *live, int *dir)
{
    int i;
    memset(dir, 0, sizeof(int) * (size_t)d->nroot);
    for (i = 0; i < d->nlive; i++) dir[d->live[i]] = live[i];
}

void hyd_drive_failure(hyd_drive *d, double t)
{
    if (!d->no_gas) return;
    d->r->t_fail = t;
    hyd_sim_setmsg(d->r, "accumulator gas exhausted at t = %.9g s: the oil driven back "
                   "into it filled its gas volume (eq. 18 has no state there)", t);
}

int hyd_drive_restart(hyd_drive *d, double t, double *y, const int *dir)
{
    const hyd_sim_opts *o = d->o;
    double u[HYD_AXES_MAX];
    int i;
    d->ts = t;
    set_meval(d);   /* a session may have set new parameters (session.c) */
    if (d->naxes) axes_segment(d);
    else drive_segment(d);
    if (drive_input(d, t, u)) return -1;
    if (dir) {
        hyd_sys_event(d->m, d->mode, y, u, dir);
        if (o->on_event) o->on_event(o->event_ctx, t, dir, d->mode, y);
        if (++d->r->stats.events > o->max_events) {
            d->r->t_fail = t;
            hyd_sim_setmsg(d->r, "more than max_events = %ld events (the mode chatters)",
                           o->max_events);
            return -1;
        }
    } else {
        hyd_sys_refresh(d->m, d->mode, y, u);
        /* only a stop passes a breakpoint: a segment restarted by an event just
         * before one must still stop there, to switch the signal's branch */
        for (i = 0; i < 2 * d->naxes; i++)
            while (d->ax_in[i].bnext <= t + d->eps)
                d->ax_in[i].bnext = next_break(d->ax_in[i].in, d->ax_in[i].bnext);
        if (!d->naxes) {
            while (d->bnext <= t + d->eps) d->bnext = next_break(d->cmd, d->bnext);
            while (d->lnext <= t + d->eps) d->lnext = next_break(o->load, d->lnext);
        }
    }
    if (o->ctl && next_sample(d) <= t + d->eps
        && (d->naxes ? axes_sample(d, t, y) : drive_sample(d, t, y)))
        return -1;
    hyd_sys_root_dirs(d->m, d->mode, d->rootdir);
    return 0;
}

int hyd_drive_push(hyd_drive *d, double t, const double *y)
{
    double u[HYD_AXES_MAX], ref[HYD_AXES_MAX];
    int k;
    if (drive_input(d, t, u)) return -1;
    ref[0] = 0.0;
    if (d->o->ctl && !d->naxes && drive_signal(d, t, &ref[0])) return -1;
    for (k = 0; k < d->naxes; k++) {   /* a closed axis's reference, 0 for an open one */
        ref[k] = 0.0;
        if (ax_closed(d, k) && slot_value(d, &d->ax_in[k], t, &ref[k])) return slot_fail(d, k, t);
    }
    if (result_push(d->r, d->m, d->mode, t, y, u, ref) == 0) return 0;
    d->r->t_fail = t;
    hyd_sim_setmsg(d->r, "out of memory (output rows at t = %.9g s)", t);
    return -1;
}

int hyd_drive_poll(hyd_drive *d, double t, long steps)
{
    /* SIGINT/SIGTERM (interrupt.h): one load per step; hyd_simulate turns the
     * failure into HYD_STATUS_INTERRUPTED, rows kept */
    if (hyd_interrupted() && t < d->o->t_end - d->eps) {
        d->r->interrupted = 1;
        d->r->t_fail = t;
        hyd_sim_setmsg(d->r, "interrupted at t = %.9g s", t);
        return -1;
    }
    /* A step that met the end of the gas was retried shorter and succeeded.
     * Many of them without the run moving on by more than its time tolerance
     * is a trajectory stuck at a state it can never pass (Adams took all of
     * max_steps there, at one t): the gas is exhausted. */
    if (d->no_gas) {
        if (d->gas_hits == 0 || t > d->gas_t + d->eps) {
            d->gas_t = t;
            d->gas_hits = 0;
        }
        if (++d->gas_hits >= HYD_GAS_HITS) {
            hyd_drive_failure(d, t);
            return -1;
        }
    }
    d->no_gas = 0;
    if (steps < d->o->max_steps || t >= d->o->t_end - d->eps) return 0;
    d->r->t_fail = t;
    hyd_sim_setmsg(d->r, "more than max_steps = %ld steps", d->o->max_steps);
    return -1;
}
