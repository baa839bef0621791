/* sparse.h: the operations CVODE's Newton set-up calls on the KLU path's
 * compressed-column matrix (linsol.c), compiled with the project's flags
 * (Debian's libsundials is not optimised). Plain SUNDIALS 6.4, no Lua. */
#ifndef HYD_SPARSE_H
#define HYD_SPARSE_H

#include <sundials/sundials_matrix.h>

/* Replaces zero, copy and scale-add-identity of a SUNDIALS CSC matrix A whose
 * structure stays fixed and holds the diagonal (jacobian.c's): zero keeps the
 * structure, copy and scale-add-identity need none of SUNDIALS' reallocation. */
void hyd_sparse_matrix_ops(SUNMatrix A);

#endif
