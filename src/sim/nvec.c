/* nvec.c: hydlua's serial N_Vector (nvec.h). Why not SUNDIALS' own: Debian's
 * libsundials 6.4.1 is compiled without optimisation, and a BDF run spent about a
 * quarter of its time in N_VLinearSum_Serial and its kin.
 *
 * Results must not move (the regression fixture: x within 1e-9 in), so each
 * operation rounds as SUNDIALS' serial vector does, as Debian's build runs it:
 *  - N_VLinearSum keeps the serial vector's special cases where they change the
 *    rounding (a == b: a (x + y); a == -b: a (x - y)) or the sign of a zero
 *    (x - y is not -(y - x) when x == y); the others (axpy, a == +-1) are the
 *    same products and sums written once.
 *  - The fused and vector-array operations are disabled in SUNDIALS' serial
 *    vector, so CVODE's generic fallbacks ran (sundials_nvector.c): N_VScale then
 *    N_VLinearSum(c[i], X[i], 1, z, z) for a linear combination, N_VLinearSum
 *    per vector for the others. Each one here is that sequence in one call, in
 *    the same order (not SUNDIALS' fused kernels, which round N_VLinearCombination
 *    of two vectors with c[0] == c[1] differently).
 * Reductions sum in index order, as the serial vector does. */
#include "nvec.h"
#include "../model/axes.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One allocation per vector: the generic object, its operations (CVODE's
 * clones copy them; the run's pool in cvode.c edits a vector's own), content,
 * and the data of a full vector. */
typedef struct block {
    struct _generic_N_Vector v;
    struct _generic_N_Vector_Ops ops;
    hyd_nvec_content c;
    realtype data[];
} block;

/* A vector made here is a block (make), so its content sits at a fixed offset
 * from the object: one load for the length or the data, not two. */
#define CON(v) (&((block *)(v))->c)
#define LEN(v) (CON(v)->n)
#define AXES(v) (CON(v)->axes)
#define DAT(v) (CON(v)->data)

static N_Vector_ID nv_id(N_Vector v)
{
    (void)v;
    return SUNDIALS_NVEC_CUSTOM;
}

static void nv_space(N_Vector v, sunindextype *lrw, sunindextype *liw)
{
    *lrw = LEN(v);
    *liw = 1;
}

static realtype *nv_getarray(N_Vector v) { return DAT(v); }

static void nv_setarray(realtype *d, N_Vector v)
{
    if (LEN(v) > 0) DAT(v) = d;
}

static sunindextype nv_length(N_Vector v) { return LEN(v); }

/* --- the standard operations ------------------------------------------------ */

/* The kernels: two entries a pass, both computed before either is stored, so z
 * may be x or y (CVODE passes the same vector or distinct ones, never a partial
 * overlap) and GCC pairs the two into one SSE2 product and sum, which round as
 * the two scalar ones do (no contraction into an FMA: -std=c99 keeps
 * -ffp-contract=off). The paper's 6 states: 3 passes; 7 (order 2): and one entry. */

/* z = a x + y */
static void k_axpy(sunindextype n, realtype a, const realtype *x, const realtype *y, realtype *z)
{
    sunindextype i;
    for (i = 0; i + 1 < n; i += 2) {
        const realtype z0 = a * x[i] + y[i], z1 = a * x[i + 1] + y[i + 1];
        z[i] = z0;
        z[i + 1] = z1;
    }
    if (i < n) z[i] = a * x[i] + y[i];
}

/* z = a x + b y */
static void k_lin(sunindextype n, realtype a, const realtype *x, realtype b, const realtype *y,
                  realtype *z)
{
    sunindextype i;
    for (i = 0; i + 1 < n; i += 2) {
        const realtype z0 = a * x[i] + b * y[i], z1 = a * x[i + 1] + b * y[i + 1];
        z[i] = z0;
        z[i + 1] = z1;
    }
    if (i < n) z[i] = a * x[i] + b * y[i];
}

/* z = a (x + y), or with sub, a (x - y) */
static void k_sum_scaled(sunindextype n, realtype a, const realtype *x, int sub, const realtype *y,
                         realtype *z)
{
    sunindextype i;
    if (sub)
        for (i = 0; i < n; i++) z[i] = a * (x[i] - y[i]);
    else
        for (i = 0; i < n; i++) z[i] = a * (x[i] + y[i]);
}

/* z = c x */
static void k_scale(sunindextype n, realtype c, const realtype *x, realtype *z)
{
    sunindextype i;
    for (i = 0; i + 1 < n; i += 2) {
        const realtype z0 = c * x[i], z1 = c * x[i + 1];
        z[i] = z0;
        z[i + 1] = z1;
    }
    if (i < n) z[i] = c * x[i];
}

static void axpy(realtype a, N_Vector x, N_Vector y)   /* y += a x */
{
    k_axpy(LEN(x), a, DAT(x), DAT(y), DAT(y));
}

/* SUNDIALS' serial N_VLinearSum has eleven cases; they give the bits of three
 * formulas. With b == 1, every case it takes (y += a x, x + y, y - x, a x + y)
 * is a x + y: 1 x is x, -1 x is -x and u + -v is u - v, zeros' signs included.
 * Otherwise a == 1 (x + b y, x - y), a == -1 (b y - x) and b == -1 (a x - y)
 * are a x + b y too, except a == -1 == b, which it takes as -y - x where
 * a (x + y) would give -0 for x = -y. What is left: a == b: a (x + y);
 * a == -b: a (x - y) (a == 1, b == -1 included: 1 (x - y) is x - y). */
static void nv_linearsum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    if (b == 1.0) k_axpy(n, a, DAT(x), DAT(y), DAT(z));
    else if (a == b && a != -1.0) k_sum_scaled(n, a, DAT(x), 0, DAT(y), DAT(z));
    else if (a == -b) k_sum_scaled(n, a, DAT(x), 1, DAT(y), DAT(z));
    else k_lin(n, a, DAT(x), b, DAT(y), DAT(z));
}

static void nv_const(realtype c, N_Vector z)
{
    sunindextype i, n = LEN(z);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = c;
}

static void nv_prod(N_Vector x, N_Vector y, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x), *yd = DAT(y);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}

static void nv_div(N_Vector x, N_Vector y, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x), *yd = DAT(y);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}

/* c x: a copy for c == 1, a negation for c == -1, as the products round. */
static void nv_scale(realtype c, N_Vector x, N_Vector z)
{
    if (c == 1.0) {
        if (z != x) memcpy(DAT(z), DAT(x), (size_t)LEN(x) * sizeof(realtype));
        return;
    }
    k_scale(LEN(x), c, DAT(x), DAT(z));
}

static void nv_abs(N_Vector x, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = fabs(xd[i]);
}

static void nv_inv(N_Vector x, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

static void nv_addconst(N_Vector x, realtype b, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = xd[i] + b;
}

static realtype nv_dotprod(N_Vector x, N_Vector y)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x), *yd = DAT(y);
    realtype s = 0.0;
    for (i = 0; i < n; i++) s += xd[i] * yd[i];
    return s;
}

static realtype nv_maxnorm(N_Vector x)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype m = 0.0;
    for (i = 0; i < n; i++)
        if (fabs(xd[i]) > m) m = fabs(xd[i]);
    return m;
}

static realtype nv_wsqrsum(N_Vector x, N_Vector w)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x), *wd = DAT(w);
    realtype s = 0.0;
    for (i = 0; i < n; i++) {
        realtype p = xd[i] * wd[i];
        s += p * p;
    }
    return s;
}

static realtype nv_wsqrsummask(N_Vector x, N_Vector w, N_Vector id)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x), *wd = DAT(w), *idd = DAT(id);
    realtype s = 0.0;
    for (i = 0; i < n; i++)
        if (idd[i] > 0.0) {
            realtype p = xd[i] * wd[i];
            s += p * p;
        }
    return s;
}

/* SUNRsqrt: 0 for a non-positive argument */
static realtype rsqrt(realtype v) { return v <= 0.0 ? 0.0 : sqrt(v); }

/* Several axes: the largest of the axes' norms, each summed as nv_wsqrsum sums
 * a one-axis vector (its view's entries in its order). */
#if defined(__GNUC__)
__attribute__((noinline))   /* out of a one-axis run's way (callgrind) */
#endif
static realtype axes_wrmsnorm(const hyd_axes *ax, const realtype *xd, const realtype *wd)
{
    realtype best = 0.0;
    int k, i;
    for (k = 0; k < ax->n; k++) {
        const int *map = ax->map[k];
        realtype s = 0.0, v;
        for (i = 0; i < ax->ax[k].nstate; i++) {
            realtype p = xd[map[i]] * wd[map[i]];
            s += p * p;
        }
        v = rsqrt(s / (realtype)ax->ax[k].nstate);
        if (v > best || v != v) best = v;
    }
    return best;
}

static realtype nv_wrmsnorm(N_Vector x, N_Vector w)
{
    if (AXES(x)) return axes_wrmsnorm(AXES(x), DAT(x), DAT(w));
    return rsqrt(nv_wsqrsum(x, w) / (realtype)LEN(x));
}

static realtype nv_wrmsnormmask(N_Vector x, N_Vector w, N_Vector id)
{
    return rsqrt(nv_wsqrsummask(x, w, id) / (realtype)LEN(x));
}

static realtype nv_min(N_Vector x)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype m = xd[0];
    for (i = 1; i < n; i++)
        if (xd[i] < m) m = xd[i];
    return m;
}

static realtype nv_wl2norm(N_Vector x, N_Vector w) { return rsqrt(nv_wsqrsum(x, w)); }

static realtype nv_l1norm(N_Vector x)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype s = 0.0;
    for (i = 0; i < n; i++) s += fabs(xd[i]);
    return s;
}

static void nv_compare(realtype c, N_Vector x, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    for (i = 0; i < n; i++) zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

static booleantype nv_invtest(N_Vector x, N_Vector z)
{
    sunindextype i, n = LEN(x);
    const realtype *xd = DAT(x);
    realtype *zd = DAT(z);
    booleantype ok = SUNTRUE;
    for (i = 0; i < n; i++) {
        if (xd[i] == 0.0) ok = SUNFALSE;
        else zd[i] = 1.0 / xd[i];
    }
    return ok;
}

/* CVODE's constraints (CVodeSetConstraints): m = 1 where x breaks c's sign rule. */
static booleantype nv_constrmask(N_Vector c, N_Vector x, N_Vector m)
{
    sunindextype i, n = LEN(x);
    const realtype *cd = DAT(c), *xd = DAT(x);
    realtype *md = DAT(m);
    booleantype ok = SUNTRUE;
    for (i = 0; i < n; i++) {
        md[i] = 0.0;
        if (cd[i] == 0.0) continue;
        if ((fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
            md[i] = 1.0;
            ok = SUNFALSE;
        }
    }
    return ok;
}

static realtype nv_minquotient(N_Vector num, N_Vector den)
{
    sunindextype i, n = LEN(num);
    const realtype *nd = DAT(num), *dd = DAT(den);
    realtype m = DBL_MAX;
    int first = 1;
    for (i = 0; i < n; i++) {
        realtype q;
        if (dd[i] == 0.0) continue;
        q = nd[i] / dd[i];
        m = first ? q : (m < q ? m : q);   /* SUNMIN(m, q): q on a tie or NaN */
        first = 0;
    }
    return m;
}

/* --- fused operations: CVODE's fallback sequences in one call ----------------- */

/* z = c[0] X[0], then z += c[i] X[i] in order (X[i] may be z) */
static int nv_linearcombination(int nvec, realtype *c, N_Vector *X, N_Vector z)
{
    int i;
    nv_scale(c[0], X[0], z);
    for (i = 1; i < nvec; i++) axpy(c[i], X[i], z);
    return 0;
}

/* Z[i] = a[i] x + Y[i] */
static int nv_scaleaddmulti(int nvec, realtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    int i;
    for (i = 0; i < nvec; i++) nv_linearsum(a[i], x, 1.0, Y[i], Z[i]);
    return 0;
}

static int nv_dotprodmulti(int nvec, N_Vector x, N_Vector *Y, realtype *d)
{
    int i;
    for (i = 0; i < nvec; i++) d[i] = nv_dotprod(x, Y[i]);
    return 0;
}

/* --- vector-array operations ------------------------------------------------- */

static int nv_linearsumarray(int nvec, realtype a, N_Vector *X, realtype b, N_Vector *Y,
                             N_Vector *Z)
{
    int i;
    for (i = 0; i < nvec; i++) nv_linearsum(a, X[i], b, Y[i], Z[i]);
    return 0;
}

static int nv_scalearray(int nvec, realtype *c, N_Vector *X, N_Vector *Z)
{
    int i;
    for (i = 0; i < nvec; i++) nv_scale(c[i], X[i], Z[i]);
    return 0;
}

static int nv_constarray(int nvec, realtype c, N_Vector *Z)
{
    int i;
    for (i = 0; i < nvec; i++) nv_const(c, Z[i]);
    return 0;
}

static int nv_wrmsnormarray(int nvec, N_Vector *X, N_Vector *W, realtype *nrm)
{
    int i;
    for (i = 0; i < nvec; i++) nrm[i] = nv_wrmsnorm(X[i], W[i]);
    return 0;
}

static int nv_wrmsnormmaskarray(int nvec, N_Vector *X, N_Vector *W, N_Vector id, realtype *nrm)
{
    int i;
    for (i = 0; i < nvec; i++) nrm[i] = nv_wrmsnormmask(X[i], W[i], id);
    return 0;
}

/* Z[j][i] = a[j] X[i] + Y[j][i], for each i, each j */
static int nv_scaleaddmultiarray(int nvec, int nsum, realtype *a, N_Vector *X, N_Vector **Y,
                                 N_Vector **Z)
{
    int i, j;
    for (i = 0; i < nvec; i++)
        for (j = 0; j < nsum; j++) nv_linearsum(a[j], X[i], 1.0, Y[j][i], Z[j][i]);
    return 0;
}

/* Z[i] = sum over j of c[j] X[j][i] */
static int nv_linearcombinationarray(int nvec, int nsum, realtype *c, N_Vector **X, N_Vector *Z)
{
    int i, j;
    for (i = 0; i < nvec; i++) {
        nv_scale(c[0], X[0][i], Z[i]);
        for (j = 1; j < nsum; j++) axpy(c[j], X[j][i], Z[i]);
    }
    return 0;
}

static int nv_dotprodmultilocal(int nvec, N_Vector x, N_Vector *Y, realtype *d)
{
    return nv_dotprodmulti(nvec, x, Y, d);
}

static const struct _generic_N_Vector_Ops ops_template = {
    .nvgetvectorid = nv_id,
    .nvclone = hyd_nvec_clone,
    .nvcloneempty = hyd_nvec_clone_empty,
    .nvdestroy = hyd_nvec_destroy,
    .nvspace = nv_space,
    .nvgetarraypointer = nv_getarray,
    .nvsetarraypointer = nv_setarray,
    .nvgetlength = nv_length,
    .nvlinearsum = nv_linearsum,
    .nvconst = nv_const,
    .nvprod = nv_prod,
    .nvdiv = nv_div,
    .nvscale = nv_scale,
    .nvabs = nv_abs,
    .nvinv = nv_inv,
    .nvaddconst = nv_addconst,
    .nvdotprod = nv_dotprod,
    .nvmaxnorm = nv_maxnorm,
    .nvwrmsnorm = nv_wrmsnorm,
    .nvwrmsnormmask = nv_wrmsnormmask,
    .nvmin = nv_min,
    .nvwl2norm = nv_wl2norm,
    .nvl1norm = nv_l1norm,
    .nvcompare = nv_compare,
    .nvinvtest = nv_invtest,
    .nvconstrmask = nv_constrmask,
    .nvminquotient = nv_minquotient,
    .nvlinearcombination = nv_linearcombination,
    .nvscaleaddmulti = nv_scaleaddmulti,
    .nvdotprodmulti = nv_dotprodmulti,
    .nvlinearsumvectorarray = nv_linearsumarray,
    .nvscalevectorarray = nv_scalearray,
    .nvconstvectorarray = nv_constarray,
    .nvwrmsnormvectorarray = nv_wrmsnormarray,
    .nvwrmsnormmaskvectorarray = nv_wrmsnormmaskarray,
    .nvscaleaddmultivectorarray = nv_scaleaddmultiarray,
    .nvlinearcombinationvectorarray = nv_linearcombinationarray,
    .nvdotprodlocal = nv_dotprod,
    .nvmaxnormlocal = nv_maxnorm,
    .nvminlocal = nv_min,
    .nvl1normlocal = nv_l1norm,
    .nvinvtestlocal = nv_invtest,
    .nvconstrmasklocal = nv_constrmask,
    .nvminquotientlocal = nv_minquotient,
    .nvwsqrsumlocal = nv_wsqrsum,
    .nvwsqrsummasklocal = nv_wsqrsummask,
    .nvdotprodmultilocal = nv_dotprodmultilocal,
    .nvgetlocallength = nv_length,
};

/* --- construction ------------------------------------------------------------ */

static N_Vector make(sunindextype n, int with_data, const struct _generic_N_Vector_Ops *ops,
                     SUNContext ctx)
{
    size_t bytes = sizeof(block) + (with_data ? (size_t)n * sizeof(realtype) : 0);
    block *b;
    if (n < 0 || !ctx) return NULL;
    b = malloc(bytes);
    if (!b) return NULL;
    b->ops = *ops;
    b->c.n = n;
    b->c.axes = NULL;
    b->c.data = with_data ? b->data : NULL;
    b->v.content = &b->c;
    b->v.ops = &b->ops;
    b->v.sunctx = ctx;
    return &b->v;
}

N_Vector hyd_nvec_new(sunindextype n, SUNContext ctx)
{
    return make(n, 1, &ops_template, ctx);
}

N_Vector hyd_nvec_clone(N_Vector w)
{
    N_Vector v = make(LEN(w), 1, w->ops, w->sunctx);
    if (v) AXES(v) = AXES(w);
    return v;
}

N_Vector hyd_nvec_clone_empty(N_Vector w)
{
    N_Vector v = make(LEN(w), 0, w->ops, w->sunctx);
    if (v) AXES(v) = AXES(w);
    return v;
}

/* The block starts with the generic object (its first member). */
void hyd_nvec_destroy(N_Vector v)
{
    free(v);
}
