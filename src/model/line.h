/* line.h: a hydraulic line of N lumped segments (piping.<line> = { length,
 * diameter, segments }), in place of the listing's K Q|Q| loss: per segment a
 * capacitance (its volume / B), an inertance (rho L / A) and a laminar/turbulent
 * resistance. docs/MODEL.md section 13 gives the equations. Plain C99 + libm. */
#ifndef HYD_LINE_H
#define HYD_LINE_H

#include "params.h"

/* What a line's equations need, computed once from the parameters. */
typedef struct hyd_line_coef {
    int n;            /* segments N; 0: the line is the K Q|Q| loss */
    double cap;       /* a segment's capacitance A Ls / B, in^3/psi (Ls = L/N) */
    double inert;     /* a segment's inertance rho Ls / A, lbf s^2/in^5 */
    double rlam;      /* a segment's laminar resistance 128 mu Ls / (pi D^4), psi/(in^3/s) */
    double re_per_q;  /* Reynolds number per unit flow, 4 / (pi D nu), s/in^3 */
    double kphi;      /* pressure drop per unit of f Re^2: rho nu^2 Ls / (2 D^3), psi */
} hyd_line_coef;

/* The coefficients of line l (enum hyd_line_kind) of p; n = 0 when it has none. */
void hyd_line_coefs(const hyd_params *p, int l, hyd_line_coef *c);

/* The pressure drop across one segment passing q (in^3/s), with q's sign. */
double hyd_line_drop(const hyd_line_coef *c, double q);

/* The time derivatives dy of a line's 2N states y = (p1, q1, ..., pN, qN): flows
 * + from the line's far end (pressure p_end: the source, the tank, a chamber)
 * toward the valve, pN the pressure at the valve's port, q_port the flow the
 * valve draws from the port. */
void hyd_line_rhs(const hyd_line_coef *c, const double *y, double p_end, double q_port,
                  double *dy);

#endif
