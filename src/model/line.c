/* line.c: the segmented line (line.h). Segment j (1..N) is an inertance and a
 * resistance in series, from the pressure upstream of it (the far end's for
 * j = 1) to its node, the node's pressure pj a capacitance: the chain starts at
 * the far end's pressure and ends at the valve's port, whose node holds half a
 * segment's volume (the other half of the first segment is at the far end's
 * pressure). That symmetric split makes the blocked line's resonances those of
 * a fixed-free chain, converging to c/(4L) with the square of 1/N:
 *   f1 = (4N/pi) sin(pi/(4N)) c/(4L)            (docs/MODEL.md section 13) */
#include "line.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

/* The Reynolds numbers between which the friction factor goes from laminar,
 * f = 64/Re (Hagen-Poiseuille), to turbulent, Blasius' f = 0.3164 Re^-1/4 for a
 * smooth pipe, joined by a cubic in Re matching both laws' f Re^2 and slope. */
#define RE_LAM 2000.0
#define RE_TURB 4000.0

void hyd_line_coefs(const hyd_params *p, int l, hyd_line_coef *c)
{
    const hyd_line *ln = &p->line[l];
    const double d = ln->diameter, a = PI / 4.0 * d * d;
    const double ls = ln->segments > 0 ? ln->length / ln->segments : 0.0;
    /* laid out before the parameters are checked: a count the check refuses
     * (NaN, fractional, past HYD_LINE_NMAX) lays out no states rather than
     * converting out of int's range */
    c->n = ln->segments >= 1.0 && ln->segments <= HYD_LINE_NMAX ? (int)ln->segments : 0;
    if (c->n <= 0) {
        c->n = 0;
        c->cap = c->inert = c->rlam = c->re_per_q = c->kphi = 0.0;
        return;
    }
    c->cap = a * ls / p->bulk;
    c->inert = p->rho * ls / a;
    c->rlam = 128.0 * p->rho * p->nu * ls / (PI * d * d * d * d);
    c->re_per_q = 4.0 / (PI * d * p->nu);
    c->kphi = p->rho * p->nu * p->nu * ls / (2.0 * d * d * d);
}

/* f Re^2 of Blasius' law, and its slope in Re. */
static double phi_turb(double re) { return 0.3164 * re * sqrt(re) * sqrt(sqrt(re)); }
static double dphi_turb(double re) { return 1.75 * 0.3164 * sqrt(re) * sqrt(sqrt(re)); }

double hyd_line_drop(const hyd_line_coef *c, double q)
{
    const double re = c->re_per_q * fabs(q);
    double phi;
    if (re <= RE_LAM) return c->rlam * q;          /* 64 Re: Hagen-Poiseuille */
    if (re >= RE_TURB) {
        phi = phi_turb(re);
    } else {   /* cubic Hermite on [RE_LAM, RE_TURB]: continuous drop and slope */
        const double h = RE_TURB - RE_LAM, t = (re - RE_LAM) / h, u = 1.0 - t;
        phi = (1.0 + 2.0 * t) * u * u * (64.0 * RE_LAM) + t * u * u * h * 64.0
            + t * t * (3.0 - 2.0 * t) * phi_turb(RE_TURB) - t * t * u * h * dphi_turb(RE_TURB);
    }
    return q >= 0 ? c->kphi * phi : -c->kphi * phi;
}

void hyd_line_rhs(const hyd_line_coef *c, const double *y, double p_end, double q_port,
                  double *dy)
{
    int j;
    for (j = 0; j < c->n; j++) {
        const double pu = j == 0 ? p_end : y[2 * j - 2];
        const double qd = j + 1 < c->n ? y[2 * j + 3] : q_port;
        const double cap = j + 1 < c->n ? c->cap : 0.5 * c->cap;   /* the port's half */
        dy[2 * j] = (y[2 * j + 1] - qd) / cap;
        dy[2 * j + 1] = (pu - y[2 * j] - hyd_line_drop(c, y[2 * j + 1])) / c->inert;
    }
}
