/* valve.h: the servovalve's spool dynamics (valve.order, valve.wn_hz, valve.zeta,
 * valve.rate_limit): the listing's first-order lag, eq. (10), or the second-order
 * response valve catalogues give, each with an optional spool velocity limit that
 * the model switches by root-found events (mode.rate), not by a smoothed
 * saturation. The metering (DEAD, eqs. 11-12) stays in model.c. Plain C99. */
#ifndef HYD_VALVE_H
#define HYD_VALVE_H

#include "params.h"

/* The spool's motion at one instant. */
typedef struct hyd_spool {
    double ydot;   /* dYV/dt as integrated (rate-limited when rate != 0) */
    double free;   /* the quantity the rate limit compares with R: order 1 the
                      unlimited (YCMD - YV)/TAU, order 2 the spool velocity state */
    double acc;    /* order 2: the spool acceleration of eq. (10'), unlimited; 0 order 1 */
} hyd_spool;

/* The spool at position yv (and velocity vv, order 2 only) for command ycmd, with
 * the rate mode rate (-1 / +1 limited at -R / +R, 0 free). */
void hyd_valve_spool(const hyd_params *p, int rate, double yv, double vv, double ycmd,
                     hyd_spool *out);

/* The two rate-limit switching functions (lower, upper) for the mode rate; both 1
 * without a limit (valve.rate_limit = 0). */
void hyd_valve_rate_roots(const hyd_params *p, int rate, const hyd_spool *sp, double *lo,
                          double *hi);

/* The rate mode the spool should be in (the refresh): a free spool beyond the
 * limit and pushed outward becomes limited, a limited one pulled back is freed. */
int hyd_valve_rate_mode(const hyd_params *p, int rate, double vv, const hyd_spool *sp);

/* The spool's natural frequency, rad/s (2 pi wn_hz). */
double hyd_valve_wn(const hyd_params *p);

/* valve.flow_curve: the slopes m[] of the monotone cubic Hermite interpolant
 * through the curve's points (Fritsch-Carlson: C1, never overshooting a monotonic
 * table), computed once per system; and the rated-flow fraction at opening
 * o >= 0 (linear past the last point, with its slope). */
void hyd_valve_curve_slopes(const hyd_curve *c, double *m);
double hyd_valve_curve(const hyd_curve *c, const double *m, double o);

/* valve.lap: 1 when every edge has the same overlap d >= 0 (stored in *d): the
 * listing's symmetric deadband DBAND = d, whose two-region model (model.c)
 * applies exactly. */
int hyd_valve_lap_uniform(const hyd_params *p, double *d);
/* Each edge's opening at spool position yv, fraction of full opening: o > 0
 * open, o <= 0 covered. P->A and B->T open with +yv: o = yv - lap; P->B and
 * A->T with -yv: o = -yv - lap. */
void hyd_valve_openings(const hyd_params *p, double yv, double *o);
/* The open edges at yv as a bit mask (bit e = HYD_EDGE_e): o > 0, or o = 0 with
 * the spool moving to open it (spool velocity ydot). */
int hyd_valve_edges(const hyd_params *p, double yv, double ydot);

#endif
