/* load.c: the load on the rod (load.h): the terms of the force balance, eq. (9),
 * that are not the cylinder's pressures or the actuator's friction. The listing
 * has one, FSTAT = WACTR + WLOAD acting along -x (a vertical rod); here gravity
 * scales with the mounting angle, and an external force, a spring and a damper
 * to ground join it:
 *   FTOTL = FCYL - FVISC - FSTAT sin(angle) + FEXT - KSPR (X - XSPR) - CDAMP XDOT
 * The mass stays (WACTR + WLOAD)/ACCG whatever the angle. */
#include "load.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

double hyd_load_gravity(const hyd_params *p)
{
    return (p->wactr + p->wload) * sin(p->angle * (PI / 180.0));
}

double hyd_load_mass(const hyd_params *p)
{
    return (p->wactr + p->wload) / p->accg;            /* MTOTL = FSTAT/ACCG */
}

double hyd_load_eval(const hyd_params *p, const hyd_derived *d, double x, double xdot,
                     double fext, hyd_load *l)
{
    l->fgrav = -d->fstat;
    l->fext = fext;
    l->fspring = -p->kspr * (x - p->xspr);
    l->fdamp = -p->cdamp * xdot;
    /* Summed in this order so that with no spring, damper or external force the
     * sum is -FSTAT bit for bit, and FTOTL the listing's FCYL - FVISC - FSTAT. */
    return ((l->fgrav + l->fext) + l->fspring) + l->fdamp;
}

double hyd_friction_sliding(const hyd_params *p, const hyd_derived *d, double fasf,
                            double xdot)
{
    if (!(p->vstrib > 0)) return fasf;                  /* FASF, the listing's */
    {
        const double r = xdot / p->vstrib;
        return copysign(d->fkin + (d->fbrk - d->fkin) * exp(-r * r), fasf);
    }
}

double hyd_load_static(const hyd_params *p, const hyd_derived *d, double x, double fext)
{
    /* at rest (xdot = 0) the cylinder cancels the load: FCYL = -(load's sum) */
    return (d->fstat - fext) + p->kspr * (x - p->xspr);
}

void hyd_load_balance(const hyd_params *p, const hyd_derived *d, double f, double *pcap,
                      double *prod)
{
    /* PCAP ACAP - PROD AROD = f with PCAP = POILCG - PROD */
    *prod = (p->poilcg * d->acap - f) / (d->arod + d->acap);
    *pcap = p->poilcg - *prod;
}
