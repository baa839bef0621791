/* test_nvec.c: hydlua's N_Vector (src/sim/nvec.c) against SUNDIALS' serial
 * vector as CVODE used it before (fused operations disabled, so CVODE's generic
 * fallbacks ran): every operation, called through the generic N_V* API on the
 * same data, gives the same bits, for the coefficients that select the serial
 * vector's special cases (1, -1, a == b, a == -b, 0) and for aliased operands
 * (z == x, z == y). Bit equality is what keeps the regression fixture's runs
 * unchanged. Also: clones copy the operations (the run's pool edits them). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "check.h"
#include "sim/nvec.h"

#define N 7
#define NV 4   /* vectors in the array operations */

static SUNContext ctx;
static unsigned long long seed = 0x2545f4914f6cdd1dULL;

static double rnd(void)
{
    seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17;
    return (double)(seed >> 11) / 9007199254740992.0 * 4.0 - 2.0;
}

/* A pair (ours, serial) holding the same data. Entries include zeros of both
 * signs and repeats, so x - y = 0 and its sign are exercised. */
typedef struct { N_Vector h, s; } pair;

static pair pair_new(int kind)
{
    pair p;
    int i;
    p.h = hyd_nvec_new(N, ctx);
    p.s = N_VNew_Serial(N, ctx);
    for (i = 0; i < N; i++) {
        double v = rnd();
        if (kind == 1 && i % 3 == 0) v = 0.0;
        if (kind == 2 && i % 3 == 1) v = -0.0;
        if (kind == 3 && i % 2 == 0) v = 0.5;   /* equal to the same entry of kind 3's twin */
        HYD_NVEC_DATA(p.h)[i] = NV_Ith_S(p.s, i) = v;
    }
    return p;
}

static void pair_free(pair *p)
{
    N_VDestroy(p->h);
    N_VDestroy(p->s);
}

static int same(pair p)
{
    return memcmp(HYD_NVEC_DATA(p.h), N_VGetArrayPointer(p.s), N * sizeof(double)) == 0;
}

static int same_real(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void copy_into(pair dst, pair src)
{
    memcpy(HYD_NVEC_DATA(dst.h), HYD_NVEC_DATA(src.h), N * sizeof(double));
    memcpy(N_VGetArrayPointer(dst.s), N_VGetArrayPointer(src.s), N * sizeof(double));
}

static const double coefs[] = { 1.0, -1.0, 0.5, -0.5, 2.0, 0.0, -3.25 };
#define NCOEF ((int)(sizeof coefs / sizeof coefs[0]))

static void test_linearsum(void)
{
    int i, j, k, bad = 0;
    for (k = 0; k < 4; k++) {
        pair x = pair_new(k), y = pair_new(k == 3 ? 3 : (k + 1) % 4), z = pair_new(0);
        pair x0 = pair_new(0), y0 = pair_new(0);
        copy_into(x0, x);
        copy_into(y0, y);
        for (i = 0; i < NCOEF; i++)
            for (j = 0; j < NCOEF; j++) {
                double a = coefs[i], b = coefs[j];
                N_VLinearSum(a, x.h, b, y.h, z.h);
                N_VLinearSum(a, x.s, b, y.s, z.s);
                bad += !same(z);
                N_VLinearSum(a, x.h, b, y.h, y.h);   /* z == y */
                N_VLinearSum(a, x.s, b, y.s, y.s);
                bad += !same(y);
                N_VLinearSum(a, x.h, b, y.h, x.h);   /* z == x */
                N_VLinearSum(a, x.s, b, y.s, x.s);
                bad += !same(x);
                copy_into(x, x0);
                copy_into(y, y0);
            }
        pair_free(&x); pair_free(&y); pair_free(&z); pair_free(&x0); pair_free(&y0);
    }
    CHECK_INT(0, bad);
}

static void test_elementwise(void)
{
    pair x = pair_new(1), y = pair_new(0), z = pair_new(0), w = pair_new(0), id = pair_new(2);
    int i, bad = 0;
    for (i = 0; i < NCOEF; i++) {
        N_VScale(coefs[i], x.h, z.h); N_VScale(coefs[i], x.s, z.s); bad += !same(z);
        N_VScale(coefs[i], z.h, z.h); N_VScale(coefs[i], z.s, z.s); bad += !same(z);
        N_VConst(coefs[i], z.h); N_VConst(coefs[i], z.s); bad += !same(z);
        N_VAddConst(x.h, coefs[i], z.h); N_VAddConst(x.s, coefs[i], z.s); bad += !same(z);
        N_VCompare(fabs(coefs[i]), x.h, z.h); N_VCompare(fabs(coefs[i]), x.s, z.s); bad += !same(z);
    }
    N_VProd(x.h, y.h, z.h); N_VProd(x.s, y.s, z.s); bad += !same(z);
    N_VDiv(y.h, w.h, z.h); N_VDiv(y.s, w.s, z.s); bad += !same(z);
    N_VAbs(y.h, z.h); N_VAbs(y.s, z.s); bad += !same(z);
    N_VInv(w.h, z.h); N_VInv(w.s, z.s); bad += !same(z);
    N_VConst(0.0, z.h); N_VConst(0.0, z.s);
    CHECK(N_VInvTest(x.h, z.h) == N_VInvTest(x.s, z.s));   /* x has zeros: false */
    CHECK(!N_VInvTest(x.h, z.h));
    bad += !same(z);
    CHECK(N_VInvTest(w.h, z.h) && N_VInvTest(w.s, z.s));
    bad += !same(z);
    N_VAbs(w.h, z.h); N_VAbs(w.s, z.s);   /* positive weights */
    CHECK(same_real(N_VDotProd(x.h, y.h), N_VDotProd(x.s, y.s)));
    CHECK(same_real(N_VMaxNorm(y.h), N_VMaxNorm(y.s)));
    CHECK(same_real(N_VWrmsNorm(y.h, z.h), N_VWrmsNorm(y.s, z.s)));
    CHECK(same_real(N_VWrmsNormMask(y.h, z.h, y.h), N_VWrmsNormMask(y.s, z.s, y.s)));
    CHECK(same_real(N_VMin(y.h), N_VMin(y.s)));
    CHECK(same_real(N_VWL2Norm(y.h, z.h), N_VWL2Norm(y.s, z.s)));
    CHECK(same_real(N_VL1Norm(y.h), N_VL1Norm(y.s)));
    CHECK(same_real(N_VMinQuotient(y.h, x.h), N_VMinQuotient(y.s, x.s)));
    CHECK(same_real(N_VWSqrSumLocal(y.h, z.h), N_VWSqrSumLocal(y.s, z.s)));
    /* constraints: c = +-1, +-2 and 0 against x with zeros */
    for (i = 0; i < N; i++)
        HYD_NVEC_DATA(w.h)[i] = NV_Ith_S(w.s, i) = (double)(i % 5) - 2.0;
    CHECK(N_VConstrMask(w.h, x.h, z.h) == N_VConstrMask(w.s, x.s, z.s));
    bad += !same(z);
    CHECK_INT(0, bad);
    CHECK(N_VGetLength(x.h) == N);
    CHECK(N_VGetVectorID(x.h) == SUNDIALS_NVEC_CUSTOM);
    pair_free(&x); pair_free(&y); pair_free(&z); pair_free(&w); pair_free(&id);
}

/* The fused and array operations against the serial vector's fallbacks. */
static void test_fused(void)
{
    pair X[NV], Y[NV], Z[NV], z = pair_new(0), x = pair_new(2);
    N_Vector Xh[NV], Xs[NV], Yh[NV], Ys[NV], Zh[NV], Zs[NV];
    N_Vector *YYh[NV], *YYs[NV], *ZZh[NV], *ZZs[NV];
    double c[NV] = { 1.0, -0.5, 0.5, 2.0 }, e[NV] = { 0.5, 0.5, -1.0, 1.0 }, rh[NV], rs[NV];
    int i, nv, bad = 0;
    for (i = 0; i < NV; i++) {
        X[i] = pair_new(i % 4); Y[i] = pair_new(3); Z[i] = pair_new(0);
        Xh[i] = X[i].h; Xs[i] = X[i].s; Yh[i] = Y[i].h; Ys[i] = Y[i].s;
        Zh[i] = Z[i].h; Zs[i] = Z[i].s;
        YYh[i] = Yh; YYs[i] = Ys; ZZh[i] = Zh; ZZs[i] = Zs;
    }
    for (nv = 1; nv <= NV; nv++) {
        double *cs[2] = { c, e };
        int ci;
        for (ci = 0; ci < 2; ci++) {
            double *k = cs[ci];
            N_VLinearCombination(nv, k, Xh, z.h); N_VLinearCombination(nv, k, Xs, z.s);
            bad += !same(z);
            copy_into(z, X[0]);   /* X[0] == z */
            Xh[0] = z.h; Xs[0] = z.s;
            N_VLinearCombination(nv, k, Xh, z.h); N_VLinearCombination(nv, k, Xs, z.s);
            bad += !same(z);
            Xh[0] = X[0].h; Xs[0] = X[0].s;
            N_VScaleAddMulti(nv, k, x.h, Yh, Zh); N_VScaleAddMulti(nv, k, x.s, Ys, Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VScaleAddMulti(nv, k, x.h, Zh, Zh); N_VScaleAddMulti(nv, k, x.s, Zs, Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VLinearSumVectorArray(nv, k[0], Xh, k[1], Yh, Zh);
            N_VLinearSumVectorArray(nv, k[0], Xs, k[1], Ys, Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VScaleVectorArray(nv, k, Xh, Zh); N_VScaleVectorArray(nv, k, Xs, Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VScaleVectorArray(nv, k, Zh, Zh); N_VScaleVectorArray(nv, k, Zs, Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VConstVectorArray(nv, k[1], Zh); N_VConstVectorArray(nv, k[1], Zs);
            for (i = 0; i < nv; i++) bad += !same(Z[i]);
            N_VScaleAddMultiVectorArray(2, nv, k, Xh, YYh, ZZh);
            N_VScaleAddMultiVectorArray(2, nv, k, Xs, YYs, ZZs);
            for (i = 0; i < NV; i++) bad += !same(Z[i]);
            N_VLinearCombinationVectorArray(2, nv, k, YYh, Zh);
            N_VLinearCombinationVectorArray(2, nv, k, YYs, Zs);
            for (i = 0; i < 2; i++) bad += !same(Z[i]);
        }
        N_VDotProdMulti(nv, x.h, Xh, rh); N_VDotProdMulti(nv, x.s, Xs, rs);
        for (i = 0; i < nv; i++) bad += !same_real(rh[i], rs[i]);
        N_VWrmsNormVectorArray(nv, Xh, Yh, rh); N_VWrmsNormVectorArray(nv, Xs, Ys, rs);
        for (i = 0; i < nv; i++) bad += !same_real(rh[i], rs[i]);
        N_VWrmsNormMaskVectorArray(nv, Xh, Yh, x.h, rh);
        N_VWrmsNormMaskVectorArray(nv, Xs, Ys, x.s, rs);
        for (i = 0; i < nv; i++) bad += !same_real(rh[i], rs[i]);
    }
    CHECK_INT(0, bad);
    /* the fused operations are ours, not CVODE's fallbacks */
    CHECK(z.h->ops->nvlinearcombination != NULL && z.h->ops->nvscaleaddmulti != NULL);
    for (i = 0; i < NV; i++) { pair_free(&X[i]); pair_free(&Y[i]); pair_free(&Z[i]); }
    pair_free(&z); pair_free(&x);
}

/* Clones copy a vector's own operations; an empty clone borrows data. */
static void test_clones(void)
{
    N_Vector v = hyd_nvec_new(N, ctx), c, e;
    double col[N];
    CHECK(v != NULL);
    v->ops->nvdotprod = NULL;   /* as cvode.c's pool edits clone/destroy */
    c = N_VClone(v);
    e = N_VCloneEmpty(v);
    CHECK(c && e && c->ops != v->ops && c->ops->nvdotprod == NULL);
    CHECK(N_VGetLength(c) == N && N_VGetArrayPointer(c) != N_VGetArrayPointer(v));
    CHECK(N_VGetArrayPointer(e) == NULL);
    N_VSetArrayPointer(col, e);
    N_VConst(3.0, e);
    CHECK(col[0] == 3.0 && col[N - 1] == 3.0);
    N_VDestroy(e);
    N_VDestroy(c);
    N_VDestroy(v);
    CHECK(hyd_nvec_new(-1, ctx) == NULL);
}

/* The kernels take two entries a pass and the last one alone: every length
 * from 1 to 9, even and odd, gives the serial vector's bits (z == y, z == x,
 * distinct) for the linear sum's and the scale's cases. */
static void test_lengths(void)
{
    int n, i, j, bad = 0;
    for (n = 1; n <= 9; n++) {
        N_Vector xh = hyd_nvec_new(n, ctx), yh = hyd_nvec_new(n, ctx), zh = hyd_nvec_new(n, ctx);
        N_Vector xs = N_VNew_Serial(n, ctx), ys = N_VNew_Serial(n, ctx), zs = N_VNew_Serial(n, ctx);
        for (i = 0; i < NCOEF; i++)
            for (j = 0; j < NCOEF; j++) {
                int k, alias;
                for (alias = 0; alias < 3; alias++) {
                    N_Vector dh = alias == 0 ? zh : alias == 1 ? yh : xh;
                    N_Vector ds = alias == 0 ? zs : alias == 1 ? ys : xs;
                    for (k = 0; k < n; k++) {
                        HYD_NVEC_DATA(xh)[k] = NV_Ith_S(xs, k) = rnd();
                        HYD_NVEC_DATA(yh)[k] = NV_Ith_S(ys, k) = k % 2 ? rnd() : -HYD_NVEC_DATA(xh)[k];
                    }
                    N_VLinearSum(coefs[i], xh, coefs[j], yh, dh);
                    N_VLinearSum(coefs[i], xs, coefs[j], ys, ds);
                    bad += memcmp(HYD_NVEC_DATA(dh), N_VGetArrayPointer(ds), (size_t)n * sizeof(double)) != 0;
                    N_VScale(coefs[i], dh, alias ? dh : zh);
                    N_VScale(coefs[i], ds, alias ? ds : zs);
                    bad += memcmp(HYD_NVEC_DATA(alias ? dh : zh), N_VGetArrayPointer(alias ? ds : zs),
                                  (size_t)n * sizeof(double)) != 0;
                }
            }
        N_VDestroy(xh); N_VDestroy(yh); N_VDestroy(zh);
        N_VDestroy(xs); N_VDestroy(ys); N_VDestroy(zs);
    }
    CHECK_INT(0, bad);
}

int main(void)
{
    if (SUNContext_Create(NULL, &ctx) != 0) return 1;
    test_linearsum();
    test_lengths();
    test_elementwise();
    test_fused();
    test_clones();
    SUNContext_Free(&ctx);
    return check_summary();
}
