/* supply.c: the pressure at the source end of the supply line (supply.h). */
#include "supply.h"

#include <math.h>
#include <string.h>

/* pow(vol, gamm), remembered for the last (vol, gamm) the thread asked: a BDF
 * run evaluates the gas law at an unchanged DELVOL more often than not (it
 * stays put while no oil leaves, QSUP = 0 with the valve shut, and the
 * Jacobian's columns of the other states keep it): 60 %, 47 %, 33 % of the
 * calls in the paper's cases 1-3, where libm's pow took a tenth of a run's
 * time (perf, case 1). Exact: the same arguments, bit for bit, give the same
 * power. Per thread (sweep workers run side by side); compilers without
 * __thread call pow every time. */
#if defined(__GNUC__)
static __thread struct { double vol, gamm, pw; int set; } gas_memo;

static double gas_pow(double vol, double gamm)
{
    if (!gas_memo.set || memcmp(&vol, &gas_memo.vol, sizeof vol) != 0
        || memcmp(&gamm, &gas_memo.gamm, sizeof gamm) != 0) {
        gas_memo.vol = vol;
        gas_memo.gamm = gamm;
        gas_memo.pw = pow(vol, gamm);
        gas_memo.set = 1;
    }
    return gas_memo.pw;
}
#else
static double gas_pow(double vol, double gamm) { return pow(vol, gamm); }
#endif

double hyd_supply_pressure(const hyd_params *p, const hyd_derived *d, double delvol,
                           double pnode)
{
    /* Pump: the node's pressure state (pump.c), or with the accumulator on the
     * node the gas pressure below, which the node then shares */
    if (p->supply_kind == HYD_SUPPLY_PUMP && !p->pump_acc) return pnode;
    /* Ideal source: PACC = POILCG for any QSUP; DELVOL still counts the oil it gave. */
    if (p->supply_kind == HYD_SUPPLY_IDEAL) return p->poilcg;
    /* VOLN2 = VLN20 + DELVOL, PACC = KACCM / VOLN2^GAMM - ATM, eqs. (14), (15), (18) */
    return d->kaccm / gas_pow(d->vln20 + delvol, p->gamm) - p->atm;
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
