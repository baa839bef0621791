/* supply.h: what feeds the valve's pressure port (supply.kind): the paper's gas
 * accumulator, an ideal constant-pressure source, or a pump's node (pump.h). The supply line's K Q|Q| loss
 * (eq. 19, model.c) sits between either and the valve. Plain C99 + libm. */
#ifndef HYD_SUPPLY_H
#define HYD_SUPPLY_H

#include "params.h"

/* supply.kind, in the schema's order of choices (schema.c). */
enum hyd_supply_kind {
    HYD_SUPPLY_ACCUMULATOR = 0,  /* the listing's accumulator, eqs. (14)-(18) */
    HYD_SUPPLY_IDEAL = 1,        /* constant pressure POILCG, whatever the flow */
    HYD_SUPPLY_PUMP = 2          /* pump + relief into a node: PACC = PNODE (pump.c) */
};

/* The source's pressure PACC, psig, with delvol = DELVOL (oil delivered, in^3)
 * and, for a pump, pnode = the node's pressure state. */
double hyd_supply_pressure(const hyd_params *p, const hyd_derived *d, double delvol,
                           double pnode);

/* Whether the source has a pressure at delvol: an accumulator needs gas left
 * (VLN20 + DELVOL > 0, eq. 18); an ideal source always has one. */
int hyd_supply_defined(const hyd_params *p, const hyd_derived *d, double delvol);

/* Whether the supply has the gas accumulator (DELVOL then being its oil out):
 * supply.kind = "accumulator", or a pump with pump.accumulator = "node". */
int hyd_supply_has_gas(const hyd_params *p);

#endif
