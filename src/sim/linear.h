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

/* Eigenvalues of the n x n row-major matrix A into wr, wi. Returns LAPACK's info
 * (0 on success), or -100 when out of memory. */
int hyd_eig(int n, const double *A, double *wr, double *wi);

/* G = C (jw I - A)^-1 B + D for ny outputs (C is ny x n row-major). G holds
 * (re, im) pairs. Returns LAPACK's info (> 0: jw is an eigenvalue). */
int hyd_freqresp(int n, const double *A, const double *B, int ny, const double *C,
                 const double *D, double w, double *G);

#endif
