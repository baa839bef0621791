/* params.c: the listing's INITIAL section (derived constants and initial state). */
#include "params.h"

#include "load.h"

#include <math.h>
#include <stddef.h>

static const double PI = 3.14159265358979323846;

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
    /* IPROD/IPCAP: split POILCG so that PCAP*ACAP - PROD*AROD = FSTAT exactly (and
     * the spring's force at x0); a run's load_force at t = 0 is added by INITIAL
     * in hyd_model_initial. */
    hyd_load_balance(p, d, hyd_load_static(p, d, d->x0, 0.0), &d->ipcap, &d->iprod);
}
