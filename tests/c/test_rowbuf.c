/* test_rowbuf.c: the run row buffers kept for the next run (src/sim/rowbuf.c):
 * a buffer handed back is the next run's when it fits (the smallest that does,
 * never one more than twice the size asked), small ones and what passes the
 * bound are freed, resizing keeps the rows, a run freed by hyd_result_free
 * hands its buffer to the next run of the same size, and the next run's rows
 * are its own. */
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "sim/rowbuf.h"
#include "sim/simulate.h"
#include "fixtures.h"

static void keep_and_reuse(void)
{
    const size_t big = 4 * HYD_ROWBUF_MIN;
    size_t bytes = 1;
    char *a, *b, *c, *d;
    hyd_rowbuf_drop();
    CHECK_INT(0, (long)hyd_rowbuf_kept(&bytes));
    CHECK_INT(0, (long)bytes);
    a = hyd_rowbuf_get(big);
    b = hyd_rowbuf_get(2 * big);
    CHECK(a && b);
    CHECK((uintptr_t)a % 16 == 0);
    memset(a, 1, big);
    hyd_rowbuf_put(a);
    hyd_rowbuf_put(b);
    CHECK_INT(2, (long)hyd_rowbuf_kept(&bytes));
    CHECK(bytes == 3 * big);
    c = hyd_rowbuf_get(big - 8);        /* the smallest that fits: a */
    CHECK(c == a);
    d = hyd_rowbuf_get(big / 2 + 8);    /* b is more than twice that: a new one */
    CHECK(d != b);
    CHECK_INT(1, (long)hyd_rowbuf_kept(NULL));
    hyd_rowbuf_put(c);
    hyd_rowbuf_put(d);
    hyd_rowbuf_drop();
    CHECK_INT(0, (long)hyd_rowbuf_kept(&bytes));
    CHECK_INT(0, (long)bytes);
}

static void limits(void)
{
    void *small = hyd_rowbuf_get(HYD_ROWBUF_MIN / 2), *p[HYD_ROWBUF_SLOTS + 1];
    size_t bytes, i;
    hyd_rowbuf_put(small);                        /* malloc's free lists do */
    CHECK_INT(0, (long)hyd_rowbuf_kept(NULL));
    for (i = 0; i < HYD_ROWBUF_SLOTS + 1; i++) p[i] = hyd_rowbuf_get(HYD_ROWBUF_MIN);
    for (i = 0; i < HYD_ROWBUF_SLOTS + 1; i++) hyd_rowbuf_put(p[i]);
    CHECK(hyd_rowbuf_kept(&bytes) <= HYD_ROWBUF_SLOTS);
    CHECK(bytes <= HYD_ROWBUF_KEEP);
    hyd_rowbuf_drop();
    /* past the bound in bytes: freed */
    p[0] = hyd_rowbuf_get(HYD_ROWBUF_KEEP + 16);
    CHECK(p[0] != NULL);
    hyd_rowbuf_put(p[0]);
    CHECK_INT(0, (long)hyd_rowbuf_kept(NULL));
    hyd_rowbuf_put(NULL);
}

static void resize_keeps_rows(void)
{
    double *p = hyd_rowbuf_resize(NULL, 1000 * sizeof(double)), *q;
    int i, same = 1;
    CHECK(p != NULL);
    for (i = 0; i < 1000; i++) p[i] = i + 0.5;
    q = hyd_rowbuf_resize(p, 100000 * sizeof(double));
    CHECK(q != NULL);
    for (i = 0; q && i < 1000; i++) same &= q[i] == i + 0.5;
    CHECK(same);
    hyd_rowbuf_put(q ? q : p);   /* 800 kB: kept */
    CHECK_INT(1, (long)hyd_rowbuf_kept(NULL));
    hyd_rowbuf_drop();
}

/* Two runs of case 1 with 1 ms output, the first freed before the second: the
 * second writes into the first's buffer, and its rows are those of a run into
 * a fresh one (here: the first's, bit for bit). */
static void runs_reuse(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    hyd_sim_opts o;
    hyd_result a, b;
    double *first, *copy;
    size_t n;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    hyd_sim_defaults(&o);
    hyd_rowbuf_drop();
    CHECK(hyd_simulate(&m, &in, &o, &a) == 0);
    n = a.nrows * HYD_NCOL;
    CHECK(n * sizeof(double) >= HYD_ROWBUF_MIN);   /* a buffer that is kept */
    first = a.data;
    copy = hyd_rowbuf_resize(NULL, n * sizeof(double));
    CHECK(copy != NULL);
    if (copy) memcpy(copy, a.data, n * sizeof(double));
    hyd_result_free(&a);
    CHECK(a.data == NULL && a.nrows == 0);
    CHECK_INT(1, (long)hyd_rowbuf_kept(NULL));
    CHECK(hyd_simulate(&m, &in, &o, &b) == 0);
    CHECK(b.data == first);
    CHECK_INT(0, (long)hyd_rowbuf_kept(NULL));
    CHECK(b.nrows * HYD_NCOL == n);
    CHECK(copy && memcmp(copy, b.data, n * sizeof(double)) == 0);
    hyd_result_free(&b);
    hyd_rowbuf_put(copy);
    hyd_rowbuf_drop();
    hyd_signal_release(cmd);
}

int main(void)
{
    keep_and_reuse();
    limits();
    resize_keeps_rows();
    runs_reuse();
    return check_summary();
}
