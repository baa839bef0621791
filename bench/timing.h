/* bench/timing.h: what the C benchmarks share: a monotonic clock in seconds and
 * the comparison qsort takes for medians. */
#ifndef HYD_BENCH_TIMING_H
#define HYD_BENCH_TIMING_H

#include <time.h>

static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static inline int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#endif
