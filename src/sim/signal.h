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

/* A signal as it stands in the segment that starts at ts (signal_seg.c; issue
 * 17: the tree walk was a twentieth of a BDF run of a ramp command): its
 * discrete choices made for ts and its constant parts folded, the rest a
 * postfix program of t - c, +, -, *, negation and, for the other kinds (sine,
 * table, clamp, rate limit ...), the subtree's walk. hyd_signal_seg_eval(g, t)
 * gives hyd_signal_eval_seg(s, t, ts)'s bits for every t: the same operations
 * in the same order. The caller's storage, no references held (keep s). */
#define HYD_SIGNAL_SEG_MAX 32
typedef struct hyd_signal_seg {
    int n;                 /* instructions; 0: the tree did not fit */
    double ts;
    struct {
        int op;
        double c;          /* the constant, the ramp's start, or the walk's delay */
        const hyd_signal *node;
    } code[HYD_SIGNAL_SEG_MAX];
} hyd_signal_seg;
/* Builds g for s from ts: 0, or -1 (g->n = 0) when s needs more than
 * HYD_SIGNAL_SEG_MAX instructions there. */
int hyd_signal_seg_make(const hyd_signal *s, double ts, hyd_signal_seg *g);
double hyd_signal_seg_eval(const hyd_signal_seg *g, double t);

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

/* The signal library (issue 3). Constructors return a new reference, or NULL
 * when out of memory or when an argument breaks the rule given beside it (the
 * Lua binding checks the rules first, to name the argument in its message).
 * Time arguments are finite. Every kind is 0 before its start unless noted. */

/* amp on [t0, t0 + width), 0 elsewhere; width > 0. */
hyd_signal *hyd_signal_pulse(double t0, double width, double amp);
/* amp*sin(2 pi f (t - t0) + phase) from t0 (phase in radians); f >= 0. */
hyd_signal *hyd_signal_sine(double amp, double freq_hz, double phase, double t0);
/* From t0: +amp for the first duty of each period 1/f, -amp for the rest;
 * f > 0, 0 < duty < 1. Breakpoints at every edge: infinitely many (periodic). */
hyd_signal *hyd_signal_square(double amp, double freq_hz, double duty, double t0);
/* amp*sin(phi(t - t0)) on [t0, t1), 0 elsewhere; the frequency sweeps from f0
 * at t0 to f1 at t1, linearly (log_sweep = 0; f0, f1 >= 0) or exponentially
 * (log_sweep = 1; f0, f1 > 0). t1 > t0. */
hyd_signal *hyd_signal_chirp(double amp, double f0_hz, double f1_hz, double t0, double t1,
                             int log_sweep);
/* Piecewise linear through the knots (t[i], v[i]), held at the ends; n >= 1,
 * t non-decreasing (two equal times make a jump; the later knot holds from
 * that time). Copies the arrays. */
hyd_signal *hyd_signal_table(const double *t, const double *v, size_t n);
/* min(max(a, lo), hi); lo <= hi, either may be infinite, neither NaN. */
hyd_signal *hyd_signal_clamp(hyd_signal *a, double lo, double hi);
/* a(t - dt), dt >= 0: the whole signal, breakpoints included, dt later. */
hyd_signal *hyd_signal_delay(hyd_signal *a, double dt);
/* a with its slope limited to +-rate (rate > 0), starting at rest on a: the
 * exact solution of y' = rate*sign(a - y) (y' = a' while y = a and |a'| <=
 * rate), in closed form. a must be piecewise linear (see below). The
 * trajectory is computed here, over a's first HYD_SIGNAL_BP_LIMIT breakpoints
 * (beyond them, each evaluation walks on from there): the node stays
 * immutable, so evaluation is thread-safe like every other kind. */
hyd_signal *hyd_signal_rate_limit(hyd_signal *a, double rate);

/* 1 if s is piecewise linear between its breakpoints (no sine, chirp, or product
 * of two non-constant pieces): what rate_limit accepts. */
int hyd_signal_piecewise_linear(const hyd_signal *s);
/* 1 if s is constant between its breakpoints (steps, pulses, square waves and
 * sums or products of them): hyd_signal_eval_seg(s, t, ts) then depends on the
 * segment start ts alone. */
int hyd_signal_piecewise_constant(const hyd_signal *s);

/* Evaluation, breakpoints, printing and release recurse over the tree, so its
 * depth is bounded: a constructor whose result would be deeper than this
 * returns NULL (check hyd_signal_depth first to tell that from no memory). */
#define HYD_SIGNAL_MAX_DEPTH 5000
size_t hyd_signal_depth(const hyd_signal *s);   /* a leaf is 1 */

/* 1 if s has infinitely many breakpoints (it contains a square wave). */
int hyd_signal_periodic(const hyd_signal *s);

/* hyd_signal_breakpoints stops after this many for a periodic signal (the
 * count returned is then at most this); use _until for a run. Evaluation is
 * exact at every breakpoint, listed or not. */
#define HYD_SIGNAL_BP_LIMIT 100000

/* As hyd_signal_breakpoints, for the breakpoints b <= t_end only: finite for
 * every signal, but as many as a square wave has edges (the solver does not
 * list them: it asks hyd_signal_next_breakpoint as it goes). */
size_t hyd_signal_breakpoints_until(const hyd_signal *s, double t_end, double *out,
                                    size_t cap);

/* Before a run: an upper bound on the number of breakpoints in [t0, t1] (a
 * double: 1e300 Hz gives 2e300), from the tree alone, without walking them; and
 * in *spacing the shortest gap between two edges of a square wave with edges in
 * [t0, t1] (HUGE_VAL when there is none). What a solver checks against its step
 * budget and its time resolution before it stops at each breakpoint. */
double hyd_signal_breakpoint_bound(const hyd_signal *s, double t0, double t1, double *spacing);

#endif
