/* signal.h: command signals as immutable expression trees, evaluated in C.
 * A signal answers two questions: its value at t, and where its corners are
 * (breakpoints), so the solver can stop there instead of stepping over them.
 * Plain C99 + libm; no Lua, no SUNDIALS. Nodes are reference counted and never
 * mutated after construction, so a tree may be shared by many runs. */
#ifndef HYD_SIGNAL_H
#define HYD_SIGNAL_H

#include <stddef.h>

typedef struct hyd_signal hyd_signal;

/* Constructors return a new reference (count 1), or NULL when out of memory.
 * Binary constructors retain their operands; the caller keeps its own refs. */
hyd_signal *hyd_signal_const(double v);
hyd_signal *hyd_signal_step(double t0);          /* ACSL STEP: 0 before t0, 1 from t0 */
hyd_signal *hyd_signal_ramp(double t0);          /* ACSL RAMP: 0 before t0, t - t0 after */
hyd_signal *hyd_signal_add(hyd_signal *a, hyd_signal *b);
hyd_signal *hyd_signal_sub(hyd_signal *a, hyd_signal *b);
hyd_signal *hyd_signal_mul(hyd_signal *a, hyd_signal *b);
hyd_signal *hyd_signal_neg(hyd_signal *a);

hyd_signal *hyd_signal_retain(hyd_signal *s);    /* returns s */
void hyd_signal_release(hyd_signal *s);          /* NULL is a no-op */

/* Value at t for a solver segment that started at ts (ts <= t). Within a segment
 * the discrete choice at each breakpoint b is made from ts, not t: a segment that
 * starts before b ends at b at the latest, so at t == b it still sees the left
 * limit. This keeps the right-hand side smooth up to and including a stop time. */
double hyd_signal_eval_seg(const hyd_signal *s, double t, double ts);

/* Plain value at t (ACSL semantics: STEP(t0) is 1 at t == t0). */
double hyd_signal_eval(const hyd_signal *s, double t);

/* Writes the sorted, de-duplicated breakpoints (times where the signal or its
 * slope may jump) into out[0..cap-1]; returns how many there are in all, which
 * may exceed cap (call again with a larger buffer). */
size_t hyd_signal_breakpoints(const hyd_signal *s, double *out, size_t cap);

/* Additions to the fixed interface above. */

/* The smallest breakpoint strictly after t: stores it in *bp and returns 1, or
 * returns 0 when there is none. Allocates nothing. */
int hyd_signal_next_breakpoint(const hyd_signal *s, double t, double *bp);

/* Writes the signal as a readable expression, e.g. "0.3*(step(0.2) - step(0.7))",
 * that reads back as Lua. snprintf-style: at most cap - 1 characters and a NUL
 * (when cap > 0); returns the full length, which may be >= cap. */
size_t hyd_signal_format(const hyd_signal *s, char *buf, size_t cap);

#endif
