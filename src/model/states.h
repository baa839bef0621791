/* states.h: the continuous states of the model (the listing's INTEG/LIMINT
 * outputs) and their table: name, unit in the core's inch-lbf units, SI unit and
 * factor, and the physical scale that sets the default absolute tolerance
 * (atol = rtol x scale, src/sim/simulate.c) and the finite-difference step of the
 * Jacobian (src/sim/linear.c). solver.atol's keys, sys:trim's and
 * sys:linearize's state names and their SI conversion all come from here; to add
 * a state, add an enum entry and a row. Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_STATES_H
#define HYD_STATES_H

#include "params.h"   /* HYD_NLINE, HYD_LINE_NMAX */

enum {
    HYD_YV,      /* spool position, fraction of full opening */
    HYD_X,       /* piston position, in */
    HYD_XDOT,    /* piston velocity, in/s */
    HYD_PCAP,    /* cap-side pressure, psig */
    HYD_PROD,    /* rod-side pressure, psig */
    HYD_DELVOL,  /* oil delivered by the accumulator, in^3 */
    /* States only some systems have follow; hyd_model_nstate (model.h) says how
     * many of the table a system's state vector holds. */
    HYD_YVDOT,   /* valve.order = 2: spool velocity, 1/s */
    HYD_PNODE,   /* supply.kind = "pump": pressure-line node pressure, psig */
    HYD_PDISP,   /* pressure-compensated pump: displacement fraction */
    /* The segmented lines (line.c): for line l (enum hyd_line_kind) and segment
     * j = 0 .. N-1 the pressure at its valve-side end and the flow through it,
     * HYD_LINE_STATE(l, j, 0) and (l, j, 1): "supply_p1", "supply_q1", ... */
    HYD_LINE0,
    HYD_NSTATE = HYD_LINE0 + HYD_NLINE * 2 * HYD_LINE_NMAX
};
#define HYD_LINE_STATE(l, j, q) (HYD_LINE0 + ((l) * HYD_LINE_NMAX + (j)) * 2 + (q))

typedef struct hyd_state_info {
    const char *name;
    const char *unit;     /* in the core's inch-lbf units */
    const char *si_unit;
    double si_factor;     /* SI value = core value x si_factor */
    double scale;         /* a typical magnitude, in unit */
    const char *meaning;
} hyd_state_info;

extern const hyd_state_info hyd_states[HYD_NSTATE];

/* The state named name, or -1. */
int hyd_state_find(const char *name);

#endif
