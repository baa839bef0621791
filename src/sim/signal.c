/* signal.c: command signals as immutable, reference-counted expression trees.
 * One node type for every kind: a kind tag, up to two operand nodes and a
 * kind-specific array of parameters (a value, a time, later table knots), so a
 * new kind (pulse, sine, table, clamp, delay, ...) is one enum entry, one row
 * in `kinds`, one case in eval and in next_bp, without reshaping the node.
 * Plain C99 + libm. Evaluation never allocates. */
#include "signal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum kind { K_CONST, K_STEP, K_RAMP, K_ADD, K_SUB, K_MUL, K_NEG };

/* Printing precedence, as in Lua: additive < multiplicative < unary < atom. */
enum { P_ADD = 1, P_MUL = 2, P_UNARY = 3, P_ATOM = 4 };

static const struct {
    const char *name;   /* function name (leaves) or operator (composites) */
    int nargs;          /* operand nodes in arg[] */
    int np;             /* parameters in p[] */
    int prec;
} kinds[] = {
    /* K_CONST */ { "",     0, 1, P_ATOM },
    /* K_STEP  */ { "step", 0, 1, P_ATOM },
    /* K_RAMP  */ { "ramp", 0, 1, P_ATOM },
    /* K_ADD   */ { " + ",  2, 0, P_ADD },
    /* K_SUB   */ { " - ",  2, 0, P_ADD },
    /* K_MUL   */ { "*",    2, 0, P_MUL },
    /* K_NEG   */ { "-",    1, 0, P_UNARY },
};

struct hyd_signal {
    unsigned long refs;
    enum kind kind;
    hyd_signal *arg[2];   /* owned references; NULL past kinds[kind].nargs */
    double p[];           /* kinds[kind].np parameters */
};

static hyd_signal *node_new(enum kind k, hyd_signal *a, hyd_signal *b)
{
    size_t np = (size_t)kinds[k].np;
    hyd_signal *s = malloc(sizeof *s + np * sizeof s->p[0]);
    if (!s)
        return NULL;
    s->refs = 1;
    s->kind = k;
    s->arg[0] = a ? hyd_signal_retain(a) : NULL;
    s->arg[1] = b ? hyd_signal_retain(b) : NULL;
    return s;
}

static hyd_signal *leaf(enum kind k, double v)
{
    hyd_signal *s = node_new(k, NULL, NULL);
    if (s)
        s->p[0] = v;
    return s;
}

/* Leaves accept any double; a non-finite t0 simply has no breakpoint. The Lua
 * binding rejects non-finite numbers before they get here. */
hyd_signal *hyd_signal_const(double v) { return leaf(K_CONST, v); }
hyd_signal *hyd_signal_step(double t0) { return leaf(K_STEP, t0); }
hyd_signal *hyd_signal_ramp(double t0) { return leaf(K_RAMP, t0); }

/* A NULL operand (a failed constructor upstream) yields NULL. */
static hyd_signal *binary(enum kind k, hyd_signal *a, hyd_signal *b)
{
    return a && b ? node_new(k, a, b) : NULL;
}

hyd_signal *hyd_signal_add(hyd_signal *a, hyd_signal *b) { return binary(K_ADD, a, b); }
hyd_signal *hyd_signal_sub(hyd_signal *a, hyd_signal *b) { return binary(K_SUB, a, b); }
hyd_signal *hyd_signal_mul(hyd_signal *a, hyd_signal *b) { return binary(K_MUL, a, b); }
hyd_signal *hyd_signal_neg(hyd_signal *a) { return a ? node_new(K_NEG, a, NULL) : NULL; }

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

double hyd_signal_eval_seg(const hyd_signal *s, double t, double ts)
{
    switch (s->kind) {
    case K_CONST: return s->p[0];
    /* The discrete choice uses ts, the segment start: see signal.h. */
    case K_STEP: return ts >= s->p[0] ? 1.0 : 0.0;
    case K_RAMP: return ts >= s->p[0] ? t - s->p[0] : 0.0;
    case K_ADD:
        return hyd_signal_eval_seg(s->arg[0], t, ts) + hyd_signal_eval_seg(s->arg[1], t, ts);
    case K_SUB:
        return hyd_signal_eval_seg(s->arg[0], t, ts) - hyd_signal_eval_seg(s->arg[1], t, ts);
    case K_MUL:
        return hyd_signal_eval_seg(s->arg[0], t, ts) * hyd_signal_eval_seg(s->arg[1], t, ts);
    case K_NEG: return -hyd_signal_eval_seg(s->arg[0], t, ts);
    }
    return NAN;
}

double hyd_signal_eval(const hyd_signal *s, double t)
{
    return hyd_signal_eval_seg(s, t, t);
}

/* Lowers *best to the smallest breakpoint of s that is > after. Walking the
 * tree once per breakpoint needs no buffer (so it cannot fail) and dedupes for
 * free; the cost, leaves x breakpoints, is nothing for command signals. */
static void next_bp(const hyd_signal *s, double after, double *best)
{
    int i;
    switch (s->kind) {
    case K_STEP:
    case K_RAMP:
        if (s->p[0] > after && s->p[0] < *best)
            *best = s->p[0];
        return;
    case K_CONST:
    case K_ADD:
    case K_SUB:
    case K_MUL:
    case K_NEG:
        break;
    }
    for (i = 0; i < kinds[s->kind].nargs; i++)
        next_bp(s->arg[i], after, best);
}

int hyd_signal_next_breakpoint(const hyd_signal *s, double t, double *bp)
{
    double best = HUGE_VAL;
    next_bp(s, t, &best);
    if (!(best < HUGE_VAL))
        return 0;
    *bp = best;
    return 1;
}

size_t hyd_signal_breakpoints(const hyd_signal *s, double *out, size_t cap)
{
    size_t n = 0;
    double t = -HUGE_VAL, b;
    while (hyd_signal_next_breakpoint(s, t, &b)) {
        if (n < cap)
            out[n] = b;
        n++;
        t = b;
    }
    return n;
}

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

/* Shortest of %.15g..%.17g that reads back as v: 0.3 prints as 0.3. */
static void put_num(writer *w, double v)
{
    char tmp[32];
    int prec;
    if (isnan(v)) {
        put(w, "nan");
        return;
    }
    if (isinf(v)) {
        put(w, v > 0 ? "inf" : "-inf");
        return;
    }
    for (prec = 15; prec < 17; prec++) {
        snprintf(tmp, sizeof tmp, "%.*g", prec, v);
        if (strtod(tmp, NULL) == v)
            break;
    }
    if (prec == 17)
        snprintf(tmp, sizeof tmp, "%.17g", v);
    put(w, tmp);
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
    int prec = prec_of(s);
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
