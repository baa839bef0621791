/* sparse.c: the CSC matrix operations of sparse.h. */
#include "sparse.h"

#include <string.h>

#include <sunmatrix/sunmatrix_sparse.h>

static int mat_zero(SUNMatrix A)   /* the values; the structure stays */
{
    memset(SM_DATA_S(A), 0, (size_t)SM_NNZ_S(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)   /* B = A, same capacity */
{
    const sunindextype n = SM_NP_S(A);
    if (SUNMatGetID(B) != SUNMATRIX_SPARSE || SM_NP_S(B) != n || SM_NNZ_S(B) < SM_NNZ_S(A)
        || SM_SPARSETYPE_S(A) != SM_SPARSETYPE_S(B))
        return SUNMAT_ILL_INPUT;
    memcpy(SM_INDEXPTRS_S(B), SM_INDEXPTRS_S(A), (size_t)(n + 1) * sizeof(sunindextype));
    memcpy(SM_INDEXVALS_S(B), SM_INDEXVALS_S(A), (size_t)SM_NNZ_S(A) * sizeof(sunindextype));
    memcpy(SM_DATA_S(B), SM_DATA_S(A), (size_t)SM_NNZ_S(A) * sizeof(realtype));
    return SUNMAT_SUCCESS;
}

static int mat_scaleaddi(realtype c, SUNMatrix A)   /* A = c A + I: the diagonal is there */
{
    const sunindextype n = SM_NP_S(A), *p = SM_INDEXPTRS_S(A), *r = SM_INDEXVALS_S(A);
    realtype *d = SM_DATA_S(A);
    sunindextype j, k;
    for (k = 0; k < p[n]; k++) d[k] *= c;
    for (j = 0; j < n; j++) {
        for (k = p[j]; k < p[j + 1] && r[k] != j; k++) {}
        if (k == p[j + 1]) return SUNMAT_ILL_INPUT;   /* no diagonal: not jacobian.c's */
        d[k] += 1.0;
    }
    return SUNMAT_SUCCESS;
}

void hyd_sparse_matrix_ops(SUNMatrix A)
{
    A->ops->zero = mat_zero;
    A->ops->copy = mat_copy;
    A->ops->scaleaddi = mat_scaleaddi;
}
