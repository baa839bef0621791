/* params.c: the listing's INITIAL section (derived constants and initial state). */
#include "params.h"

#include <math.h>
#include <stdio.h>

static const double PI = 3.14159265358979323846;

static int fail(char *err, int n, const char *msg, double v)
{
    if (err && n > 0) snprintf(err, (size_t)n, "%s (got %.17g)", msg, v);
    return -1;
}

int hyd_params_derive(const hyd_params *p, hyd_derived *d, char *err, int n)
{
    if (!(p->cydia > 0)) return fail(err, n, "actuator bore must be > 0", p->cydia);
    if (!(p->roddia >= 0 && p->roddia < p->cydia))
        return fail(err, n, "rod diameter must be in [0, bore)", p->roddia);
    if (!(p->tau > 0)) return fail(err, n, "valve time constant must be > 0", p->tau);
    if (!(p->all < p->aul && p->aul <= p->cystk && p->all > 0))
        return fail(err, n, "stroke limits must satisfy 0 < lower < upper <= length", p->all);
    if (!(p->wactr + p->wload > 0)) return fail(err, n, "moving weight must be > 0", p->wactr + p->wload);
    if (!(p->poilcg + p->atm > 0)) return fail(err, n, "absolute system pressure must be > 0", p->poilcg);
    if (!(p->pn2chg > 0 && p->pn2chg < p->poilcg + p->atm))
        return fail(err, n, "gas precharge must be in (0, system pressure) absolute", p->pn2chg);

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
    return 0;
}
