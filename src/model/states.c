/* states.c: the table of continuous states (states.h), in the order of the
 * state vector. The scales are the magnitudes the paper's cases reach: a full
 * spool opening, an inch of stroke, 10 in/s, 1000 psi, 10 in^3 of oil. */
#include "states.h"

#include <string.h>

#include "units.h"

const hyd_state_info hyd_states[HYD_NSTATE] = {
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
};

int hyd_state_find(const char *name)
{
    int i;
    for (i = 0; i < HYD_NSTATE; i++)
        if (strcmp(name, hyd_states[i].name) == 0) return i;
    return -1;
}
