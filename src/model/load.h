/* load.h: the forces on the rod besides the cylinder's pressures and the
 * actuator's own friction (viscous KFV, Coulomb/sticking FCF): gravity along the
 * rod at the mounting angle, the external load force of a run (an input, like
 * the valve command), a spring and a damper to ground. They enter eq. (9)'s
 * FTOTL, so the stick/slip logic (FIA) sees them like every other force. Sign
 * convention: positive along +x, the direction of extension. Plain C99 + libm. */
#ifndef HYD_LOAD_H
#define HYD_LOAD_H

#include "params.h"

/* The load's terms at one instant, lbf, each positive along +x. */
typedef struct hyd_load {
    double fgrav;    /* -(WACTR + WLOAD) sin(angle): gravity along the rod */
    double fext;     /* the run's load_force input */
    double fspring;  /* -kspr (x - xspr) */
    double fdamp;    /* -cdamp xdot */
} hyd_load;

/* Gravity's magnitude along the rod, (WACTR + WLOAD) sin(angle): the listing's
 * FSTAT at 90 degrees (sin = 1 exactly there, so the paper's runs are unchanged). */
double hyd_load_gravity(const hyd_params *p);

/* The moving mass, (WACTR + WLOAD)/ACCG (the listing's MTOTL): the angle does
 * not change it. */
double hyd_load_mass(const hyd_params *p);

/* The terms at position x, velocity xdot and external force fext into *l;
 * returns their sum, the load's part of FTOTL. */
double hyd_load_eval(const hyd_params *p, const hyd_derived *d, double x, double xdot,
                     double fext, hyd_load *l);

/* The force the cylinder must give (PCAP ACAP - PROD AROD) to hold the piston at
 * rest at x against the load with external force fext: the listing's FSTAT
 * when there is no spring and no external force. */
double hyd_load_static(const hyd_params *p, const hyd_derived *d, double x, double fext);

/* The chamber pressures with PCAP + PROD = POILCG that give the cylinder force f,
 * as INITIAL splits them (IPROD, IPCAP): PROD = (POILCG ACAP - f)/(AROD + ACAP). */
void hyd_load_balance(const hyd_params *p, const hyd_derived *d, double f, double *pcap,
                      double *prod);

/* The moving piston's friction force (FCF when not stuck), + along +x, against
 * the motion whose direction the sign of fasf holds (the listing's FASF = SIGN(
 * FCOL, -FTOTL), set at each velocity event). With a Stribeck velocity v_s > 0
 * its size falls from the breakaway force to the Coulomb force with speed:
 * (FSTK, FCOL from d: the actuator's, hyd_derived)
 *   |FCF| = FCOL + (FSTK - FCOL) exp(-(XDOT / v_s)^2),
 * smooth in XDOT, so the stick/slip events (FIA) are the listing's. */
double hyd_friction_sliding(const hyd_params *p, const hyd_derived *d, double fasf,
                            double xdot);

#endif
