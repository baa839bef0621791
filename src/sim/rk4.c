/* rk4.c: ACSL's default integrator, classical fixed-step RK4, behind hyd_simulate.
 * Steps end on the grid n * dt, and are cut short at command breakpoints and at
 * the controller's sample instants (closed loop). The
 * switching functions are checked at each step's end; a sign change is located on
 * the step's cubic Hermite interpolant (modified regula falsi, as CVODE's
 * rootfinder), the event is applied there and the integration restarts. Outputs
 * come from the same interpolant. Plain C: no SUNDIALS. A sibling of cvode.c:
 * both only call drive.c. */
#include "drive.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define N HYD_NSTATE

typedef struct rk {
    hyd_drive d;           /* mode, command, breakpoints, controller (drive.c) */
    hyd_result *r;
} rk;

static int rhs(rk *k, double t, const double *y, double *f)
{
    if (hyd_drive_eval(&k->d, t, y, f, NULL)) return -1;
    k->r->stats.rhs_evals++;
    return 0;
}

static int roots(rk *k, double t, const double *y, double *g)
{
    if (hyd_drive_eval(&k->d, t, y, NULL, g)) return -1;
    k->r->stats.root_evals++;
    return 0;
}

/* Derivatives and switching functions from one evaluation of the model. */
static int rhs_roots(rk *k, double t, const double *y, double *f, double *g)
{
    if (hyd_drive_eval(&k->d, t, y, f, g)) return -1;
    k->r->stats.rhs_evals++;
    k->r->stats.root_evals++;
    return 0;
}

/* One step's dense output: y0, f0 at t0 and y1, f1 at t0 + h. */
typedef struct step {
    double t0, h;
    const double *y0, *f0, *y1, *f1;
} step;

/* Cubic Hermite interpolant at t: 4th-order accurate like the step itself. */
static void interp(const step *s, double t, double *y)
{
    const double th = (t - s->t0) / s->h, a = 1.0 - th;
    const double h00 = (1.0 + 2.0 * th) * a * a, h10 = th * a * a * s->h;
    const double h01 = th * th * (3.0 - 2.0 * th), h11 = -th * th * a * s->h;
    int i;
    if (th >= 1.0) { memcpy(y, s->y1, sizeof(double) * N); return; }
    for (i = 0; i < N; i++)
        y[i] = h00 * s->y0[i] + h10 * s->f0[i] + h01 * s->y1[i] + h11 * s->f1[i];
}

/* A root function starting exactly at zero has no side yet: it is not crossed. */
static int crossed(double ga, double gb)
{
    return (ga < 0 && gb >= 0) || (ga > 0 && gb <= 0);
}

static int any_crossed(const double *ga, const double *gb)
{
    int i;
    for (i = 0; i < HYD_NROOT; i++)
        if (crossed(ga[i], gb[i])) return 1;
    return 0;
}

/* Locates the first root in (t0, t0 + h] given g at both ends (CVODE's cvRootfind:
 * regula falsi on the component crossing first, the Illinois weight against
 * stalling, safeguards near the ends). Returns the time just past the root in
 * *troot with the state there in yr and each component's crossing in dir. */
static int locate(rk *k, const step *s, const double *g0, const double *g1,
                  double *troot, double *yr, int *dir)
{
    double ga[HYD_NROOT], gb[HYD_NROOT], gm[HYD_NROOT];
    double ta = s->t0, tb = s->t0 + s->h, alpha = 1.0;
    const double ttol = 100.0 * DBL_EPSILON * (fabs(s->t0) + s->h);
    int side = 0, sideprev = -1, it, i;

    memcpy(ga, g0, sizeof ga);
    memcpy(gb, g1, sizeof gb);
    for (it = 0; it < 200 && tb - ta > ttol; it++) {
        double tm, maxfrac = -1.0;
        int imax = 0;
        for (i = 0; i < HYD_NROOT; i++)
            if (crossed(ga[i], gb[i])) {
                double frac = fabs(gb[i] / (gb[i] - ga[i]));
                if (frac > maxfrac) { maxfrac = frac; imax = i; }
            }
        if (sideprev == side) alpha = side == 2 ? 2.0 * alpha : 0.5 * alpha;
        else alpha = 1.0;
        tm = tb - (tb - ta) * gb[imax] / (gb[imax] - alpha * ga[imax]);
        if (!(tm - ta >= 0.5 * ttol)) {        /* also catches NaN */
            double fi = (tb - ta) / ttol;
            tm = ta + (fi > 5.0 ? 0.1 : 0.5 / fi) * (tb - ta);
        }
        if (tb - tm < 0.5 * ttol) {
            double fi = (tb - ta) / ttol;
            tm = tb - (fi > 5.0 ? 0.1 : 0.5 / fi) * (tb - ta);
        }
        interp(s, tm, yr);
        if (roots(k, tm, yr, gm)) return -1;
        sideprev = side;
        if (any_crossed(ga, gm)) { tb = tm; memcpy(gb, gm, sizeof gb); side = 1; }
        else { ta = tm; memcpy(ga, gm, sizeof ga); side = 2; }
    }
    for (i = 0; i < HYD_NROOT; i++)
        dir[i] = crossed(ga[i], gb[i]) ? (gb[i] > ga[i] ? 1 : -1) : 0;
    *troot = tb;
    interp(s, tb, yr);
    return 0;
}

static int finite_state(const double *y)
{
    int i;
    for (i = 0; i < N; i++)
        if (!isfinite(y[i])) return 0;
    return 1;
}

int hyd_rk4_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                hyd_result *r)
{
    rk k;
    double y[N], f0[N], y1[N], f1[N], ys[N], ka[N], kb[N], kc[N];
    double g0[HYD_NROOT], g1[HYD_NROOT], gs[HYD_NROOT];
    const double dt = o->dt, eps = 1e-12 * o->t_end;
    double t = 0.0, hmax;
    size_t nsamp = hyd_sim_sample_count(o), ks = 0;
    int dir[HYD_NROOT], restart = 1, i;

    memset(&k, 0, sizeof k);
    k.r = r;
    /* the model fills the system's hyd_model_nstate entries; the rest stay 0 */
    memset(y, 0, sizeof y); memset(f0, 0, sizeof f0); memset(y1, 0, sizeof y1);
    memset(f1, 0, sizeof f1); memset(ys, 0, sizeof ys); memset(ka, 0, sizeof ka);
    memset(kb, 0, sizeof kb); memset(kc, 0, sizeof kc);
    if (!(dt > 0) || !isfinite(dt)) {
        return hyd_sim_fail(r, -1, 0.0, "rk4: dt must be a finite number > 0, got %g", dt);
    }
    /* the initial state, the controller's first sample and the row at t = 0 */
    if (hyd_drive_begin(&k.d, m, cmd, o, r, y)) goto fail;
    hmax = hyd_drive_hmax(&k.d);
    ks = 1;

    while (t < o->t_end - eps) {
        const double tstop = hyd_drive_tstop(&k.d);
        double t1, h, tend, troot = 0.0;
        int at_root = 0, at_stop;
        step s;

        if (restart) {
            if (rhs_roots(&k, t, y, f0, g0)) goto fail;
            restart = 0;
        }
        /* The next grid point, skipping one within 1e-6 dt of t. */
        t1 = (floor(t / dt + 1e-6) + 1.0) * dt;
        if (hmax > 0 && t1 - t > hmax) t1 = t + hmax;
        if (t1 > tstop - eps) t1 = tstop;
        h = t1 - t;
        at_stop = t1 == tstop;

        /* Classical RK4. */
        for (i = 0; i < N; i++) ys[i] = y[i] + 0.5 * h * f0[i];
        if (rhs(&k, t + 0.5 * h, ys, ka)) goto fail;
        for (i = 0; i < N; i++) ys[i] = y[i] + 0.5 * h * ka[i];
        if (rhs(&k, t + 0.5 * h, ys, kb)) goto fail;
        for (i = 0; i < N; i++) ys[i] = y[i] + h * kb[i];
        if (rhs(&k, t1, ys, kc)) goto fail;
        for (i = 0; i < N; i++)
            y1[i] = y[i] + h / 6.0 * (f0[i] + 2.0 * (ka[i] + kb[i]) + kc[i]);
        r->stats.steps++;
        if (!finite_state(y1)) {
            hyd_sim_setmsg(r, "rk4: the state is not finite at t = %.9g s (dt = %g s is too "
                   "large for stability?)", t1, dt);
            r->t_fail = t1;
            goto fail;
        }
        if (rhs_roots(&k, t1, y1, f1, g1)) goto fail;

        s.t0 = t; s.h = h; s.y0 = y; s.f0 = f0; s.y1 = y1; s.f1 = f1;
        /* A function at zero where the segment starts (e.g. XDOT = 0 just after
         * breakaway) takes its side from a point just inside the step. */
        for (i = 0; i < HYD_NROOT && g0[i] != 0.0; i++) {}
        if (i < HYD_NROOT) {
            double tz = t + 1e-6 * h;
            interp(&s, tz, ys);
            if (roots(&k, tz, ys, gs)) goto fail;
            for (i = 0; i < HYD_NROOT; i++)
                if (g0[i] == 0.0) g0[i] = gs[i];
        }
        if (any_crossed(g0, g1)) {
            if (locate(&k, &s, g0, g1, &troot, ys, dir)) goto fail;
            at_root = 1;
        }
        tend = at_root ? troot : t1;

        /* Samples inside the step from the interpolant; one at a restart waits
         * until the event (or the breakpoint's refresh) has been applied. */
        while (ks < nsamp) {
            double tk = hyd_sim_sample_time(o, ks, nsamp);
            if (tk > tend + eps || ((at_root || at_stop) && tk > tend - eps)) break;
            if (tk >= t1 - eps) memcpy(kc, y1, sizeof kc);
            else interp(&s, tk, kc);
            if (hyd_drive_push(&k.d, tk, kc)) goto fail;
            ks++;
        }

        if (at_root || at_stop) {
            t = at_root ? troot : tstop;
            memcpy(y, at_root ? ys : y1, sizeof y);
            /* the event or the breakpoint's refresh, and the controller's sample */
            if (hyd_drive_restart(&k.d, t, y, at_root ? dir : NULL)) goto fail;
            restart = 1;
        } else {
            t = t1;
            memcpy(y, y1, sizeof y);
            memcpy(f0, f1, sizeof f0);
            memcpy(g0, g1, sizeof g0);
        }
        if (restart) {
            while (ks < nsamp && hyd_sim_sample_time(o, ks, nsamp) <= t + eps) {
                if (hyd_drive_push(&k.d, hyd_sim_sample_time(o, ks, nsamp), y)) goto fail;
                ks++;
            }
            if (t < o->t_end - eps) r->stats.restarts++;
        }
        if (hyd_drive_poll(&k.d, t, r->stats.steps)) goto fail;
    }
    hyd_drive_end(&k.d);
    return 0;

fail:
    hyd_drive_failure(&k.d, t);
    hyd_drive_end(&k.d);
    r->status = -1;
    r->flag = -1;
    if (!r->msg[0]) hyd_sim_setmsg(r, "rk4 failed at t = %.9g s", t);
    return -1;
}
