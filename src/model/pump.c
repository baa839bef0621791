/* pump.c: pump, relief valve and pressure-line node (pump.h).
 *
 * Node continuity (the oil in the line between pump and valve, V = pump.node_volume,
 * bulk modulus B):  (V / B) dPNODE/dt = QP - QR - QSUP,
 * QSUP the flow the valve draws (the listing's QSUP, interpretation 3). With the
 * valve shut (QSUP = 0) the node settles where QR = QP, at
 * PNODE = PCRACK + QP (PFULL - PCRACK)/QP = relief.full_flow_pressure, i.e. crack +
 * Q x gradient with the gradient (PFULL - PCRACK)/QP in psi per in^3/s.
 * The relief's opening at PNODE = PCRACK is a root (HYD_ROOT_RELIEF, model.c): the
 * branch is the frozen mode between events, never a smoothed switch. */
#include "pump.h"

double hyd_pump_flow(const hyd_params *p)
{
    if (p->pump_flow > 0) return p->pump_flow * p->cnvrt;
    return p->pump_disp * p->pump_rpm / 60.0;
}

double hyd_relief_flow(const hyd_params *p, int open, double pnode)
{
    if (!open) return 0.0;
    return hyd_pump_flow(p) * (pnode - p->relief_crack) / (p->relief_full - p->relief_crack);
}

double hyd_node_dpdt(const hyd_params *p, double qpump, double qrelief, double qsup)
{
    return (qpump - qrelief - qsup) * (p->bulk / p->node_vol);
}
