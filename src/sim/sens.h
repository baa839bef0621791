/* sens.h: forward sensitivities of a run (issue 16): d(column)/d(parameter)
 * for parameters of the schema (the user-facing fields: derived quantities are
 * recomputed for each perturbed value) and stored output columns, integrated
 * by CVODES beside the states, with the jump conditions at events (docs/MODEL.md
 * section 12). Open loop, or closed by the built-in PID; BDF or Adams. Knows
 * SUNDIALS, not Lua; never prints.
 * Implemented by sens.c, a sibling of cvode.c over drive.h.
 * A system with several axes (axes.h): a parameter is one axis's field or a
 * shared one (the supply's sections: every axis's copy moves together), and a
 * column one axis's block or the shared one (hyd_sys_col). */
#ifndef HYD_SENS_H
#define HYD_SENS_H

#include <stddef.h>

#include "../model/axes.h"
#include "../model/schema.h"
#include "controller.h"
#include "simulate.h"

#define HYD_SENS_MAXP 32   /* parameters of one run */
/* columns of one run: every stored column of the shared block and of each axis's */
#define HYD_SENS_MAXCOL (HYD_NCOL * (1 + HYD_AXES_MAX))

typedef struct hyd_sens_opts {
    int np;                                  /* 1 .. HYD_SENS_MAXP */
    const hyd_param_field *par[HYD_SENS_MAXP];
    /* several axes: the axis whose field par[j] is, or -1 for a field of the
     * supply's sections, which every axis shares (hyd_axes_shared_section);
     * ignored for a model built by hyd_model_init (0 there) */
    int axis[HYD_SENS_MAXP];
    int ncol;                                /* 1 .. HYD_SENS_MAXCOL */
    int col[HYD_SENS_MAXCOL];                /* stored columns, HYD_COL_* */
    /* several axes: col[q] of this axis's block, or -1 of the shared block
     * (hyd_sys_col); ignored (0) for a model built by hyd_model_init */
    int col_axis[HYD_SENS_MAXCOL];
    /* closed loop (o->ctl running the built-in PID): each closed axis's PID as
     * its controller runs it (pid[0] for a one-axis model; NULL: open loop, and
     * refused for a closed axis), its measurements x times pid_xscale (the
     * binding's core -> the system's units); gain[j] = HYD_PID_KP, _KI or _KD
     * when parameter j is that gain of axis axis[j]'s PID (par[j] NULL), else 0. */
    const hyd_pid_cfg *pid[HYD_AXES_MAX];
    double pid_xscale;
    int gain[HYD_SENS_MAXP];
} hyd_sens_opts;

typedef struct hyd_sens_result {
    double *data;        /* one row per output row of the run, width ncol * np:
                          * [row][col][par], d(stored column)/d(parameter) in the
                          * core's inch-lbf units (the parameter as hyd_param_load
                          * gives it: valve.bandwidth_hz in Hz, not tau) */
    size_t nrows;
    int width;
    double value[HYD_SENS_MAXP];   /* each parameter's value, core units */
    double pbar[HYD_SENS_MAXP];    /* its scale: |value|, or 1 at 0 (tolerances, steps) */
    long sens_rhs_evals;           /* model evaluations of the sensitivity RHS */
    long jumps;                    /* events and breakpoints whose jump was applied */
    long nondiff;                  /* events whose map changed mode under the
                                    * perturbation (one-sided or no jump used) */
} hyd_sens_result;

/* Whether field f of model m (one axis: hyd_sys_axis) may be a sensitivity parameter: a numeric field
 * (not an enum, not valve.order), not at a value where the schema says 0 is a
 * switch ("0 = none"), and whose perturbation keeps the state layout. 0, or -1
 * with the reason in err (size n), without the field's name. */
int hyd_sens_param_check(const hyd_model *m, const hyd_param_field *f, char *err, size_t n);

/* Runs the simulation into r (as hyd_simulate, which it does not call) and the
 * sensitivities into sr (both initialised here; free both, whatever it returns).
 * o->method must be BDF or Adams (not RK4 or ERK); a closed axis (o->ctl) must
 * run so->pid (the binding refuses the rest); the held output's sensitivity
 * jumps at each sample by the PID's law (docs/MODEL.md 12); o->linsol AUTO is the dense solver at any size (N identical
 * axes step as one there), BAND and SPARSE as cvode.c takes them (linsol.h).
 * With several axes, cmd and o->load are arrays of naxes inputs, as for
 * hyd_simulate, and the error norm and Jacobian are a run's with axes (linsol.h).
 * Returns r->status. */
int hyd_sensitivity(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                    const hyd_sens_opts *so, hyd_result *r, hyd_sens_result *sr);

void hyd_sens_result_free(hyd_sens_result *sr);

#endif
