/* rk4.c: ACSL's default integrator, classical fixed-step RK4, behind hyd_simulate.
 * Steps end on the grid n * dt, and are cut short at command breakpoints and at
 * the controller's sample instants (closed loop). The
 * switching functions are checked at each step's end; a sign change in the
 * direction the mode counts (hyd_model_root_dirs) is located on the step's cubic
 * Hermite interpolant (explicit.c: in differences from y0, so a frozen state
 * stays exact; modified regula falsi, as CVODE's rootfinder), the event is
 * applied there and the integration restarts. Outputs come from the same
 * interpolant. Plain C: no SUNDIALS. A sibling of cvode.c:
 * both only call drive.c. */
#include "explicit.h"

#include <math.h>
#include <string.h>

#define N HYD_SYS_NSTATE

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

/* Derivatives and switching functions from one evaluation of the model. */
static int rhs_roots(rk *k, double t, const double *y, double *f, double *g)
{
    if (hyd_drive_eval(&k->d, t, y, f, g)) return -1;
    k->r->stats.rhs_evals++;
    k->r->stats.root_evals++;
    return 0;
}

static int finite_state(const double *y, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(y[i])) return 0;
    return 1;
}

int hyd_rk4_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                hyd_result *r)
{
    rk k;
    double y[N], f0[N], y1[N], f1[N], ys[N], ka[N], kb[N], kc[N];
    double g0[HYD_SYS_NROOT], g1[HYD_SYS_NROOT];
    const double dt = o->dt, eps = 1e-12 * o->t_end;
    double t = 0.0, hmax;
    const size_t nsamp = hyd_sim_sample_count(o);
    size_t ks = 0;
    int dir[HYD_SYS_NROOT], restart = 1, i, n;

    memset(&k, 0, sizeof k);
    k.r = r;
    n = hyd_sys_nstate(m);
    /* the model fills the system's hyd_sys_nstate entries; the rest stay 0 */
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
        int at_root = 0, at_stop, st;
        hyd_hermite s;
        hyd_dense ds;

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
        for (i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * f0[i];
        if (rhs(&k, t + 0.5 * h, ys, ka)) goto fail;
        for (i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * ka[i];
        if (rhs(&k, t + 0.5 * h, ys, kb)) goto fail;
        for (i = 0; i < n; i++) ys[i] = y[i] + h * kb[i];
        if (rhs(&k, t1, ys, kc)) goto fail;
        for (i = 0; i < n; i++)
            y1[i] = y[i] + h / 6.0 * (f0[i] + 2.0 * (ka[i] + kb[i]) + kc[i]);
        r->stats.steps++;
        if (!finite_state(y1, n)) {
            hyd_sim_setmsg(r, "rk4: the state is not finite at t = %.9g s (dt = %g s is too "
                   "large for stability?)", t1, dt);
            r->t_fail = t1;
            goto fail;
        }
        if (rhs_roots(&k, t1, y1, f1, g1)) goto fail;

        s.n = n; s.t0 = t; s.h = h; s.y0 = y; s.f0 = f0; s.y1 = y1; s.f1 = f1; s.r5 = NULL;
        ds.t0 = t; ds.h = h; ds.at = hyd_hermite_at; ds.ctx = &s;
        ds.dir = k.d.rootdir;   /* the crossings that are events in this mode */
        ds.live = k.d.live;   /* only these can cross */
        ds.nlive = k.d.nlive;
        st = hyd_explicit_cross(&k.d, &ds, g0, g1);
        if (st < 0) goto fail;
        if (st) {
            if (hyd_explicit_locate(&k.d, &ds, g0, g1, &troot, ys, dir)) goto fail;
            at_root = 1;
        }
        tend = at_root ? troot : t1;

        /* Samples inside the step from the interpolant; one at a restart waits
         * until the event (or the breakpoint's refresh) has been applied. */
        if (hyd_explicit_samples(&k.d, &ds, t1, y1, tend, at_root || at_stop, nsamp, &ks))
            goto fail;

        if (at_root || at_stop) {
            t = at_root ? troot : tstop;
            memcpy(y, at_root ? ys : y1, sizeof(double) * (size_t)n);
            /* the event or the breakpoint's refresh, and the controller's sample */
            if (hyd_drive_restart(&k.d, t, y, at_root ? dir : NULL)) goto fail;
            restart = 1;
        } else {
            t = t1;
            memcpy(y, y1, sizeof(double) * (size_t)n);
            memcpy(f0, f1, sizeof(double) * (size_t)n);
            hyd_drive_gcopy(&k.d, g0, g1);
        }
        if (restart && hyd_explicit_restarted(&k.d, t, y, nsamp, &ks)) goto fail;
        if (hyd_drive_poll(&k.d, t, r->stats.steps)) goto fail;
    }
    hyd_drive_end(&k.d);
    return 0;

fail:
    return hyd_explicit_fail(&k.d, t, "rk4");
}
