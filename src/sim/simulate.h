/* simulate.h: the solver driver. Integrates a hyd_model with CVODE between
 * events and command breakpoints, samples the outputs at a fixed interval from
 * CVODE's interpolant, and reports statistics. Knows SUNDIALS, not Lua; never
 * prints: failures come back as a status and a message. */
#ifndef HYD_SIMULATE_H
#define HYD_SIMULATE_H

#include <stddef.h>
#include "../model/model.h"

/* The servovalve command. eval returns 0 and the value at t for a segment that
 * started at ts, or nonzero when it failed (its message is the caller's). */
typedef struct hyd_input {
    int (*eval)(void *ctx, double t, double ts, double *value);
    void *ctx;
} hyd_input;

enum hyd_method { HYD_METHOD_BDF = 0, HYD_METHOD_ADAMS = 1 };

typedef struct hyd_sim_opts {
    double t_end;          /* s, > 0 */
    double output_dt;      /* s, in (0, t_end] */
    int method;            /* enum hyd_method */
    double rtol;
    double atol[HYD_NSTATE];
    long max_steps;        /* over the whole run */
    long max_events;       /* guards against chattering between modes */
    double h0;             /* initial step at each restart; 0 = CVODE's choice */
    double hmax;           /* 0 = unlimited */
    int max_order;         /* 0 = the method's maximum */
    const double *breaks;  /* sorted times where the command has corners */
    size_t nbreaks;
} hyd_sim_opts;

typedef struct hyd_stats {
    long steps, rhs_evals, jac_evals, lin_rhs_evals, root_evals;
    long err_test_fails, conv_fails;
    long events, restarts;
} hyd_stats;

typedef struct hyd_result {
    double *data;          /* nrows x HYD_NCOL, row-major */
    size_t nrows, cap;
    hyd_stats stats;
    int status;            /* 0 finished; -1 failed (rows up to t_fail are kept) */
    int flag;              /* CVODE's return code when it failed, else 0 */
    double t_fail;
    char msg[512];
} hyd_result;

/* Fills default options: BDF, rtol 1e-6, per-state atol from physical scales. */
void hyd_sim_defaults(hyd_sim_opts *o);

/* Per-state absolute tolerances for a relative tolerance: rtol times the scale of
 * each state (1 for the spool, 1 in, 10 in/s, 1000 psi, 10 in^3). */
void hyd_sim_atol_for(double rtol, double *atol);

/* Runs the simulation into r (which it initialises). Returns r->status. */
int hyd_simulate(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                 hyd_result *r);

void hyd_result_free(hyd_result *r);

#endif
