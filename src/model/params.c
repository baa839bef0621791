/* params.c: the listing's INITIAL section (derived constants and initial state). */
#include "params.h"

#include "load.h"
#include "pump.h"

#include <math.h>
#include <stddef.h>

static const double PI = 3.14159265358979323846;

int hyd_motor_unlimited(const hyd_params *p)
{
    return p->mthmin == 0 && p->mthmax == 0;
}

void hyd_params_initial(const hyd_params *p, hyd_derived *d)
{
    /* ACAP less a cap-side rod's section (0 for the paper's single-rod cylinder) */
    d->acap = (PI / 4.0) * p->cydia * p->cydia - (PI / 4.0) * p->rodcap * p->rodcap;
    d->arod = (PI / 4.0) * p->cydia * p->cydia - (PI / 4.0) * p->roddia * p->roddia;
    d->fstat = hyd_load_gravity(p);                 /* FSTAT, along the rod (load.c) */
    d->mtotl = hyd_load_mass(p);                    /* MTOTL = (WACTR + WLOAD)/ACCG */
    d->kqser = p->cnvrt * p->servfl / sqrt(p->servpr);                  /* eq. (13) */
    d->vln20 = p->volacc * p->inpgal * p->pn2chg / (p->poilcg + p->atm); /* eq. (14) */
    d->kaccm = (p->poilcg + p->atm) * pow(d->vln20, p->gamm);
    /* X = LIMINT(XDOT, IX, ALL, AUL): an IC outside the limits starts at the bound. */
    d->x0 = p->ix < p->all ? p->all : (p->ix > p->aul ? p->aul : p->ix);
    d->kv = p->kfv;
    d->fbrk = p->fstk;
    d->fkin = p->fcol;
    d->xmin = p->all;
    d->xmax = p->aul;
    if (p->kind == HYD_ACT_ROTARY) {
        /* A motor (docs/MODEL.md section 10): the torque D (PA - PB) is eq. (9)
         * with both areas D, the flows D omega eq. (6); the inertia is the mass;
         * no gravity acts on the shaft; THETA = LIMINT(OMEGA, THETA0, MIN, MAX). */
        d->acap = d->arod = p->mdisp;
        d->fstat = 0.0;
        d->mtotl = p->minert;
        d->kv = p->mvisc;
        d->fbrk = p->mstk;
        d->fkin = p->mcol;
        d->xmin = hyd_motor_unlimited(p) ? -HUGE_VAL : p->mthmin;
        d->xmax = hyd_motor_unlimited(p) ? HUGE_VAL : p->mthmax;
        d->x0 = hyd_motor_unlimited(p) ? p->mth0
              : p->mth0 < p->mthmin ? p->mthmin : (p->mth0 > p->mthmax ? p->mthmax : p->mth0);
    }
    /* The relief by its full-flow pressure or by its gradient (pump.c) */
    if (p->relief_grad > 0) {
        d->relief_gain = 1.0 / p->relief_grad;
        d->relief_pf = p->relief_crack + hyd_pump_flow(p) * p->relief_grad;
    } else {
        d->relief_gain = p->relief_full > p->relief_crack
                       ? hyd_pump_flow(p) / (p->relief_full - p->relief_crack) : 0.0;
        d->relief_pf = p->relief_full;
    }
    /* IPROD/IPCAP: split POILCG so that PCAP*ACAP - PROD*AROD = FSTAT exactly (and
     * the spring's force at x0); a run's load_force at t = 0 is added by INITIAL
     * in hyd_model_initial. */
    hyd_load_balance(p, d, hyd_load_static(p, d, d->x0, 0.0), &d->ipcap, &d->iprod);
}
