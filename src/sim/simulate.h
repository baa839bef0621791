/* simulate.h: the solver driver's public interface. Integrates a hyd_model with
 * CVODE (BDF/Adams), fixed-step RK4 or an adaptive embedded Runge-Kutta pair
 * (erk) between events, command breakpoints and
 * (closed loop) the controller's sample instants, samples the outputs at a fixed
 * interval from the method's interpolant, and reports statistics. Knows
 * SUNDIALS, not Lua; never prints: failures come back as a status and a message.
 * Implemented by simulate.c (dispatch), cvode.c, rk4.c and erk.c (the loops) and
 * drive.c (what the loops share, drive.h: internal to src/sim). */
#ifndef HYD_SIMULATE_H
#define HYD_SIMULATE_H

#include <stddef.h>
#include "../model/model.h"
#include "controller.h"
#include "interrupt.h"
#include "signal.h"

/* The servovalve command (open loop) or the position reference (closed loop):
 * either a C signal, which the driver evaluates per segment and asks for its
 * breakpoints one at a time (the next one after t), or a callback (a Lua
 * function: the binding's), which has no breakpoints but those its owner
 * declares, and whose steps are capped (a pulse between two steps would go
 * unseen). fn returns 0 and the value at t, or nonzero when it failed (its
 * message is the caller's). Shared read-only by the runs of a sweep. */
typedef struct hyd_input {
    const hyd_signal *sig;     /* a C signal; NULL for the callback */
    int (*fn)(void *ctx, double t, double *value);
    void *ctx;
    const double *breaks;      /* fn: declared breakpoints, sorted (NULL: none) */
    size_t nbreaks;
    double max_step;           /* fn: largest step, s; 0 = the output interval */
} hyd_input;

enum hyd_method { HYD_METHOD_BDF = 0, HYD_METHOD_ADAMS = 1, HYD_METHOD_RK4 = 2,
                  HYD_METHOD_ERK = 3, HYD_NMETHOD };
/* solver.method's names, indexed by enum hyd_method, NULL-terminated (simulate.c). */
extern const char *const hyd_method_names[HYD_NMETHOD + 1];

/* method "erk"'s embedded pairs (erk.c): Bogacki-Shampine 3(2), the default,
 * and Dormand-Prince 5(4); solver.pair's names, indexed by the enum,
 * NULL-terminated. */
enum hyd_erk_pair { HYD_ERK_BS3 = 0, HYD_ERK_DP5 = 1, HYD_NERK_PAIR };
extern const char *const hyd_erk_pair_names[HYD_NERK_PAIR + 1];

/* CVODE's linear solver for the Newton iteration (solver.linear_solver, linsol.c):
 * "dense", LU of the whole matrix, CVODE's difference-quotient Jacobian (one
 * right-hand side per state); "band" and "sparse", on the Jacobian's structure
 * (the model's, src/model/pattern.c), the Jacobian by coloured finite
 * differences (one right-hand side per colour), LU within the band of a
 * reordered state vector or KLU; "auto", dense below HYD_LINSOL_AUTO_MIN states
 * (every system of the paper: their runs stay bit for bit), sparse from there
 * (bench/linsol.c and callgrind measured the crossover, ~22 states). Names
 * indexed by the enum, NULL-terminated. */
enum hyd_linsol { HYD_LINSOL_AUTO = 0, HYD_LINSOL_DENSE, HYD_LINSOL_BAND, HYD_LINSOL_SPARSE,
                  HYD_NLINSOL };
extern const char *const hyd_linsol_names[HYD_NLINSOL + 1];
#define HYD_LINSOL_AUTO_MIN 24
/* The solver a request gives for n states: requested itself, or auto's choice. */
int hyd_linsol_pick(int requested, int n);

/* A model with several axes (axes.h) takes one input per axis: hyd_simulate's
 * cmd then points to hyd_sys_naxes(m) inputs, cmd[k] axis k's valve command (an
 * input with neither sig nor fn holds that valve at neutral, 0), and o->load is
 * NULL or points to naxes load forces likewise (neither sig nor fn: 0). o->ctl
 * is NULL (open loop) or points to naxes controllers: an entry with update
 * NULL leaves that axis open loop; the others close it, cmd[k] being that
 * axis's reference, each at its own rate, measuring its own axis (pacc the
 * shared supply's). xdata then holds each axis's ref and u (xstride). */
typedef struct hyd_sim_opts {
    double t_end;          /* s, > 0 */
    double output_dt;      /* s, in (0, t_end] */
    int method;            /* enum hyd_method */
    double rtol;
    double atol[HYD_NSTATE];   /* by table index (states.h): every axis's x alike */
    /* NULL, or one atol per entry of the system's vector (hyd_sys_nstate: a
     * multi-axis system's "<axis>.<state>" keys), used in place of atol */
    const double *atol_at;
    long max_steps;        /* over the whole run */
    long max_events;       /* guards against chattering between modes */
    double h0;             /* initial step at each restart; 0 = the method's choice */
    double hmax;           /* 0 = unlimited */
    int max_order;         /* 0 = the method's maximum */
    double dt;             /* RK4's step, s, in (0, t_end]; unused by CVODE */
    int pair;              /* method "erk": enum hyd_erk_pair */
    int linsol;            /* bdf/adams: enum hyd_linsol, 0 = auto */
    /* Closed loop: NULL for open loop. The input is then the reference; the valve
     * command is the controller's output, held between its sample instants, which
     * are stop times like the breakpoints. Read-only: the per-run state of the
     * controller lives in the driver, so runs may share it. */
    const hyd_controller *ctl;
    /* The external load force on the rod, lbf, + along +x (load.c): a signal or
     * a callback like the command, its breakpoints stop times too; NULL: none. */
    const hyd_input *load;
    /* Called at each event, after the mode and state were updated (dir: the roots
     * crossed, as hyd_model_event takes them), e.g. to log the event sequence;
     * NULL: none. It must not fail or keep the pointers. */
    void (*on_event)(void *ctx, double t, const int *dir, const hyd_mode *mode,
                     const double *y);
    void *event_ctx;
} hyd_sim_opts;

typedef struct hyd_stats {
    long steps, rhs_evals, jac_evals, lin_rhs_evals, root_evals;
    long err_test_fails, conv_fails;
    long events, restarts;
    long samples;          /* controller updates (closed loop) */
} hyd_stats;

typedef struct hyd_result {
    double *data;          /* nrows x stride, row-major */
    double *xdata;         /* closed loop: nrows x xstride (reference, controller
                            * output: HYD_XCOL_*, columns.h); NULL in open loop */
    int stride;            /* values per row of data: hyd_sys_stride (axes.h),
                            * HYD_NCOL for a single-axis (legacy) model */
    int xstride;           /* of xdata: HYD_NXCOL x naxes, axis k's at k HYD_NXCOL */
    int closed;            /* 1: a closed-loop run (xdata is kept) */
    size_t nrows, cap;
    hyd_stats stats;
    int status;            /* 0 finished; -1 failed (rows up to t_fail are kept);
                            * HYD_STATUS_INTERRUPTED (interrupt.h): stopped by
                            * the interrupt flag at t_fail, rows kept */
    int flag;              /* CVODE's return code when it failed, else 0 */
    double t_fail;
    int interrupted;       /* set by the loops' poll when the flag stopped them */
    int cvode_said;        /* 1: msg is CVODE's own words for its failure, and flag
                            * its return code; 0: the driver's or RK4's words (the
                            * binding then cites no CVODE flag) */
    char msg[512];
} hyd_result;

/* Fills default options: BDF, rtol 1e-6, per-state atol from physical scales. */
void hyd_sim_defaults(hyd_sim_opts *o);

/* Per-state absolute tolerances for a relative tolerance: rtol times the scale of
 * each state in the table of states (src/model/states.c). */
void hyd_sim_atol_for(double rtol, double *atol);

/* Runs the simulation into r (which it initialises). Returns r->status. */
int hyd_simulate(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                 hyd_result *r);

void hyd_result_free(hyd_result *r);

#endif
