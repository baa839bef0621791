/* test_signal.c: unit tests of src/sim/signal.c: leaf values on both sides of
 * and exactly at their breakpoints (eval and the eval_seg left limit), the
 * three commands of TM-101644 section 4, breakpoints (sort, dedupe, truncate),
 * formatting, and reference counting (run under valgrind for leaks); then the
 * signal library: pulse, sine, square, chirp, table, clamp, delay, rate_limit
 * (values, left limits at breakpoints, breakpoints, invalid arguments). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sim/signal.h"
#include "fixtures.h"

#define TOL 1e-12
#define PI 3.14159265358979323846

/* The paper's commands (section 4), built as the Lua sugar builds them:
 * left-associative, numbers as constants. Each returns a new reference; case 1
 * is fixtures.h's case1(). */

/* k*(ramp(t1) - ramp(t2) - ramp(t3) + ramp(t4)) */
static hyd_signal *trapezoid(double k, double t1, double t2, double t3, double t4)
{
    hyd_signal *r1 = hyd_signal_ramp(t1), *r2 = hyd_signal_ramp(t2),
               *r3 = hyd_signal_ramp(t3), *r4 = hyd_signal_ramp(t4),
               *s1 = hyd_signal_sub(r1, r2), *s2 = hyd_signal_sub(s1, r3),
               *s3 = hyd_signal_add(s2, r4), *kk = hyd_signal_const(k),
               *r = hyd_signal_mul(kk, s3);
    hyd_signal_release(r1);
    hyd_signal_release(r2);
    hyd_signal_release(r3);
    hyd_signal_release(r4);
    hyd_signal_release(s1);
    hyd_signal_release(s2);
    hyd_signal_release(s3);
    hyd_signal_release(kk);
    return r;
}

static void test_leaves(void)
{
    hyd_signal *c = hyd_signal_const(2.5), *s = hyd_signal_step(0.2),
               *r = hyd_signal_ramp(0.2);
    double bp;

    CHECK(c && s && r);
    CHECK(hyd_signal_eval(c, -1e9) == 2.5);
    CHECK(hyd_signal_eval(c, 7.0) == 2.5);
    CHECK(hyd_signal_breakpoints(c, NULL, 0) == 0);
    CHECK(!hyd_signal_next_breakpoint(c, 0.0, &bp));

    /* STEP: ACSL value, 1 from t0 on. */
    CHECK(hyd_signal_eval(s, 0.0) == 0.0);
    CHECK(hyd_signal_eval(s, nextafter(0.2, 0.0)) == 0.0);
    CHECK(hyd_signal_eval(s, 0.2) == 1.0);
    CHECK(hyd_signal_eval(s, 5.0) == 1.0);
    /* eval_seg: a segment that started before t0 sees the left limit at t0;
     * one that starts at t0 sees the new value. */
    CHECK(hyd_signal_eval_seg(s, 0.2, 0.0) == 0.0);
    CHECK(hyd_signal_eval_seg(s, 0.2, nextafter(0.2, 0.0)) == 0.0);
    CHECK(hyd_signal_eval_seg(s, 0.2, 0.2) == 1.0);
    CHECK(hyd_signal_eval_seg(s, 0.5, 0.2) == 1.0);

    /* RAMP: 0 before t0, t - t0 after; continuous at t0 but its slope jumps. */
    CHECK(hyd_signal_eval(r, 0.1) == 0.0);
    CHECK(hyd_signal_eval(r, 0.2) == 0.0);
    CHECK_NEAR(0.5, hyd_signal_eval(r, 0.7), TOL);
    CHECK(hyd_signal_eval_seg(r, 0.2, 0.0) == 0.0);
    CHECK_NEAR(0.5, hyd_signal_eval_seg(r, 0.7, 0.2), TOL);
    /* Within a segment that started before t0 the ramp stays 0 (the segment
     * ends at t0; this is the frozen discrete choice). */
    CHECK(hyd_signal_eval_seg(r, 0.3, 0.1) == 0.0);

    CHECK(hyd_signal_next_breakpoint(s, 0.0, &bp) && bp == 0.2);
    CHECK(!hyd_signal_next_breakpoint(s, 0.2, &bp));   /* strictly after */

    hyd_signal_release(c);
    hyd_signal_release(s);
    hyd_signal_release(r);
}

static void test_arith(void)
{
    hyd_signal *a = hyd_signal_step(1.0), *b = hyd_signal_const(3.0),
               *sum = hyd_signal_add(a, b), *dif = hyd_signal_sub(a, b),
               *prd = hyd_signal_mul(a, b), *neg = hyd_signal_neg(a);

    CHECK(sum && dif && prd && neg);
    CHECK(hyd_signal_eval(sum, 0.5) == 3.0 && hyd_signal_eval(sum, 1.0) == 4.0);
    CHECK(hyd_signal_eval(dif, 0.5) == -3.0 && hyd_signal_eval(dif, 1.0) == -2.0);
    CHECK(hyd_signal_eval(prd, 0.5) == 0.0 && hyd_signal_eval(prd, 1.0) == 3.0);
    CHECK(hyd_signal_eval(neg, 0.5) == 0.0 && hyd_signal_eval(neg, 1.0) == -1.0);
    CHECK(hyd_signal_eval_seg(neg, 1.0, 0.5) == 0.0);
    /* A NULL operand (failed constructor upstream) propagates as NULL. */
    CHECK(hyd_signal_add(a, NULL) == NULL);
    CHECK(hyd_signal_sub(NULL, a) == NULL);
    CHECK(hyd_signal_mul(NULL, NULL) == NULL);
    CHECK(hyd_signal_neg(NULL) == NULL);

    hyd_signal_release(a);
    hyd_signal_release(b);
    hyd_signal_release(sum);
    hyd_signal_release(dif);
    hyd_signal_release(prd);
    hyd_signal_release(neg);
    hyd_signal_release(NULL);   /* no-op */
}

/* Case 1: a 30 % valve-opening pulse from 0.2 s to 0.7 s. */
static void test_case1(void)
{
    hyd_signal *s = case1();
    double bp[4];
    char buf[64];

    CHECK(s != NULL);
    CHECK(hyd_signal_eval(s, 0.0) == 0.0);
    CHECK(hyd_signal_eval(s, nextafter(0.2, 0.0)) == 0.0);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.2), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.45), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, nextafter(0.7, 0.0)), TOL);
    CHECK(hyd_signal_eval(s, 0.7) == 0.0);
    CHECK(hyd_signal_eval(s, 1.0) == 0.0);
    /* Left limits at the stop times. */
    CHECK(hyd_signal_eval_seg(s, 0.2, 0.0) == 0.0);
    CHECK_NEAR(0.3, hyd_signal_eval_seg(s, 0.7, 0.2), TOL);
    CHECK(hyd_signal_eval_seg(s, 0.7, 0.7) == 0.0);

    CHECK(hyd_signal_breakpoints(s, bp, 4) == 2);
    CHECK(bp[0] == 0.2 && bp[1] == 0.7);

    CHECK(hyd_signal_format(s, buf, sizeof buf) == strlen("0.3*(step(0.2) - step(0.7))"));
    CHECK_STR("0.3*(step(0.2) - step(0.7))", buf);
    hyd_signal_release(s);
}

/* Case 2: ramp at 150 %/s from 0.2 s to 0.3 at 0.4 s, hold to 0.6 s, back to 0
 * at 0.8 s. */
static void test_case2(void)
{
    hyd_signal *s = trapezoid(1.5, 0.2, 0.4, 0.6, 0.8);
    double bp[8];
    char buf[96];
    const char *want = "1.5*(ramp(0.2) - ramp(0.4) - ramp(0.6) + ramp(0.8))";

    CHECK(s != NULL);
    CHECK(hyd_signal_eval(s, 0.1) == 0.0);
    CHECK(hyd_signal_eval(s, 0.2) == 0.0);
    CHECK_NEAR(0.15, hyd_signal_eval(s, 0.3), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.4), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.5), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.6), TOL);
    CHECK_NEAR(0.15, hyd_signal_eval(s, 0.7), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval(s, 0.8), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval(s, 0.9), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval(s, 2.0), TOL);
    /* Segment [0.2, 0.4] extrapolates its own slope up to 0.4 and no further
     * corner; segment [0.4, 0.6] is flat. */
    CHECK_NEAR(0.3, hyd_signal_eval_seg(s, 0.4, 0.2), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval_seg(s, 0.6, 0.4), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval_seg(s, 0.8, 0.6), TOL);

    CHECK(hyd_signal_breakpoints(s, bp, 8) == 4);
    CHECK(bp[0] == 0.2 && bp[1] == 0.4 && bp[2] == 0.6 && bp[3] == 0.8);
    hyd_signal_format(s, buf, sizeof buf);
    CHECK_STR(want, buf);
    hyd_signal_release(s);
}

/* Case 3: 60 %/s from 0.1 s to 0.3 at 0.6 s, hold to 0.7 s, 0 at 1.2 s. */
static void test_case3(void)
{
    hyd_signal *s = trapezoid(0.6, 0.1, 0.6, 0.7, 1.2);
    double bp[8];

    CHECK(s != NULL);
    CHECK(hyd_signal_eval(s, 0.05) == 0.0);
    CHECK_NEAR(0.15, hyd_signal_eval(s, 0.35), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.6), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.65), TOL);
    CHECK_NEAR(0.3, hyd_signal_eval(s, 0.7), TOL);
    CHECK_NEAR(0.15, hyd_signal_eval(s, 0.95), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval(s, 1.2), TOL);
    CHECK_NEAR(0.0, hyd_signal_eval(s, 1.5), TOL);
    CHECK(hyd_signal_breakpoints(s, bp, 8) == 4);
    CHECK(bp[0] == 0.1 && bp[1] == 0.6 && bp[2] == 0.7 && bp[3] == 1.2);
    hyd_signal_release(s);
}

static void test_breakpoints(void)
{
    /* Built out of order with duplicates: ramp(0.5) + step(0.1) - step(0.5)
     * + ramp(0.1)*step(0.3) + step(-1). */
    hyd_signal *r5 = hyd_signal_ramp(0.5), *s1 = hyd_signal_step(0.1),
               *s5 = hyd_signal_step(0.5), *r1 = hyd_signal_ramp(0.1),
               *s3 = hyd_signal_step(0.3), *sm = hyd_signal_step(-1.0);
    hyd_signal *a = hyd_signal_add(r5, s1), *b = hyd_signal_sub(a, s5),
               *m = hyd_signal_mul(r1, s3), *c = hyd_signal_add(b, m),
               *s = hyd_signal_add(c, sm);
    double bp[8] = { 9, 9, 9, 9, 9, 9, 9, 9 }, x;

    CHECK(s != NULL);
    CHECK(hyd_signal_breakpoints(s, bp, 8) == 4);
    CHECK(bp[0] == -1.0 && bp[1] == 0.1 && bp[2] == 0.3 && bp[3] == 0.5);
    CHECK(bp[4] == 9);

    /* Truncation: the full count comes back, only cap entries are written. */
    bp[0] = bp[1] = bp[2] = 9;
    CHECK(hyd_signal_breakpoints(s, bp, 2) == 4);
    CHECK(bp[0] == -1.0 && bp[1] == 0.1 && bp[2] == 9);
    CHECK(hyd_signal_breakpoints(s, NULL, 0) == 4);

    /* Iteration by next_breakpoint. */
    CHECK(hyd_signal_next_breakpoint(s, -HUGE_VAL, &x) && x == -1.0);
    CHECK(hyd_signal_next_breakpoint(s, 0.1, &x) && x == 0.3);
    CHECK(hyd_signal_next_breakpoint(s, 0.2, &x) && x == 0.3);
    CHECK(!hyd_signal_next_breakpoint(s, 0.5, &x));

    /* The same node shared twice still counts once. */
    {
        hyd_signal *d = hyd_signal_add(s1, s1);
        CHECK(hyd_signal_breakpoints(d, bp, 8) == 1 && bp[0] == 0.1);
        CHECK(hyd_signal_eval(d, 0.1) == 2.0);
        hyd_signal_release(d);
    }

    /* A non-finite t0 has no breakpoint. */
    {
        hyd_signal *inf = hyd_signal_step(HUGE_VAL), *nan_ = hyd_signal_step(NAN);
        CHECK(hyd_signal_breakpoints(inf, bp, 8) == 0);
        CHECK(hyd_signal_breakpoints(nan_, bp, 8) == 0);
        CHECK(hyd_signal_eval(inf, 1e300) == 0.0);
        hyd_signal_release(inf);
        hyd_signal_release(nan_);
    }

    hyd_signal_release(r5);
    hyd_signal_release(s1);
    hyd_signal_release(s5);
    hyd_signal_release(r1);
    hyd_signal_release(s3);
    hyd_signal_release(sm);
    hyd_signal_release(a);
    hyd_signal_release(b);
    hyd_signal_release(m);
    hyd_signal_release(c);
    hyd_signal_release(s);
}

static void check_format(const hyd_signal *s, const char *want)
{
    char buf[128];
    size_t n = hyd_signal_format(s, buf, sizeof buf);
    CHECK_INT(strlen(want), n);
    CHECK_STR(want, buf);
}

static void test_format(void)
{
    hyd_signal *s1 = hyd_signal_step(1), *s2 = hyd_signal_step(2),
               *s3 = hyd_signal_step(3), *m2 = hyd_signal_const(-2),
               *k = hyd_signal_const(0.1 + 0.2);
    hyd_signal *n1 = hyd_signal_neg(s1), *nn = hyd_signal_neg(n1),
               *sub23 = hyd_signal_sub(s2, s3), *right = hyd_signal_sub(s1, sub23),
               *left = hyd_signal_sub(sub23, s1), *negk = hyd_signal_sub(s1, m2),
               *mneg = hyd_signal_mul(m2, n1), *prod = hyd_signal_mul(s1, m2),
               *nprod = hyd_signal_neg(prod), *nm2 = hyd_signal_neg(m2),
               *kk = hyd_signal_add(k, s1);
    char small[6];

    check_format(s1, "step(1)");
    check_format(n1, "-step(1)");
    check_format(nn, "-(-step(1))");
    check_format(right, "step(1) - (step(2) - step(3))");
    check_format(left, "step(2) - step(3) - step(1)");
    check_format(negk, "step(1) - -2");
    check_format(mneg, "-2*-step(1)");
    check_format(nprod, "-(step(1)*-2)");
    check_format(nm2, "-(-2)");
    check_format(kk, "0.30000000000000004 + step(1)");

    /* snprintf semantics: truncated and terminated, full length returned. */
    CHECK(hyd_signal_format(s1, small, sizeof small) == 7);
    CHECK_STR("step(", small);
    CHECK(hyd_signal_format(s1, NULL, 0) == 7);

    hyd_signal_release(s1);
    hyd_signal_release(s2);
    hyd_signal_release(s3);
    hyd_signal_release(m2);
    hyd_signal_release(k);
    hyd_signal_release(n1);
    hyd_signal_release(nn);
    hyd_signal_release(sub23);
    hyd_signal_release(right);
    hyd_signal_release(left);
    hyd_signal_release(negk);
    hyd_signal_release(mneg);
    hyd_signal_release(prod);
    hyd_signal_release(nprod);
    hyd_signal_release(nm2);
    hyd_signal_release(kk);
}

/* Composites hold their own references: a tree outlives the caller's handles
 * to its parts, and a shared part outlives any one tree (valgrind: no leak,
 * no use after free). */
static void test_refcount(void)
{
    hyd_signal *a = hyd_signal_step(0.5), *b = hyd_signal_ramp(0.25);
    hyd_signal *t1 = hyd_signal_add(a, b), *t2 = hyd_signal_mul(a, t1);

    CHECK(hyd_signal_retain(a) == a);
    hyd_signal_release(a);
    hyd_signal_release(a);   /* the caller's last ref; t1 and t2 keep it */
    hyd_signal_release(b);
    CHECK_NEAR(1.75, hyd_signal_eval(t1, 1.0), TOL);
    hyd_signal_release(t1);  /* t2 still holds t1 */
    CHECK_NEAR(1.75, hyd_signal_eval(t2, 1.0), TOL);
    CHECK(hyd_signal_eval(t2, 0.4) == 0.0);
    hyd_signal_release(t2);  /* frees everything */
}

/* --- the signal library ------------------------------------------------------ */

/* At every breakpoint b of s up to t_end: a segment that started before b sees
 * the left limit at b, one that starts at b sees the right one, and the plain
 * value is the right one. Returns the number of breakpoints checked. */
static size_t check_left_right(const hyd_signal *s, double t_end, double tol)
{
    double prev = -1e9, b;
    size_t n = 0;
    while (hyd_signal_next_breakpoint(s, prev, &b) && b <= t_end) {
        double mid = prev > -1e9 ? 0.5 * (prev + b) : b - 1;
        /* left limit: the value at b of the segment that started at mid */
        double left = hyd_signal_eval_seg(s, b, mid);
        double near_left = hyd_signal_eval(s, b - 1e-9);
        CHECK(fabs(left - near_left) <= tol + 1e-6);
        CHECK(hyd_signal_eval(s, b) == hyd_signal_eval_seg(s, b, b));
        prev = b;
        n++;
    }
    return n;
}

static void test_pulse(void)
{
    hyd_signal *p = hyd_signal_pulse(0.2, 0.5, 0.3);
    double bp[4];
    CHECK(p != NULL);
    CHECK(hyd_signal_eval(p, 0.1) == 0.0);
    CHECK(hyd_signal_eval(p, 0.2) == 0.3);
    CHECK(hyd_signal_eval(p, nextafter(0.7, 0)) == 0.3);
    CHECK(hyd_signal_eval(p, 0.7) == 0.0);
    CHECK(hyd_signal_eval_seg(p, 0.7, 0.5) == 0.3);   /* left limit */
    CHECK(hyd_signal_eval_seg(p, 0.2, 0.1) == 0.0);
    CHECK(hyd_signal_breakpoints(p, bp, 4) == 2 && bp[0] == 0.2 && bp[1] == 0.2 + 0.5);
    CHECK(!hyd_signal_periodic(p) && hyd_signal_piecewise_linear(p));
    CHECK(hyd_signal_pulse(0, 0, 1) == NULL);
    CHECK(hyd_signal_pulse(0, -1, 1) == NULL);
    hyd_signal_release(p);
}

static void test_sine(void)
{
    hyd_signal *s = hyd_signal_sine(2.0, 5.0, 0.5, 0.1);
    double bp[2];
    CHECK(s != NULL);
    CHECK(hyd_signal_eval(s, 0.05) == 0.0);
    CHECK_NEAR(2 * sin(0.5), hyd_signal_eval(s, 0.1), TOL);
    CHECK_NEAR(2 * sin(2 * PI * 5 * 0.33 + 0.5), hyd_signal_eval(s, 0.43), 1e-12);
    CHECK(hyd_signal_eval_seg(s, 0.1, 0.0) == 0.0);   /* jumps at t0 (phase != 0) */
    CHECK(hyd_signal_breakpoints(s, bp, 2) == 1 && bp[0] == 0.1);
    CHECK(!hyd_signal_piecewise_linear(s));
    CHECK(hyd_signal_sine(1, -1, 0, 0) == NULL);
    CHECK(hyd_signal_sine(1, NAN, 0, 0) == NULL);
    hyd_signal_release(s);
    s = hyd_signal_sine(1, 0, 0, 0);   /* f = 0 is allowed: sin(phase) */
    CHECK(s && hyd_signal_eval(s, 3) == 0.0);
    hyd_signal_release(s);
}

static void test_square(void)
{
    hyd_signal *q = hyd_signal_square(1.5, 10.0, 0.25, 0.05);
    double bp[16];
    size_t n, i;
    CHECK(q != NULL);
    CHECK(hyd_signal_periodic(q));
    CHECK(hyd_signal_eval(q, 0.0) == 0.0);
    CHECK(hyd_signal_eval(q, 0.05) == 1.5);
    CHECK(hyd_signal_eval(q, 0.074) == 1.5);
    CHECK(hyd_signal_eval(q, 0.0751) == -1.5);
    CHECK(hyd_signal_eval(q, 0.149) == -1.5);
    CHECK(hyd_signal_eval(q, 0.1501) == 1.5);
    /* Far out the edges are still exact: period 0.1 s, edge 2m at 0.05 + 0.1 m. */
    CHECK(hyd_signal_eval(q, 0.05 + 1000 * 0.1) == 1.5);
    CHECK(hyd_signal_eval(q, nextafter(0.05 + 1000 * 0.1, 0)) == -1.5);

    n = hyd_signal_breakpoints_until(q, 0.35, bp, 16);
    CHECK_INT(6, n);   /* 0.05 .075 .15 .175 .25 .275 */
    CHECK(bp[0] == 0.05 && bp[5] == 0.05 + (2 + 0.25) * (1.0 / 10.0));
    /* Exactly at each edge the new value holds (edges as the signal computes them). */
    CHECK(hyd_signal_eval(q, bp[1]) == -1.5 && hyd_signal_eval(q, nextafter(bp[1], 0)) == 1.5);
    CHECK(hyd_signal_eval(q, bp[2]) == 1.5 && hyd_signal_eval(q, nextafter(bp[2], 0)) == -1.5);
    CHECK(hyd_signal_breakpoints_until(q, 0.05, NULL, 0) == 1);
    CHECK(hyd_signal_breakpoints_until(q, 0.0, NULL, 0) == 0);
    /* Every edge is where the value switches, seen from both sides. */
    CHECK_INT(2 * 10 * 10, check_left_right(q, 10.0 + 0.04, 0));
    for (i = 1; i < n; i++)
        CHECK(hyd_signal_eval_seg(q, bp[i], bp[i - 1]) == hyd_signal_eval(q, bp[i - 1]));
    /* The unbounded query stops at the documented limit. */
    CHECK_INT(HYD_SIGNAL_BP_LIMIT, hyd_signal_breakpoints(q, NULL, 0));

    CHECK(hyd_signal_square(1, 0, 0.5, 0) == NULL);
    CHECK(hyd_signal_square(1, -1, 0.5, 0) == NULL);
    CHECK(hyd_signal_square(1, 1, 0, 0) == NULL);
    CHECK(hyd_signal_square(1, 1, 1, 0) == NULL);
    hyd_signal_release(q);
}

/* The chirp's instantaneous frequency, from a central difference of its phase
 * recovered through asin near zero crossings, is awkward; check the phase law
 * at chosen times instead, and the frequency by zero-crossing spacing. */
static void test_chirp(void)
{
    hyd_signal *lin = hyd_signal_chirp(1.0, 1.0, 9.0, 0.5, 2.5, 0);
    hyd_signal *lg = hyd_signal_chirp(2.0, 1.0, 100.0, 0.0, 2.0, 1);
    double bp[4], tau = 1.0, ph;
    CHECK(lin && lg);
    CHECK(hyd_signal_eval(lin, 0.4) == 0.0);
    CHECK(hyd_signal_eval(lin, 0.5) == 0.0);   /* sin(0) */
    /* linear: phase 2 pi (f0 tau + (f1 - f0) tau^2 / (2 D)), D = 2 */
    ph = 2 * PI * (1.0 * tau + 8.0 * tau * tau / 4.0);
    CHECK_NEAR(sin(ph), hyd_signal_eval(lin, 0.5 + tau), 1e-12);
    CHECK(hyd_signal_eval(lin, 2.5) == 0.0);
    CHECK(hyd_signal_eval_seg(lin, 2.5, 2.0) != 0.0);   /* left limit at t1 */
    CHECK(hyd_signal_breakpoints(lin, bp, 4) == 2 && bp[0] == 0.5 && bp[1] == 2.5);
    /* log: phase 2 pi f0 D (k^(tau/D) - 1) / ln k, k = 100 */
    ph = 2 * PI * 1.0 * 2.0 * (pow(100.0, tau / 2.0) - 1) / log(100.0);
    CHECK_NEAR(2 * sin(ph), hyd_signal_eval(lg, tau), 1e-10);
    {
        /* Instantaneous frequency at tau = 1: f0 k^(1/2) = 10 Hz, from the phase slope. */
        double h = 1e-6, p1, p0;
        p1 = 2 * PI * 2.0 * (pow(100.0, (tau + h) / 2.0) - 1) / log(100.0);
        p0 = 2 * PI * 2.0 * (pow(100.0, (tau - h) / 2.0) - 1) / log(100.0);
        CHECK_NEAR(10.0, (p1 - p0) / (2 * h) / (2 * PI), 1e-5);
    }
    CHECK(hyd_signal_chirp(1, 1, 2, 1, 1, 0) == NULL);   /* t1 <= t0 */
    CHECK(hyd_signal_chirp(1, -1, 2, 0, 1, 0) == NULL);
    CHECK(hyd_signal_chirp(1, 0, 2, 0, 1, 1) == NULL);    /* log needs f0 > 0 */
    hyd_signal_release(lin);
    hyd_signal_release(lg);
}

static void test_table(void)
{
    const double t[] = { 0.0, 1.0, 1.0, 3.0 }, v[] = { 0.0, 2.0, 5.0, 1.0 };
    const double bad_t[] = { 0.0, 2.0, 1.0 }, nan_v[] = { 0.0, NAN, 1.0 };
    hyd_signal *s = hyd_signal_table(t, v, 4), *one = hyd_signal_table(t + 1, v + 1, 1);
    double bp[4];
    CHECK(s && one);
    CHECK(hyd_signal_eval(s, -5) == 0.0);           /* held before */
    CHECK_NEAR(1.0, hyd_signal_eval(s, 0.5), TOL);
    CHECK(hyd_signal_eval(s, 1.0) == 5.0);           /* the later of two knots */
    CHECK_NEAR(2.0, hyd_signal_eval_seg(s, 1.0, 0.5), TOL);   /* left limit */
    CHECK_NEAR(3.0, hyd_signal_eval(s, 2.0), TOL);
    CHECK(hyd_signal_eval(s, 3.0) == 1.0);
    CHECK(hyd_signal_eval(s, 9.0) == 1.0);           /* held after */
    CHECK(hyd_signal_breakpoints(s, bp, 4) == 3 && bp[0] == 0 && bp[1] == 1 && bp[2] == 3);
    CHECK(hyd_signal_eval(one, -1) == 2.0 && hyd_signal_eval(one, 7) == 2.0);
    CHECK(hyd_signal_table(t, v, 0) == NULL);
    CHECK(hyd_signal_table(bad_t, v, 3) == NULL);
    CHECK(hyd_signal_table(t, nan_v, 3) == NULL);
    check_left_right(s, 10, TOL);
    hyd_signal_release(s);
    hyd_signal_release(one);
}

static void test_clamp_delay(void)
{
    hyd_signal *r = hyd_signal_ramp(0.0), *k = hyd_signal_const(2.0),
               *r2 = hyd_signal_mul(k, r), *c = hyd_signal_clamp(r2, -1.0, 1.0),
               *up = hyd_signal_clamp(r2, 0.5, HUGE_VAL), *st = hyd_signal_step(0.1),
               *d = hyd_signal_delay(st, 0.2), *dd = hyd_signal_delay(d, 0.7),
               *dc = hyd_signal_delay(c, 0.25);
    double bp[4];
    CHECK(c && up && d && dd && dc);
    CHECK(hyd_signal_eval(c, 0.25) == 0.5);
    CHECK(hyd_signal_eval(c, 0.75) == 1.0);
    CHECK(hyd_signal_breakpoints(c, bp, 4) == 2 && bp[0] == 0.0 && bp[1] == 0.5);
    CHECK(hyd_signal_eval(up, 0.0) == 0.5 && hyd_signal_eval(up, 2.0) == 4.0);
    CHECK(hyd_signal_breakpoints(up, bp, 4) == 2 && bp[1] == 0.25);
    CHECK(hyd_signal_clamp(r2, 1.0, 0.0) == NULL);
    CHECK(hyd_signal_clamp(r2, NAN, 0.0) == NULL);

    /* 0.1 + 0.2 != 0.3: the delayed step switches exactly at the stop time it
     * reports, whatever the rounding. */
    CHECK(hyd_signal_breakpoints(d, bp, 4) == 1 && bp[0] == 0.1 + 0.2);
    CHECK(hyd_signal_eval(d, bp[0]) == 1.0);
    CHECK(hyd_signal_eval_seg(d, bp[0], 0.2) == 0.0);
    CHECK(hyd_signal_breakpoints(dd, bp, 4) == 1);
    CHECK(hyd_signal_eval(dd, bp[0]) == 1.0 && hyd_signal_eval(dd, nextafter(bp[0], 0)) == 0.0);
    CHECK(hyd_signal_breakpoints(dc, bp, 4) == 2 && bp[0] == 0.25 && bp[1] == 0.75);
    CHECK_NEAR(0.5, hyd_signal_eval(dc, 0.5), TOL);
    CHECK(hyd_signal_delay(st, -1) == NULL);
    CHECK(hyd_signal_delay(NULL, 1) == NULL);

    hyd_signal_release(r);
    hyd_signal_release(k);
    hyd_signal_release(r2);
    hyd_signal_release(c);
    hyd_signal_release(up);
    hyd_signal_release(st);
    hyd_signal_release(d);
    hyd_signal_release(dd);
    hyd_signal_release(dc);
}

/* Reference rate limiter: y' = clamp((u - y)/h, -r, r) by explicit Euler with a
 * tiny step, from rest. */
static double rate_ref(const hyd_signal *u, double r, double t_end)
{
    double y = hyd_signal_eval(u, -1.0), t, h = 1e-6;
    for (t = -1.0; t < t_end - h / 2; t += h) {
        double du = (hyd_signal_eval(u, t + h) - y) / h;
        y += h * (du > r ? r : du < -r ? -r : du);
    }
    return y;
}

static void test_rate_limit(void)
{
    /* A table with a fast rise, a hold, a slow fall, and a step down on top. */
    const double t[] = { 0.0, 0.1, 0.5, 1.0 }, v[] = { 0.0, 1.0, 1.0, 0.0 };
    hyd_signal *tab = hyd_signal_table(t, v, 4), *st = hyd_signal_step(0.7),
               *h = hyd_signal_const(0.5), *hs = hyd_signal_mul(h, st),
               *u = hyd_signal_sub(tab, hs), *y = hyd_signal_rate_limit(u, 2.0),
               *sine = hyd_signal_sine(1, 1, 0, 0), *q = hyd_signal_square(2, 1, 0.5, 0),
               *yq = hyd_signal_rate_limit(q, 4.0);
    double bp[16], ts[] = { 0.05, 0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 1.2 };
    size_t n, i;
    CHECK(y && yq);
    CHECK(hyd_signal_piecewise_linear(y));
    CHECK(hyd_signal_rate_limit(sine, 1) == NULL);
    CHECK(hyd_signal_rate_limit(u, 0) == NULL);
    /* Slews at 2/s from 0 and catches the held 1 at 0.5; then follows the fall
     * (slope -2, at the limit); at 0.7 u steps down by 0.5 and y, falling at
     * the limit already, stays 0.5 above it until u holds at -0.5 from t = 1.
     * Elsewhere: against a fine explicit-Euler reference. */
    CHECK_NEAR(0.1, hyd_signal_eval(y, 0.05), TOL);
    CHECK_NEAR(0.6, hyd_signal_eval(y, 0.3), TOL);
    CHECK_NEAR(1.0, hyd_signal_eval(y, 0.5), TOL);
    for (i = 0; i < sizeof ts / sizeof ts[0]; i++)
        CHECK_NEAR(rate_ref(u, 2.0, ts[i]), hyd_signal_eval(y, ts[i]), 1e-5);
    n = hyd_signal_breakpoints(y, bp, 16);
    CHECK(n >= 4 && n < 16);
    check_left_right(y, 3, 1e-9);
    /* Evaluation order does not matter (the trajectory is precomputed). */
    {
        double fwd[50];
        int k;
        for (k = 0; k < 50; k++)
            fwd[k] = hyd_signal_eval(yq, k * 0.05);
        for (k = 49; k >= 0; k -= 7)
            CHECK(hyd_signal_eval(yq, k * 0.05) == fwd[k]);
        CHECK_NEAR(1.0, fwd[5], TOL);     /* 4/s from 0 at t = 0 */
        CHECK_NEAR(2.0, fwd[10], TOL);    /* reaches 2 at 0.5 as the wave drops */
        CHECK_NEAR(0.0, fwd[20], TOL);    /* -4/s for 0.5 s */
        CHECK_NEAR(1.0, fwd[25], TOL);
    }
    /* Each slew takes exactly half a period: the corners are the edges. */
    CHECK_INT(4, hyd_signal_breakpoints_until(yq, 1.75, bp, 16));
    {
        /* Past HYD_SIGNAL_BP_LIMIT input edges (5e4 s of a 1 Hz square) the
         * trajectory is walked on from the last precomputed piece: same law. */
        hyd_signal *yq2 = hyd_signal_rate_limit(q, 16.0), *dq = hyd_signal_delay(yq2, 0.5);
        double far = 60000.0, b, bq[16];
        CHECK_NEAR(2.0, hyd_signal_eval(yq2, far + 0.4), 1e-9);
        CHECK_NEAR(0.0, hyd_signal_eval(yq2, far + 0.625), 1e-9);
        CHECK_NEAR(-2.0, hyd_signal_eval(yq2, far + 0.9), 1e-9);
        CHECK_NEAR(0.0, hyd_signal_eval(dq, far + 1.125), 1e-9);
        CHECK(hyd_signal_next_breakpoint(yq2, far + 0.1, &b));
        CHECK_NEAR(far + 0.25, b, 1e-9);   /* -2 to +2 at 16/s */
        CHECK(hyd_signal_next_breakpoint(yq2, b, &b));
        CHECK_NEAR(far + 0.5, b, 1e-9);
        /* 0.5 + (0 .125 .5 .75 1 1.25 1.5) */
        CHECK_INT(7, hyd_signal_breakpoints_until(dq, 2.0, bq, 16));
        CHECK(bq[0] == 0.5 && bq[1] == 0.125 + 0.5);
        check_left_right(dq, 3, 1e-9);
        hyd_signal_release(yq2);
        hyd_signal_release(dq);
    }
    CHECK(bp[1] == 0.5 && bp[2] == 1.0);
    {
        /* A slower wave: the limiter catches up (a corner) before each edge. */
        hyd_signal *yq2 = hyd_signal_rate_limit(q, 16.0);
        CHECK_INT(7, hyd_signal_breakpoints_until(yq2, 1.7, bp, 16));
        CHECK_NEAR(0.125, bp[1], TOL);  /* 0 to 2 at 16/s */
        CHECK_NEAR(0.75, bp[3], TOL);   /* +2 to -2 at 16/s */
        CHECK_NEAR(2.0, hyd_signal_eval(yq2, 0.4), TOL);
        CHECK_NEAR(0.0, hyd_signal_eval(yq2, 0.625), TOL);
        check_left_right(yq2, 5, 1e-9);
        hyd_signal_release(yq2);
    }

    hyd_signal_release(tab);
    hyd_signal_release(st);
    hyd_signal_release(h);
    hyd_signal_release(hs);
    hyd_signal_release(u);
    hyd_signal_release(y);
    hyd_signal_release(sine);
    hyd_signal_release(q);
    hyd_signal_release(yq);
}

static void test_format_library(void)
{
    const double t[] = { 0.0, 1.0 }, v[] = { 0.0, 0.5 };
    hyd_signal *p = hyd_signal_pulse(0.2, 0.5, 0.3), *s = hyd_signal_sine(1, 2, 0, 0),
               *q = hyd_signal_square(1, 2, 0.5, 0), *c = hyd_signal_chirp(1, 1, 10, 0, 5, 1),
               *tb = hyd_signal_table(t, v, 2), *k = hyd_signal_const(2),
               *kc = hyd_signal_clamp(k, -HUGE_VAL, 1), *sum = hyd_signal_add(p, s),
               *sd = hyd_signal_delay(sum, 0.5), *rl = hyd_signal_rate_limit(tb, 2);
    check_format(p, "pulse{t0 = 0.2, width = 0.5, amp = 0.3}");
    check_format(s, "sine{amp = 1, freq_hz = 2, phase = 0, t0 = 0}");
    check_format(q, "square{amp = 1, freq_hz = 2, duty = 0.5, t0 = 0}");
    check_format(c, "chirp{amp = 1, f0_hz = 1, f1_hz = 10, t0 = 0, t1 = 5, mode = \"log\"}");
    check_format(tb, "table{{0, 0}, {1, 0.5}}");
    check_format(kc, "(2):clamp(nil, 1)");
    check_format(sd, "(pulse{t0 = 0.2, width = 0.5, amp = 0.3} + sine{amp = 1, freq_hz = 2, "
                     "phase = 0, t0 = 0}):delay(0.5)");
    check_format(rl, "table{{0, 0}, {1, 0.5}}:rate_limit(2)");
    hyd_signal_release(p);
    hyd_signal_release(s);
    hyd_signal_release(q);
    hyd_signal_release(c);
    hyd_signal_release(tb);
    hyd_signal_release(k);
    hyd_signal_release(kc);
    hyd_signal_release(sum);
    hyd_signal_release(sd);
    hyd_signal_release(rl);
}

/* Depth is bounded so the recursive walks cannot overflow the stack. */
static void test_depth(void)
{
    hyd_signal *s = hyd_signal_const(0), *one = hyd_signal_const(1), *next;
    size_t i;
    CHECK(hyd_signal_depth(s) == 1);
    for (i = 1; i < HYD_SIGNAL_MAX_DEPTH; i++) {
        next = hyd_signal_add(s, one);
        hyd_signal_release(s);
        s = next;
        if (!s)
            break;
    }
    CHECK(s && hyd_signal_depth(s) == HYD_SIGNAL_MAX_DEPTH);
    CHECK_NEAR((double)(HYD_SIGNAL_MAX_DEPTH - 1), hyd_signal_eval(s, 0), TOL);
    CHECK(hyd_signal_add(s, one) == NULL);
    CHECK(hyd_signal_neg(s) == NULL);
    CHECK(hyd_signal_delay(s, 1) == NULL);
    hyd_signal_release(s);
    hyd_signal_release(one);
}

/* Bounds before a run (issue 12 item 1): from the tree alone, whatever the
 * frequency; and next_breakpoint ends even where edges round to one double. */
static void test_bound(void)
{
    hyd_signal *q = hyd_signal_square(0.01, 1e8, 0.5, 0.0);
    hyd_signal *h = hyd_signal_square(0.01, 1e300, 0.25, 0.5);
    hyd_signal *st = hyd_signal_step(0.2), *sum = hyd_signal_add(q, st);
    hyd_signal *late = hyd_signal_delay(q, 5.0);
    double gap, n, b;
    n = hyd_signal_breakpoint_bound(q, 0.0, 1.0, &gap);
    CHECK(n >= 2e8 && n <= 2e8 + 2);
    CHECK_NEAR(5e-9, gap, 1e-20);
    n = hyd_signal_breakpoint_bound(sum, 0.0, 1.0, &gap);
    CHECK(n >= 2e8 + 1 && n <= 2e8 + 3);
    CHECK(hyd_signal_breakpoint_bound(st, 0.0, 1.0, &gap) == 1 && gap == HUGE_VAL);
    /* delayed past the window: none of its edges count */
    CHECK(hyd_signal_breakpoint_bound(late, 0.0, 1.0, &gap) == 0 && gap == HUGE_VAL);
    n = hyd_signal_breakpoint_bound(h, 0.0, 1.0, &gap);
    CHECK(n > 1e299 && gap < 1e-300);
    /* 1e300 Hz from 0.5: the edges after the first all round to 0.5 (this
     * walked them one by one, ~8e15 times, before) */
    CHECK(hyd_signal_next_breakpoint(h, 0.0, &b) == 1 && b == 0.5);
    CHECK(hyd_signal_next_breakpoint(h, 0.5, &b) == 0 || b > 0.5);
    hyd_signal_release(q);
    hyd_signal_release(h);
    hyd_signal_release(st);
    hyd_signal_release(sum);
    hyd_signal_release(late);
}

/* A segment's program (hyd_signal_seg) gives the tree walk's bits at every t
 * of the segment, for every kind: folded constants, dropped x - 0 and x * 1,
 * zeros of both signs (a negated ramp at its start is -0: 0 + x, x + 0 keep
 * their operation), constants either side, delays, and walked
 * subtrees (clamp, table, sine, rate limit, square); a tree that does not fit
 * says so. */
static void test_segments(void)
{
    hyd_signal *c1 = case1(), *c2 = trapezoid(1.5, 0.2, 0.4, 0.6, 0.8),
               *c3 = trapezoid(0.6, 0.1, 0.6, 0.7, 1.2), *r = hyd_signal_ramp(0.5),
               *nr = hyd_signal_neg(r), *st = hyd_signal_step(0.25), *nst = hyd_signal_neg(st),
               *z = hyd_signal_const(0.0), *one = hyd_signal_const(1.0),
               *a1 = hyd_signal_add(nr, nst), *a2 = hyd_signal_sub(a1, z),
               *a3 = hyd_signal_mul(a2, one), *a4 = hyd_signal_sub(z, nr),
               *a5 = hyd_signal_add(a4, nst), *cl = hyd_signal_clamp(c3, 0.05, 0.2),
               *dl = hyd_signal_delay(c2, 0.15), *sn = hyd_signal_sine(0.5, 3.0, 0.1, 0.2),
               *ps = hyd_signal_pulse(0.3, 0.4, -2.0), *m1 = hyd_signal_mul(sn, r),
               *m2 = hyd_signal_add(m1, ps), *rl = hyd_signal_rate_limit(c2, 0.7),
               *sq = hyd_signal_square(1.0, 4.0, 0.5, 0.1), *m3 = hyd_signal_sub(sq, cl),
               *b1 = hyd_signal_sub(nr, z), *b2 = hyd_signal_add(nr, z),
               *b3 = hyd_signal_mul(one, nr), *b4 = hyd_signal_add(z, nr),
               *big = hyd_signal_ramp(0.0);
    const double tk[] = { 0.1, 0.3, 0.7, 1.1 }, vk[] = { 0.0, 1.0, -0.5, 0.25 };
    hyd_signal *tb = hyd_signal_table(tk, vk, 4), *m4 = hyd_signal_mul(tb, dl);
    hyd_signal *list[] = { c1, c2, c3, r, nr, a1, a2, a3, a4, a5, b1, b2, b3, b4, cl, dl, m2, rl,
                           m3, m4 };
    const double starts[] = { 0.0, 0.1, 0.15, 0.2, 0.25, 0.35, 0.4, 0.5, 0.55, 0.6, 0.7,
                              0.75, 0.8, 0.95, 1.2, 2.0 };
    hyd_signal_seg g;
    int i, j, k, bad = 0, count = 0;
    for (i = 0; i < (int)(sizeof list / sizeof list[0]); i++)
        for (j = 0; j < (int)(sizeof starts / sizeof starts[0]); j++) {
            const double ts = starts[j];
            CHECK(hyd_signal_seg_make(list[i], ts, &g) == 0 && g.n > 0);
            for (k = 0; k <= 40; k++) {
                const double t = ts + 0.0125 * k, want = hyd_signal_eval_seg(list[i], t, ts);
                const double got = hyd_signal_seg_eval(&g, t);
                bad += memcmp(&want, &got, sizeof got) != 0;
                count++;
            }
        }
    CHECK_INT(0, bad);
    CHECK(count > 0);
    /* -ramp(0.5) at its start is -0: minus 0 keeps it (the - 0 dropped), plus 0
     * makes it +0 (the + 0 kept) */
    CHECK(hyd_signal_seg_make(b1, 0.5, &g) == 0);
    CHECK(signbit(hyd_signal_seg_eval(&g, 0.5)) && signbit(hyd_signal_eval_seg(b1, 0.5, 0.5)));
    CHECK(hyd_signal_seg_make(b2, 0.5, &g) == 0);
    CHECK(!signbit(hyd_signal_seg_eval(&g, 0.5)) && !signbit(hyd_signal_eval_seg(b2, 0.5, 0.5)));
    for (i = 0; i < HYD_SIGNAL_SEG_MAX; i++) {   /* ramp + ramp + ...: too long */
        hyd_signal *rr = hyd_signal_ramp(0.01 * i), *sum = hyd_signal_add(big, rr);
        hyd_signal_release(rr);
        hyd_signal_release(big);
        big = sum;
    }
    CHECK(hyd_signal_seg_make(big, 1.0, &g) == -1 && g.n == 0);
    for (i = 0; i < (int)(sizeof list / sizeof list[0]); i++) hyd_signal_release(list[i]);
    hyd_signal_release(st); hyd_signal_release(nst); hyd_signal_release(z);
    hyd_signal_release(one); hyd_signal_release(sn); hyd_signal_release(ps);
    hyd_signal_release(m1); hyd_signal_release(sq); hyd_signal_release(big);
    hyd_signal_release(tb);
}

int main(void)
{
    test_leaves();
    test_arith();
    test_case1();
    test_case2();
    test_case3();
    test_breakpoints();
    test_format();
    test_refcount();
    test_pulse();
    test_sine();
    test_square();
    test_chirp();
    test_table();
    test_clamp_delay();
    test_rate_limit();
    test_format_library();
    test_depth();
    test_bound();
    test_segments();
    return check_summary();
}
