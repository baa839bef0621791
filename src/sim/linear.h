/* linear.h: linear analysis of the model about an operating point: Jacobians by
 * central differences of the C right-hand side, eigenvalues (LAPACK dgeev) and
 * frequency responses (LAPACK zgesv). Knows LAPACK, not Lua. */
#ifndef HYD_LINEAR_H
#define HYD_LINEAR_H

#include "../model/model.h"

/* A (n x n, row-major) = d(dy/dt)/dy and B (n) = d(dy/dt)/dycmd at (s, u) with the
 * mode frozen. Steps are relative to each state's magnitude and scale. */
void hyd_jacobian(const hyd_model *m, const hyd_mode *mode, const double *s, double u,
                  double *A, double *B);

/* The same for a system of one axis or several (axes.h): n = hyd_sys_nstate(m)
 * states, A n x n row-major (stride n, not HYD_NSTATE), B n x naxes row-major
 * (column k: d(dy/dt)/du_k), at (s, u[naxes]) with the modes frozen. A legacy
 * model gives hyd_jacobian's numbers in the compact layout. */
void hyd_sys_jacobian(const hyd_model *m, const hyd_mode *mode, const double *s,
                      const double *u, double *A, double *B);

/* What hyd_eig and hyd_freqresp return when LAPACK cannot be loaded (lapack.h:
 * hyd_lapack_error() says why). */
#define HYD_NO_LAPACK (-101)

/* Eigenvalues of the n x n row-major matrix A into wr, wi. Returns LAPACK's info
 * (0 on success), -100 when out of memory, or HYD_NO_LAPACK. */
int hyd_eig(int n, const double *A, double *wr, double *wi);

/* G = C (jw I - A)^-1 B + D for ny outputs (C is ny x n row-major). G holds
 * (re, im) pairs. Returns LAPACK's info (> 0: jw is an eigenvalue), -100 when
 * out of memory, or HYD_NO_LAPACK. */
int hyd_freqresp(int n, const double *A, const double *B, int ny, const double *C,
                 const double *D, double w, double *G);

#endif
