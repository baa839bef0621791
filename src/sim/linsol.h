/* linsol.h: the linear solver behind a CVODE run's Newton iteration
 * (solver.linear_solver, simulate.h): the dense LU of dense.c with CVODE's own
 * difference-quotient Jacobian, or, for large systems, a band LU (band.c) or
 * KLU (SUNDIALS' sunlinsol_klu) on the Jacobian's structure (jacobian.c), the
 * Jacobian by coloured finite differences. Internal to src/sim (cvode.c). */
#ifndef HYD_LINSOL_H
#define HYD_LINSOL_H

#include "drive.h"
#include "jacobian.h"

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

typedef struct hyd_linsol_ctx {
    int kind;          /* enum hyd_linsol, resolved (never AUTO) */
    hyd_jac jac;       /* band and sparse: the structure */
    void *mem;         /* CVODE: its error weights and step for the increments */
    hyd_drive *d;
    double t;          /* the Jacobian's time, for its evaluations */
    long nfe;          /* right-hand sides the Jacobians evaluated */
} hyd_linsol_ctx;

/* ls for m's run with option o->linsol, and CVODE's matrix and solver for it.
 * 0, or -1 out of memory (*what: which constructor). hyd_linsol_free(ls) must
 * follow, whatever it returns. */
int hyd_linsol_make(hyd_linsol_ctx *ls, const hyd_model *m, const hyd_sim_opts *o,
                    SUNContext ctx, SUNMatrix *A, SUNLinearSolver *LS, const char **what);
/* After CVodeSetLinearSolver: the Jacobian CVODE takes (band and sparse: their
 * coloured differences; dense with several axes: each axis's columns as a one-axis
 * run has them; one axis dense: CVODE's own). The run's hyd_drive d is CVODE's
 * user data and carries ls (d->jac). */
int hyd_linsol_attach(hyd_linsol_ctx *ls, void *mem, hyd_drive *d);
void hyd_linsol_free(hyd_linsol_ctx *ls);

#endif
