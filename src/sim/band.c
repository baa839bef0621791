/* band.c: the permuted band solver of band.h. The factorisation is SUNDIALS'
 * SUNDlsMat_bandGBTRF/GBTRS (column-oriented Gaussian elimination within the
 * band, partial pivoting, the negated multipliers stored below the diagonal, the
 * fill-in in the upper smu - mu rows of the storage), here compiled with the
 * project's flags: Debian's libsundials is not optimised, and its band LU took
 * more than dense.c's full LU on 134 states (bench/linsol.c). */
#include "band.h"
#include "dense.h"   /* the direct solvers' shell */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sunmatrix/sunmatrix_band.h>

static sunindextype min_i(sunindextype a, sunindextype b) { return a < b ? a : b; }

/* a: the columns of the band storage (element (i, j) at a[j][i - j + smu]),
 * n x n, bandwidths mu and ml, storage upper bandwidth smu >= mu + ml. 0, or
 * k + 1 when the k-th pivot is zero. *ub: U's upper bandwidth, mu + the
 * farthest pivot row (a row swapped up from k + d brings entries to k + d + mu,
 * and updates from the rows above reach no farther), at most smu: M = I - gamma J
 * pivots little, and the solve then skips the fill-in room left empty. */
long hyd_band_factor(realtype **a, sunindextype n, sunindextype mu, sunindextype ml,
                     sunindextype smu, sunindextype *piv, sunindextype *ub)
{
    sunindextype i, j, k, d = 0;
    *ub = smu;
    for (k = 0; k + 1 < n; k++) {
        realtype *restrict ck = a[k], mult;
        const sunindextype last_row = min_i(n - 1, k + ml), last_col = min_i(k + smu, n - 1);
        sunindextype l = k;
        int swap;
        for (i = k + 1; i <= last_row; i++)
            if (fabs(ck[i - k + smu]) > fabs(ck[l - k + smu])) l = i;
        piv[k] = l;
        if (ck[l - k + smu] == 0.0) return (long)k + 1;
        if (l - k > d) d = l - k;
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
    *ub = mu + d < smu ? mu + d : smu;
    return 0;
}

/* Solves A x = b with hyd_band_factor's factors (ub its *ub), b overwritten by x. */
void hyd_band_solve(realtype **a, sunindextype n, sunindextype ml, sunindextype smu,
                    sunindextype ub, const sunindextype *piv, realtype *restrict b)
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
        const sunindextype first_row = k - ub > 0 ? k - ub : 0;
        realtype mult;
        b[k] /= dk[0];
        mult = -b[k];
        for (i = first_row; i < k; i++) b[i] += mult * dk[i - k];
    }
}

typedef struct band_solver {
    hyd_direct h;         /* dense.h's shell */
    sunindextype ub;      /* U's upper bandwidth (hyd_band_factor) */
    sunindextype *piv;
    int *perm;
    realtype *w;          /* the right-hand side in the band's order */
} band_solver;

#define BS(S) ((band_solver *)(S))

/* A holds M in the band's order, factored in place (CVODE copies J afresh);
 * its storage has room for the fill-in (SUNBandMatrix: smu = mu + ml). */
static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    if (!A || SUNMatGetID(A) != SUNMATRIX_BAND || SM_COLUMNS_B(A) != BS(S)->h.n
        || SM_SUBAND_B(A) < SM_UBAND_B(A) + SM_LBAND_B(A)) {
        BS(S)->h.last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    BS(S)->h.last_flag = hyd_band_factor(SM_COLS_B(A), BS(S)->h.n, SM_UBAND_B(A),
                                         SM_LBAND_B(A), SM_SUBAND_B(A), BS(S)->piv, &BS(S)->ub);
    return BS(S)->h.last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol)
{
    band_solver *s = BS(S);
    realtype *xd = x->ops->nvgetarraypointer(x);
    const realtype *bd = b->ops->nvgetarraypointer(b);
    sunindextype k;
    (void)tol;
    for (k = 0; k < s->h.n; k++) s->w[k] = bd[s->perm[k]];
    hyd_band_solve(SM_COLS_B(A), s->h.n, SM_LBAND_B(A), SM_SUBAND_B(A), s->ub, s->piv, s->w);
    for (k = 0; k < s->h.n; k++) xd[s->perm[k]] = s->w[k];
    s->h.last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

SUNLinearSolver hyd_band_solver(sunindextype n, const int *perm, SUNContext ctx)
{
    const size_t m = n > 0 ? (size_t)n : 0;
    band_solver *s = hyd_direct_new(sizeof *s + m * (sizeof *s->w + sizeof *s->piv + sizeof *s->perm),
                                    n, ctx, ls_setup, ls_solve);
    if (!s) return NULL;
    s->w = (realtype *)(void *)(s + 1);
    s->piv = (sunindextype *)(void *)(s->w + n);
    s->perm = (int *)(void *)(s->piv + n);
    memcpy(s->perm, perm, m * sizeof *perm);
    return &s->h.s;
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
