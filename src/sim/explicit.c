/* explicit.c: the per-step work of the explicit loops rk4.c and erk.c
 * (explicit.h): the step's Hermite dense output, sign changes of the switching functions over a step and their
 * location on the step's interpolant (root evaluations count in the run's
 * root_evals), the step's output samples, and a failed run's message. */
#include "explicit.h"

#include <float.h>
#include <math.h>
#include <string.h>

void hyd_hermite_at(const void *ctx, double t, double *y)
{
    const hyd_hermite *s = ctx;
    const double th = (t - s->t0) / s->h, th1 = 1.0 - th, h = s->h;
    int i;
    if (th >= 1.0) { memcpy(y, s->y1, sizeof(double) * (size_t)s->n); return; }
    /* In differences from y0, so that a frozen state (a held LIMINT, x while
     * stuck: y1 = y0, f = 0) stays exactly what it is and its switching
     * function exactly 0: written as a sum of y0 and y1 (h00 y0 + h01 y1 + ...)
     * the interpolant moved it by an ulp, the function then took a side, and
     * a spurious event followed (issue 17: erk's prototypes, RK4). */
    for (i = 0; i < s->n; i++) {
        const double dy = s->y1[i] - s->y0[i], c3 = h * s->f0[i] - dy;
        const double c4 = dy - h * s->f1[i] - c3;
        const double r = s->r5 ? c4 + th1 * s->r5[i] : c4;
        y[i] = s->y0[i] + th * (dy + th1 * (c3 + th * r));
    }
}

static int roots(hyd_drive *d, double t, const double *y, double *g)
{
    if (hyd_drive_eval(d, t, y, NULL, g)) return -1;
    d->r->stats.root_evals++;
    return 0;
}

/* In the direction an event needs (dir: +1 rising, -1 falling, 0 both). */
static int crossed(double ga, double gb, int dir)
{
    return (dir >= 0 && ga < 0 && gb >= 0) || (dir <= 0 && ga > 0 && gb <= 0);
}

int hyd_explicit_any(const hyd_dense *s, const double *ga, const double *gb)
{
    int j;
    for (j = 0; j < s->nlive; j++) {
        const int i = s->live[j];
        if (crossed(ga[i], gb[i], s->dir[i])) return 1;
    }
    return 0;
}

/* A function exactly at zero where the step starts (e.g. XDOT = 0 just after
 * a reversal) takes its side from the interpolant 1e-6 h inside the step:
 * g0's zeros are replaced there. */
static int sides(hyd_drive *d, const hyd_dense *s, double *g0)
{
    double y[HYD_SYS_NSTATE], gs[HYD_SYS_NROOT], tz = s->t0 + 1e-6 * s->h;
    int j;
    memset(y, 0, sizeof(double) * (size_t)hyd_sys_nstate(d->m));
    s->at(s->ctx, tz, y);
    if (roots(d, tz, y, gs)) return -1;
    for (j = 0; j < s->nlive; j++)
        if (g0[s->live[j]] == 0.0) g0[s->live[j]] = gs[s->live[j]];
    return 0;
}

int hyd_explicit_cross(hyd_drive *d, const hyd_dense *s, double *g0, const double *g1)
{
    int j, zero = 0, any = 0;
    for (j = 0; j < s->nlive; j++) {   /* one pass: crossed(0, g) is never true */
        const int i = s->live[j];
        /* the common case first: both ends nonzero on one side, no crossing and
         * no zero (an underflowed product or a NaN takes the exact test) */
        if (g0[i] * g1[i] > 0.0) continue;
        zero |= g0[i] == 0.0;
        any |= crossed(g0[i], g1[i], s->dir[i]);
    }
    if (!zero) return any;
    if (sides(d, s, g0)) return -1;
    return hyd_explicit_any(s, g0, g1);
}

int hyd_explicit_locate(hyd_drive *d, const hyd_dense *s, const double *g0, const double *g1,
                     double *troot, double *yr, int *dir)
{
    double ga[HYD_SYS_NROOT], gb[HYD_SYS_NROOT], gm[HYD_SYS_NROOT];
    double ta = s->t0, tb = s->t0 + s->h, alpha = 1.0;
    const double ttol = 100.0 * DBL_EPSILON * (fabs(s->t0) + s->h);
    int side = 0, sideprev = -1, it, i, j;

    hyd_drive_gcopy(d, ga, g0);
    hyd_drive_gcopy(d, gb, g1);
    for (it = 0; it < 200 && tb - ta > ttol; it++) {
        double tm, maxfrac = -1.0;
        int imax = 0;
        for (j = 0; j < s->nlive; j++) {
            i = s->live[j];
            if (crossed(ga[i], gb[i], s->dir[i])) {
                double frac = fabs(gb[i] / (gb[i] - ga[i]));
                if (frac > maxfrac) { maxfrac = frac; imax = i; }
            }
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
        s->at(s->ctx, tm, yr);
        if (roots(d, tm, yr, gm)) return -1;
        sideprev = side;
        if (hyd_explicit_any(s, ga, gm)) { tb = tm; hyd_drive_gcopy(d, gb, gm); side = 1; }
        else { ta = tm; hyd_drive_gcopy(d, ga, gm); side = 2; }
    }
    memset(dir, 0, sizeof(int) * (size_t)d->nroot);
    for (j = 0; j < s->nlive; j++) {
        i = s->live[j];
        dir[i] = crossed(ga[i], gb[i], s->dir[i]) ? (gb[i] > ga[i] ? 1 : -1) : 0;
    }
    *troot = tb;
    s->at(s->ctx, tb, yr);
    return 0;
}

int hyd_explicit_samples(hyd_drive *d, const hyd_dense *s, double t1, const double *y1,
                         double tend, int at_restart, size_t nsamp, size_t *ks)
{
    const hyd_sim_opts *o = d->o;
    while (*ks < nsamp) {
        double tk = hyd_sim_sample_time(o, *ks, nsamp), yk[HYD_SYS_NSTATE];
        if (tk > tend + d->eps || (at_restart && tk > tend - d->eps)) break;
        if (tk >= t1 - d->eps) memcpy(yk, y1, sizeof(double) * (size_t)hyd_sys_nstate(d->m));
        else s->at(s->ctx, tk, yk);
        if (hyd_drive_push(d, tk, yk)) return -1;
        (*ks)++;
    }
    return 0;
}

int hyd_explicit_restarted(hyd_drive *d, double t, const double *y, size_t nsamp,
                           size_t *ks)
{
    const hyd_sim_opts *o = d->o;
    while (*ks < nsamp && hyd_sim_sample_time(o, *ks, nsamp) <= t + d->eps) {
        if (hyd_drive_push(d, hyd_sim_sample_time(o, *ks, nsamp), y)) return -1;
        (*ks)++;
    }
    if (t < o->t_end - d->eps) d->r->stats.restarts++;
    return 0;
}

int hyd_explicit_fail(hyd_drive *d, double t, const char *name)
{
    hyd_result *r = d->r;
    hyd_drive_failure(d, t);
    hyd_drive_end(d);
    r->status = -1;
    r->flag = -1;
    if (!r->msg[0]) hyd_sim_setmsg(r, "%s failed at t = %.9g s", name, t);
    return -1;
}
