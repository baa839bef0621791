/* params.c: the listing's INITIAL section (derived constants and initial state). */
#include "params.h"

#include <math.h>
#include <stddef.h>

static const double PI = 3.14159265358979323846;

void hyd_params_initial(const hyd_params *p, hyd_derived *d)
{
    d->acap = (PI / 4.0) * p->cydia * p->cydia;
    d->arod = d->acap - (PI / 4.0) * p->roddia * p->roddia;
    d->fstat = p->wactr + p->wload;
    d->mtotl = d->fstat / p->accg;
    d->kqser = p->cnvrt * p->servfl / sqrt(p->servpr);                  /* eq. (13) */
    d->vln20 = p->volacc * p->inpgal * p->pn2chg / (p->poilcg + p->atm); /* eq. (14) */
    d->kaccm = (p->poilcg + p->atm) * pow(d->vln20, p->gamm);
    /* IPROD/IPCAP: split POILCG so that PCAP*ACAP - PROD*AROD = FSTAT exactly. */
    d->iprod = (p->poilcg * d->acap - d->fstat) / (d->arod + d->acap);
    d->ipcap = p->poilcg - d->iprod;
    /* X = LIMINT(XDOT, IX, ALL, AUL): an IC outside the limits starts at the bound. */
    d->x0 = p->ix < p->all ? p->all : (p->ix > p->aul ? p->aul : p->ix);
}
