/* model.h: the hybrid model of TM-101644's listing: continuous states, the
 * discrete state that is frozen between events, the right-hand side, the root
 * (switching) functions, the event update and the output columns.
 * Plain C99 + libm: no Lua, no SUNDIALS. */
#ifndef HYD_MODEL_H
#define HYD_MODEL_H

#include "columns.h"
#include "line.h"
#include "load.h"
#include "stop.h"
#include "params.h"
#include "states.h"   /* the continuous states HYD_YV ... HYD_NSTATE and their table */

/* The limited integrators (LIMINT) in root order. */
enum { HYD_LIM_YV, HYD_LIM_X, HYD_LIM_PCAP, HYD_LIM_PROD, HYD_NLIM };

/* Root functions, one per switching surface. */
enum {
    HYD_ROOT_FIA = 0,                       /* SCHEDULE STICK .XZ. FIA */
    HYD_ROOT_LIM = 1,                       /* 2 per limited state: lower, upper */
    HYD_ROOT_DB_LO = HYD_ROOT_LIM + 2 * HYD_NLIM,  /* spool at -DBAND */
    HYD_ROOT_DB_HI,                         /* spool at +DBAND */
    HYD_ROOT_EDGE_A,                        /* dp across the supply-side metering edge */
    HYD_ROOT_EDGE_B,                        /* dp across the return-side metering edge */
    HYD_ROOT_RATE_LO,                       /* spool rate at -valve.rate_limit (valve.c) */
    HYD_ROOT_RATE_HI,                       /* spool rate at +valve.rate_limit */
    HYD_ROOT_RELIEF,                        /* pump node at relief.crack_pressure (pump.c) */
    HYD_ROOT_COMP_LO,                       /* node at compensator_pressure - band */
    HYD_ROOT_COMP_HI,                       /* node at compensator_pressure */
    /* valve.lap with unequal or negative laps only (the four-edge valve): */
    HYD_ROOT_OPEN,                          /* edge e's opening, HYD_ROOT_OPEN + e */
    HYD_ROOT_EDGE_DP = HYD_ROOT_OPEN + HYD_NEDGE,   /* dp across open edge e */
    HYD_NROOT = HYD_ROOT_EDGE_DP + HYD_NEDGE
};

/* Discrete state, constant between events. */
typedef struct hyd_mode {
    int stuck;            /* STUCK */
    int stop;             /* inelastic end stop: -1/+1 resting on the lower/upper stop */
    double fasf;          /* FASF: Coulomb force set at the last velocity event, lbf */
    int hold[HYD_NLIM];   /* LIMINT: -1 held at lower bound, +1 at upper, 0 free */
    int region;           /* spool: -1 below -DBAND, 0 inside the deadband, +1 above */
    int edges;            /* four-edge valve (valve.lap): bit e set = edge e open */
    int contact;          /* compliant stop: -1/+1 in contact with the lower/upper one */
    int rate;             /* spool rate limit (valve.c): -1/+1 limited at -R/+R, 0 free */
    int relief;           /* pump's relief valve (pump.c): 1 open (past crack), 0 shut */
    int comp;             /* pump's compensator (pump.c): -1 full, 0 regulating, +1 zero */
} hyd_mode;

/* Everything the DERIVATIVE section computes at one instant. */
typedef struct hyd_vars {
    double ycmd, y, ydot;
    double yfree, yacc;          /* valve.c's hyd_spool: the rate the limit compares, the
                                    order-2 spool acceleration (0 for order 1) */
    double vcap, vrod;
    double qcap, qrod;           /* listing signs: ACAP*XDOT, AROD*XDOT */
    double qsup, qret, ql, qvc, qvr;
    double pacc, psrvp, psrvt, psrva, psrvb;
    double qpump, qrelief, pdnode;  /* supply.kind = "pump" (pump.c); 0 otherwise */
    double qacc;                    /* pump with its accumulator: its oil into the node */
    double pddisp;                  /* compensated pump: dPDISP/dt */
    double dp_a, dp_b;           /* pressure drops across the two active edges */
    double dpe[HYD_NEDGE];       /* four-edge valve: the drop across each edge, in its
                                    direction (P->A: PSRVP - cap port, ...) */
    double fcyl, fvisc, ftotl, fcf, xddot;
    hyd_load load;               /* gravity, external force, spring, damper (load.c) */
    double fstop;                /* compliant stop's contact force, + along +x (stop.c) */
    double pdcap, pdrod;         /* unclamped pressure derivatives */
} hyd_vars;

struct hyd_axes;   /* axes.h: several axes on one supply */

typedef struct hyd_model {
    hyd_params p;
    hyd_derived d;
    /* The external load force on the rod at the instant evaluated, lbf, + along
     * +x: an input like the valve command, which the driver sets (from the run's
     * load_force) before each evaluation on its own copy of the model; 0 for a
     * model that no run drives (hyd_model_init). INITIAL balances its value. */
    double fext;
    /* The segmented lines (line.c), laid out by hyd_model_init: each one's
     * coefficients and where its 2N states start in the vector (-1: none). */
    hyd_line_coef line[HYD_NLINE];
    int line_at[HYD_NLINE];
    int nline;            /* how many lines have segments */
    int nstate;           /* hyd_model_nstate */
    /* How the valve meters, decided once per system (hyd_model_init): the
     * listing's two regions with DBAND (a uniform valve.lap is that deadband), or
     * the four-edge valve of valve.lap; and valve.flow_curve's slopes. */
    int lapped;                  /* 1: four edges (HYD_EDGE_*), mode.edges */
    int curved;                  /* 1: valve.flow_curve given */
    double curve_m[HYD_CURVE_MAX];
    /* Several axes on one supply (axes.h, hyd_model_init_axes): their models
     * and layout, the caller's storage; NULL for a single-axis (legacy) model,
     * whose hyd_sys_* calls are the functions below. The fields above are then
     * axis 0's. */
    const struct hyd_axes *axes;
} hyd_model;

/* Builds the model from parameters; -1 and a message when they are unusable. */
int hyd_model_init(hyd_model *m, const hyd_params *p, char *err, int n);

/* After an edit of m->p that keeps the state layout (a perturbed parameter):
 * INITIAL's derived quantities and the lines' coefficients recomputed. */
void hyd_model_rederive(hyd_model *m);

/* How many states of the table (states.h) the system's state vector holds: the
 * listing's six (HYD_YV ... HYD_DELVOL) first, at their table indices, then
 * HYD_YVDOT with valve.order = 2, HYD_PNODE with supply.kind = "pump", HYD_PDISP
 * with a compensated pump, then each segmented line's 2N states (p1, q1, ...,
 * pN, qN; supply, return, cap, rod), in the table's order. The solvers' vectors
 * have this length; the model reads and writes no entry beyond it. */
int hyd_model_nstate(const hyd_model *m);
/* Where state k (a table index) sits in the vector, or -1 when the system has
 * none; and the table index of the vector's entry i. */
int hyd_model_state_at(const hyd_model *m, int k);
int hyd_model_state_of(const hyd_model *m, int i);

/* The listing's INITIAL section: initial states and the initial discrete state. */
void hyd_model_initial(const hyd_model *m, double ycmd, double *y, hyd_mode *mode);

/* Sets each segmented line's states at rest: every node at the pressure of the
 * line's far end (the source's from DELVOL and PNODE, the tank's, a chamber's),
 * no flow. For INITIAL and the trim, after the other states. */
void hyd_model_lines_rest(const hyd_model *m, double *s);

/* Evaluates the DERIVATIVE section at state y with command ycmd. */
void hyd_model_eval(const hyd_model *m, const hyd_mode *mode, const double *y,
                    double ycmd, hyd_vars *v);

/* Status of a right-hand side, in SUNDIALS' convention (0 fine, > 0 the solver
 * may retry a shorter step): HYD_RHS_NO_GAS, the state has no accumulator gas
 * left (eq. 18 undefined; dydt then holds NaN). */
enum { HYD_RHS_OK = 0, HYD_RHS_NO_GAS = 1 };

/* dy/dt for CVODE: the evaluated derivatives with held states frozen. Returns
 * HYD_RHS_OK or HYD_RHS_NO_GAS. */
int hyd_model_rhs(const hyd_model *m, const hyd_mode *mode, const double *y,
                  double ycmd, double *dydt);

/* The HYD_NROOT switching functions. Inactive ones return 1. Returns the
 * state's status as hyd_model_rhs does. */
int hyd_model_roots(const hyd_model *m, const hyd_mode *mode, const double *y,
                    double ycmd, double *g);

/* 1 when switching function k can take a value other than 1 in some mode and
 * state of m, 0 when roots_of gives it 1 whatever they are (a part m does not
 * have: the rate limit, the pump's relief or compensator, the four-edge valve's
 * edges, or the listing valve's deadband and edges on a four-edge one). A solver
 * that searches only the live ones finds the same crossings: a constant never
 * changes sign. CVODE's root search, unoptimised in Debian's build, costs in
 * proportion to their number at every step. */
int hyd_model_root_live(const hyd_model *m, int k);

/* The direction in which a crossing of each switching function is an event in
 * this mode: +1 rising only, -1 falling only, 0 both (CVODE's rootdir). A free
 * limited state meets its bound as x - lo (hi - x) falls; a held one is released
 * as its derivative turns inward; a stuck piston breaks free as FIA rises. The
 * solvers ignore the other crossings, so a numerical dip past a bound and back
 * (a restart that left the state exactly at it) is no event. */
void hyd_model_root_dirs(const hyd_model *m, const hyd_mode *mode, int *dir);

/* Both of the above from one evaluation (a fixed-step method needs both at
 * every step's end), with their status. */
int hyd_model_rhs_roots(const hyd_model *m, const hyd_mode *mode, const double *s,
                        double ycmd, double *dydt, double *g);

/* Updates the discrete state (and resets states such as XDOT, or a limited state
 * to its bound) for the roots found: dir[i] is +1/-1 where root i was crossed
 * upward/downward, 0 elsewhere. Then makes the mode consistent with the state.
 * Returns the number of discrete changes made. */
int hyd_model_event(const hyd_model *m, hyd_mode *mode, double *y, double ycmd,
                    const int *dir);

/* Makes the mode consistent with the state at a restart (a limited state at its
 * bound and pushed outward is held; one pushed inward is released). */
int hyd_model_refresh(const hyd_model *m, hyd_mode *mode, double *y, double ycmd);

/* hyd_model_rhs and hyd_model_roots from an evaluated DERIVATIVE section v
 * (hyd_model_eval at the same mode, s and command): for axes.c, which needs
 * each axis's variables too. */
int hyd_model_rhs_from(const hyd_model *m, const hyd_mode *mode, const double *s,
                       const hyd_vars *v, double *dydt);
void hyd_model_roots_from(const hyd_model *m, const hyd_mode *mode, const double *s,
                          const hyd_vars *v, double *g);

/* One output row at time t: the stored columns HYD_COL_* (columns.h). */
void hyd_model_outputs(const hyd_model *m, const hyd_mode *mode, double t,
                       const double *y, double ycmd, double *row);

#endif
