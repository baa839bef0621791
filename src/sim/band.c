/* band.c: the permuted band solver of band.h. The factorisation is SUNDIALS'
 * SUNDlsMat_bandGBTRF/GBTRS (column-oriented Gaussian elimination within the
 * band, partial pivoting, the negated multipliers stored below the diagonal, the
 * fill-in in the upper smu - mu rows of the storage), here compiled with the
 * project's flags: Debian's libsundials is not optimised, and its band LU took
 * more than dense.c's full LU on 134 states (bench/linsol.c). */
#include "band.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sunmatrix/sunmatrix_band.h>

static sunindextype min_i(sunindextype a, sunindextype b) { return a < b ? a : b; }

/* a: the columns of the band storage (element (i, j) at a[j][i - j + smu]),
 * n x n, lower bandwidth ml, storage upper bandwidth smu >= mu + ml. 0, or
 * k + 1 when the k-th pivot is zero. */
long hyd_band_factor(realtype **a, sunindextype n, sunindextype ml, sunindextype smu,
                     sunindextype *piv)
{
    sunindextype i, j, k;
    for (k = 0; k + 1 < n; k++) {
        realtype *restrict ck = a[k], mult;
        const sunindextype last_row = min_i(n - 1, k + ml), last_col = min_i(k + smu, n - 1);
        sunindextype l = k;
        int swap;
        for (i = k + 1; i <= last_row; i++)
            if (fabs(ck[i - k + smu]) > fabs(ck[l - k + smu])) l = i;
        piv[k] = l;
        if (ck[l - k + smu] == 0.0) return (long)k + 1;
        swap = l != k;
        if (swap) {
            const realtype t = ck[l - k + smu];
            ck[l - k + smu] = ck[smu];
            ck[smu] = t;
        }
        mult = -1.0 / ck[smu];
        for (i = k + 1; i <= last_row; i++) ck[i - k + smu] *= mult;
        for (j = k + 1; j <= last_col; j++) {
            realtype *restrict cj = a[j];
            const realtype akj = cj[l - j + smu];
            if (swap) {
                cj[l - j + smu] = cj[k - j + smu];
                cj[k - j + smu] = akj;
            }
            if (akj != 0.0)
                for (i = k + 1; i <= last_row; i++) cj[i - j + smu] += akj * ck[i - k + smu];
        }
    }
    if (n > 0) {
        piv[n - 1] = n - 1;
        if (a[n - 1][smu] == 0.0) return (long)n;
    }
    return 0;
}

/* Solves A x = b with hyd_band_factor's factors, b overwritten by x. */
void hyd_band_solve(realtype **a, sunindextype n, sunindextype ml, sunindextype smu,
                    const sunindextype *piv, realtype *restrict b)
{
    sunindextype i, k;
    for (k = 0; k + 1 < n; k++) {   /* L y = P b */
        const sunindextype l = piv[k], last_row = min_i(n - 1, k + ml);
        const realtype *restrict dk = a[k] + smu;
        const realtype mult = b[l];
        if (l != k) {
            b[l] = b[k];
            b[k] = mult;
        }
        for (i = k + 1; i <= last_row; i++) b[i] += mult * dk[i - k];
    }
    for (k = n - 1; k >= 0; k--) {   /* U x = y */
        const realtype *restrict dk = a[k] + smu;
        const sunindextype first_row = k - smu > 0 ? k - smu : 0;
        realtype mult;
        b[k] /= dk[0];
        mult = -b[k];
        for (i = first_row; i < k; i++) b[i] += mult * dk[i - k];
    }
}

typedef struct band_solver {
    struct _generic_SUNLinearSolver s;
    struct _generic_SUNLinearSolver_Ops ops;
    sunindextype n;
    long last_flag;
    sunindextype *piv;
    int *perm;
    realtype *w;          /* the right-hand side in the band's order */
} band_solver;

#define BS(S) ((band_solver *)(S))

static SUNLinearSolver_Type ls_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID ls_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int ls_initialize(SUNLinearSolver S)
{
    BS(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

/* A holds M in the band's order, factored in place (CVODE copies J afresh);
 * its storage has room for the fill-in (SUNBandMatrix: smu = mu + ml). */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    if (!A || SUNMatGetID(A) != SUNMATRIX_BAND || SM_COLUMNS_B(A) != BS(S)->n
        || SM_SUBAND_B(A) < SM_UBAND_B(A) + SM_LBAND_B(A)) {
        BS(S)->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    BS(S)->last_flag = hyd_band_factor(SM_COLS_B(A), BS(S)->n, SM_LBAND_B(A), SM_SUBAND_B(A),
                                       BS(S)->piv);
    return BS(S)->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol)
{
    band_solver *s = BS(S);
    realtype *xd = x->ops->nvgetarraypointer(x);
    const realtype *bd = b->ops->nvgetarraypointer(b);
    sunindextype k;
    (void)tol;
    for (k = 0; k < s->n; k++) s->w[k] = bd[s->perm[k]];
    hyd_band_solve(SM_COLS_B(A), s->n, SM_LBAND_B(A), SM_SUBAND_B(A), s->piv, s->w);
    for (k = 0; k < s->n; k++) xd[s->perm[k]] = s->w[k];
    s->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static sunindextype ls_lastflag(SUNLinearSolver S) { return BS(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long *lrw, long *liw)
{
    *lrw = (long)BS(S)->n;
    *liw = 2 + 2 * (long)BS(S)->n;
    return SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S)
{
    free(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver hyd_band_solver(sunindextype n, const int *perm, SUNContext ctx)
{
    band_solver *s;
    if (n < 1 || !ctx) return NULL;
    s = calloc(1, sizeof *s + (size_t)n * (sizeof *s->w + sizeof *s->piv + sizeof *s->perm));
    if (!s) return NULL;
    s->w = (realtype *)(void *)(s + 1);
    s->piv = (sunindextype *)(void *)(s->w + n);
    s->perm = (int *)(void *)(s->piv + n);
    memcpy(s->perm, perm, (size_t)n * sizeof *perm);
    s->ops.gettype = ls_type;
    s->ops.getid = ls_id;
    s->ops.initialize = ls_initialize;
    s->ops.setup = ls_setup;
    s->ops.solve = ls_solve;
    s->ops.lastflag = ls_lastflag;
    s->ops.space = ls_space;
    s->ops.free = ls_free;
    s->s.ops = &s->ops;
    s->s.content = &s->n;
    s->s.sunctx = ctx;
    s->n = n;
    return &s->s;
}

/* --- the matrix operations CVODE's Newton set-up calls ------------------------
 * On the whole storage, fill-in rows included: CVODE's saved Jacobian, which A
 * is copied from, has zeros there (zeroed, then filled within the band). */

static int same_shape(SUNMatrix A, SUNMatrix B)
{
    return SUNMatGetID(B) == SUNMATRIX_BAND && SM_COLUMNS_B(A) == SM_COLUMNS_B(B)
        && SM_UBAND_B(A) == SM_UBAND_B(B) && SM_LBAND_B(A) == SM_LBAND_B(B)
        && SM_SUBAND_B(A) == SM_SUBAND_B(B);
}

static int mat_zero(SUNMatrix A)
{
    memset(SM_DATA_B(A), 0, (size_t)SM_LDATA_B(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)   /* B = A */
{
    if (!same_shape(A, B)) return SUNMAT_ILL_INPUT;
    memcpy(SM_DATA_B(B), SM_DATA_B(A), (size_t)SM_LDATA_B(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_scaleaddi(realtype c, SUNMatrix A)   /* A = c A + I */
{
    realtype *restrict d = SM_DATA_B(A);
    const sunindextype len = SM_LDATA_B(A), n = SM_COLUMNS_B(A);
    sunindextype k;
    for (k = 0; k < len; k++) d[k] *= c;
    for (k = 0; k < n; k++) SM_COLUMN_B(A, k)[0] += 1.0;   /* SM_COLUMN_B: the diagonal */
    return SUNMAT_SUCCESS;
}

void hyd_band_matrix_ops(SUNMatrix A)
{
    A->ops->zero = mat_zero;
    A->ops->copy = mat_copy;
    A->ops->scaleaddi = mat_scaleaddi;
}
