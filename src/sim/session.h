/* session.h: a stepping session: the model integrated by CVODE (BDF/Adams)
 * forward in steps the caller chooses, its inputs (the valve command and the
 * load force) held constant over each step, as a co-simulation master (an FMI
 * importer, src/fmu/fmi2.c) drives it. Within a step the events are located and
 * applied as in hyd_simulate (drive.c's machinery); each step ends exactly at
 * its end time (a CVODE stop time). Failures come back as -1 and a message; a
 * session that failed stays failed until reset. No globals: sessions are
 * independent, one per thread at a time. Knows SUNDIALS, not Lua. */
#ifndef HYD_SESSION_H
#define HYD_SESSION_H

#include <stddef.h>
#include "simulate.h"

typedef struct hyd_session hyd_session;

/* A session of model m (copied) with the solver options of o (method BDF or
 * Adams, rtol, atol, max_steps and max_events per step, h0, hmax, max_order;
 * t_end, output_dt, ctl and load are ignored), started at t0 from the listing's
 * INITIAL state with the command u0 and the load force f0 (lbf, + along +x; a
 * motor's load torque), which INITIAL balances. NULL with a message in err when
 * out of memory or when the start fails. */
hyd_session *hyd_session_new(const hyd_model *m, const hyd_sim_opts *o, double t0,
                             double u0, double f0, char *err, size_t n);
void hyd_session_free(hyd_session *s);   /* NULL is a no-op */

/* The inputs for the steps from now on (held constant over each). */
void hyd_session_set_command(hyd_session *s, double u);
void hyd_session_set_load(hyd_session *s, double f);
double hyd_session_command(const hyd_session *s);
double hyd_session_load(const hyd_session *s);

/* Replaces the model (a parameter changed between steps): the state stays, the
 * discrete state is made consistent with it at the next step's start, where
 * the integrator restarts. The model must have the same states
 * (hyd_model_nstate); -1 and the message otherwise. */
int hyd_session_set_model(hyd_session *s, const hyd_model *m);

/* Integrates from the session's time to t (>= it): 0, or -1 with the message
 * (the state stays at the last successful time, hyd_session_time). */
int hyd_session_advance(hyd_session *s, double t);

/* Back to the INITIAL state at t0 with the current inputs (the failure cleared). */
int hyd_session_reset(hyd_session *s, double t0);

double hyd_session_time(const hyd_session *s);
/* The output row (HYD_COL_*, columns.h) at the session's time with its inputs. */
void hyd_session_outputs(hyd_session *s, double row[HYD_NCOL]);
/* The message of the last failure ("" when none), and the counters so far. */
const char *hyd_session_message(const hyd_session *s);
const hyd_stats *hyd_session_stats(const hyd_session *s);

#endif
