/* events.h: the C tests' event log (sim opts' on_event): each event's time, the
 * roots crossed with their directions and the mode after it, and the
 * comparison of two runs' sequences. Header-only, as check.h; test_erk.c and
 * test_events.c hold methods to BDF's sequence with it. */
#ifndef HYD_TEST_EVENTS_H
#define HYD_TEST_EVENTS_H

#include <math.h>
#include <string.h>

#include "model/model.h"
#include "sim/simulate.h"

#define MAXEV 64

typedef struct event {
    double t;
    int dir[HYD_NROOT];
    hyd_mode mode;
} event;

typedef struct evlog {
    int n;
    event ev[MAXEV];
} evlog;

/* An on_event callback; ctx an evlog (n counts past MAXEV too). */
static inline void log_event(void *ctx, double t, const int *dir, const hyd_mode *mode,
                             const double *y)
{
    evlog *l = ctx;
    (void)y;
    if (l->n < MAXEV) {
        l->ev[l->n].t = t;
        memcpy(l->ev[l->n].dir, dir, sizeof l->ev[0].dir);
        l->ev[l->n].mode = *mode;
    }
    l->n++;
}

static inline int same_mode(const hyd_mode *a, const hyd_mode *b)
{
    int k;
    for (k = 0; k < HYD_NLIM; k++)
        if (a->hold[k] != b->hold[k]) return 0;
    return a->stuck == b->stuck && a->stop == b->stop && a->region == b->region &&
           a->fasf == b->fasf && a->rate == b->rate;
}

/* The first n events of a and b agree (the roots and their directions, the
 * mode after, times within dt); returns the first that does not, or n. */
static inline int agree(const evlog *a, const evlog *b, int n, double dt)
{
    int i;
    for (i = 0; i < n && i < a->n && i < b->n && i < MAXEV; i++)
        if (memcmp(a->ev[i].dir, b->ev[i].dir, sizeof a->ev[i].dir) != 0 ||
            !same_mode(&a->ev[i].mode, &b->ev[i].mode) || fabs(a->ev[i].t - b->ev[i].t) > dt)
            return i;
    return i;
}

#endif
