/* explicit.h: what the explicit loops (rk4.c, erk.c) do with each step they
 * take: which switching functions crossed zero between the step's ends, and
 * where, located on the step's interpolant (dense output) as CVODE's
 * rootfinder does; the output samples inside the step and at a restart; the
 * failure's message; the Hermite interpolant both use. Internal to src/sim. */
#ifndef HYD_EXPLICIT_H
#define HYD_EXPLICIT_H

#include "drive.h"

/* A step's dense output: the state at t in [t0, t0 + h] into y (HYD_NSTATE
 * entries), from the loop's own data ctx; and the directions of the crossings
 * that count (hyd_model_root_dirs: the drive's rootdir, +1 rising, -1 falling,
 * 0 both). */
typedef struct hyd_dense {
    double t0, h;
    void (*at)(const void *ctx, double t, double *y);
    const void *ctx;
    const int *dir;
    /* the live switching functions (the drive's live, nlive: hyd_sys_live_roots),
     * in order: the others are 1 in every mode and state, they never cross */
    const int *live;
    int nlive;
} hyd_dense;

/* A step's dense output from its ends: the cubic Hermite of y0, f0 at t0 and
 * y1, f1 at t0 + h (rk4.c, erk.c's bs3: error O(h^4) as the step's), plus
 * th^2 (1-th)^2 r5 when r5 is not NULL (erk.c's dp5, DOPRI5's continuous
 * extension). n: the system's states (HYD_NSTATE is the table's). */
typedef struct hyd_hermite {
    double t0, h;
    const double *y0, *f0, *y1, *f1, *r5;
    int n;
} hyd_hermite;

/* A hyd_dense's at for ctx a hyd_hermite: the state at t into y. */
void hyd_hermite_at(const void *ctx, double t, double *y);

/* A function going from ga to gb crossed zero (in s->dir's direction); one
 * starting exactly at zero has no side yet: it is not crossed. */
int hyd_explicit_any(const hyd_dense *s, const double *ga, const double *gb);

/* Whether the step crossed (1) or not (0), given g at its ends: a function
 * exactly at zero where the step starts (e.g. XDOT = 0 just after a reversal)
 * first takes its side from the interpolant 1e-6 h inside the step (g0's
 * zeros are replaced there). -1 when the model failed. */
int hyd_explicit_cross(hyd_drive *d, const hyd_dense *s, double *g0, const double *g1);

/* Locates the first root in (t0, t0 + h] given g at both ends (CVODE's
 * cvRootfind: regula falsi on the component crossing first, the Illinois weight
 * against stalling, safeguards near the ends). Gives the time just past the
 * root in *troot, the state there in yr and each component's crossing in dir
 * (+1 up, -1 down, 0 none). 0, or -1 when the model failed. */
int hyd_explicit_locate(hyd_drive *d, const hyd_dense *s, const double *g0, const double *g1,
                     double *troot, double *yr, int *dir);

/* The output samples (*ks: the next of nsamp, hyd_sim_sample_count) of a step
 * ending at t1 with state y1, up
 * to tend (a root inside it, or t1), from its dense output; one at tend waits
 * when the step ends at a restart (an event or a stop time: at_restart) and is
 * taken after it, by hyd_explicit_restarted. 0, or -1 (out of memory). */
int hyd_explicit_samples(hyd_drive *d, const hyd_dense *s, double t1, const double *y1,
                         double tend, int at_restart, size_t nsamp, size_t *ks);

/* After the restart at t (state y, the event applied): its samples, and the
 * restart counted. 0, or -1. */
int hyd_explicit_restarted(hyd_drive *d, double t, const double *y, size_t nsamp,
                           size_t *ks);

/* A loop named name failed at t (its last accepted time): the run fails with
 * the model's cause where there is one (no gas), else the message already
 * there, else "<name> failed at t = ...". Returns -1. */
int hyd_explicit_fail(hyd_drive *d, double t, const char *name);

#endif
