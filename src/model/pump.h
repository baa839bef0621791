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
 * valve open (open = 1, past crack: QR = QP (PNODE - PCRACK) / (PFULL - PCRACK),
 * so it passes the whole pump flow at relief.full_flow_pressure) or shut. */
double hyd_relief_flow(const hyd_params *p, int open, double pnode);

/* dPNODE/dt, psi/s, for the flows in and out of the node (in^3/s):
 * (QP - QR - QSUP) B / V, the node's oil compressibility. */
double hyd_node_dpdt(const hyd_params *p, double qpump, double qrelief, double qsup);

#endif
