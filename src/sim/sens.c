/* sens.c: the CVODES loop with forward sensitivities behind hyd_sensitivity
 * (sens.h; docs/MODEL.md section 12). A sibling of cvode.c: the same segments,
 * restarts and samples through drive.h, plus the sensitivities s_j = dy/dp_j:
 * their right-hand side J s_j + df/dp_j is a central difference of the model's
 * right-hand side along (s_j, e_j), with the model rebuilt for the perturbed
 * parameter (hyd_params_initial: every derived quantity follows it), and at
 * each event the jump conditions for a moving switching time and a state reset.
 * A closed loop (the built-in PID): the held output's sensitivity du/dp, set at
 * each sample by the PID law's derivative (hyd_pid_step_sens), moves u in every
 * perturbed evaluation beside y and p; the open loop's evaluations are untouched.
 * A system with several axes (axes.h) runs through the hyd_sys_* maps: a
 * per-axis parameter moves that axis's model, a shared one every axis's; the
 * vectors, their norm and the Jacobian are cvode.c's (nvec.h, linsol.h). */
#include "sens.h"
#include "drive.h"
#include "linsol.h"
#include "nvec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <sundials/sundials_context.h>

/* Relative step of every central difference: near (3 eps)^(1/3), where the
 * truncation error h^2 f'''/6 and the rounding error eps f/h balance. */
#define DELTA 1e-5
/* Room for what one evaluation gives: a row of outputs, the roots, the states. */
#define OUTN (HYD_NCOL * (1 + HYD_AXES_MAX) + HYD_SYS_NROOT + HYD_SYS_NSTATE)

typedef struct sens {
    hyd_drive d;              /* first: the RHS's (and linsol.c's Jacobian's) user data
                               * is the drive's */
    const hyd_sens_opts *so;
    hyd_sens_result *sr;
    int n, na;                /* the system's states and axes */
    hyd_model mt;             /* scratch: the model at a perturbed parameter */
    /* several axes: mt's axes, the run's with one parameter moved in the axes
     * moved[k] (the others' load forces follow the run's) */
    hyd_axes *axt;
    unsigned char moved[HYD_AXES_MAX];
    double scale[HYD_SYS_NSTATE];   /* each entry's typical size (states.h) */
    int owner[HYD_SYS_NSTATE];      /* each entry's axis, -1 for a shared one */
    int entry[HYD_SENS_MAXCOL];     /* column q's state entry, or -1: an output */
    int off[HYD_SENS_MAXCOL];       /* column q's place in a stored row */
    double op[OUTN], om[OUTN];      /* the two sides of a difference */
    /* closed loop (so->pid): each axis's held output's sensitivity du[j][k]
     * since its last sample, its PID's state as the driver's before the next
     * sample, and that state's sensitivities */
    int closed;
    double du[HYD_SENS_MAXP][HYD_AXES_MAX];
    hyd_pid_state pid[HYD_AXES_MAX];
    hyd_pid_dstate dpid[HYD_SENS_MAXP][HYD_AXES_MAX];
} sens;

/* Where one map is evaluated: modes (one per axis), state, commands (one per
 * axis), time, roots crossed, and whose: axis >= 0, that axis's event alone
 * (hyd_sys_event_axis) and only its mode compared; -1, the system's. */
typedef struct at {
    const hyd_mode *mode;
    const double *y;
    const double *u;
    double t;
    const int *dir;
    int axis;
} at;

enum { MAP_RHS, MAP_ROOTS, MAP_EVENT, MAP_REFRESH, MAP_OUTPUTS, MAP_INITIAL };

/* Every axis's mode of a and b alike (na of them; axis >= 0: that axis's alone). */
static int mode_eq(const hyd_mode *a, const hyd_mode *b, int na, int axis)
{
    int k, q;
    if (axis >= 0) {
        a += axis;
        b += axis;
        na = 1;
    }
    for (q = 0; q < na; q++, a++, b++) {
        for (k = 0; k < HYD_NLIM; k++)
            if (a->hold[k] != b->hold[k]) return 0;
        /* FASF by its sign: its size is the parameter FCOL (the mode stores it) */
        if (!(a->stuck == b->stuck && a->stop == b->stop
              && (a->fasf > 0) == (b->fasf > 0) && (a->fasf < 0) == (b->fasf < 0)
              && a->region == b->region && a->contact == b->contact && a->rate == b->rate
              && a->relief == b->relief && a->comp == b->comp))
            return 0;
    }
    return 1;
}

/* Several axes: the run's axes with parameter j at value + e in the axes it
 * belongs to (a shared field: all), each moved axis rederived. */
static const hyd_model *axes_at(sens *c, int j, double e)
{
    const hyd_axes *ax = c->d.m->axes;
    hyd_axes *pt = c->axt;
    const int a = c->so->axis[j];
    int k;
    for (k = 0; k < ax->n; k++) {
        if (c->moved[k]) pt->ax[k] = ax->ax[k];   /* back to the run's */
        else pt->ax[k].fext = ax->ax[k].fext;     /* the load forces go on */
        c->moved[k] = a < 0 || a == k;
        if (c->moved[k]) {
            hyd_param_store(&pt->ax[k].p, c->so->par[j], c->sr->value[j] + e);
            hyd_model_rederive(&pt->ax[k]);
        }
    }
    c->mt = pt->ax[0];          /* as hyd_axes_rederive keeps the system's own fields */
    c->mt.axes = pt;
    return &c->mt;
}

/* The model with parameter j at value + e (j < 0 or e = 0: the run's own model,
 * its load force included), derived quantities recomputed. */
static const hyd_model *model_at(sens *c, int j, double e)
{
    if (j < 0 || e == 0 || c->so->gain[j]) return c->d.m;   /* a gain moves u alone */
    if (c->axt) return axes_at(c, j, e);
    c->mt = *c->d.m;
    hyd_param_store(&c->mt.p, c->so->par[j], c->sr->value[j] + e);
    hyd_model_rederive(&c->mt);   /* derived quantities and line coefficients */
    return &c->mt;
}

/* Map `kind` at (y + e v, p + e e_j) into out, the modes after it into mo. */
static int map_eval(sens *c, int kind, const at *a, const double *v, int j, double e,
                    double *out, hyd_mode *mo)
{
    const hyd_model *m = model_at(c, j, e);
    double yb[HYD_SYS_NSTATE], ub[HYD_AXES_MAX];
    const double *u = a->u;
    hyd_mode md[HYD_AXES_MAX];
    int i, k, st = 0;
    if (c->closed && j >= 0 && u) {   /* the held outputs move with p: u + e du/dp */
        for (k = 0; k < c->na; k++) ub[k] = c->so->pid[k] ? u[k] + e * c->du[j][k] : u[k];
        u = ub;
    }
    for (i = 0; i < c->n; i++) yb[i] = a->y ? a->y[i] + (v ? e * v[i] : 0.0) : 0.0;
    for (; i < HYD_NSTATE; i++) yb[i] = 0.0;   /* a one-axis model's view is HYD_NSTATE long */
    memcpy(md, a->mode, sizeof *md * (size_t)c->na);
    /* the mode holds FASF = +-FCOL (set at the last velocity event): it follows
     * a perturbed FCOL (motor.coulomb), as the event would have set it */
    for (k = 0; k < c->na; k++)
        if (md[k].fasf != 0) md[k].fasf = copysign(hyd_sys_axis(m, k)->d.fkin, md[k].fasf);
    c->sr->sens_rhs_evals++;
    switch (kind) {
    case MAP_RHS: st = hyd_sys_rhs(m, md, yb, u, out); break;
    case MAP_ROOTS: st = hyd_sys_roots(m, md, yb, u, out); break;
    case MAP_EVENT:
        if (a->axis >= 0) hyd_sys_event_axis(m, md, yb, u, a->axis, a->dir);
        else hyd_sys_event(m, md, yb, u, a->dir);
        memcpy(out, yb, sizeof *yb * (size_t)c->n);
        break;
    case MAP_REFRESH:
        hyd_sys_refresh(m, md, yb, u);
        memcpy(out, yb, sizeof *yb * (size_t)c->n);
        break;
    case MAP_OUTPUTS: hyd_sys_outputs(m, md, a->t, yb, u, out); break;
    default: hyd_sys_initial(m, u, out, md); break;
    }
    if (mo) memcpy(mo, md, sizeof *md * (size_t)c->na);
    return st;
}

/* Entry i is axis `axis`'s or the supply's (axis < 0: every entry is). */
static int mine(const sens *c, int axis, int i)
{
    return axis < 0 || c->owner[i] == axis || c->owner[i] < 0;
}

/* The step along (v, e_j) (v NULL: the parameter alone; j < 0: the state
 * alone) that moves every state and the parameter by at most DELTA of its scale;
 * for one axis's map (axis >= 0) every state of that axis and the supply's, as
 * a one-axis run's step. */
static double step_for(const sens *c, const double *y, const double *v, int j, int axis)
{
    double r = j >= 0 ? 1.0 / c->sr->pbar[j] : 0.0;
    int i;
    for (i = 0; v && i < c->n; i++) {
        double s;
        if (!mine(c, axis, i)) continue;
        s = fmax(fabs(y[i]), c->scale[i]);
        r = fmax(r, fabs(v[i]) / s);
    }
    for (i = 0; c->closed && j >= 0 && i < c->na; i++)
        r = fmax(r, fabs(c->du[j][i]));       /* u's scale: 1, full opening */
    return r > 0 && isfinite(r) ? DELTA / r : 0.0;
}

/* The directional derivative of map `kind` along (v, e_j) into out[0..nout):
 * central; when a mode is given and one side's mode differs from it (the
 * perturbation crossed a decision of the event), one-sided against nominal.
 * Returns the model's status, or 2 when neither side keeps the mode. */
static int ddir(sens *c, int kind, const at *a, const double *v, int j, int nout,
                const double *nominal, const hyd_mode *mnom, double *out)
{
    double *op = c->op, *om = c->om;
    double h = step_for(c, a->y, v, j, a->axis);
    hyd_mode mp[HYD_AXES_MAX], mm[HYD_AXES_MAX];
    int i, st, okp, okm;
    if (h == 0) {
        for (i = 0; i < nout; i++) out[i] = 0.0;
        return 0;
    }
    if ((st = map_eval(c, kind, a, v, j, h, op, mp)) != 0) return st;
    if ((st = map_eval(c, kind, a, v, j, -h, om, mm)) != 0) return st;
    okp = !mnom || mode_eq(mp, mnom, c->na, a->axis);
    okm = !mnom || mode_eq(mm, mnom, c->na, a->axis);
    if (!okp && !okm) return 2;
    for (i = 0; i < nout; i++)
        out[i] = okp && okm ? (op[i] - om[i]) / (2 * h)
               : okp ? (op[i] - nominal[i]) / h : (nominal[i] - om[i]) / h;
    return 0;
}

/* --- CVODES callbacks ----------------------------------------------------- */

static int f_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    return hyd_drive_eval(ud, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
}

/* the live switching functions only, as cvode.c gives CVODE (hyd_sys_live_roots) */
static int f_roots(realtype t, N_Vector y, realtype *g, void *ud)
{
    return hyd_drive_live_roots(ud, t, N_VGetArrayPointer(y), g);
}

/* ds_j/dt = J s_j + df/dp_j, one central difference along (s_j, e_j). */
static int f_sens(int ns, realtype t, N_Vector y, N_Vector ydot, N_Vector *yS,
                  N_Vector *ySdot, void *ud, N_Vector tmp1, N_Vector tmp2)
{
    sens *c = ud;
    double u[HYD_AXES_MAX];
    at a;
    int j, st;
    (void)ydot; (void)tmp1; (void)tmp2;
    a.mode = c->d.mode;
    a.y = N_VGetArrayPointer(y);
    a.u = u;
    a.t = t;
    a.dir = NULL;
    a.axis = -1;
    if (hyd_drive_input(&c->d, t, u)) return -1;
    for (j = 0; j < ns; j++) {
        st = ddir(c, MAP_RHS, &a, N_VGetArrayPointer(yS[j]), j, c->n, NULL, NULL,
                  N_VGetArrayPointer(ySdot[j]));
        if (st) return st < 0 ? -1 : 1;     /* no gas at the perturbed state: retry */
    }
    return 0;
}

/* --- initial values, samples, jumps ---------------------------------------- */

/* s_j(0) = dy0/dp_j: INITIAL (x0, the chamber pressures balancing the load, a
 * pump's displacement) at p_j +- h. */
static void sens_initial(sens *c, const double *y0, const double *u0, N_Vector *yS)
{
    at a;
    int j;
    a.mode = c->d.mode;
    a.y = y0;
    a.u = u0;
    a.t = 0.0;
    a.dir = NULL;
    a.axis = -1;
    for (j = 0; j < c->so->np; j++)
        if (ddir(c, MAP_INITIAL, &a, NULL, j, c->n, y0, c->d.mode, N_VGetArrayPointer(yS[j])))
            c->sr->nondiff++;                /* keeps 0: INITIAL switches mode there */
}

/* The sensitivities of the row just pushed (state y, sensitivities s): a state's
 * column is its s, any other column a central difference of the outputs. */
static void sens_row(sens *c, const double *y, N_Vector *s)
{
    const hyd_sens_opts *so = c->so;
    hyd_result *r = c->d.r;
    const size_t row = r->nrows - 1;
    const double *rr = r->data + row * (size_t)r->stride;
    double *dst = c->sr->data + row * (size_t)c->sr->width, u[HYD_AXES_MAX];
    double out[HYD_NCOL * (1 + HYD_AXES_MAX)];
    at a;
    int j, q, k;
    for (k = 0; k < c->na; k++) u[k] = rr[hyd_sys_col(c->d.m, k, HYD_COL_YCMD)];
    a.mode = c->d.mode;
    a.y = y;
    a.u = u;
    a.t = rr[HYD_COL_T];
    a.dir = NULL;
    a.axis = -1;
    for (j = 0; j < so->np; j++) {
        const double *sj = N_VGetArrayPointer(s[j]);
        int fd = 0, st = 0;
        for (q = 0; q < so->ncol; q++) {
            const int e = c->entry[q];
            if (e < 0 && !fd) {
                st = ddir(c, MAP_OUTPUTS, &a, sj, j, r->stride, NULL, NULL, out);
                fd = 1;
            }
            dst[q * so->np + j] = e >= 0 ? sj[e] : st ? NAN : out[c->off[q]];
        }
    }
    c->sr->nrows = r->nrows;
}

/* Column q's state entry when the column is a state (its sensitivity is that
 * entry's), else -1 (a difference of the outputs): a per-axis column is its
 * axis's entry, a shared one only a state every axis shares (a total of the
 * axes' DELVOLs is a sum, not an entry). */
static int column_entry(const hyd_model *m, int col, int axis)
{
    int k = col == HYD_COL_YV ? HYD_YV : col == HYD_COL_X || col == HYD_COL_THETA ? HYD_X
          : col == HYD_COL_XDOT || col == HYD_COL_OMEGA ? HYD_XDOT
          : col == HYD_COL_PCAP ? HYD_PCAP : col == HYD_COL_PROD ? HYD_PROD
          : col == HYD_COL_DELVOL ? HYD_DELVOL : -1, i, owner;
    if (k < 0) return -1;
    if (!m->axes) return hyd_model_state_at(m, k);
    i = hyd_sys_state_at(m, axis, k);
    if (i < 0) return -1;
    hyd_sys_state_of(m, i, &owner);
    return owner == axis ? i : -1;
}

/* dg_k/dt along the trajectory before the event, at (t, y = a->y), f = dy/dt:
 * g's explicit dependence on time (the command, the load force: a stuck
 * piston breaks free under a rising load with nothing moving) included. */
static int root_rate(sens *c, const at *a, const double *f, int k, double *rate)
{
    double *gp = c->op, *gm = c->om, u[HYD_AXES_MAX], dt = step_for(c, a->y, f, -1, a->axis);
    at b = *a;
    if (!(dt > 0) || dt > DELTA * c->d.o->t_end) dt = DELTA * c->d.o->t_end;
    b.u = u;
    b.t = a->t + dt;
    if (hyd_drive_input(&c->d, b.t, u) || map_eval(c, MAP_ROOTS, &b, f, -1, dt, gp, NULL))
        return -1;
    b.t = a->t - dt;
    if (hyd_drive_input(&c->d, b.t, u) || map_eval(c, MAP_ROOTS, &b, f, -1, -dt, gm, NULL))
        return -1;
    *rate = (gp[k] - gm[k]) / (2 * dt);
    return hyd_drive_input(&c->d, a->t, u);   /* the input at t again (the load's fext) */
}

/* The jump of the sensitivities across one event (or stop time) at t: ym, modem
 * before, yp, modep after, u the commands. A root (dir) moves with the
 * parameters: dtau/dp = -(g_y s + g_p)/(dg/dt) for the first root crossed
 * (dg/dt = g_y f- + g_t), and
 *   s+ = D(event)[s- + f- dtau/dp, e_j] - f+ dtau/dp,
 * the event's map differentiated along the switching surface (which also
 * carries a reset's dependence on the parameter: a bound, a zeroed velocity).
 * A stop time (dir NULL) does not move: s+ = D(refresh)[s-, e_j].
 * One axis's event (axis >= 0) moves that axis's entries and the supply's: the
 * others' states and derivatives are the same on both sides, so their s is too
 * (kept exactly, not through differences that round). */
static int jump_one(sens *c, double t, const double *u, const double *ym, const hyd_mode *modem,
                    const double *yp, const hyd_mode *modep, const int *dir, int axis,
                    N_Vector *yS)
{
    const int n = c->n;
    double fm[HYD_SYS_NSTATE], fp[HYD_SYS_NSTATE], g[HYD_SYS_NROOT], v[HYD_SYS_NSTATE];
    double w[HYD_SYS_NSTATE], gdot = 0;
    at a;
    int j, i, k = 0;
    a.mode = modem;
    a.y = ym;
    a.u = u;
    a.t = t;
    a.dir = dir;
    a.axis = axis;
    if (dir) {
        while (k < c->d.nroot && !dir[k]) k++;
        if (hyd_sys_rhs(c->d.m, modem, ym, u, fm) || hyd_sys_rhs(c->d.m, modep, yp, u, fp)
            || root_rate(c, &a, fm, k, &gdot))
            return 0;                         /* no gas there: the run fails on */
    }
    for (j = 0; j < c->so->np; j++) {
        double *s = N_VGetArrayPointer(yS[j]), dtau = 0.0;
        if (dir) {
            if (ddir(c, MAP_ROOTS, &a, s, j, c->d.nroot, NULL, NULL, g)) return 0;
            /* a root crossed with dg/dt = 0 (tangent) has no switching-time derivative */
            if (fabs(gdot) > 0 && isfinite(g[k] / gdot)) dtau = -g[k] / gdot;
            else c->sr->nondiff++;
        }
        for (i = 0; i < n; i++) v[i] = s[i] + (dir && mine(c, axis, i) ? fm[i] * dtau : 0.0);
        if (ddir(c, dir ? MAP_EVENT : MAP_REFRESH, &a, v, j, n, yp, modep, w)) {
            c->sr->nondiff++;                 /* the map's mode changes either way */
            memcpy(w, v, sizeof(double) * n);
        }
        for (i = 0; i < n; i++)
            if (mine(c, axis, i)) s[i] = w[i] - (dir ? fp[i] * dtau : 0.0);
    }
    return 0;
}

/* Axis k's controller sample at t, which the driver has just taken (state y):
 * the held output's new sensitivities du_j = dPID/dx s_j[x] + dPID/d(gain_j),
 * the PID's own state's carried from sample to sample. The sample instants do
 * not move with p, so the states' sensitivities are continuous there. */
static int sens_sample(sens *c, double t, const double *y, N_Vector *yS, int k)
{
    const hyd_sens_opts *so = c->so;
    const int ix = c->d.m->axes ? hyd_sys_state_at(c->d.m, k, HYD_X) : HYD_X;
    const double sx = so->pid_xscale, xs = y[ix] * sx;
    double ref, e;
    int j;
    if (hyd_drive_reference(&c->d, t, k, &ref)) return -1;
    e = ref * sx - xs;                  /* as the controller (l_controller.c) */
    for (j = 0; j < so->np; j++) {
        const double dx = N_VGetArrayPointer(yS[j])[ix] * sx;
        const int g = so->axis[j] == k || !c->d.m->axes ? so->gain[j] : 0;   /* its own gain */
        c->du[j][k] = hyd_pid_step_sens(so->pid[k], &c->pid[k], &c->dpid[j][k], e, xs, -dx, dx, g);
    }
    /* the mirror steps as the driver's PID did: the same output, else a bug */
    if (hyd_pid_step(so->pid[k], &c->pid[k], e, xs) != (c->d.m->axes ? c->d.ax_u[k] : c->d.u))
        c->sr->nondiff++;
    return 0;
}

/* The samples the driver took at t: each closed axis whose sample counter moved
 * from kc (the counters before; NULL: begin's first samples, every closed axis). */
static int sens_samples(sens *c, double t, const double *y, N_Vector *yS, const long *kc)
{
    int k;
    for (k = 0; k < c->na; k++) {
        const long now = c->d.m->axes ? c->d.ax_kc[k] : c->d.kc;
        if (c->so->pid[k] && (!kc || now != kc[k]) && sens_sample(c, t, y, yS, k)) return -1;
    }
    return 0;
}

/* The jump of the sensitivities at a restart at t: ym, modem before, the
 * driver's y+ (y) and modes after, dir the roots crossed (NULL: a stop time).
 * Several axes whose roots were crossed at once (identical axes, one command)
 * are as many events: a parameter of one axis moves that axis's switching
 * time only, so each axis's event is differentiated on its own, axis by axis
 * from the state and modes the one before left (the driver's y+ after the last). */
static int sens_jump(sens *c, double t, const double *ym, const hyd_mode *modem,
                     const double *y, const int *dir, N_Vector *yS)
{
    double u[HYD_AXES_MAX], yin[HYD_SYS_NSTATE], yout[HYD_SYS_NSTATE];
    hyd_mode min[HYD_AXES_MAX], mout[HYD_AXES_MAX];
    int one[HYD_SYS_NROOT], a, last = -1, i, st;
    if (hyd_drive_input(&c->d, t, u)) return -1;
    c->sr->jumps++;
    if (!dir) return jump_one(c, t, u, ym, modem, y, c->d.mode, NULL, -1, yS);
    for (a = 0; a < c->na; a++)
        for (i = a * HYD_NROOT; i < (a + 1) * HYD_NROOT; i++)
            if (dir[i]) last = a;
    memcpy(yin, ym, sizeof(double) * (size_t)c->n);
    memcpy(min, modem, sizeof *min * (size_t)c->na);
    for (a = 0; a <= last; a++) {
        int any = 0;
        for (i = 0; i < c->d.nroot; i++) {   /* axis a's roots alone */
            one[i] = i / HYD_NROOT == a ? dir[i] : 0;
            any |= one[i];
        }
        if (!any) continue;
        /* a one-axis model: the system's event (as the driver's, bit for bit) */
        if (a == last) return jump_one(c, t, u, yin, min, y, c->d.mode, one, c->d.m->axes ? a : -1, yS);
        memcpy(yout, yin, sizeof(double) * (size_t)c->n);
        memcpy(mout, min, sizeof *mout * (size_t)c->na);
        hyd_sys_event_axis(c->d.m, mout, yout, u, a, one);
        if ((st = jump_one(c, t, u, yin, min, yout, mout, one, a, yS)) != 0) return st;
        memcpy(yin, yout, sizeof(double) * (size_t)c->n);
        memcpy(min, mout, sizeof *min * (size_t)c->na);
    }
    return 0;
}

/* --- the run --------------------------------------------------------------- */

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

int hyd_sens_param_check(const hyd_model *m, const hyd_param_field *f, char *err, size_t n)
{
    double v;
    int side, k;
    /* a table field (valve.lap, valve.flow_curve) has no one number to perturb */
    if (f->store == HYD_STORE_INT || f->rule == HYD_RULE_ENUM || f->rule == HYD_RULE_ORDER
        || f->rule == HYD_RULE_SEGMENTS || f->store == HYD_STORE_LAP || f->store == HYD_STORE_CURVE) {
        snprintf(err, n, "not a continuous parameter (%s)", f->meaning);
        return -1;
    }
    if (hyd_param_sub_absent(&m->p, f)) {   /* a segmented line's field, no such line */
        snprintf(err, n, "belongs to a sub-table the set does not give (%s)", f->meaning);
        return -1;
    }
    v = hyd_param_load(&m->p, f);
    /* the schema says where 0 is a switch, not a value ("0 = none") */
    if (v == 0 && (strstr(f->meaning, "0 = ") || strstr(f->meaning, "= 0:"))) {
        snprintf(err, n, "is 0, which switches it off (%s): the model is not smooth in it "
                 "there; give it a value first", f->meaning);
        return -1;
    }
    for (side = -1; side <= 1; side += 2) {
        hyd_model t = *m;
        hyd_param_store(&t.p, f, v + side * DELTA * (v != 0 ? fabs(v) : 1.0));
        hyd_model_rederive(&t);
        for (k = 0; k < HYD_NSTATE; k++)
            if (hyd_model_state_at(&t, k) != hyd_model_state_at(m, k)) {
                snprintf(err, n, "changes the system's states when it moves (%s)", f->meaning);
                return -1;
            }
    }
    return 0;
}

void hyd_sens_result_free(hyd_sens_result *sr)
{
    free(sr->data);
    sr->data = NULL;
    sr->nrows = 0;
}

int hyd_sensitivity(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                    const hyd_sens_opts *so, hyd_result *r, hyd_sens_result *sr)
{
    SUNContext ctx = NULL;
    N_Vector y = NULL, tmp = NULL, atol = NULL, *yS = NULL, *ySk = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    sens *c = NULL;
    double t = 0.0, u0[HYD_AXES_MAX], ym[HYD_SYS_NSTATE];
    const double eps = 1e-12 * o->t_end;
    const size_t nsamp = hyd_sim_sample_count(o);
    size_t k = 0;
    int rootdir[HYD_SYS_NROOT], livedir[HYD_SYS_NROOT], flag = 0, i, j, began = 0, axis;
    const int n = hyd_sys_nstate(m), np = so->np;
    hyd_mode modem[HYD_AXES_MAX];
    hyd_sim_opts od = *o;            /* o with "auto" made dense (below) */
    hyd_linsol_ctx lsol;
    const char *what = "";

    memset(r, 0, sizeof *r);
    memset(sr, 0, sizeof *sr);
    memset(&lsol, 0, sizeof lsol);
    /* "auto" is dense at any size: with axes, N identical axes then step as one,
     * their sensitivities the one axis's (band and sparse: within the tolerance) */
    if (od.linsol == HYD_LINSOL_AUTO) od.linsol = HYD_LINSOL_DENSE;
    /* what the binding checks, checked again: the arrays' bounds are these */
    if (np < 1 || np > HYD_SENS_MAXP || so->ncol < 1 || so->ncol > HYD_SENS_MAXCOL)
        return hyd_sim_fail(r, 0, 0.0, "sensitivities: %d parameters and %d columns, expected "
                            "1 to %d and 1 to %d", np, so->ncol, HYD_SENS_MAXP, HYD_SENS_MAXCOL);
    for (i = 0; m->axes && i < np + so->ncol; i++) {
        const int a = i < np ? so->axis[i] : so->col_axis[i - np];
        if (a < -1 || a >= m->axes->n)
            return hyd_sim_fail(r, 0, 0.0, "sensitivities: %s %d names axis %d of %d",
                                i < np ? "parameter" : "column", i < np ? i : i - np, a, m->axes->n);
    }
#define CHECK(cond, what) do {                                   \
        if (!(cond)) {                                           \
            flag = -1;                                           \
            if (!r->msg[0]) hyd_sim_setmsg(r, "%s failed", what); \
            goto fail;                                           \
        }                                                        \
    } while (0)
#define DRIVE(call) do { if ((call) != 0) { flag = -1; goto fail; } } while (0)
    sr->width = so->ncol * np;
    for (i = 0; i < hyd_sys_naxes(m); i++)   /* a closed axis runs so->pid[i]; an open one none */
        if ((o->ctl && o->ctl[i].update) != (so->pid[i] != NULL))
            return hyd_sim_fail(r, 0, 0.0, "sensitivities: axis %d's controller is %s", i,
                                so->pid[i] ? "absent" : "not the built-in PID");
    for (j = 0; j < np; j++) {   /* a shared field has one value in every axis */
        const int aj = m->axes && so->axis[j] >= 0 ? so->axis[j] : 0;
        const hyd_model *mj = hyd_sys_axis(m, aj);
        const hyd_pid_cfg *pj = so->pid[aj];
        const int g = so->gain[j];
        if (g && (!pj || (m->axes && so->axis[j] < 0)))
            return hyd_sim_fail(r, 0, 0.0, "sensitivities: parameter %d is a gain of no "
                                "controller", j);
        sr->value[j] = g == HYD_PID_KP ? pj->kp : g == HYD_PID_KI ? pj->ki
                     : g == HYD_PID_KD ? pj->kd : hyd_param_load(&mj->p, so->par[j]);
        sr->pbar[j] = sr->value[j] != 0 ? fabs(sr->value[j]) : 1.0;
    }
    c = calloc(1, sizeof *c);
    sr->data = calloc(nsamp ? nsamp : 1, sizeof(double) * (size_t)sr->width);
    if (c && m->axes) c->axt = malloc(sizeof *c->axt);
    if (!c || !sr->data || (m->axes && !c->axt)) {
        hyd_sim_setmsg(r, "out of memory (the sensitivities' %zu rows)", nsamp);
        CHECK(0, "calloc");
    }
    c->so = so;
    c->sr = sr;
    c->closed = o->ctl != NULL;
    c->n = n;
    c->na = hyd_sys_naxes(m);
    for (i = 0; i < n; i++) {
        c->scale[i] = hyd_states[hyd_sys_state_of(m, i, &axis)].scale;
        c->owner[i] = m->axes ? axis : 0;
    }
    for (i = 0; i < so->ncol; i++) {
        const int a = m->axes ? so->col_axis[i] : 0;
        c->entry[i] = column_entry(m, so->col[i], a);
        c->off[i] = hyd_sys_col(m, a, so->col[i]);
    }
    CHECK(SUNContext_Create(NULL, &ctx) == 0, "SUNContext_Create");
    y = hyd_nvec_new(n, ctx);
    tmp = hyd_nvec_new(n, ctx);
    atol = hyd_nvec_new(n, ctx);
    CHECK(y && tmp && atol, "N_VNew");
    if (hyd_sys_naxes(m) > 1)   /* the axes' norm (nvec.h): CVODES clones y, yS too */
        ((hyd_nvec_content *)y->content)->axes = m->axes;
    hyd_drive_atol(m, o, N_VGetArrayPointer(atol));
    yS = N_VCloneVectorArray(np, y);
    ySk = N_VCloneVectorArray(np, y);
    CHECK(yS && ySk, "N_VCloneVectorArray");

    began = 1;
    DRIVE(hyd_drive_begin(&c->d, m, cmd, o, r, N_VGetArrayPointer(y)));
    if (c->axt) *c->axt = *c->d.m->axes;   /* the run's (with their loads: drive.c's copy) */
    DRIVE(hyd_drive_input(&c->d, 0.0, u0));
    sens_initial(c, N_VGetArrayPointer(y), u0, yS);
    if (c->closed) DRIVE(sens_samples(c, 0.0, N_VGetArrayPointer(y), yS, NULL));   /* begin's */
    sens_row(c, N_VGetArrayPointer(y), yS);

    mem = CVodeCreate(o->method == HYD_METHOD_ADAMS ? CV_ADAMS : CV_BDF, ctx);
    CHECK(mem, "CVodeCreate");
    CVodeSetErrHandlerFn(mem, hyd_sim_cvode_err, r);
    CHECK(CVodeInit(mem, f_rhs, 0.0, y) == 0, "CVodeInit");
    CHECK(CVodeSVtolerances(mem, o->rtol, atol) == 0, "CVodeSVtolerances");
    CHECK(CVodeSetUserData(mem, c) == 0, "CVodeSetUserData");
    if (hyd_linsol_make(&lsol, m, &od, ctx, &A, &LS, &what)) {
        hyd_sim_setmsg(r, "out of memory (%s)", what);
        CHECK(0, what);
    }
    CHECK(CVodeSetLinearSolver(mem, LS, A) == 0, "CVodeSetLinearSolver");
    /* several axes: each axis's Jacobian columns as a one-axis run has them */
    CHECK(hyd_linsol_attach(&lsol, mem, &c->d) == 0, "CVodeSetJacFn");
    CHECK(CVodeRootInit(mem, c->d.nlive, f_roots) == 0, "CVodeRootInit");
    CVodeSetNoInactiveRootWarn(mem);
    hyd_drive_live_dirs(&c->d, livedir);
    CHECK(CVodeSetRootDirection(mem, livedir) == 0, "CVodeSetRootDirection");
    CHECK(CVodeSetMaxNumSteps(mem, o->max_steps) == 0, "CVodeSetMaxNumSteps");
    if (hyd_drive_hmax(&c->d) > 0)
        CHECK(CVodeSetMaxStep(mem, hyd_drive_hmax(&c->d)) == 0, "CVodeSetMaxStep");
    if (o->max_order > 0) CHECK(CVodeSetMaxOrd(mem, o->max_order) == 0, "CVodeSetMaxOrd");
    /* the sensitivities' own RHS; tolerances atol/pbar; in the error test too */
    CHECK(CVodeSensInit(mem, np, CV_STAGGERED, f_sens, yS) == 0, "CVodeSensInit");
    CHECK(CVodeSetSensParams(mem, NULL, sr->pbar, NULL) == 0, "CVodeSetSensParams");
    CHECK(CVodeSensEEtolerances(mem) == 0, "CVodeSensEEtolerances");
    CHECK(CVodeSetSensErrCon(mem, SUNTRUE) == 0, "CVodeSetSensErrCon");
    k = 1;

    while (k < nsamp || t < o->t_end - eps) {
        double tstop = hyd_drive_tstop(&c->d), tret = t;
        long kc[HYD_AXES_MAX];
        int at_stop, at_root;
        if (o->h0 > 0) CVodeSetInitStep(mem, o->h0);
        CHECK(CVodeSetStopTime(mem, tstop) == 0, "CVodeSetStopTime");
        for (;;) {
            long nst;
            flag = CVode(mem, tstop, y, &tret, CV_ONE_STEP);
            if (flag < 0) {
                r->t_fail = tret;
                if (c->d.failed) hyd_sim_setmsg(r, "the command failed at t = %.9g s", tret);
                hyd_drive_failure(&c->d, tret);
                goto fail;
            }
            at_root = flag == CV_ROOT_RETURN;
            at_stop = !at_root && tret >= tstop - eps;
            while (k < nsamp) {     /* samples inside the step, as cvode.c */
                double tk = hyd_sim_sample_time(o, k, nsamp);
                if (tk > tret + eps || ((at_root || at_stop) && tk > tret - eps)) break;
                if (tk > tret) tk = tret;
                CHECK(CVodeGetDky(mem, tk, 0, tmp) == 0, "CVodeGetDky");
                CHECK(CVodeGetSensDky(mem, tk, 0, ySk) == 0, "CVodeGetSensDky");
                DRIVE(hyd_drive_push(&c->d, tk, N_VGetArrayPointer(tmp)));
                sens_row(c, N_VGetArrayPointer(tmp), ySk);
                k++;
            }
            CVodeGetNumSteps(mem, &nst);
            if (hyd_drive_poll(&c->d, tret, r->stats.steps + nst)) {
                flag = CV_TOO_MUCH_WORK;
                goto fail;
            }
            if (at_root || at_stop) break;
        }
        t = at_root ? tret : tstop;
        if (at_root) {
            CHECK(CVodeGetRootInfo(mem, livedir) == 0, "CVodeGetRootInfo");
            hyd_drive_full_dirs(&c->d, livedir, rootdir);
        }
        CHECK(CVodeGetSens(mem, &tret, yS) == 0, "CVodeGetSens");
        memcpy(ym, N_VGetArrayPointer(y), sizeof(double) * n);
        memcpy(modem, c->d.mode, sizeof *modem * (size_t)c->na);
        for (i = 0; c->closed && i < c->na; i++) kc[i] = c->d.m->axes ? c->d.ax_kc[i] : c->d.kc;
        DRIVE(hyd_drive_restart(&c->d, t, N_VGetArrayPointer(y), at_root ? rootdir : NULL));
        /* a sample: the new output's du first, as the jump sees the new output */
        if (c->closed) DRIVE(sens_samples(c, t, N_VGetArrayPointer(y), yS, kc));
        DRIVE(sens_jump(c, t, ym, modem, N_VGetArrayPointer(y), at_root ? rootdir : NULL, yS));
        while (k < nsamp && hyd_sim_sample_time(o, k, nsamp) <= t + eps) {
            DRIVE(hyd_drive_push(&c->d, hyd_sim_sample_time(o, k, nsamp), N_VGetArrayPointer(y)));
            sens_row(c, N_VGetArrayPointer(y), yS);
            k++;
        }
        if (t >= o->t_end - eps) break;
        add_stats(mem, &r->stats);
        r->stats.restarts++;
        CHECK(CVodeReInit(mem, t, y) == 0, "CVodeReInit");
        CHECK(CVodeSensReInit(mem, CV_STAGGERED, yS) == 0, "CVodeSensReInit");
        /* the crossings that are events in the new mode, as cvode.c */
        hyd_drive_live_dirs(&c->d, livedir);
        CHECK(CVodeSetRootDirection(mem, livedir) == 0, "CVodeSetRootDirection");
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
    r->stats.lin_rhs_evals += lsol.nfe;   /* band/sparse: their Jacobians' (CVODES counts none) */
    if (began) hyd_drive_end(&c->d);
    if (r->interrupted) {           /* as hyd_simulate: the poll stopped it */
        r->status = HYD_STATUS_INTERRUPTED;
        r->flag = 0;
    }
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    hyd_linsol_free(&lsol);
    if (ySk) N_VDestroyVectorArray(ySk, np);
    if (yS) N_VDestroyVectorArray(yS, np);
    N_VDestroy(atol);
    N_VDestroy(tmp);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    if (c) free(c->axt);
    free(c);
    return r->status;
}
