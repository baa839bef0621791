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

#endif
