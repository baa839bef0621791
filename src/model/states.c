/* states.c: the table of continuous states (states.h), in the order of the
 * state vector. The scales are the magnitudes the paper's cases reach: a full
 * spool opening, an inch of stroke, 10 in/s, 1000 psi, 10 in^3 of oil. */
#include "states.h"

#include <string.h>

#include "units.h"

/* A segmented line's two states per segment j (line.c): the pressure at the
 * segment's valve-side end and the flow through it, + toward the valve. */
#define SEG(l, j) \
    { l "_p" #j, "psig", "Pa", HYD_PA_PER_PSI, 1000.0, \
      "piping." l ": pressure at the valve-side end of segment " #j " (segmented line)" }, \
    { l "_q" #j, "in^3/s", "m^3/s", HYD_M3_PER_IN3, 10.0, \
      "piping." l ": flow through segment " #j ", + toward the valve (segmented line)" }
/* HYD_LINE_NMAX (params.h) segments; the size check below fails otherwise */
#define LINE(l) SEG(l, 1), SEG(l, 2), SEG(l, 3), SEG(l, 4), SEG(l, 5), SEG(l, 6), SEG(l, 7), \
    SEG(l, 8), SEG(l, 9), SEG(l, 10), SEG(l, 11), SEG(l, 12), SEG(l, 13), SEG(l, 14), \
    SEG(l, 15), SEG(l, 16)

const hyd_state_info hyd_states[] = {
    { "yv", "-", "-", 1, 1.0, "spool position, fraction of full opening (YV)" },
    { "x", "in", "m", HYD_M_PER_IN, 1.0, "piston position (X)" },
    { "xdot", "in/s", "m/s", HYD_M_PER_IN, 10.0, "piston velocity (XDOT)" },
    { "pcap", "psig", "Pa", HYD_PA_PER_PSI, 1000.0, "cap-side pressure, gauge (PCAP)" },
    { "prod", "psig", "Pa", HYD_PA_PER_PSI, 1000.0, "rod-side pressure, gauge (PROD)" },
    { "delvol", "in^3", "m^3", HYD_M3_PER_IN3, 10.0, "oil delivered by the accumulator (DELVOL)" },
    /* 1/TAU of the paper's 25 Hz valve is 157 /s: full opening in tens of ms */
    { "yvdot", "1/s", "1/s", 1, 100.0, "spool velocity, fraction of full opening per s (valve.order = 2 only)" },
    { "pnode", "psig", "Pa", HYD_PA_PER_PSI, 1000.0, "pump's pressure-line node, gauge (supply.kind = \"pump\" only)" },
    { "pdisp", "-", "-", 1, 1.0, "pressure-compensated pump's displacement, fraction of full" },
    /* enum hyd_line_kind's order */
    LINE("supply"), LINE("return"), LINE("cap"), LINE("rod"),
};
/* one row per state, HYD_NSTATE of them (a negative size does not compile) */
typedef char hyd_states_rows_check[sizeof hyd_states / sizeof hyd_states[0] == HYD_NSTATE ? 1 : -1];

int hyd_state_find(const char *name)
{
    int i;
    for (i = 0; i < HYD_NSTATE; i++)
        if (strcmp(name, hyd_states[i].name) == 0) return i;
    return -1;
}
