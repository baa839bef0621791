/* trim.h: static equilibria of the model (the operating points of a linear
 * analysis), found from the force balance as the listing's INITIAL section
 * finds the starting pressures. Plain C99. */
#ifndef HYD_TRIM_H
#define HYD_TRIM_H

#include "model.h"

/* The state at rest at position x with command ycmd, and the mode to linearise
 * in (not stuck, Coulomb force off, valve region from the spool; at the neutral
 * position of a zero-overlap spool, region = direction). Returns 0, or -1 with a
 * message when no equilibrium exists there. */
int hyd_model_trim(const hyd_model *m, double x, double ycmd, int direction,
                   double *s, hyd_mode *mode, char *err, int n);

#endif
