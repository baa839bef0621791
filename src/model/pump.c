/* pump.c: pump, relief valve and pressure-line node (pump.h).
 *
 * Node continuity (the oil in the line between pump and valve, V = pump.node_volume,
 * bulk modulus B):  (V / B) dPNODE/dt = QP - QR - QSUP,
 * QSUP the flow the valve draws (the listing's QSUP, interpretation 3). With the
 * valve shut (QSUP = 0) the node settles where QR = QP, at
 * PNODE = PCRACK + QP (PFULL - PCRACK)/QP = relief.full_flow_pressure, i.e. crack +
 * Q x gradient with the gradient (PFULL - PCRACK)/QP in psi per in^3/s; or the
 * relief is given by that gradient G (relief.gradient): QR = (PNODE - PCRACK)/G,
 * settling at PCRACK + QP G (hyd_params_initial computes the gain once).
 * With the accumulator on the node (pump.accumulator = "node") the gas and the
 * node share one pressure, PNODE = KACCM/VOLN2^GAMM - ATM (eq. 18), and the
 * continuity becomes (V/B + VOLN2/(GAMM (P + ATM))) dP/dt = QP - QR - QSUP, the
 * gas volume following with dDELVOL/dt = -VOLN2/(GAMM (P + ATM)) dP/dt; the node
 * then needs no state of its own (DELVOL holds it).
 * The relief's opening at PNODE = PCRACK is a root (HYD_ROOT_RELIEF, model.c): the
 * branch is the frozen mode between events, never a smoothed switch. */
#include "pump.h"

double hyd_pump_flow(const hyd_params *p)
{
    if (p->pump_flow > 0) return p->pump_flow * p->cnvrt;
    return p->pump_disp * p->pump_rpm / 60.0;
}

double hyd_relief_flow(const hyd_params *p, const hyd_derived *d, int open, double pnode)
{
    if (!open) return 0.0;
    return d->relief_gain * (pnode - p->relief_crack);
}

double hyd_comp_target(const hyd_params *p, int region, double pnode)
{
    if (region < 0) return 1.0;
    if (region > 0) return 0.0;
    return (p->comp_p - pnode) / p->comp_band;
}

int hyd_comp_region(const hyd_params *p, double pnode)
{
    if (pnode < p->comp_p - p->comp_band) return -1;
    return pnode > p->comp_p ? 1 : 0;
}

double hyd_node_dpdt(const hyd_params *p, double qpump, double qrelief, double qsup,
                     double pnode, double voln2, double *qacc)
{
    const double cgas = p->pump_acc ? voln2 / (p->gamm * (pnode + p->atm)) : 0.0;
    const double dpdt = (qpump - qrelief - qsup) / (p->node_vol / p->bulk + cgas);
    *qacc = -cgas * dpdt;
    return dpdt;
}
