/* signal_node.h: the node of a signal tree, shared by the files that read
 * nodes: signal.c (construction, evaluation, breakpoints, printing) and
 * signal_seg.c (a segment's program). Not part of signal.h: outside these files
 * a signal is opaque. */
#ifndef HYD_SIGNAL_NODE_H
#define HYD_SIGNAL_NODE_H

#include "signal.h"

#include <stddef.h>

enum kind {
    K_CONST, K_STEP, K_RAMP, K_ADD, K_SUB, K_MUL, K_NEG,
    K_PULSE, K_SINE, K_SQUARE, K_CHIRP, K_TABLE, K_CLAMP, K_DELAY, K_RATE
};

/* Degree between breakpoints: what rate_limit and clamp's crossings need. */
enum { D_CONST = 0, D_LINEAR = 1, D_OTHER = 2 };

struct hyd_signal {
    unsigned long refs;
    enum kind kind;
    int deg;              /* D_CONST, D_LINEAR or D_OTHER */
    int periodic;         /* infinitely many breakpoints */
    size_t depth;         /* 1 for a leaf; at most HYD_SIGNAL_MAX_DEPTH */
    hyd_signal *arg[2];   /* owned references; NULL past kinds[kind].nargs */
    size_t np;            /* parameters in p[] */
    double p[];
};

/* ev(s, t, ts, off) of signal.c: s's value at t in the segment from ts, under
 * delays adding up to off (what a segment's program walks for the kinds it does
 * not compile). */
double hyd_signal_walk(const hyd_signal *s, double t, double ts, double off);

#endif
