/* session.h: a stepping session: the model integrated by CVODE (BDF/Adams)
 * forward in steps the caller chooses, its inputs (each axis's valve command
 * and load force) held constant over each step, as a co-simulation master (an
 * FMI importer, src/fmu/fmi2.c) drives it. A system with several axes (axes.h)
 * runs through the hyd_sys_* maps, with cvode.c's vectors (the axes' error
 * norm, nvec.h) and linear solver (linsol.h), so N identical axes step as one. Within a step the events are located and
 * applied as in hyd_simulate (drive.c's machinery); each step ends exactly at
 * its end time (a CVODE stop time). Failures come back as -1 and a message; a
 * session that failed stays failed until reset. No globals: sessions are
 * independent, one per thread at a time. Knows SUNDIALS, not Lua. */
#ifndef HYD_SESSION_H
#define HYD_SESSION_H

#include <stddef.h>
#include "simulate.h"

typedef struct hyd_session hyd_session;

/* A session of model m (copied, its axes too) with the solver options of o
 * (method BDF or Adams, rtol, atol, atol_at, linsol ("auto" is dense: then N
 * identical axes step as one), max_steps and max_events per step, h0, hmax,
 * max_order; t_end, output_dt, ctl and load are ignored), started at t0 from
 * the listing's INITIAL state of each axis with the commands u0 and the load
 * forces f0 (hyd_sys_naxes(m) of each, NULL: all 0; lbf, + along +x; a motor's
 * load torque), which INITIAL balances. NULL with a message in err when out of
 * memory or when the start fails. */
hyd_session *hyd_session_new(const hyd_model *m, const hyd_sim_opts *o, double t0,
                             const double *u0, const double *f0, char *err, size_t n);
void hyd_session_free(hyd_session *s);   /* NULL is a no-op */

/* The inputs of axis k (0 .. hyd_session_naxes - 1) for the steps from now on
 * (held constant over each): 0, or -1 with the message for an axis out of range. */
int hyd_session_set_command(hyd_session *s, int k, double u);
int hyd_session_set_load(hyd_session *s, int k, double f);
double hyd_session_command(const hyd_session *s, int k);   /* 0 for k out of range */
double hyd_session_load(const hyd_session *s, int k);
int hyd_session_naxes(const hyd_session *s);

/* Replaces the model (a parameter changed between steps): the state stays, the
 * discrete state is made consistent with it at the next step's start, where
 * the integrator restarts. The model must have the same axes and states
 * (hyd_sys_nstate); -1 and the message otherwise. */
int hyd_session_set_model(hyd_session *s, const hyd_model *m);

/* Integrates from the session's time to t (>= it): 0, or -1 with the message
 * (the state stays at the last successful time, hyd_session_time). */
int hyd_session_advance(hyd_session *s, double t);

/* Back to the INITIAL state at t0 with the current inputs (the failure cleared). */
int hyd_session_reset(hyd_session *s, double t0);

double hyd_session_time(const hyd_session *s);
/* The output row at the session's time with its inputs: hyd_sys_stride(m)
 * values, as a run's stored row (axes.h: HYD_COL_* for one axis; with axes the
 * shared block, then axis k's at hyd_sys_col(m, k, col)). */
void hyd_session_outputs(hyd_session *s, double *row);
/* The message of the last failure ("" when none), and the counters so far. */
const char *hyd_session_message(const hyd_session *s);
const hyd_stats *hyd_session_stats(const hyd_session *s);

#endif
