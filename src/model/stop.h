/* stop.h: the compliant end stop (actuator.end_stop = "compliant"): beyond a
 * stroke limit the piston meets a spring and damper, as Simscape's translational
 * hard stop does; the contact force is part of FTOTL. The limits are ALL and
 * AUL; which one is in contact is discrete state (hyd_mode.contact), switched at
 * the roots x = ALL, x = AUL (model.c). Plain C99. */
#ifndef HYD_STOP_H
#define HYD_STOP_H

#include "params.h"

/* The contact force on the rod, lbf, + along +x, while in contact with the lower
 * (contact = -1) or upper (+1) stop; 0 for contact = 0:
 *   lower: F = K (ALL - x) - C xdot,   upper: F = -K (x - AUL) - C xdot. */
double hyd_stop_force(const hyd_params *p, int contact, double x, double xdot);

#endif
