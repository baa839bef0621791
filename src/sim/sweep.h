/* sweep.h: many runs of the solver driver on a pool of POSIX threads, each run
 * reduced to a few numbers (max, min, final value, ...) and its result freed.
 * Knows the driver (simulate.h), not Lua; never prints: progress goes to a
 * callback on the calling thread, failures into each job's status and message.
 *
 * Threads share the command (hyd_input) and the options read-only: a signal
 * tree is safe to evaluate from several threads at once; a callback (a Lua
 * function) is not: run those with workers = 1, which uses the calling thread
 * only. Each run creates its own CVODE instance and SUNContext inside
 * hyd_simulate, so runs share no solver state. Jobs are handed out in index
 * order, and each result lands in its own job, so the results do not depend on
 * the number of workers. */
#ifndef HYD_SWEEP_H
#define HYD_SWEEP_H

#include <stddef.h>
#include "simulate.h"
#include "interrupt.h"
#include "../model/axes.h"

/* What one output column of a sweep reduces a run to. */
enum hyd_reduce_op {
    HYD_RED_MAX,      /* largest sample (as run:max) */
    HYD_RED_MIN,      /* smallest sample (as run:min) */
    HYD_RED_ABSMAX,   /* largest |sample| */
    HYD_RED_PTP,      /* max - min (peak to peak) */
    HYD_RED_MEAN,     /* mean of the samples */
    HYD_RED_RMS,      /* sqrt(mean of squares) */
    HYD_RED_TMAX,     /* time of the largest sample (the first, as run:max) */
    HYD_RED_TMIN,     /* time of the smallest sample */
    HYD_RED_FINAL,    /* the last sample */
    HYD_RED_AT,       /* linear interpolation at time t0 (as run:at) */
    HYD_RED_STAT      /* a solver statistic (col is an enum hyd_stat) */
};

/* Solver statistics HYD_RED_STAT can report. */
enum hyd_stat {
    HYD_STAT_STEPS, HYD_STAT_RHS_EVALS, HYD_STAT_JAC_EVALS, HYD_STAT_ROOT_EVALS,
    HYD_STAT_ERR_TEST_FAILS, HYD_STAT_CONV_FAILS, HYD_STAT_EVENTS, HYD_STAT_RESTARTS,
    HYD_STAT_ROWS, HYD_NSTAT
};
extern const char *const hyd_stat_names[HYD_NSTAT];

/* hyd_reduction.col of a closed loop's xdata values: past any row of data. */
#define HYD_SWEEP_XCOL (HYD_NCOL * (1 + HYD_AXES_MAX))

typedef struct hyd_reduction {
    int op;           /* enum hyd_reduce_op */
    int col;          /* where the value sits in a stored row: its offset in data
                       * (HYD_COL_*; a system with axes: hyd_sys_col's), or
                       * HYD_SWEEP_XCOL + its offset in a closed loop's xdata
                       * (HYD_XCOL_*: columns.h); or enum hyd_stat for HYD_RED_STAT */
    double scale;     /* each sample counts as stored value x scale: the factor of
                       * the column as the run shows it (1, or its SI factor) */
    int window;       /* 1: only samples with t0 <= t <= t1 count */
    double t0, t1;    /* the window, or (HYD_RED_AT) the time in t0 */
} hyd_reduction;

/* One run of a sweep: its model in, its reductions and status out. */
typedef struct hyd_sweep_job {
    hyd_model m;
    int skip;         /* 1: not run (the caller already failed it) */
    int status;       /* 0 finished, -1 failed, HYD_STATUS_INTERRUPTED */
    int flag;         /* as hyd_result */
    int cvode_said;   /* as hyd_result */
    double t_fail;
    hyd_stats stats;
    size_t nrows;
    double *values;   /* nred values, filled when status == 0 (NaN: no sample) */
    /* This run's controller in place of opts->ctl (a study varying controller
     * gains gives each run its own), or NULL. */
    const hyd_controller *ctl;
    /* This run's per-entry tolerances in place of opts->atol_at (a study of sets
     * with axes: its own system's vector), or NULL. */
    const double *atol_at;
    /* With hyd_sweep.nkeep: nrows x nkeep samples of the kept columns, row-major,
     * malloc'd by the run (status 0 only); the caller frees it. */
    double *series;
    char msg[512];
} hyd_sweep_job;

typedef struct hyd_sweep {
    const hyd_input *cmd;         /* shared by all runs (see above) */
    const hyd_sim_opts *opts;     /* shared by all runs */
    const hyd_reduction *red;
    size_t nred;
    /* Columns kept whole, sample by sample (col and scale of each; op unused), for
     * a caller that needs trajectories (hyd.fit's residuals); 0 for none. */
    const hyd_reduction *keep;
    size_t nkeep;
    hyd_sweep_job *jobs;
    size_t njobs;
    int workers;                  /* threads; 1 = the calling thread only */
    /* Called on the calling thread about every interval seconds while runs go on
     * (and once at the end) with the jobs finished so far; NULL for none. */
    void (*progress)(void *ctx, size_t done, size_t total, double elapsed);
    void *progress_ctx;
    double interval;
    /* out */
    int workers_used;             /* threads that actually ran jobs */
    int interrupted;              /* 1: the interrupt flag (interrupt.h) stopped it:
                                   * jobs not run have HYD_STATUS_INTERRUPTED */
    double elapsed;               /* wall-clock seconds of hyd_sweep_run */
} hyd_sweep;

/* Reduces a finished run to out[0..nred-1]. A window with no sample gives NaN. */
void hyd_reduce(const hyd_result *r, const hyd_reduction *red, size_t nred, double *out);

/* Runs every job not skipped, on s->workers threads (fewer when fewer can be
 * started; the calling thread when none can, or when workers <= 1). Per-run
 * failures are in the jobs: a sweep as a whole cannot fail. */
void hyd_sweep_run(hyd_sweep *s);

/* Runs job j alone (on the calling thread), start to freed result: what each
 * worker does. Touches only j and what s shares read-only. */
void hyd_sweep_job_run(const hyd_sweep *s, hyd_sweep_job *j);

/* Wall-clock seconds on a monotonic clock (for rates). */
double hyd_sweep_clock(void);

#endif
