/* columns.c: the table of output columns (columns.h). Units follow section 4.1
 * of TM-101644: the *g flows in gal/min, xg in g, the rest in the listing's
 * inch-lbf-second units; cylinder flows positive into the chamber. */
#include "columns.h"

#include <string.h>

#include "units.h"

#define LEN HYD_M_PER_IN
#define PRES HYD_PA_PER_PSI
#define VOL HYD_M3_PER_IN3
#define FORCE HYD_N_PER_LBF
/* in^3/s -> L/min: the *_lpm columns of an SI run, beside the gpm ones */
#define LPM (HYD_M3_PER_IN3 * 1000.0 * 60.0)

#define A HYD_WHEN_ALWAYS
#define S HYD_SCOPE_SHARED   /* the supply's: once, unprefixed, in a run of several axes */
#define AX HYD_SCOPE_AXIS    /* each axis's own, "<axis>.<column>" */
#define TOT HYD_SCOPE_TOTAL /* each axis's, and their sum unprefixed */
const hyd_column hyd_columns[HYD_NCOLUMN] = {
    { "t", HYD_COL_T, A, "s", "s", 1, "time", S },
    { "ycmd", HYD_COL_YCMD, A, "-", "-", 1, "valve command, fraction of full opening (YCMD)", AX },
    { "yv", HYD_COL_YV, A, "-", "-", 1, "spool position, fraction of full opening (YV)", AX },
    { "yvdot", HYD_COL_YVDOT, A, "1/s", "1/s", 1, "spool velocity dYV/dt, fraction of full opening per s (eq. 10, valve.c)", AX },
    { "y", HYD_COL_Y, A, "-", "-", 1, "spool opening beyond the deadband (Y = DEAD(-DBAND, DBAND, YV)); with valve.lap's "
      "four edges the supply edges' net opening, P->A less P->B", AX },
    { "x", HYD_COL_X, A, "in", "m", LEN, "piston position (X)", AX },
    { "xdot", HYD_COL_XDOT, A, "in/s", "m/s", LEN, "piston velocity (XDOT)", AX },
    { "xddot", HYD_COL_XDDOT, A, "in/s^2", "m/s^2", LEN, "piston acceleration (XDDOT)", AX },
    { "xg", HYD_COL_XG, A, "g", "g", 1, "piston acceleration in g (XDDOT / ACCG)", AX },
    { "pcap", HYD_COL_PCAP, A, "psig", "Pa", PRES, "cap-side pressure, gauge (PCAP)", AX },
    { "prod", HYD_COL_PROD, A, "psig", "Pa", PRES, "rod-side pressure, gauge (PROD)", AX },
    { "pacc", HYD_COL_PACC, A, "psig", "Pa", PRES, "accumulator pressure, gauge (PACC)", S },
    { "qcap", HYD_COL_QCAP, A, "in^3/s", "m^3/s", VOL, "cap-side flow, positive into the chamber (QCAP)", AX },
    { "qrod", HYD_COL_QROD, A, "in^3/s", "m^3/s", VOL, "rod-side flow, positive into the chamber (-QROD of the listing)", AX },
    { "qsup", HYD_COL_QSUP, A, "in^3/s", "m^3/s", VOL, "supply flow, positive out of the accumulator (QSUP)", TOT },
    { "qret", HYD_COL_QRET, A, "in^3/s", "m^3/s", VOL, "return flow, positive into the tank (QRET)", TOT },
    { "qcapg", HYD_COL_QCAPG, A, "gpm", "gpm", 1, "qcap in gal/min", AX },
    { "qrodg", HYD_COL_QRODG, A, "gpm", "gpm", 1, "qrod in gal/min", AX },
    { "qsupg", HYD_COL_QSUPG, A, "gpm", "gpm", 1, "qsup in gal/min", TOT },
    { "qretg", HYD_COL_QRETG, A, "gpm", "gpm", 1, "qret in gal/min", TOT },
    { "qcap_lpm", HYD_COL_QCAP, HYD_WHEN_SI, "L/min", "L/min", LPM, "qcap in L/min (SI runs)", AX },
    { "qrod_lpm", HYD_COL_QROD, HYD_WHEN_SI, "L/min", "L/min", LPM, "qrod in L/min (SI runs)", AX },
    { "qsup_lpm", HYD_COL_QSUP, HYD_WHEN_SI, "L/min", "L/min", LPM, "qsup in L/min (SI runs)", TOT },
    { "qret_lpm", HYD_COL_QRET, HYD_WHEN_SI, "L/min", "L/min", LPM, "qret in L/min (SI runs)", TOT },
    { "ql", HYD_COL_QL, A, "in^3/s", "m^3/s", VOL, "leakage flow across the piston, cap to rod (QL)", AX },
    { "pnode", HYD_COL_PNODE, A, "psig", "Pa", PRES, "pump's pressure-line node, gauge (PNODE; = pacc for the other supplies)", S },
    { "qpump", HYD_COL_QPUMP, A, "in^3/s", "m^3/s", VOL, "pump delivery into the node (0 unless supply.kind = \"pump\")", S },
    { "qrelief", HYD_COL_QRELIEF, A, "in^3/s", "m^3/s", VOL, "relief valve flow, node to return", S },
    { "qpumpg", HYD_COL_QPUMPG, A, "gpm", "gpm", 1, "qpump in gal/min", S },
    { "qreliefg", HYD_COL_QRELIEFG, A, "gpm", "gpm", 1, "qrelief in gal/min", S },
    { "pdisp", HYD_COL_PDISP, A, "-", "-", 1, "pump displacement, fraction of full (1 without a compensator, 0 without a pump)", S },
    { "stuck", HYD_COL_STUCK, A, "-", "-", 1, "1 while the piston is stuck (STUCK)", AX },
    { "delvol", HYD_COL_DELVOL, A, "in^3", "m^3", VOL, "oil delivered by the accumulator (DELVOL); per axis: the oil it drew", TOT },
    { "ftotl", HYD_COL_FTOTL, A, "lbf", "N", FORCE, "net force on the piston without Coulomb friction (FTOTL)", AX },
    { "fcf", HYD_COL_FCF, A, "lbf", "N", FORCE, "friction force (FCF)", AX },
    { "fload", HYD_COL_FLOAD, A, "lbf", "N", FORCE, "external load force on the rod, + along +x (the run's load_force)", AX },
    { "fspring", HYD_COL_FSPRING, A, "lbf", "N", FORCE, "spring force on the rod, -load.spring_rate (x - load.spring_x0)", AX },
    { "fdamp", HYD_COL_FDAMP, A, "lbf", "N", FORCE, "damper force on the rod, -load.damping xdot", AX },
    { "fstop", HYD_COL_FSTOP, A, "lbf", "N", FORCE, "compliant end stop's contact force, + along +x (0 off contact)", AX },
    /* The pressures at the valve's four ports: after the K Q|Q| losses, eqs.
     * (19)-(22), or a segmented line's valve-end node (line.c); in the runs of
     * systems with a segmented line only (the paper's CSVs keep their width). */
#define L HYD_WHEN_LINES
    { "psrvp", HYD_COL_PSRVP, L, "psig", "Pa", PRES, "pressure at the valve's supply port (PSRVP)", AX },
    { "psrvt", HYD_COL_PSRVT, L, "psig", "Pa", PRES, "pressure at the valve's return port (PSRVT)", AX },
    { "psrva", HYD_COL_PSRVA, L, "psig", "Pa", PRES, "pressure at the valve's rod-side port (PSRVA)", AX },
    { "psrvb", HYD_COL_PSRVB, L, "psig", "Pa", PRES, "pressure at the valve's cap-side port (PSRVB)", AX },
#undef L
    /* A rotary actuator's (actuator.kind = "rotary"): the X and XDOT states are
     * its angle and speed, the cylinder force eq. (9) its torque D (PA - PB). */
    { "theta", HYD_COL_THETA, HYD_WHEN_ROTARY, "rad", "rad", 1, "rotary: shaft angle (the X state)", AX },
    { "omega", HYD_COL_OMEGA, HYD_WHEN_ROTARY, "rad/s", "rad/s", 1, "rotary: shaft speed (the XDOT state)", AX },
    { "rpm", HYD_COL_RPM, HYD_WHEN_ROTARY, "rpm", "rpm", 1, "rotary: shaft speed in rev/min, omega 60/(2 pi)", AX },
    { "torque", HYD_COL_TORQUE, HYD_WHEN_ROTARY, "lbf in", "N m", FORCE * LEN,
      "rotary: hydraulic torque D (pcap - prod), ports A and B", AX },
    /* The reference enters the core in inches (the binding converts an SI
     * system's metres), like every input. */
    { "ref", HYD_NCOL + HYD_XCOL_REF, HYD_WHEN_CLOSED, "in", "m", LEN,
      "closed loop: the position reference", AX },
    { "u", HYD_NCOL + HYD_XCOL_U, HYD_WHEN_CLOSED, "-", "-", 1,
      "closed loop: the controller's output, the valve command it holds (equals ycmd)", AX },
};
#undef A
#undef S
#undef TOT
#undef AX

int hyd_column_find(const char *name)
{
    int c;
    for (c = 0; c < HYD_NCOLUMN; c++)
        if (hyd_columns[c].name && strcmp(name, hyd_columns[c].name) == 0) return c;
    return -1;
}

int hyd_column_shown(const hyd_column *c, int si, int closed, int rotary)
{
    return c->when == HYD_WHEN_ALWAYS || (c->when == HYD_WHEN_SI && si)
        || (c->when == HYD_WHEN_CLOSED && closed)
        || (c->when == HYD_WHEN_ROTARY && (rotary & HYD_KIND_ROTARY))
        || (c->when == HYD_WHEN_LINES && (rotary & HYD_KIND_LINES));
}

const char *hyd_column_when_name(const hyd_column *c)
{
    return c->when == HYD_WHEN_SI ? "SI" : c->when == HYD_WHEN_ROTARY ? "rotary"
         : c->when == HYD_WHEN_LINES ? "segmented-line" : "closed-loop";
}

void hyd_columns_scale(int si, double scale[HYD_NCOL])
{
    int c;
    for (c = 0; c < HYD_NCOLUMN; c++)
        if (hyd_columns[c].when == HYD_WHEN_ALWAYS || hyd_columns[c].when == HYD_WHEN_ROTARY
            || hyd_columns[c].when == HYD_WHEN_LINES)
            scale[hyd_columns[c].src] = si ? hyd_columns[c].si_factor : 1.0;
}
