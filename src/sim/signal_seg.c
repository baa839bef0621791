/* signal_seg.c: a signal's program in one solver segment (hyd_signal_seg,
 * declared in signal.h): the tree's discrete choices made for the segment's
 * start, its constants folded, the rest a short postfix program, so that the
 * right-hand side does not walk the tree at every evaluation. Same operations
 * in the same order as the walk (signal.c's ev), so the same bits. Plain C99 +
 * libm; never allocates. */
#include "signal_node.h"

#include <math.h>
#include <string.h>

/* The instructions: push c, push t - c, the binary operations on the top two,
 * the same with the constant c as right operand (x + c, x - c, x * c) or as
 * left one (c - x; c + x and c x are x + c and x c), negation, and the walk of
 * a subtree (c its delay). */
enum { S_CONST, S_TMINUS, S_ADD, S_SUB, S_MUL, S_ADDC, S_SUBC, S_MULC, S_RSUBC, S_NEG, S_WALK };

static int seg_put(hyd_signal_seg *g, int op, double c, const hyd_signal *node)
{
    if (g->n == HYD_SIGNAL_SEG_MAX) return -1;
    g->code[g->n].op = op;
    g->code[g->n].c = c;
    g->code[g->n].node = node;
    g->n++;
    return 0;
}

/* The operation op on the programs of its left operand (from code[a0]) and its
 * right one (from code[a1] to the end). Two constants fold into one, the
 * operation ev would do, done now; a constant operand becomes the
 * instruction's own, and one that gives x for every x (x - +0, x + -0, x 1,
 * 1 x: a step or ramp not yet started) is dropped. */
static int seg_binary(hyd_signal_seg *g, int op, int a0, int a1)
{
    const int lconst = a1 - a0 == 1 && g->code[a0].op == S_CONST;
    const int rconst = g->n - a1 == 1 && g->code[a1].op == S_CONST;
    if (lconst && rconst) {
        const double a = g->code[a0].c, b = g->code[a1].c;
        g->n--;
        g->code[a0].c = op == S_ADD ? a + b : op == S_SUB ? a - b : a * b;
        return 0;
    }
    if (rconst) {
        const double b = g->code[a1].c;
        if ((op == S_SUB && b == 0.0 && !signbit(b)) || (op == S_ADD && b == 0.0 && signbit(b))
            || (op == S_MUL && b == 1.0)) {
            g->n--;
            return 0;
        }
        g->code[a1].op = op == S_ADD ? S_ADDC : op == S_SUB ? S_SUBC : S_MULC;
        return 0;
    }
    if (lconst) {
        const double a = g->code[a0].c;
        memmove(&g->code[a0], &g->code[a1], (size_t)(g->n - a1) * sizeof g->code[0]);
        g->n--;
        if (op == S_MUL && a == 1.0) return 0;
        return seg_put(g, op == S_ADD ? S_ADDC : op == S_SUB ? S_RSUBC : S_MULC, a, NULL);
    }
    return seg_put(g, op, 0.0, NULL);
}

/* Appends s's program as ev(s, t, g->ts, off) would evaluate it. */
static int seg_emit(hyd_signal_seg *g, const hyd_signal *s, double off)
{
    const double *p = s->p, ts = g->ts;
    switch (s->kind) {
    case K_CONST: return seg_put(g, S_CONST, p[0], NULL);
    case K_STEP: return seg_put(g, S_CONST, ts >= p[0] + off ? 1.0 : 0.0, NULL);
    case K_RAMP:
        return ts >= p[0] + off ? seg_put(g, S_TMINUS, p[0] + off, NULL)
                                : seg_put(g, S_CONST, 0.0, NULL);
    case K_PULSE:
        return seg_put(g, S_CONST, ts >= p[0] + off && ts < p[3] + off ? p[2] : 0.0, NULL);
    case K_ADD: case K_SUB: case K_MUL: {
        const int a0 = g->n;
        int a1;
        if (seg_emit(g, s->arg[0], off)) return -1;
        a1 = g->n;
        if (seg_emit(g, s->arg[1], off)) return -1;
        return seg_binary(g, s->kind == K_ADD ? S_ADD : s->kind == K_SUB ? S_SUB : S_MUL, a0, a1);
    }
    case K_NEG:
        if (seg_emit(g, s->arg[0], off)) return -1;
        if (g->code[g->n - 1].op == S_CONST) {
            g->code[g->n - 1].c = -g->code[g->n - 1].c;
            return 0;
        }
        return seg_put(g, S_NEG, 0.0, NULL);
    case K_DELAY: return seg_emit(g, s->arg[0], off + p[0]);
    default: return seg_put(g, S_WALK, off, s);
    }
}

int hyd_signal_seg_make(const hyd_signal *s, double ts, hyd_signal_seg *g)
{
    g->n = 0;
    g->ts = ts;
    if (seg_emit(g, s, 0.0) == 0) return 0;
    g->n = 0;
    return -1;
}

double hyd_signal_seg_eval(const hyd_signal_seg *g, double t)
{
    double st[HYD_SIGNAL_SEG_MAX];
    int i, k = 0;
    for (i = 0; i < g->n; i++) {
        const double c = g->code[i].c;
        switch (g->code[i].op) {
        case S_CONST: st[k++] = c; break;
        case S_TMINUS: st[k++] = t - c; break;
        case S_ADD: k--; st[k - 1] = st[k - 1] + st[k]; break;
        case S_SUB: k--; st[k - 1] = st[k - 1] - st[k]; break;
        case S_MUL: k--; st[k - 1] = st[k - 1] * st[k]; break;
        case S_ADDC: st[k - 1] = st[k - 1] + c; break;
        case S_SUBC: st[k - 1] = st[k - 1] - c; break;
        case S_MULC: st[k - 1] = st[k - 1] * c; break;
        case S_RSUBC: st[k - 1] = c - st[k - 1]; break;
        case S_NEG: st[k - 1] = -st[k - 1]; break;
        default: st[k++] = hyd_signal_walk(g->code[i].node, t, g->ts, c); break;
        }
    }
    return st[0];
}
