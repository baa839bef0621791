/* axes.h: several axes on one hydraulic supply. An axis is today's single-axis
 * model (model.h: valve, piping with its own supply and return lines, actuator,
 * load); the axes share one supply: the accumulator (DELVOL), the ideal source,
 * or the pump's node (PNODE, PDISP) with its relief and compensator. The shared
 * states, their roots and their mode bits exist once; each axis draws through
 * its own supply line from the shared pressure, and the shared states'
 * derivatives take the SUM of the axes' supply flows (docs/MODEL.md, "Several
 * axes").
 *
 * The hyd_sys_* functions are the system's: a model built by hyd_model_init
 * (m->axes == NULL, "legacy") is one axis and they call model.h's functions
 * unchanged; one built by hyd_model_init_axes lays its axes out in one vector:
 *   states: axis 0's block is the single-axis layout of axis 0 (model.h), the
 *           shared states included; axis k >= 1's block follows, the
 *           single-axis layout of axis k without the shared ones. Shared: the
 *           pump's PNODE and PDISP, and DELVOL of an accumulator on the pump's
 *           node; otherwise each axis has its DELVOL, the oil it drew, and the
 *           accumulator's gas volume is VLN20 + their sum (eq. 18 of the sum);
 *   roots:  HYD_NROOT per axis, axis k's at k * HYD_NROOT; the shared roots
 *           (RELIEF, COMP_LO, COMP_HI) live in axis 0's block (1 elsewhere);
 *   modes:  one hyd_mode per axis (an array); relief and comp are axis 0's;
 *   inputs: one valve command per axis (u[k]) and one load force per axis;
 *   rows:   hyd_sys_stride values: HYD_NCOL for a legacy model, else
 *           (1 + naxes) HYD_NCOL: the shared block first (columns of scope
 *           shared or total, columns.h: t, pacc, delvol, pnode, qpump, ...,
 *           and qsup/qret as the axes' totals; the rest 0), then axis k's
 *           block at (1 + k) HYD_NCOL, hyd_model_outputs of that axis alone.
 * Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_AXES_H
#define HYD_AXES_H

#include "model.h"
#include "schema.h"

#define HYD_AXES_MAX 16          /* axes on one supply */
#define HYD_AXIS_NAME_MAX 32     /* an axis name's bytes, the terminating 0 included */
/* The most states and roots a system's vector holds (the drivers' buffers). */
#define HYD_SYS_NSTATE 512
#define HYD_SYS_NROOT (HYD_NROOT * HYD_AXES_MAX)

/* The most states every axis shares (table indices, states.h). */
enum { HYD_NSHARED_MAX = 3 };

typedef struct hyd_axes {
    int n;                                   /* axes, 1 .. HYD_AXES_MAX */
    char name[HYD_AXES_MAX][HYD_AXIS_NAME_MAX];
    /* each axis's complete single-axis model (ax[0] equals the owning model's
     * own fields): its fext is its load force, set by the driver's copy */
    hyd_model ax[HYD_AXES_MAX];
    int at[HYD_AXES_MAX + 1];                /* where axis k's block starts; at[n] = nstate */
    /* map[k][i]: the vector index of axis k's single-axis state i (i below
     * ax[k].nstate); shared ones point into axis 0's block */
    int map[HYD_AXES_MAX][HYD_NSTATE];
    int nshared, shared[HYD_NSHARED_MAX];    /* the shared states (table indices) */
    int delvol_own;                          /* 1: each axis has its DELVOL (its oil) */
    /* the shared block's columns (hyd_columns' src below HYD_NCOL), from the
     * table once: the supply's (axis 0's value) and the axes' totals */
    int nsupcol, supcol[HYD_NCOL], ntotcol, totcol[HYD_NCOL];
} hyd_axes;

/* Builds a system of n axes on one supply into m, with ax as its storage (the
 * caller owns it and keeps it while m is used; m->axes points to it). p[k] is
 * axis k's complete single-axis parameter set (the shared sections copied into
 * each, so that each passes hyd_model_init's checks) and names[k] its name.
 * Refuses (-1, message in err naming the axis, the field and the values):
 * n < 1 or > HYD_AXES_MAX; an empty, too long (>= HYD_AXIS_NAME_MAX bytes),
 * duplicate name, or one with a '.' (columns are "<axis>.<col>"); an axis whose
 * parameters fail the single-axis checks; a shared field (supply, accumulator,
 * pump, fluid, constants: hyd_axes_shared_field) that differs from axis 0's;
 * more than HYD_SYS_NSTATE states in all. n = 1 builds a one-axis system with
 * the multi-axis layout of rows and names (its numbers are the legacy model's,
 * bit for bit). */
int hyd_model_init_axes(hyd_model *m, hyd_axes *ax, int n, const hyd_params p[],
                        const char *const names[], char *err, int nerr);

/* After an edit of ax->ax[k].p that keeps the layout: rederives axis k (and m's
 * own copy for k = 0). */
void hyd_axes_rederive(hyd_model *m, hyd_axes *ax, int k);

/* The supply's sections, whose fields every axis shares (supply, accumulator,
 * pump, relief, fluid, constants): 1 when section is one. The binding copies
 * them into each axis's set; the check compares them. */
int hyd_axes_shared_section(const char *section);
/* The first shared field (schema.h) whose values differ in a and b, or NULL. */
const hyd_param_field *hyd_axes_shared_field(const hyd_params *a, const hyd_params *b);

/* --- the system: one axis (legacy) or several ------------------------------- */

int hyd_sys_naxes(const hyd_model *m);           /* 1 for a legacy model */
int hyd_sys_nstate(const hyd_model *m);
int hyd_sys_nroot(const hyd_model *m);           /* HYD_NROOT x naxes */
/* The system's live switching functions (hyd_model_root_live of each axis; the
 * supply's only in axis 0's block): their indices, ascending, into idx (room for
 * hyd_sys_nroot); returns how many. Every other one is 1 in every mode. */
int hyd_sys_live_roots(const hyd_model *m, int *idx);
int hyd_sys_stride(const hyd_model *m);          /* stored values per output row */
/* Axis k's single-axis model (the model itself for a legacy one). */
const hyd_model *hyd_sys_axis(const hyd_model *m, int k);
/* Axis k's name ("" for a legacy model); the axis named name, or -1. */
const char *hyd_sys_axis_name(const hyd_model *m, int k);
int hyd_sys_axis_find(const hyd_model *m, const char *name);

/* Vector entry i: its table index (states.h), and in *axis the axis it belongs
 * to (-1 for a shared state of a multi-axis system; 0 for a legacy model). */
int hyd_sys_state_of(const hyd_model *m, int i, int *axis);
/* The vector entry of table state k of axis `axis` (a shared state: the same
 * entry for every axis), or -1. */
int hyd_sys_state_at(const hyd_model *m, int axis, int k);
/* Entry i's name: the table's ("x", "delvol") for a legacy model and for shared
 * states, "<axis>.<state>" ("aileron.x") for the others. Returns snprintf's count. */
int hyd_sys_state_name(const hyd_model *m, int i, char *buf, int n);
/* The entry named name (as hyd_sys_state_name writes it), or -1. */
int hyd_sys_state_find(const hyd_model *m, const char *name);

/* Where column src (HYD_COL_*) of axis `axis` sits in a stored row: src for a
 * legacy model; for a multi-axis one axis < 0 gives the shared block's src
 * (for the columns of scope shared or total, columns.h), else
 * (1 + axis) HYD_NCOL + src. */
int hyd_sys_col(const hyd_model *m, int axis, int src);

/* The model.h functions for the whole system: mode is an array of naxes
 * modes, u an array of naxes valve commands; the load forces are each axis
 * model's fext (ax->ax[k].fext; the legacy model's m->fext). */
void hyd_sys_initial(const hyd_model *m, const double *u, double *y, hyd_mode *mode);
/* The several axes' derivatives and/or switching functions (either may be
 * NULL): what hyd_sys_rhs, _roots and _rhs_roots call for a model with axes. */
int hyd_axes_eval(const hyd_model *m, const hyd_mode *mode, const double *y,
                  const double *u, double *dydt, double *g);
/* One axis without a pump, the axis (NULL otherwise, and without axes):
 * hyd_axes_eval would evaluate it in place, its DELVOL the supply's, and change
 * nothing after, so its one-axis model gives the same derivatives, switching
 * functions and status without the bookkeeping (callgrind: RK4 on case 1 as a
 * one-axis set paid 12 % for it); hyd_axes_eval takes it, and drive.c
 * evaluates it as a legacy model. ax[0], not m: a load force sets the run's
 * copy's fext. */
const hyd_model *hyd_sys_one_axis(const hyd_model *m);
/* Inline: a one-axis run's every evaluation passes here (callgrind: the call
 * cost RK4 on case 1 half a percent). */
static inline int hyd_sys_rhs(const hyd_model *m, const hyd_mode *mode, const double *y,
                              const double *u, double *dydt)
{
    if (!m->axes) return hyd_model_rhs(m, mode, y, u[0], dydt);
    return hyd_axes_eval(m, mode, y, u, dydt, NULL);
}
static inline int hyd_sys_roots(const hyd_model *m, const hyd_mode *mode, const double *y,
                                const double *u, double *g)
{
    if (!m->axes) return hyd_model_roots(m, mode, y, u[0], g);
    return hyd_axes_eval(m, mode, y, u, NULL, g);
}
static inline int hyd_sys_rhs_roots(const hyd_model *m, const hyd_mode *mode, const double *y,
                                    const double *u, double *dydt, double *g)
{
    if (!m->axes) return hyd_model_rhs_roots(m, mode, y, u[0], dydt, g);
    return hyd_axes_eval(m, mode, y, u, dydt, g);
}
void hyd_sys_root_dirs(const hyd_model *m, const hyd_mode *mode, int *dir);
int hyd_sys_event(const hyd_model *m, hyd_mode *mode, double *y, const double *u,
                  const int *dir);
int hyd_sys_refresh(const hyd_model *m, hyd_mode *mode, double *y, const double *u);
/* The event of axis k's roots in dir (the system's, hyd_sys_nroot long) on axis k
 * alone, the other axes as they are (hyd_sys_event refreshes them): each axis's
 * event on its own, for the sensitivities' jumps (sens.c) when several axes cross
 * roots at one time. The supply's modes then follow axis 0's. */
int hyd_sys_event_axis(const hyd_model *m, hyd_mode *mode, double *y, const double *u, int k,
                       const int *dir);
void hyd_sys_outputs(const hyd_model *m, const hyd_mode *mode, double t, const double *y,
                     const double *u, double *row);
/* For a difference-quotient Jacobian with several axes: a column of an axis's
 * own entry (not its DELVOL, which sets every axis's PACC) changes that axis's
 * rows and the shared ones only. hyd_sys_base_eval keeps what the others give
 * the supply at the Jacobian's point (their supply flows, axis 0's supply
 * variables); hyd_sys_rhs_axis then gives the derivatives at y, which differs
 * from that point in axis k's own entries only: f0 (the derivatives at the
 * point) with axis k's rows and the shared ones evaluated, the same numbers a
 * whole evaluation gives, for one axis's work. */
/* The supply's variables of axis 0's evaluation the node's continuity takes. */
typedef struct hyd_sys_node { double qpump, qrelief, pacc; } hyd_sys_node;
typedef struct hyd_sys_base {
    double qsup[HYD_AXES_MAX];
    double tot;              /* all axes' DELVOL */
    hyd_sys_node v0;
} hyd_sys_base;
void hyd_sys_base_eval(const hyd_model *m, const hyd_mode *mode, const double *y,
                       const double *u, hyd_sys_base *b);
int hyd_sys_rhs_axis(const hyd_model *m, const hyd_mode *mode, const double *y,
                     const double *u, int k, const hyd_sys_base *b, const double *f0,
                     double *dydt);

/* Each axis's static equilibrium (trim.h) at x[k] with command u[k] and
 * direction dir[k] into y and mode[k]; 0, or -1 with the first axis's message
 * ("axes.<name>: ...") when one has none. */
int hyd_sys_trim(const hyd_model *m, const double *x, const double *u, const int *dir,
                 double *y, hyd_mode *mode, char *err, int nerr);
/* Axis k's state in the single-axis layout (shared states gathered from axis
 * 0's block) into s, HYD_NSTATE long; for a controller's measurements, trim. */
void hyd_sys_axis_state(const hyd_model *m, int k, const double *y, double *s);

#endif
