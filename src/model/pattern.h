/* pattern.h: the structure of the model's Jacobian, for the solvers' band and
 * sparse linear algebra (src/sim/jacobian.c). Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_PATTERN_H
#define HYD_PATTERN_H

#include "model.h"

/* Which derivatives may depend on which states, in any mode: dep (n x n, n =
 * hyd_sys_nstate: several axes too, axes.h; column-major) gets dep[j * n + i] = 1
 * where dy_i/dt may depend on y_j, 0 where it never does. A superset of every mode's Jacobian
 * (tests/c/test_linsol.c checks it against finite differences), with the
 * diagonal. */
void hyd_model_pattern(const hyd_model *m, unsigned char *dep);

#endif
