/* sens.h: forward sensitivities of a run (issue 16): d(column)/d(parameter)
 * for parameters of the schema (the user-facing fields: derived quantities are
 * recomputed for each perturbed value) and stored output columns, integrated
 * by CVODES beside the states, with the jump conditions at events (docs/MODEL.md
 * section 12). Open loop, BDF or Adams. Knows SUNDIALS, not Lua; never prints.
 * Implemented by sens.c, a sibling of cvode.c over drive.h. */
#ifndef HYD_SENS_H
#define HYD_SENS_H

#include <stddef.h>

#include "../model/schema.h"
#include "simulate.h"

#define HYD_SENS_MAXP 32   /* parameters of one run */

typedef struct hyd_sens_opts {
    int np;                                  /* 1 .. HYD_SENS_MAXP */
    const hyd_param_field *par[HYD_SENS_MAXP];
    int ncol;                                /* 1 .. HYD_NCOL */
    int col[HYD_NCOL];                       /* stored columns, HYD_COL_* */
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

/* Whether field f of model m may be a sensitivity parameter: a numeric field
 * (not an enum, not valve.order), not at a value where the schema says 0 is a
 * switch ("0 = none"), and whose perturbation keeps the state layout. 0, or -1
 * with the reason in err (size n), without the field's name. */
int hyd_sens_param_check(const hyd_model *m, const hyd_param_field *f, char *err, size_t n);

/* Runs the simulation into r (as hyd_simulate, which it does not call) and the
 * sensitivities into sr (both initialised here; free both, whatever it returns).
 * o->method must be BDF or Adams (not RK4 or ERK) and o->ctl NULL (the binding
 * refuses the rest).
 * Returns r->status. */
int hyd_sensitivity(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                    const hyd_sens_opts *so, hyd_result *r, hyd_sens_result *sr);

void hyd_sens_result_free(hyd_sens_result *sr);

#endif
