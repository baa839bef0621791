/* dynlib.h: cminpack (hyd.fit's Levenberg-Marquardt, lsq.c) and NLopt
 * (hyd.optimize, optim.c), loaded on first use as LAPACK is (lapack.h): hydlua
 * and hyd.core do not link them, since each library mapped costs every process
 * its start-up time (two: ~0.5 ms of CPU here) and most scripts never fit or
 * optimise. The routines' types come from the libraries' own headers (their -dev
 * packages stay build dependencies). Knows no Lua. */
#ifndef HYD_DYNLIB_H
#define HYD_DYNLIB_H

#include <cminpack.h>
#include <nlopt.h>

/* The cminpack routines lsq.c calls. */
typedef struct hyd_cminpack {
    __typeof__(lmder) *lmder;
    __typeof__(qrfac) *qrfac;
    __typeof__(covar1) *covar1;
} hyd_cminpack;

/* The NLopt routines optim.c calls. */
typedef struct hyd_nlopt {
    __typeof__(nlopt_create) *create;
    __typeof__(nlopt_destroy) *destroy;
    __typeof__(nlopt_set_lower_bounds) *set_lower_bounds;
    __typeof__(nlopt_set_upper_bounds) *set_upper_bounds;
    __typeof__(nlopt_set_min_objective) *set_min_objective;
    __typeof__(nlopt_set_maxeval) *set_maxeval;
    __typeof__(nlopt_set_xtol_rel) *set_xtol_rel;
    __typeof__(nlopt_set_ftol_rel) *set_ftol_rel;
    __typeof__(nlopt_set_ftol_abs) *set_ftol_abs;
    __typeof__(nlopt_set_initial_step) *set_initial_step;
    __typeof__(nlopt_add_inequality_constraint) *add_inequality_constraint;
    __typeof__(nlopt_optimize) *optimize;
    __typeof__(nlopt_force_stop) *force_stop;
} hyd_nlopt;

/* The library, loaded once (thread-safe); NULL when it cannot be, with the
 * reason (the library's file, dlerror's text, the Debian package to install)
 * in hyd_cminpack_error() / hyd_nlopt_error(). */
const hyd_cminpack *hyd_cminpack_get(void);
const char *hyd_cminpack_error(void);
const hyd_nlopt *hyd_nlopt_get(void);
const char *hyd_nlopt_error(void);

#endif
