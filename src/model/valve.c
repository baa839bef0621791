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
 * acceleration pushes outward). Either switch is a root-found event. */
#include "valve.h"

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
