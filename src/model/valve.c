/* valve.c: spool dynamics (valve.h).
 *
 * Order 1, the listing: dYV/dt = (YCMD - YV)/TAU, eq. (10).
 * Order 2, a catalogue valve with natural frequency wn = 2 pi wn_hz and damping
 * zeta: dYV/dt = VV, dVV/dt = wn^2 (YCMD - YV) - 2 zeta wn VV (eq. 10'), whose
 * step response overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) at t = pi / wd,
 * wd = wn sqrt(1 - zeta^2), and whose linearisation has the poles
 * -zeta wn +- i wd.
 * Rate limit R = valve.rate_limit (fraction of full stroke per s, 0 = none):
 * |dYV/dt| <= R. Order 1: dYV/dt = +-R while the unlimited rate is beyond it;
 * order 2: VV is a limited integrator at +-R (LIMINT semantics: held while the
 * acceleration pushes outward). Either switch is a root-found event.
 *
 * valve.lap (per metering edge) and valve.flow_curve (opening -> rated-flow
 * fraction): the edges' openings and the curve; model.c meters the flows. */
#include "valve.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

double hyd_valve_wn(const hyd_params *p) { return 2.0 * PI * p->wn_hz; }

void hyd_valve_spool(const hyd_params *p, int rate, double yv, double vv, double ycmd,
                     hyd_spool *out)
{
    const double r = p->rate_limit;
    if (p->vorder == 2) {
        const double wn = hyd_valve_wn(p);
        out->free = vv;
        out->ydot = vv;                      /* held at +-R by the mode when limited */
        out->acc = wn * wn * (ycmd - yv) - 2.0 * p->zeta * wn * vv;   /* eq. (10') */
        return;
    }
    out->free = (ycmd - yv) / p->tau;        /* eq. (10) */
    out->ydot = rate > 0 ? r : rate < 0 ? -r : out->free;
    out->acc = 0.0;
}

void hyd_valve_rate_roots(const hyd_params *p, int rate, const hyd_spool *sp, double *lo,
                          double *hi)
{
    const double r = p->rate_limit;
    *lo = *hi = 1.0;
    if (!(r > 0)) return;
    if (rate == 0) {                         /* reaching -R or +R */
        *lo = sp->free + r;
        *hi = r - sp->free;
    } else if (p->vorder == 2) {             /* released when the push turns back */
        if (rate > 0) *hi = sp->acc; else *lo = -sp->acc;
    } else {                                 /* released when (YCMD - YV)/TAU is back inside */
        if (rate > 0) *hi = r - sp->free; else *lo = sp->free + r;
    }
}

int hyd_valve_rate_mode(const hyd_params *p, int rate, double vv, const hyd_spool *sp)
{
    const double r = p->rate_limit;
    if (!(r > 0)) return 0;
    if (p->vorder == 2) {
        if (rate == 0) return vv >= r && sp->acc > 0 ? 1 : vv <= -r && sp->acc < 0 ? -1 : 0;
        return (rate > 0 && sp->acc < 0) || (rate < 0 && sp->acc > 0) ? 0 : rate;
    }
    if (rate == 0) return sp->free > r ? 1 : sp->free < -r ? -1 : 0;
    return (rate > 0 && sp->free < r) || (rate < 0 && sp->free > -r) ? 0 : rate;
}

void hyd_valve_curve_slopes(const hyd_curve *c, double *m)
{
    int k, n = c->n;
    double d[HYD_CURVE_MAX], h[HYD_CURVE_MAX];
    if (n < 2) return;
    for (k = 0; k + 1 < n; k++) {
        h[k] = c->x[k + 1] - c->x[k];
        d[k] = (c->q[k + 1] - c->q[k]) / h[k];
    }
    if (n == 2) { m[0] = m[1] = d[0]; return; }
    /* interior: weighted harmonic mean of the secants, 0 at a flat secant or an
     * extremum (Fritsch & Carlson 1980; Fritsch & Butland's weights) */
    for (k = 1; k + 1 < n; k++) {
        const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
        m[k] = d[k - 1] * d[k] > 0 ? (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]) : 0.0;
    }
    /* ends: the three-point formula, kept shape-preserving */
    for (k = 0; k < 2; k++) {
        const int i = k ? n - 1 : 0;                       /* the end point */
        const double h0 = k ? h[n - 2] : h[0], h1 = k ? h[n - 3] : h[1];
        const double d0 = k ? d[n - 2] : d[0], d1 = k ? d[n - 3] : d[1];
        double e = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if (e * d0 <= 0) e = 0.0;
        else if (d0 * d1 <= 0 && fabs(e) > 3 * fabs(d0)) e = 3 * d0;
        m[i] = e;
    }
}

double hyd_valve_curve(const hyd_curve *c, const double *m, double o)
{
    int k = 0;
    const int n = c->n;
    double h, t;
    if (n == 2) return c->q[0] + m[0] * (o - c->x[0]);   /* a line: {0,0},{1,1} is o itself */
    if (o >= c->x[n - 1]) return c->q[n - 1] + m[n - 1] * (o - c->x[n - 1]);
    while (k + 2 < n && o >= c->x[k + 1]) k++;
    h = c->x[k + 1] - c->x[k];
    t = (o - c->x[k]) / h;
    /* cubic Hermite basis on [x_k, x_k+1] */
    return c->q[k] * (1 + 2 * t) * (1 - t) * (1 - t) + h * m[k] * t * (1 - t) * (1 - t)
         + c->q[k + 1] * t * t * (3 - 2 * t) - h * m[k + 1] * t * t * (1 - t);
}

int hyd_valve_lap_uniform(const hyd_params *p, double *d)
{
    int e;
    for (e = 1; e < HYD_NEDGE; e++)
        if (p->lap[e] != p->lap[0]) return 0;
    *d = p->lap[0];
    return p->lap[0] >= 0;
}

void hyd_valve_openings(const hyd_params *p, double yv, double *o)
{
    o[HYD_EDGE_PA] = yv - p->lap[HYD_EDGE_PA];
    o[HYD_EDGE_BT] = yv - p->lap[HYD_EDGE_BT];
    o[HYD_EDGE_PB] = -yv - p->lap[HYD_EDGE_PB];
    o[HYD_EDGE_AT] = -yv - p->lap[HYD_EDGE_AT];
}

int hyd_valve_edges(const hyd_params *p, double yv, double ydot)
{
    double o[HYD_NEDGE];
    int e, mask = 0;
    hyd_valve_openings(p, yv, o);
    for (e = 0; e < HYD_NEDGE; e++) {
        /* +yv opens PA and BT, -yv opens PB and AT */
        const double rate = e == HYD_EDGE_PA || e == HYD_EDGE_BT ? ydot : -ydot;
        if (o[e] > 0 || (o[e] == 0 && rate > 0)) mask |= 1 << e;
    }
    return mask;
}
