/* supply.c: the pressure at the source end of the supply line (supply.h). */
#include "supply.h"

#include <math.h>

double hyd_supply_pressure(const hyd_params *p, const hyd_derived *d, double delvol,
                           double pnode)
{
    /* Pump: the node's pressure state (pump.c), or with the accumulator on the
     * node the gas pressure below, which the node then shares */
    if (p->supply_kind == HYD_SUPPLY_PUMP && !p->pump_acc) return pnode;
    /* Ideal source: PACC = POILCG for any QSUP; DELVOL still counts the oil it gave. */
    if (p->supply_kind == HYD_SUPPLY_IDEAL) return p->poilcg;
    /* VOLN2 = VLN20 + DELVOL, PACC = KACCM / VOLN2^GAMM - ATM, eqs. (14), (15), (18) */
    return d->kaccm / pow(d->vln20 + delvol, p->gamm) - p->atm;
}

int hyd_supply_defined(const hyd_params *p, const hyd_derived *d, double delvol)
{
    return !hyd_supply_has_gas(p) || d->vln20 + delvol > 0;
}

int hyd_supply_has_gas(const hyd_params *p)
{
    return p->supply_kind == HYD_SUPPLY_ACCUMULATOR
        || (p->supply_kind == HYD_SUPPLY_PUMP && p->pump_acc);
}
