/* lsq.h: bounded nonlinear least squares by Levenberg-Marquardt (cminpack's
 * lmder, MINPACK-1) over residuals and a Jacobian given by a callback, with the
 * covariance of the estimate. Knows cminpack (loaded on first use: dynlib.h), not
 * Lua; never prints. A callback
 * that fails stops lmder through its own return value (negative iflag), never by
 * a longjmp; the interrupt flag (interrupt.h) stops it the same way.
 *
 * Bounds by a transform, as MINUIT does: lmder moves u freely and the callback
 * sees p = lo + (hi - lo) (1 + sin u) / 2, always inside [lo, hi]; the Jacobian
 * the callback returns (with respect to p) is chained by dp/du =
 * (hi - lo) cos(u) / 2. The covariance is computed afterwards from a Jacobian with
 * respect to p itself at the estimate, so it does not depend on the transform. */
#ifndef HYD_LSQ_H
#define HYD_LSQ_H

enum hyd_lsq_call {
    HYD_LSQ_PROGRESS = 0,    /* an iteration starts at p: fvec holds its residuals (read only) */
    HYD_LSQ_RESIDUALS = 1,   /* fill fvec[0..m) at p */
    HYD_LSQ_JACOBIAN = 2     /* fill fjac[i + j m] = d fvec_i / d p_j at p */
};

/* Returns 0, or nonzero to stop (a failure: its message is the callback's). */
typedef int (*hyd_lsq_fn)(void *ctx, int call, int iter, const double *p, double *fvec,
                          double *fjac);

typedef struct hyd_lsq_problem {
    int m, n;                /* residuals, unknowns: 1 <= n <= m */
    const double *lo, *hi;   /* bounds, lo[j] < hi[j] */
    hyd_lsq_fn fn;
    void *ctx;
    double ftol, xtol, gtol; /* lmder's tolerances (xtol on u, which is O(1)) */
    int max_evals;           /* residual evaluations (lmder's maxfev) */
} hyd_lsq_problem;

typedef struct hyd_lsq_result {
    int info;                /* lmder's info (1..4 converged, 5 max_evals, 6..8 tolerances) */
    int ok;                  /* 1: converged (info 1..4) */
    int nfev, njev, iterations;
    double ssr;              /* sum of squared residuals at the estimate */
    int rank;                /* of the Jacobian at the estimate (n: full) */
    int failed;              /* 1: a callback failed */
    int interrupted;
    int unavailable;         /* 1: cminpack could not be loaded (dynlib.h; msg says why) */
    char msg[256];
} hyd_lsq_result;

/* Minimises sum fvec_i^2 from p (in: the start, strictly inside the bounds; out:
 * the estimate). Out: fvec[m] the residuals and fjac[m n] the Jacobian at the
 * estimate, cov[n n] = s^2 (J^T J)^-1 with s^2 = ssr / (m - rank) (the
 * pseudo-inverse when J is rank deficient; NaN where m == rank). Returns 0 when
 * lmder converged, -1 otherwise (r says why; the arrays hold the last point). */
int hyd_lsq(const hyd_lsq_problem *pr, double *p, double *fvec, double *fjac, double *cov,
            hyd_lsq_result *r);

/* cov[n n] = s^2 (J^T J)^-1 of the m x n Jacobian fjac (column-major, kept) with
 * s^2 = ssr / (m - rank); the columns are scaled to unit norm first, so the rank
 * test compares like with like. Returns the rank, or -1 when out of memory or
 * when cminpack cannot be loaded (hyd_cminpack_error()). */
int hyd_lsq_covariance(int m, int n, const double *fjac, double ssr, double *cov);

#endif
