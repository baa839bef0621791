/* test_signal.c: unit tests of src/sim/signal.c: leaf values on both sides of
 * and exactly at their breakpoints (eval and the eval_seg left limit), the
 * three commands of TM-101644 section 4, breakpoints (sort, dedupe, truncate),
 * formatting, and reference counting (run under valgrind for leaks). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sim/signal.h"

#define TOL 1e-12

/* The paper's commands (section 4), built as the Lua sugar builds them:
 * left-associative, numbers as constants. Each returns a new reference. */
static hyd_signal *case1(void)   /* 0.3*(step(.2) - step(.7)) */
{
    hyd_signal *k = hyd_signal_const(0.3), *a = hyd_signal_step(0.2),
               *b = hyd_signal_step(0.7), *d = hyd_signal_sub(a, b),
               *r = hyd_signal_mul(k, d);
    hyd_signal_release(k);
    hyd_signal_release(a);
    hyd_signal_release(b);
    hyd_signal_release(d);
    return r;
}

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
    return check_summary();
}
