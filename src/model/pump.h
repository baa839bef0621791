/* pump.h: supply.kind = "pump" (supply.h): a fixed-displacement pump feeding a
 * pressure-line node of volume pump.node_volume, whose pressure PNODE is a state
 * (states.h), with a relief valve from the node to return. Plain C99. */
#ifndef HYD_PUMP_H
#define HYD_PUMP_H

#include "params.h"

/* The pump's delivery, in^3/s: pump.flow (gpm) x CNVRT when given (> 0), else
 * pump.displacement (in^3/rev) x pump.speed_rpm / 60. */
double hyd_pump_flow(const hyd_params *p);

/* The relief valve's flow to return, in^3/s, at node pressure pnode with the
 * valve open (open = 1, past crack: QR = d->relief_gain (PNODE - PCRACK), the
 * gain QP / (PFULL - PCRACK) or 1 / relief.gradient, so it passes the whole pump
 * flow at d->relief_pf) or shut. */
double hyd_relief_flow(const hyd_params *p, const hyd_derived *d, int open, double pnode);

/* dPNODE/dt, psi/s, for the flows in and out of the node (in^3/s):
 * (QP - QR - QSUP) / C with the node's capacitance C = V/B, plus, with the
 * accumulator on the node at gas volume voln2 (in^3) and pressure pnode, the gas
 * compliance VOLN2 / (GAMM (PNODE + ATM)) (isentropic, eq. 14). *qacc is then the
 * accumulator's oil into the node, dVOLN2/dt = -VOLN2/(GAMM (P + ATM)) dP/dt. */
double hyd_node_dpdt(const hyd_params *p, double qpump, double qrelief, double qsup,
                     double pnode, double voln2, double *qacc);

/* Pressure compensator (pump.compensator_pressure PC > 0): the displacement
 * fraction the compensator asks for at node pressure pnode in its region
 * (-1 full below PC - band, 0 regulating, +1 zero above PC):
 * 1, (PC - PNODE)/band, 0. The displacement follows it in first order,
 * dPDISP/dt = (target - PDISP)/tau, and the pump delivers PDISP x QP. */
double hyd_comp_target(const hyd_params *p, int region, double pnode);
/* The region for pnode (the refresh) and its two switching functions. */
int hyd_comp_region(const hyd_params *p, double pnode);

#endif
