/* drive.h: the discrete side of a run, which the CVODE loop (cvode.c) and the
 * RK4 loop (rk4.c) share: the mode, the command or reference, the breakpoints
 * and controller samples still ahead (stop times), the output samples and
 * rows, and the run's message. Internal to src/sim: simulate.c (the public
 * dispatcher), cvode.c and rk4.c include it; it includes only the public
 * simulate.h, and the two loops never call each other. */
#ifndef HYD_DRIVE_H
#define HYD_DRIVE_H

#include <stddef.h>
#include <string.h>
#include "simulate.h"
#include "../model/axes.h"

/* One input of a run with several axes (axes.h): an axis's command or load
 * force, its next breakpoint and, for a piecewise-constant signal, its value
 * in the current segment. */
typedef struct hyd_drive_in {
    const hyd_input *in;   /* NULL, or an input with neither sig nor fn: 0 */
    double bnext;
    int is_const;
    double value;
} hyd_drive_in;

typedef struct hyd_drive {
    const hyd_model *m;
    const hyd_input *cmd;
    const hyd_sim_opts *o;
    hyd_result *r;
    hyd_mode mode[HYD_AXES_MAX];   /* one per axis (axes.h); a legacy model's is mode[0] */
    double ts;             /* start of the current segment (signal left limits) */
    double eps;            /* time tolerance: 1e-12 t_end */
    double bnext;          /* the next breakpoint after the segment's start, or
                            * HUGE_VAL: found one at a time (hyd_signal_next_breakpoint) */
    double lnext;          /* the same for the load force (o->load) */
    int in_const;          /* 1: the command/reference is a piecewise-constant
                            * signal, its value in this segment in_value (the
                            * model's every evaluation would walk its tree) */
    double in_value;
    double in_t;           /* a signal that is not: its value in_value at in_t,
                            * the last time asked (NAN: none in this segment) */
    hyd_signal_seg in_seg; /* and its program in this segment (n = 0: the tree's walk) */
    hyd_model mload;       /* with o->load: the run's copy of the model, whose fext
                            * the load force sets before each evaluation (d->m) */
    const hyd_model *meval;  /* what hyd_drive_eval evaluates: m, or a one-axis set's
                              * axis as a legacy model (hyd_sys_one_axis: the same
                              * bits), set at the start and at each restart */
    long kc;               /* next controller sample */
    double u;              /* closed loop: the output held since the last sample */
    void *cstate;          /* closed loop: the controller's per-run state */
    int rootdir[HYD_SYS_NROOT];  /* the directions of events in the current mode
                                  * (hyd_sys_root_dirs), set at each restart */
    int nroot;             /* hyd_sys_nroot */
    int nlive;             /* the live ones (hyd_sys_live_roots), which the CVODE */
    int live[HYD_SYS_NROOT];  /* loops give CVODE: their indices */
    /* Several axes (d->m->axes): axis k's command at ax_in[k], its load force at
     * ax_in[naxes + k]; cmd, bnext, lnext and in_const above serve a legacy
     * model alone. axload: the run's copy of the axes, whose fext the load
     * forces set (mload.axes points to it). */
    int naxes;
    hyd_drive_in ax_in[2 * HYD_AXES_MAX];
    hyd_axes *axload;
    int ax_fixed;          /* 1: every axis open, its command constant in this segment
                            * (or absent: 0) and no load forces: the commands ax_fixed_u */
    double ax_fixed_u[HYD_AXES_MAX];
    /* Several axes in closed loop (o->ctl: one controller per axis, update
     * NULL: that axis open loop): each one's next sample, held output, state. */
    long ax_kc[HYD_AXES_MAX];
    double ax_u[HYD_AXES_MAX];
    void *ax_cstate[HYD_AXES_MAX];
    int failed;            /* 1 the command/reference failed, 2 the controller */
    int no_gas;            /* a model evaluation since the last step found no gas */
    int gas_hits;          /* steps that met the end of the gas since gas_t */
    double gas_t;
    void *jac;             /* cvode.c's linear solver context (linsol.c): its Jacobians' */
} hyd_drive;

/* The run's message, printf-style (the one place that writes r->msg). */
void hyd_sim_setmsg(hyd_result *r, const char *fmt, ...);

/* CVODE's error handler for the CVODE-based loops (cvode.c, sens.c, session.c),
 * ud the run's hyd_result: CVODE's own words for a failure become the run's
 * message, which may then cite CVODE's flag (cvode_said). */
void hyd_sim_cvode_err(int code, const char *module, const char *function, char *msg,
                       void *ud);

/* Fails the run at t: status -1, the flag, t_fail and (when fmt is not NULL
 * and no message is there yet) the message. Returns -1. */
int hyd_sim_fail(hyd_result *r, int flag, double t, const char *fmt, ...);

/* Output samples: k * output_dt for k = 0, 1, ..., and t_end when it is off that grid. */
size_t hyd_sim_sample_count(const hyd_sim_opts *o);
double hyd_sim_sample_time(const hyd_sim_opts *o, size_t k, size_t nsamp);

/* Copies a system's switching functions (the explicit loops do at every step):
 * a one-axis system's HYD_NROOT at a constant size, which the compiler inlines. */
static inline void hyd_drive_gcopy(const hyd_drive *d, double *dst, const double *src)
{
    if (d->nroot == HYD_NROOT) memcpy(dst, src, sizeof(double) * HYD_NROOT);
    else memcpy(dst, src, sizeof(double) * (size_t)d->nroot);
}

/* The absolute tolerance of each entry of m's vector (hyd_sys_nstate of them):
 * o->atol_at's, else o->atol's by table state. */
void hyd_drive_atol(const hyd_model *m, const hyd_sim_opts *o, double *atol);

/* Sets up d, the initial state y and mode, runs the controller's first sample and
 * pushes the row at t = 0. hyd_drive_end must follow, whatever it returns. Each
 * hyd_drive_* returning int gives 0, or -1 with r->msg and r->t_fail set. */
int hyd_drive_begin(hyd_drive *d, const hyd_model *m, const hyd_input *cmd,
                    const hyd_sim_opts *o, hyd_result *r, double *y);
void hyd_drive_end(hyd_drive *d);

/* Where the segment from the current restart must end: the next breakpoint or
 * sample instant before t_end, or t_end. */
double hyd_drive_tstop(const hyd_drive *d);

/* The largest step the loops may take, s (0: no limit): solver.hmax, and for a
 * callback command (open loop) its max_step, by default the output interval. */
double hyd_drive_hmax(const hyd_drive *d);

/* The model's derivatives f and/or switching functions g at (t, y) with the
 * valve command of the current segment (either pointer may be NULL), in
 * SUNDIALS' convention: 0; > 0 (HYD_RHS_NO_GAS) the state has no accumulator
 * gas left, a shorter step may not; -1 the command failed (fatal). */
int hyd_drive_eval(hyd_drive *d, double t, const double *y, double *f, double *g);

/* The valve command u at t in the current segment, as hyd_drive_eval sees it
 * (and the load force into d->m's fext): for a loop that evaluates the model
 * itself (sens.c's perturbed models). u has naxes entries (one for a legacy
 * model). 0, or -1 (the input failed). */
int hyd_drive_input(hyd_drive *d, double t, double *u);

/* A closed loop's reference at t (axis `axis`'s; 0 for a one-axis model), as the
 * controller's sample there saw it (sens.c differentiates the sample). 0, or -1
 * (the input failed). */
int hyd_drive_reference(hyd_drive *d, double t, int axis, double *ref);

/* CVODE's switching functions: only the d->nlive live ones (d->live), whose
 * values hyd_drive_live_roots gives, in order, at (t, y) (hyd_drive_eval's
 * status); hyd_drive_live_dirs their event directions in the current mode, and
 * hyd_drive_full_dirs a root info of theirs (CVodeGetRootInfo) as the
 * system's, which hyd_drive_restart takes. */
int hyd_drive_live_roots(hyd_drive *d, double t, const double *y, double *g);
void hyd_drive_live_dirs(const hyd_drive *d, int *dir);
void hyd_drive_full_dirs(const hyd_drive *d, const int *live, int *dir);

/* A loop failed at t (its last accepted time): where the cause is the model's
 * (no gas left), the run's message says so, the same words for every method. */
void hyd_drive_failure(hyd_drive *d, double t);

/* A restart at t with state y: applies the event of the roots crossed in dir (or,
 * dir NULL, the refresh at a stop time), passes the breakpoints at t, and runs the
 * controller when a sample instant is due. */
int hyd_drive_restart(hyd_drive *d, double t, double *y, const int *dir);

/* Appends the output row at t. */
int hyd_drive_push(hyd_drive *d, double t, const double *y);

/* Called once per accepted step of either loop, at time t after `steps` steps
 * in all: the one place a loop learns it must stop (the step budget; the end
 * of the gas met on HYD_GAS_HITS steps within the time tolerance). */
#define HYD_GAS_HITS 50
int hyd_drive_poll(hyd_drive *d, double t, long steps);

/* Fault injection, for tests only: with hyd_sim_fault_at = n > 0, the n-th
 * allocation the driver makes (counted in hyd_sim_fault_n) fails as if out of
 * memory; hyd_sim_fault() says whether this one must. 0, as in every other
 * use, writes nothing: concurrent runs share nothing. */
extern long hyd_sim_fault_at, hyd_sim_fault_n;
int hyd_sim_fault(void);
/* cvode.c, while hyd_sim_fault_at > 0: the most vectors CVODE has cloned from
 * one run's pool, and the clones it made past the pool (which must not happen:
 * SUNDIALS uses those unchecked). */
extern long hyd_cvode_pool_peak, hyd_cvode_pool_misses;

/* The loops behind hyd_simulate: they fill r (initialised by the caller)
 * and return r->status. */
int hyd_cvode_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                  hyd_result *r);
int hyd_rk4_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                hyd_result *r);
int hyd_erk_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                hyd_result *r);
/* sens.c's loop (sens.h) is a fourth sibling: CVODES with forward sensitivities. */

#endif
