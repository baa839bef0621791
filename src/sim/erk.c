/* erk.c: adaptive embedded explicit Runge-Kutta pairs behind hyd_simulate
 * (solver.method = "erk"): Bogacki-Shampine 3(2) ("bs3", the default) and
 * Dormand-Prince 5(4) ("dp5"), both FSAL, propagating the higher order. Each
 * step's local error estimate (the difference of the pair's two solutions) is
 * held to rtol |y| + atol per state in the WRMS norm, as CVODE's tests; a PI
 * controller picks the next step. Segments, stop times, events and restarts
 * are drive.c's, as for cvode.c and rk4.c: the switching functions come from
 * the FSAL evaluation at each step's end, a sign change is located on the
 * step's dense output (explicit.c's hyd_hermite_at: bs3 the cubic Hermite,
 * dp5 its 4th-order continuous extension), and samples come from that dense
 * output too. Plain C: no SUNDIALS. */
#include "explicit.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define N HYD_SYS_NSTATE
#define SMAX 7

const char *const hyd_erk_pair_names[HYD_NERK_PAIR + 1] = { "bs3", "dp5", NULL };

/* A pair's Butcher tableau: stage i at t + c[i] h from y + h sum_j a[i][j] k_j;
 * the last stage is at (t + h, y1) (FSAL: a[s-1] = b), so it is the next step's
 * first; e = b - bhat weighs the local error estimate. */
typedef struct erk_pair {
    int s;                 /* stages */
    int q;                 /* order of the embedded solution: error ~ h^(q+1) */
    double c[SMAX], a[SMAX][SMAX], b[SMAX], e[SMAX];
} erk_pair;

static const erk_pair pairs[HYD_NERK_PAIR] = {
    /* Bogacki & Shampine, "A 3(2) pair of Runge-Kutta formulas", Appl. Math.
     * Lett. 2 (1989); bhat = (7/24, 1/4, 1/3, 1/8) */
    { 4, 2, { 0, 0.5, 0.75, 1 },
      { { 0 }, { 0.5 }, { 0, 0.75 }, { 2.0 / 9, 1.0 / 3, 4.0 / 9 } },
      { 2.0 / 9, 1.0 / 3, 4.0 / 9, 0 },
      { 2.0 / 9 - 7.0 / 24, 1.0 / 3 - 1.0 / 4, 4.0 / 9 - 1.0 / 3, -1.0 / 8 } },
    /* Dormand & Prince, "A family of embedded Runge-Kutta formulae", J. Comp.
     * Appl. Math. 6 (1980); e as Hairer, Norsett & Wanner's DOPRI5 */
    { 7, 4, { 0, 0.2, 0.3, 0.8, 8.0 / 9, 1, 1 },
      { { 0 },
        { 0.2 },
        { 3.0 / 40, 9.0 / 40 },
        { 44.0 / 45, -56.0 / 15, 32.0 / 9 },
        { 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729 },
        { 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656 },
        { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84 } },
      { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0 },
      { 71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525,
        -1.0 / 40 } },
};

/* DOPRI5's dense output (Shampine 1986, as in Hairer et al.'s dopri5.f): the
 * step's cubic Hermite plus th^2 (1-th)^2 r5, r5 = h sum d_j k_j; 4th order. */
static const double dp5_d[SMAX] = {
    -12715105075.0 / 11282082432.0, 0, 87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0 };

typedef struct erk {
    hyd_drive d;           /* mode, command, breakpoints, controller (drive.c) */
    hyd_result *r;
    const erk_pair *p;
    int n;                 /* the system's states (hyd_sys_nstate) */
    double atol[N];        /* per entry of the state vector */
    double h;              /* the accepted step's */
    double y0[N], y1[N], k[SMAX][N];
    double ys[N];          /* a stage's argument */
    double r5[N];          /* dp5: h sum d_j k_j of the accepted step */
    const hyd_axes *axes;  /* several axes: the norms are the largest of theirs */
    double sq[N];          /* with axes: each entry's weighted square */
} erk;

/* sqrt(sum / n) of the weighted squares e->sq: over the vector, or with several
 * axes the largest over each axis's one-axis view in its order (as CVODE's norm
 * in nvec.c), so each axis is held to a one-axis run's tolerance. */
static double axes_rms(const erk *e)
{
    const hyd_axes *ax = e->axes;
    double best = 0.0;
    int k, i;
    for (k = 0; k < ax->n; k++) {
        double sum = 0.0, v;
        for (i = 0; i < ax->ax[k].nstate; i++) sum += e->sq[ax->map[k][i]];
        v = sqrt(sum / ax->ax[k].nstate);
        if (v > best || v != v) best = v;
    }
    return best;
}

static int rhs(erk *e, double t, const double *y, double *f)
{
    int st = hyd_drive_eval(&e->d, t, y, f, NULL);
    e->r->stats.rhs_evals++;
    return st;
}

/* Derivatives and switching functions from one evaluation of the model. */
static int rhs_roots(erk *e, double t, const double *y, double *f, double *g)
{
    int st = hyd_drive_eval(&e->d, t, y, f, g);
    e->r->stats.rhs_evals++;
    e->r->stats.root_evals++;
    return st;
}

/* dp5's r5 for the accepted step. */
static void dp5_dense(erk *e)
{
    int i, j;
    for (i = 0; i < e->n; i++) {
        double s = 0.0;
        for (j = 0; j < SMAX; j++) s += dp5_d[j] * e->k[j][i];
        e->r5[i] = e->h * s;
    }
}

/* The WRMS norm of the local error estimate h sum e_j k_j, weighed by
 * rtol max(|y0|, |y1|) + atol; infinite when the step is not finite. Each
 * state's sum stays in a register (summed in memory stage by stage, the stores
 * and reloads cost more than the arithmetic). */
static double error_norm(erk *e, double rtol, double h)
{
    const erk_pair *p = e->p;
    double sum = 0.0;
    int i, j;
    for (i = 0; i < e->n; i++) {
        const double a0 = fabs(e->y0[i]), a1 = fabs(e->y1[i]);
        const double w = rtol * (a0 > a1 ? a0 : a1) + e->atol[i];
        double est = 0.0, q;
        for (j = 0; j < p->s; j++) est += p->e[j] * e->k[j][i];
        q = h * est / w;
        sum += q * q;
        e->sq[i] = q * q;
    }
    sum = e->axes ? axes_rms(e) : sqrt(sum / e->n);
    return isfinite(sum) ? sum : HUGE_VAL;
}

/* The first step of a segment (Hairer, Norsett & Wanner, Solving ODEs I,
 * II.4): h0 from |y| / |f|, refined by one more evaluation to the
 * tolerance's step for the pair's order. f0 = f(t, y0) is e->k[0]. */
static int initial_step(erk *e, double t, double rtol, double hlim, double *h)
{
    double d0 = 0.0, d1 = 0.0, d2 = 0.0, h0, h1, yt[N], ft[N];
    int i, st;
    for (i = 0; i < e->n; i++) {
        const double w = rtol * fabs(e->y0[i]) + e->atol[i];
        d0 += (e->y0[i] / w) * (e->y0[i] / w);
        d1 += (e->k[0][i] / w) * (e->k[0][i] / w);
    }
    d0 = sqrt(d0 / e->n); d1 = sqrt(d1 / e->n);
    if (e->axes) {   /* the axes' own, as error_norm */
        for (i = 0; i < e->n; i++) {
            const double w = rtol * fabs(e->y0[i]) + e->atol[i];
            e->sq[i] = (e->y0[i] / w) * (e->y0[i] / w);
        }
        d0 = axes_rms(e);
        for (i = 0; i < e->n; i++) {
            const double w = rtol * fabs(e->y0[i]) + e->atol[i];
            e->sq[i] = (e->k[0][i] / w) * (e->k[0][i] / w);
        }
        d1 = axes_rms(e);
    }
    h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
    if (h0 > hlim) h0 = hlim;
    memcpy(yt, e->y0, sizeof(double) * (size_t)e->n);
    for (i = 0; i < e->n; i++) yt[i] = e->y0[i] + h0 * e->k[0][i];
    memset(ft, 0, sizeof ft);
    st = rhs(e, t + h0, yt, ft);
    if (st < 0) return -1;
    for (i = 0; st == 0 && i < e->n; i++) {
        const double w = rtol * fabs(e->y0[i]) + e->atol[i];
        const double df = (ft[i] - e->k[0][i]) / w;
        d2 += df * df;
        e->sq[i] = df * df;
    }
    d2 = st == 0 ? (e->axes ? axes_rms(e) : sqrt(d2 / e->n)) / h0 : HUGE_VAL;   /* no gas: small */
    if (fmax(d1, d2) <= 1e-15) h1 = fmax(1e-6, 1e-3 * h0);
    else h1 = pow(0.01 / fmax(d1, d2), 1.0 / (e->p->q + 1));
    *h = fmin(100.0 * h0, h1);
    if (*h > hlim) *h = hlim;
    return 0;
}

/* One attempt from (t, y0) with k[0] = f(t, y0) over h: the stages, y1 and
 * f(t + h, y1) into the last stage with g1 beside it. 0; > 0 a stage met the
 * end of the gas (retry shorter); -1 the command failed. */
static int attempt(erk *e, double t, double h, double *g1)
{
    const erk_pair *p = e->p;
    int i, j, l, st;
    for (l = 1; l < p->s; l++) {
        double *y = l == p->s - 1 ? e->y1 : e->ys;
        for (i = 0; i < e->n; i++) {   /* the sum in a register, as error_norm */
            double sum = 0.0;
            for (j = 0; j < l; j++) sum += p->a[l][j] * e->k[j][i];
            y[i] = e->y0[i] + h * sum;
        }
        st = l == p->s - 1 ? rhs_roots(e, t + h, y, e->k[l], g1)
                           : rhs(e, t + p->c[l] * h, y, e->k[l]);
        if (st) return st;
    }
    return 0;
}

int hyd_erk_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                hyd_result *r)
{
    /* PI step control (Hairer et al., IV.2; DOPRI5's beta) */
    const double safe = 0.9, facmin = 0.2, facmax = 10.0, beta = 0.04;
    erk e;
    double ys[N], g0[HYD_SYS_NROOT], g1[HYD_SYS_NROOT];
    const double eps = 1e-12 * o->t_end;
    double t = 0.0, hmax, h = 0.0, lerrold = log(1e-4), expo, tstop = 0.0;
    const size_t nsamp = hyd_sim_sample_count(o);
    size_t ks = 0;
    int dir[HYD_SYS_NROOT], restart = 1;

    memset(&e, 0, sizeof e);   /* entries past the system's states stay 0 */
    e.r = r;
    memset(ys, 0, sizeof ys);
    if (o->pair < 0 || o->pair >= HYD_NERK_PAIR)
        return hyd_sim_fail(r, -1, 0.0, "erk: unknown pair %d", o->pair);
    if (!(o->rtol > 0) || !isfinite(o->rtol))
        return hyd_sim_fail(r, -1, 0.0, "erk: rtol must be a finite number > 0, got %g", o->rtol);
    e.p = &pairs[o->pair];
    expo = 1.0 / (e.p->q + 1) - 0.75 * beta;
    /* the initial state, the controller's first sample and the row at t = 0 */
    if (hyd_drive_begin(&e.d, m, cmd, o, r, e.y0)) goto fail;
    e.n = hyd_sys_nstate(m);
    e.axes = hyd_sys_naxes(m) > 1 ? m->axes : NULL;
    hyd_drive_atol(m, o, e.atol);
    hmax = hyd_drive_hmax(&e.d);
    ks = 1;

    while (t < o->t_end - eps) {
        double t1, hs, err, tend, troot = 0.0;
        int at_root = 0, at_stop, rejected = 0, st;
        hyd_hermite hm;
        hyd_dense ds;

        if (restart) {   /* the stop time changes at restarts only (drive.c) */
            double hlim;
            tstop = hyd_drive_tstop(&e.d);
            hlim = hmax > 0 && hmax < tstop - t ? hmax : tstop - t;
            st = rhs_roots(&e, t, e.y0, e.k[0], g0);
            if (st) goto fail;   /* > 0: the state the event left has no gas */
            if (o->h0 > 0) h = o->h0;
            else if (initial_step(&e, t, o->rtol, hlim, &h)) goto fail;
            restart = 0;
        }
        /* Attempts until the local error passes. */
        for (;;) {
            hs = hmax > 0 && h > hmax ? hmax : h;
            t1 = t + hs;
            /* to the stop time, rather than leave a sliver before it */
            if (t + 1.01 * hs > tstop - eps) { t1 = tstop; hs = tstop - t; }
            if (!(hs >= eps)) {
                r->t_fail = t;
                hyd_sim_setmsg(r, "erk: the step size fell to %g s at t = %.9g s, below the "
                               "time resolution (1e-12 t_end)", hs, t);
                goto fail;
            }
            st = attempt(&e, t, hs, g1);
            if (st < 0) goto fail;
            err = st > 0 ? HUGE_VAL : error_norm(&e, o->rtol, hs);
            if (err <= 1.0) break;
            if (st == 0) r->stats.err_test_fails++;
            rejected = 1;
            h = hs * (st > 0 ? 0.25 : fmax(facmin, safe * exp(-expo * log(err))));
        }
        r->stats.steps++;
        {   /* the next step: PI control, safe err^-expo errold^beta (one log, one
             * exp: pow's cost showed in profiles), not growing after a rejection */
            const double lerr = log(fmax(err, 1e-10));
            double fac = safe * exp(beta * lerrold - expo * lerr);
            fac = fmin(facmax, fmax(facmin, fac));
            if (rejected && fac > 1.0) fac = 1.0;
            h = hs * fac;
            lerrold = fmax(lerr, log(1e-4));
        }
        at_stop = t1 == tstop;

        e.h = hs;
        hm.t0 = t; hm.h = hs; hm.y0 = e.y0; hm.f0 = e.k[0]; hm.y1 = e.y1; hm.f1 = e.k[e.p->s - 1];
        hm.r5 = NULL;
        hm.n = e.n;
        if (o->pair == HYD_ERK_DP5) { dp5_dense(&e); hm.r5 = e.r5; }
        ds.t0 = t; ds.h = hs; ds.at = hyd_hermite_at; ds.ctx = &hm; ds.dir = e.d.rootdir;
        ds.live = e.d.live;   /* only these can cross */
        ds.nlive = e.d.nlive;
        st = hyd_explicit_cross(&e.d, &ds, g0, g1);
        if (st < 0) goto fail;
        if (st) {
            if (hyd_explicit_locate(&e.d, &ds, g0, g1, &troot, ys, dir)) goto fail;
            at_root = 1;
        }
        tend = at_root ? troot : t1;

        /* Samples inside the step from the dense output; one at a restart waits
         * until the event (or the breakpoint's refresh) has been applied. */
        if (hyd_explicit_samples(&e.d, &ds, t1, e.y1, tend, at_root || at_stop, nsamp, &ks))
            goto fail;

        if (at_root || at_stop) {
            t = at_root ? troot : tstop;
            memcpy(e.y0, at_root ? ys : e.y1, sizeof(double) * (size_t)e.n);
            /* the event or the breakpoint's refresh, and the controller's sample */
            if (hyd_drive_restart(&e.d, t, e.y0, at_root ? dir : NULL)) goto fail;
            restart = 1;
        } else {
            t = t1;
            memcpy(e.y0, e.y1, sizeof(double) * (size_t)e.n);
            memcpy(e.k[0], e.k[e.p->s - 1], sizeof(double) * (size_t)e.n);   /* FSAL */
            hyd_drive_gcopy(&e.d, g0, g1);
        }
        if (restart && hyd_explicit_restarted(&e.d, t, e.y0, nsamp, &ks)) goto fail;
        if (hyd_drive_poll(&e.d, t, r->stats.steps)) goto fail;
    }
    hyd_drive_end(&e.d);
    return 0;

fail:
    return hyd_explicit_fail(&e.d, t, "erk");
}
