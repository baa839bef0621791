/* signal.c: command signals as immutable, reference-counted expression trees.
 * One node type for every kind (signal_node.h): a kind tag, up to two operand
 * nodes and a kind-specific array of parameters (a value, a time, table knots),
 * so a new kind is one enum entry, one row in `kinds`, one case in eval, slope,
 * next_bp and the printer, without reshaping the node.
 *
 * Every internal walk carries `off`, the sum of the delays above the node: a
 * leaf compares ts with its own time plus off, and reports that same sum as
 * its breakpoint, so a delayed step is seen exactly at the stop time the
 * solver was given (computing ts - dt instead could round to just before it).
 *
 * Nodes are never written after construction (rate_limit computes its whole
 * trajectory up front), so one tree may be evaluated by several threads.
 * Plain C99 + libm. Evaluation never allocates. */
#include "signal_node.h"
#include "../model/numtext.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Printing precedence, as in Lua: additive < multiplicative < unary < number <
 * call. A method call (x:clamp(...)) needs a call or a parenthesised receiver. */
enum { P_ADD = 1, P_MUL = 2, P_UNARY = 3, P_ATOM = 4, P_CALL = 5 };

static const struct {
    const char *name;   /* function name (leaves, methods) or operator (composites) */
    int nargs;          /* operand nodes in arg[] */
    int np;             /* parameters in p[]; -1: variable (table) */
    int prec;
} kinds[] = {
    /* K_CONST  */ { "",           0, 1, P_ATOM },
    /* K_STEP   */ { "step",       0, 1, P_CALL },
    /* K_RAMP   */ { "ramp",       0, 1, P_CALL },
    /* K_ADD    */ { " + ",        2, 0, P_ADD },
    /* K_SUB    */ { " - ",        2, 0, P_ADD },
    /* K_MUL    */ { "*",          2, 0, P_MUL },
    /* K_NEG    */ { "-",          1, 0, P_UNARY },
    /* K_PULSE  */ { "pulse",      0, 4, P_CALL },   /* t0 width amp t1 */
    /* K_SINE   */ { "sine",       0, 4, P_CALL },   /* amp f phase t0 */
    /* K_SQUARE */ { "square",     0, 5, P_CALL },   /* amp f duty t0 period */
    /* K_CHIRP  */ { "chirp",      0, 6, P_CALL },   /* amp f0 f1 t0 t1 log */
    /* K_TABLE  */ { "table",      0, -1, P_CALL },  /* t0 v0 t1 v1 ... */
    /* K_CLAMP  */ { "clamp",      1, 2, P_CALL },   /* lo hi */
    /* K_DELAY  */ { "delay",      1, 1, P_CALL },   /* dt */
    /* K_RATE   */ { "rate_limit", 1, -1, P_CALL },  /* see RT_* */
};


/* K_RATE's parameters: the limiter's trajectory, computed once at construction
 * (nodes stay immutable, so a tree may be evaluated from several threads at
 * once, as sweeps do): RT_N pieces (t, y, slope) from p[RT_K] on, y(t) = y +
 * slope (t - t) up to the next piece's t, RT_Y0 before the first. When the input
 * had more than HYD_SIGNAL_BP_LIMIT breakpoints (a square wave), RT_DONE is 0
 * and the pieces end at RT_PB, where the limiter is at RT_YB: past that point
 * it is walked on from there at each evaluation (correct, and slower). */
enum { RT_RATE, RT_N, RT_DONE, RT_PB, RT_YB, RT_Y0, RT_K };

static int max_i(int a, int b) { return a > b ? a : b; }

static hyd_signal *node_new(enum kind k, hyd_signal *a, hyd_signal *b, size_t np)
{
    size_t depth = 1 + (a ? a->depth : 0);
    hyd_signal *s;
    if (b && b->depth >= depth)
        depth = b->depth + 1;
    if (depth > HYD_SIGNAL_MAX_DEPTH)
        return NULL;
    s = malloc(sizeof *s + np * sizeof s->p[0]);
    if (!s)
        return NULL;
    s->depth = depth;
    s->refs = 1;
    s->kind = k;
    s->deg = D_CONST;
    s->periodic = 0;
    s->arg[0] = a ? hyd_signal_retain(a) : NULL;
    s->arg[1] = b ? hyd_signal_retain(b) : NULL;
    s->np = np;
    if (a) {
        s->deg = a->deg;
        s->periodic = a->periodic;
    }
    if (b) {
        s->deg = max_i(s->deg, b->deg);
        s->periodic |= b->periodic;
    }
    return s;
}

static hyd_signal *leaf(enum kind k, int deg, const double *p)
{
    hyd_signal *s = node_new(k, NULL, NULL, (size_t)kinds[k].np);
    if (s) {
        memcpy(s->p, p, s->np * sizeof p[0]);
        s->deg = deg;
    }
    return s;
}

/* Leaves accept any double; a non-finite t0 simply has no breakpoint. The Lua
 * binding rejects non-finite numbers before they get here. */
hyd_signal *hyd_signal_const(double v) { return leaf(K_CONST, D_CONST, &v); }
hyd_signal *hyd_signal_step(double t0) { return leaf(K_STEP, D_CONST, &t0); }
hyd_signal *hyd_signal_ramp(double t0) { return leaf(K_RAMP, D_LINEAR, &t0); }

/* A NULL operand (a failed constructor upstream) yields NULL. */
static hyd_signal *binary(enum kind k, hyd_signal *a, hyd_signal *b)
{
    return a && b ? node_new(k, a, b, 0) : NULL;
}

hyd_signal *hyd_signal_add(hyd_signal *a, hyd_signal *b) { return binary(K_ADD, a, b); }
hyd_signal *hyd_signal_sub(hyd_signal *a, hyd_signal *b) { return binary(K_SUB, a, b); }
hyd_signal *hyd_signal_neg(hyd_signal *a) { return a ? node_new(K_NEG, a, NULL, 0) : NULL; }

hyd_signal *hyd_signal_mul(hyd_signal *a, hyd_signal *b)
{
    hyd_signal *s = binary(K_MUL, a, b);
    if (s)   /* degrees add: ramp*ramp is quadratic */
        s->deg = a->deg + b->deg > D_OTHER ? D_OTHER : a->deg + b->deg;
    return s;
}

hyd_signal *hyd_signal_pulse(double t0, double width, double amp)
{
    double p[4];
    if (!(width > 0))
        return NULL;
    p[0] = t0, p[1] = width, p[2] = amp, p[3] = t0 + width;
    return leaf(K_PULSE, D_CONST, p);
}

hyd_signal *hyd_signal_sine(double amp, double freq_hz, double phase, double t0)
{
    double p[4];
    if (!(freq_hz >= 0))
        return NULL;
    p[0] = amp, p[1] = freq_hz, p[2] = phase, p[3] = t0;
    return leaf(K_SINE, D_OTHER, p);
}

hyd_signal *hyd_signal_square(double amp, double freq_hz, double duty, double t0)
{
    double p[5];
    hyd_signal *s;
    if (!(freq_hz > 0 && isfinite(freq_hz) && duty > 0 && duty < 1))
        return NULL;
    p[0] = amp, p[1] = freq_hz, p[2] = duty, p[3] = t0, p[4] = 1.0 / freq_hz;
    s = leaf(K_SQUARE, D_CONST, p);
    if (s)
        s->periodic = isfinite(t0);
    return s;
}

hyd_signal *hyd_signal_chirp(double amp, double f0_hz, double f1_hz, double t0, double t1,
                             int log_sweep)
{
    double p[6];
    if (!(t1 > t0 && f0_hz >= 0 && f1_hz >= 0) || (log_sweep && !(f0_hz > 0 && f1_hz > 0)))
        return NULL;
    p[0] = amp, p[1] = f0_hz, p[2] = f1_hz, p[3] = t0, p[4] = t1, p[5] = log_sweep ? 1 : 0;
    return leaf(K_CHIRP, D_OTHER, p);
}

hyd_signal *hyd_signal_table(const double *t, const double *v, size_t n)
{
    hyd_signal *s;
    size_t i;
    if (n == 0 || n > ((size_t)-1 - sizeof *s) / (2 * sizeof s->p[0]))
        return NULL;
    for (i = 0; i < n; i++)
        if (!isfinite(t[i]) || !isfinite(v[i]) || (i > 0 && t[i] < t[i - 1]))
            return NULL;
    s = node_new(K_TABLE, NULL, NULL, 2 * n);
    if (!s)
        return NULL;
    for (i = 0; i < n; i++) {
        s->p[2 * i] = t[i];
        s->p[2 * i + 1] = v[i];
    }
    s->deg = D_LINEAR;
    return s;
}

hyd_signal *hyd_signal_clamp(hyd_signal *a, double lo, double hi)
{
    hyd_signal *s;
    if (!a || !(lo <= hi))
        return NULL;
    s = node_new(K_CLAMP, a, NULL, 2);
    if (s)
        s->p[0] = lo, s->p[1] = hi;
    return s;
}

hyd_signal *hyd_signal_delay(hyd_signal *a, double dt)
{
    hyd_signal *s;
    if (!a || !(dt >= 0 && isfinite(dt)))
        return NULL;
    s = node_new(K_DELAY, a, NULL, 1);
    if (s)
        s->p[0] = dt;
    return s;
}

static size_t rate_build(const hyd_signal *u, double r, double *p, double *k);

hyd_signal *hyd_signal_rate_limit(hyd_signal *a, double rate)
{
    hyd_signal *s;
    double info[RT_K];
    size_t n;
    if (!a || !(rate > 0 && isfinite(rate)) || a->deg > D_LINEAR)
        return NULL;
    n = rate_build(a, rate, info, NULL);   /* count the pieces, then fill them in */
    if (n > ((size_t)-1 - sizeof *s) / sizeof s->p[0] / 3 - RT_K)
        return NULL;
    s = node_new(K_RATE, a, NULL, RT_K + 3 * n);
    if (s) {
        rate_build(a, rate, s->p, s->p + RT_K);
        s->deg = D_LINEAR;
    }
    return s;
}

size_t hyd_signal_depth(const hyd_signal *s) { return s->depth; }
int hyd_signal_piecewise_linear(const hyd_signal *s) { return s->deg <= D_LINEAR; }
int hyd_signal_piecewise_constant(const hyd_signal *s) { return s->deg == D_CONST; }
int hyd_signal_periodic(const hyd_signal *s) { return s->periodic; }

hyd_signal *hyd_signal_retain(hyd_signal *s)
{
    if (s)
        s->refs++;
    return s;
}

void hyd_signal_release(hyd_signal *s)
{
    if (!s || --s->refs > 0)
        return;
    hyd_signal_release(s->arg[0]);
    hyd_signal_release(s->arg[1]);
    free(s);
}

/* --- the kinds' pieces ------------------------------------------------------ */

/* Square wave edges: edge 2m is t0 + m T (rising to +amp), edge 2m+1 is
 * t0 + (m + duty) T. Computed from j every time, never accumulated, so the
 * same edge is the same double in eval and in next_bp. */
static double sq_edge(const double *p, double j, double off)
{
    double m = floor(j / 2);
    return (p[3] + (m + (j - 2 * m) * p[2]) * p[4]) + off;
}

/* The last edge at or before ts (-1 if none): estimated, then corrected
 * against sq_edge itself so that rounding cannot disagree with it. */
static double sq_index(const double *p, double ts, double off)
{
    double x, m, j;
    int i;
    if (!(ts >= sq_edge(p, 0, off)))
        return -1;
    x = (ts - off - p[3]) / p[4];
    if (x > 4e15)
        x = 4e15;   /* beyond any run; keeps j exact */
    m = floor(x);
    j = 2 * m + (x - m >= p[2] ? 1 : 0);
    for (i = 0; i < 8 && sq_edge(p, j + 1, off) <= ts; i++)
        j++;
    for (i = 0; i < 8 && j > 0 && sq_edge(p, j, off) > ts; i++)
        j--;
    return j;
}

/* Table knots: the last index whose (shifted) time is <= ts, or -1. */
static long tb_index(const hyd_signal *s, double ts, double off)
{
    long lo = -1, hi = (long)(s->np / 2);   /* t[lo] <= ts < t[hi] */
    while (hi - lo > 1) {
        long mid = lo + (hi - lo) / 2;
        if (s->p[2 * mid] + off <= ts)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Chirp phase tau seconds after its start. */
static double chirp_phase(const double *p, double tau)
{
    double f0 = p[1], f1 = p[2], d = p[4] - p[3];
    if (p[5] == 0 || f0 == f1)
        return 2 * PI * (f0 * tau + (f1 - f0) * tau * tau / (2 * d));
    {
        double lk = log(f1 / f0);
        return 2 * PI * f0 * d * expm1(tau / d * lk) / lk;
    }
}

/* The rate limiter's output on the piece of it that contains target. */
typedef struct {
    double start, end;   /* [start, end): no breakpoint of y inside */
    double y0, slope;    /* y(t) = y0 + slope (t - start) */
} rate_piece;

static double ev(const hyd_signal *s, double t, double ts, double off);
static double slope(const hyd_signal *s, double ts, double off);
static void next_bp(const hyd_signal *s, double after, double *best, double off);

/* Differences this small count as the limiter having caught up: rounding of
 * two paths to the same value must not start a slew. */
static double rate_tol(double u) { return 1e-12 * (1 + fabs(u)); }

/* The limiter across one affine piece [pb, pe) of its input u, entered at y:
 * it tracks u (caught up and |u'| <= r) or slews at +-r toward it until it
 * catches up, so there are one or two sub-pieces. Writes them to out[] (start,
 * y, slope triples; out may be NULL) and returns how many; *y_end is y at pe
 * when pe is finite. */
static int rate_across(const hyd_signal *u, double r, double pb, double pe, double y,
                       double off, double *out, double *y_end)
{
    double u0 = ev(u, pb, pb, off), su = slope(u, pb, off), tau = pb;
    int m = 0;
    for (;;) {
        double uu = u0 + su * (tau - pb), gap = uu - y, sl, end = pe;
        if (fabs(gap) <= rate_tol(uu)) {
            y = uu;
            gap = 0;
        }
        if (gap == 0 && fabs(su) <= r) {
            sl = su;   /* tracking */
        } else {
            sl = (gap > 0 || (gap == 0 && su > 0)) ? r : -r;
            if (gap != 0 && (su - sl) * gap < 0) {
                double c = tau - gap / (su - sl);   /* catches up */
                if (c > tau && c < pe)
                    end = c;
            }
        }
        if (out) {
            out[3 * m] = tau;
            out[3 * m + 1] = y;
            out[3 * m + 2] = sl;
        }
        m++;
        if (end == pe) {
            if (pe < HUGE_VAL)
                *y_end = y + sl * (pe - tau);
            return m;
        }
        tau = end;
        y = u0 + su * (tau - pb);
    }
}

/* Walks the limiter from its input's first breakpoint (before it the input is
 * constant and y rests on it) across up to HYD_SIGNAL_BP_LIMIT pieces of the
 * input: sets p[RT_RATE..RT_Y0], writes the pieces to k (when not NULL) and
 * returns their number. The constructor calls it to count, then to fill. */
static size_t rate_build(const hyd_signal *u, double r, double *p, double *k)
{
    double first = HUGE_VAL, pb, y;
    size_t n = 0, count = 0;
    next_bp(u, -HUGE_VAL, &first, 0.0);
    p[RT_RATE] = r;
    p[RT_DONE] = 1;
    p[RT_PB] = p[RT_YB] = 0;
    p[RT_N] = 0;
    if (!(first < HUGE_VAL)) {
        p[RT_Y0] = ev(u, 0.0, 0.0, 0.0);   /* a constant input */
        return 0;
    }
    pb = first;
    y = p[RT_Y0] = ev(u, first, -HUGE_VAL, 0.0);   /* the left limit at first */
    for (;;) {
        double pe = HUGE_VAL;
        next_bp(u, pb, &pe, 0.0);
        n += (size_t)rate_across(u, r, pb, pe, y, 0.0, k ? k + 3 * n : NULL, &y);
        if (!(pe < HUGE_VAL))
            break;
        pb = pe;
        if (++count >= HYD_SIGNAL_BP_LIMIT) {
            p[RT_DONE] = 0;
            p[RT_PB] = pb;
            p[RT_YB] = y;
            break;
        }
    }
    p[RT_N] = (double)n;
    return n;
}

/* The piece of the limiter's output that contains ts, with every piece time
 * shifted by off (the output is continuous, so shifting its corners by a
 * rounded off cannot make a jump appear on the wrong side of a stop time). */
static void rate_find(const hyd_signal *s, double ts, double off, rate_piece *out)
{
    const double *p = s->p, *k = p + RT_K;
    long n = (long)p[RT_N], lo = -1, hi = n;   /* k[lo] <= ts < k[hi] */
    if (p[RT_DONE] == 0 && ts >= p[RT_PB] + off) {
        /* Past the precomputed pieces: walk on from the last one. */
        const hyd_signal *u = s->arg[0];
        double pb = HUGE_VAL, y = p[RT_YB], sub[6];
        /* the input's own breakpoint, as it is computed under off */
        next_bp(u, nextafter(nextafter(p[RT_PB] + off, -HUGE_VAL), -HUGE_VAL), &pb, off);
        if (!(pb < HUGE_VAL))
            pb = p[RT_PB] + off;
        for (;;) {
            double pe = HUGE_VAL, y_end = y;
            int m, i;
            next_bp(u, pb, &pe, off);
            m = rate_across(u, p[RT_RATE], pb, pe, y, off, sub, &y_end);
            if (ts < pe) {
                for (i = m - 1; i > 0 && sub[3 * i] > ts; i--)
                    ;
                out->start = sub[3 * i];
                out->y0 = sub[3 * i + 1];
                out->slope = sub[3 * i + 2];
                out->end = i + 1 < m ? sub[3 * i + 3] : pe;
                return;
            }
            pb = pe;
            y = y_end;
        }
    }
    while (hi - lo > 1) {
        long mid = lo + (hi - lo) / 2;
        if (k[3 * mid] + off <= ts)
            lo = mid;
        else
            hi = mid;
    }
    if (lo < 0) {
        out->start = -HUGE_VAL;
        out->y0 = p[RT_Y0];
        out->slope = 0;
        out->end = n > 0 ? k[0] + off : HUGE_VAL;
        return;
    }
    out->start = k[3 * lo] + off;
    out->y0 = k[3 * lo + 1];
    out->slope = k[3 * lo + 2];
    out->end = lo + 1 < n ? k[3 * lo + 3] + off : p[RT_DONE] != 0 ? HUGE_VAL : p[RT_PB] + off;
}

/* --- evaluation -------------------------------------------------------------- */

static double ev(const hyd_signal *s, double t, double ts, double off)
{
    const double *p = s->p;
    switch (s->kind) {
    case K_CONST: return p[0];
    /* The discrete choice uses ts, the segment start: see signal.h. */
    case K_STEP: return ts >= p[0] + off ? 1.0 : 0.0;
    case K_RAMP: return ts >= p[0] + off ? t - (p[0] + off) : 0.0;
    case K_ADD: return ev(s->arg[0], t, ts, off) + ev(s->arg[1], t, ts, off);
    case K_SUB: return ev(s->arg[0], t, ts, off) - ev(s->arg[1], t, ts, off);
    case K_MUL: return ev(s->arg[0], t, ts, off) * ev(s->arg[1], t, ts, off);
    case K_NEG: return -ev(s->arg[0], t, ts, off);
    case K_PULSE: return ts >= p[0] + off && ts < p[3] + off ? p[2] : 0.0;
    case K_SINE:
        return ts >= p[3] + off ? p[0] * sin(2 * PI * p[1] * (t - (p[3] + off)) + p[2]) : 0.0;
    case K_SQUARE: {
        double j = sq_index(p, ts, off);
        return j < 0 ? 0.0 : fmod(j, 2) == 0 ? p[0] : -p[0];
    }
    case K_CHIRP:
        return ts >= p[3] + off && ts < p[4] + off
                   ? p[0] * sin(chirp_phase(p, t - (p[3] + off))) : 0.0;
    case K_TABLE: {
        long i = tb_index(s, ts, off), n = (long)(s->np / 2);
        double t0, t1;
        if (i < 0)
            return p[1];
        if (i >= n - 1)
            return p[2 * n - 1];
        t0 = p[2 * i] + off;
        t1 = p[2 * i + 2] + off;
        return p[2 * i + 1] + (p[2 * i + 3] - p[2 * i + 1]) * ((t - t0) / (t1 - t0));
    }
    case K_CLAMP: {
        /* Continuous in t: a crossing inside a segment (a curved input) is a
         * corner, not a jump. */
        double v = ev(s->arg[0], t, ts, off);
        return v < p[0] ? p[0] : v > p[1] ? p[1] : v;
    }
    case K_DELAY: return ev(s->arg[0], t, ts, off + p[0]);
    case K_RATE: {
        rate_piece pc;
        rate_find(s, ts, off, &pc);
        return pc.slope == 0 ? pc.y0 : pc.y0 + pc.slope * (t - pc.start);
    }
    }
    return NAN;
}

/* The slope of a piecewise-linear signal on its piece that starts at ts. */
static double slope(const hyd_signal *s, double ts, double off)
{
    const double *p = s->p;
    switch (s->kind) {
    case K_RAMP: return ts >= p[0] + off ? 1.0 : 0.0;
    case K_ADD: return slope(s->arg[0], ts, off) + slope(s->arg[1], ts, off);
    case K_SUB: return slope(s->arg[0], ts, off) - slope(s->arg[1], ts, off);
    case K_NEG: return -slope(s->arg[0], ts, off);
    case K_MUL: {
        /* One factor is piecewise constant (the degree check), so this is exact. */
        double sa = slope(s->arg[0], ts, off), sb = slope(s->arg[1], ts, off);
        return (sa != 0 ? sa * ev(s->arg[1], ts, ts, off) : 0)
             + (sb != 0 ? sb * ev(s->arg[0], ts, ts, off) : 0);
    }
    case K_TABLE: {
        long i = tb_index(s, ts, off), n = (long)(s->np / 2);
        if (i < 0 || i >= n - 1)
            return 0.0;
        return (p[2 * i + 3] - p[2 * i + 1]) / ((p[2 * i + 2] + off) - (p[2 * i] + off));
    }
    case K_CLAMP: {
        double v = ev(s->arg[0], ts, ts, off), sv = slope(s->arg[0], ts, off);
        if (v < p[0] - rate_tol(p[0]) || (v <= p[0] + rate_tol(p[0]) && sv < 0))
            return 0.0;
        if (v > p[1] + rate_tol(p[1]) || (v >= p[1] - rate_tol(p[1]) && sv > 0))
            return 0.0;
        return sv;
    }
    case K_DELAY: return slope(s->arg[0], ts, off + p[0]);
    case K_RATE: {
        rate_piece pc;
        rate_find(s, ts, off, &pc);
        return pc.slope;
    }
    case K_CONST:
    case K_STEP:
    case K_PULSE:
    case K_SQUARE:
    case K_SINE:    /* not piecewise linear: never asked */
    case K_CHIRP:
        break;
    }
    return 0.0;
}

double hyd_signal_eval_seg(const hyd_signal *s, double t, double ts)
{
    return ev(s, t, ts, 0.0);
}

double hyd_signal_eval(const hyd_signal *s, double t)
{
    return ev(s, t, t, 0.0);
}

double hyd_signal_walk(const hyd_signal *s, double t, double ts, double off)
{
    return ev(s, t, ts, off);
}

/* --- breakpoints ------------------------------------------------------------- */

static void lower(double *best, double b, double after)
{
    if (b > after && b < *best)
        *best = b;
}

/* The first time after `after`, before `limit`, at which the piecewise-linear
 * a crosses lo or hi: where clamp's corners are. */
static double clamp_crossing(const hyd_signal *s, double after, double limit, double off)
{
    const hyd_signal *a = s->arg[0];
    double v, sv, c = HUGE_VAL, b;
    int i;
    if (!(after > -HUGE_VAL) || a->deg > D_LINEAR)
        return HUGE_VAL;   /* before any breakpoint the input is constant */
    v = ev(a, after, after, off);
    sv = slope(a, after, off);
    if (sv == 0)
        return HUGE_VAL;
    for (i = 0; i < 2; i++) {
        b = s->p[i];
        if (isfinite(b) && (b - v) / sv > 0) {
            double t = after + (b - v) / sv;
            if (t > after && t < c)
                c = t;
        }
    }
    return c < limit ? c : HUGE_VAL;
}

/* Lowers *best to the smallest breakpoint of s that is > after. Walking the
 * tree once per breakpoint needs no buffer (so it cannot fail) and dedupes for
 * free; the cost, leaves x breakpoints, is nothing for command signals. */
static void next_bp(const hyd_signal *s, double after, double *best, double off)
{
    const double *p = s->p;
    int i;
    switch (s->kind) {
    case K_STEP:
    case K_RAMP:
        lower(best, p[0] + off, after);
        return;
    case K_PULSE:
        lower(best, p[0] + off, after);
        lower(best, p[3] + off, after);
        return;
    case K_SINE:
        lower(best, p[3] + off, after);
        return;
    case K_CHIRP:
        lower(best, p[3] + off, after);
        lower(best, p[4] + off, after);
        return;
    case K_SQUARE: {
        double j = sq_index(p, after, off) + 1;
        if (!isfinite(p[3]))
            return;
        if (!(sq_edge(p, j, off) > after)) {
            /* Edges equal to `after` after rounding (a period below its ulp):
             * the first one past it by doubling, then bisection (sq_edge is
             * monotone in j), not one by one, which never ends at 1e300 Hz. */
            double lo = j, d = 1, hi;
            while (!(sq_edge(p, lo + d, off) > after) && d < 8e15)
                d *= 2;
            hi = lo + d;
            while (hi - lo > 1) {
                double mid = floor(lo + (hi - lo) / 2);
                if (sq_edge(p, mid, off) > after) hi = mid; else lo = mid;
            }
            j = hi;
        }
        lower(best, sq_edge(p, j, off), after);
        return;
    }
    case K_TABLE: {
        long i1 = tb_index(s, after, off) + 1;
        if (i1 < (long)(s->np / 2))
            lower(best, p[2 * i1] + off, after);
        return;
    }
    case K_DELAY:
        next_bp(s->arg[0], after, best, off + p[0]);
        return;
    case K_CLAMP: {
        double cb = HUGE_VAL;
        next_bp(s->arg[0], after, &cb, off);
        lower(best, cb, after);
        lower(best, clamp_crossing(s, after, cb, off), after);
        return;
    }
    case K_RATE: {
        rate_piece pc;
        rate_find(s, after, off, &pc);
        lower(best, pc.end, after);
        return;
    }
    case K_CONST:
    case K_ADD:
    case K_SUB:
    case K_MUL:
    case K_NEG:
        break;
    }
    for (i = 0; i < kinds[s->kind].nargs; i++)
        next_bp(s->arg[i], after, best, off);
}

int hyd_signal_next_breakpoint(const hyd_signal *s, double t, double *bp)
{
    double best = HUGE_VAL;
    next_bp(s, t, &best, 0.0);
    if (!(best < HUGE_VAL))
        return 0;
    *bp = best;
    return 1;
}

/* See signal.h. [t0, t1] is the window in the node's own time (a delay shifts it). */
static double bp_bound(const hyd_signal *s, double t0, double t1, double *spacing)
{
    const double *p = s->p;
    double n = 0;
    int i;
    switch (s->kind) {
    case K_CONST: return 0;
    case K_STEP: case K_RAMP: case K_SINE: return 1;
    case K_PULSE: case K_CHIRP: return 2;
    case K_TABLE: return (double)(s->np / 2);
    case K_SQUARE: {
        double from = p[3] > t0 ? p[3] : t0, gap;
        if (!(isfinite(p[3]) && p[3] <= t1))
            return 0;
        gap = (p[2] < 0.5 ? p[2] : 1 - p[2]) * p[4];
        if (gap < *spacing)
            *spacing = gap;
        return 2 * p[1] * (t1 - from) + 2;
    }
    case K_DELAY:
        return bp_bound(s->arg[0], t0 - p[0], t1 - p[0], spacing);
    case K_CLAMP:   /* a crossing of each bound per piece of the input at most */
    case K_RATE:    /* the start and the end of slewing per piece at most */
        n = bp_bound(s->arg[0], t0, t1, spacing);
        return 3 * n + 2;
    case K_ADD: case K_SUB: case K_MUL: case K_NEG:
        break;
    }
    for (i = 0; i < kinds[s->kind].nargs; i++)
        n += bp_bound(s->arg[i], t0, t1, spacing);
    return n;
}

double hyd_signal_breakpoint_bound(const hyd_signal *s, double t0, double t1, double *spacing)
{
    *spacing = HUGE_VAL;
    return bp_bound(s, t0, t1, spacing);
}

size_t hyd_signal_breakpoints_until(const hyd_signal *s, double t_end, double *out,
                                    size_t cap)
{
    size_t n = 0;
    double t = -HUGE_VAL, b;
    while (hyd_signal_next_breakpoint(s, t, &b) && b <= t_end) {
        if (n < cap)
            out[n] = b;
        n++;
        t = b;
    }
    return n;
}

size_t hyd_signal_breakpoints(const hyd_signal *s, double *out, size_t cap)
{
    size_t n = 0;
    double t = -HUGE_VAL, b;
    while ((!s->periodic || n < HYD_SIGNAL_BP_LIMIT) && hyd_signal_next_breakpoint(s, t, &b)) {
        if (n < cap)
            out[n] = b;
        n++;
        t = b;
    }
    return n;
}

/* --- printing ---------------------------------------------------------------- */

/* snprintf-style output into a bounded buffer, counting what did not fit. */
typedef struct {
    char *buf;
    size_t cap, len;
} writer;

static void put(writer *w, const char *str)
{
    size_t n = strlen(str);
    if (w->len < w->cap) {
        size_t room = w->cap - w->len;
        memcpy(w->buf + w->len, str, n < room ? n : room);
    }
    w->len += n;
}

/* The shortest decimal that reads back as v (numtext.h): 0.3 prints as 0.3. */
static void put_num(writer *w, double v)
{
    char tmp[HYD_NUMTEXT_SIZE];
    hyd_numtext(tmp, v);
    put(w, tmp);
}

/* `name = v` fields of a leaf's option table. */
static void put_fields(writer *w, const char *const *names, const double *v, int n)
{
    int i;
    put(w, "{");
    for (i = 0; i < n; i++) {
        if (i)
            put(w, ", ");
        put(w, names[i]);
        put(w, " = ");
        put_num(w, v[i]);
    }
}

static int prec_of(const hyd_signal *s)
{
    if (s->kind == K_CONST && signbit(s->p[0]))
        return P_UNARY;   /* "-2" binds like unary minus */
    return kinds[s->kind].prec;
}

/* Prints s, in parentheses if it binds looser than min. Operands on the right
 * of a binary operator need a strictly tighter binding, so the printed text
 * parses back (as Lua) to the same tree; "-" is never followed by "-". */
static void put_expr(writer *w, const hyd_signal *s, int min)
{
    static const char *const pulse_f[] = { "t0", "width", "amp" };
    static const char *const sine_f[] = { "amp", "freq_hz", "phase", "t0" };
    static const char *const square_f[] = { "amp", "freq_hz", "duty", "t0" };
    static const char *const chirp_f[] = { "amp", "f0_hz", "f1_hz", "t0", "t1" };
    int prec = prec_of(s);
    size_t i;
    if (prec < min)
        put(w, "(");
    switch (s->kind) {
    case K_CONST:
        put_num(w, s->p[0]);
        break;
    case K_STEP:
    case K_RAMP:
        put(w, kinds[s->kind].name);
        put(w, "(");
        put_num(w, s->p[0]);
        put(w, ")");
        break;
    case K_ADD:
    case K_SUB:
    case K_MUL:
        put_expr(w, s->arg[0], prec);
        put(w, kinds[s->kind].name);
        put_expr(w, s->arg[1], prec + 1);
        break;
    case K_NEG:
        put(w, "-");
        put_expr(w, s->arg[0], P_ATOM);
        break;
    case K_PULSE:
    case K_SINE:
    case K_SQUARE:
    case K_CHIRP:
        put(w, kinds[s->kind].name);
        if (s->kind == K_PULSE)
            put_fields(w, pulse_f, s->p, 3);
        else if (s->kind == K_SINE)
            put_fields(w, sine_f, s->p, 4);
        else if (s->kind == K_SQUARE)
            put_fields(w, square_f, s->p, 4);
        else {
            put_fields(w, chirp_f, s->p, 5);
            put(w, s->p[5] != 0 ? ", mode = \"log\"" : ", mode = \"linear\"");
        }
        put(w, "}");
        break;
    case K_TABLE:
        put(w, "table{");
        for (i = 0; i < s->np; i += 2) {
            put(w, i ? ", {" : "{");
            put_num(w, s->p[i]);
            put(w, ", ");
            put_num(w, s->p[i + 1]);
            put(w, "}");
        }
        put(w, "}");
        break;
    case K_CLAMP:
    case K_DELAY:
    case K_RATE:
        put_expr(w, s->arg[0], P_CALL);
        put(w, ":");
        put(w, kinds[s->kind].name);
        put(w, "(");
        if (s->kind == K_CLAMP) {   /* an infinite bound prints as nil: no bound */
            if (isinf(s->p[0])) put(w, "nil"); else put_num(w, s->p[0]);
            put(w, ", ");
            if (isinf(s->p[1])) put(w, "nil"); else put_num(w, s->p[1]);
        } else {
            put_num(w, s->p[0]);
        }
        put(w, ")");
        break;
    }
    if (prec < min)
        put(w, ")");
}

size_t hyd_signal_format(const hyd_signal *s, char *buf, size_t cap)
{
    writer w;
    w.buf = buf;
    w.cap = cap;
    w.len = 0;
    put_expr(&w, s, 0);
    if (cap > 0)
        buf[w.len < cap ? w.len : cap - 1] = '\0';
    return w.len;
}
