/* stop.c: the compliant end stop's contact force (stop.h). A linear spring K =
 * actuator.stop_stiffness and damper C = actuator.stop_damping act on the
 * penetration beyond the stroke limit while the piston is in contact; the
 * damper acts for the whole contact, so the rebound leaves with the restitution
 * of a linear oscillator, e = exp(-zeta pi / sqrt(1 - zeta^2)), zeta = C / (2
 * sqrt(K M)) (docs/MODEL.md section 9). */
#include "stop.h"

double hyd_stop_force(const hyd_params *p, int contact, double x, double xdot)
{
    if (contact < 0) return p->kstop * (p->all - x) - p->cstop * xdot;
    if (contact > 0) return -p->kstop * (x - p->aul) - p->cstop * xdot;
    return 0.0;
}
