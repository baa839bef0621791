/* optim.h: derivative-free minimisation over NLopt (Nelder-Mead, BOBYQA, COBYLA
 * with inequality constraints) of an objective given as a callback. Knows NLopt
 * (loaded on first use: dynlib.h), not Lua; never prints. A callback that fails (returns nonzero) stops NLopt with
 * nlopt_force_stop: the failure unwinds through NLopt's own return, never by a
 * longjmp, and the caller reports what the callback recorded. The interrupt flag
 * (interrupt.h) stops it the same way. */
#ifndef HYD_OPTIM_H
#define HYD_OPTIM_H

enum hyd_opt_method { HYD_OPT_NELDERMEAD, HYD_OPT_BOBYQA, HYD_OPT_COBYLA, HYD_OPT_NMETHOD };
extern const char *const hyd_opt_method_names[HYD_OPT_NMETHOD];

/* f(ctx, x, &value): the objective at x; constraint k: value <= 0 is feasible.
 * Both return 0, or nonzero when they failed (the message is the callback's). */
typedef int (*hyd_opt_fn)(void *ctx, const double *x, double *value);
typedef int (*hyd_opt_cons_fn)(void *ctx, int k, const double *x, double *value);

typedef struct hyd_opt_problem {
    int method;              /* enum hyd_opt_method */
    int n;                   /* unknowns, >= 1 */
    const double *lo, *hi;   /* bounds, lo[i] < hi[i] */
    const double *step;      /* initial step per unknown, or NULL (NLopt's default) */
    hyd_opt_fn f;
    int ncons;               /* COBYLA only */
    hyd_opt_cons_fn cons;
    double cons_tol;         /* a constraint counts as met at value <= cons_tol */
    void *ctx;
    long max_evals;          /* objective evaluations, >= 1 */
    double xtol_rel, ftol_rel, ftol_abs;   /* 0 = not used */
} hyd_opt_problem;

typedef struct hyd_opt_result {
    double f;                /* the objective at x (the best found) */
    long evals;              /* objective evaluations */
    int code;                /* NLopt's nlopt_result */
    int failed;              /* 1: a callback failed (its own message is the caller's) */
    int interrupted;         /* 1: the interrupt flag stopped it */
    int ok;                  /* 1: NLopt reports success (a tolerance or max_evals met) */
    int unavailable;         /* 1: NLopt could not be loaded (dynlib.h; msg says why) */
    char msg[256];           /* what stopped it, in words */
} hyd_opt_result;

/* Minimises p->f from x (in: the start, out: the best point found). Returns 0 when
 * NLopt reports success, -1 otherwise (r says why). */
int hyd_optimize(const hyd_opt_problem *p, double *x, hyd_opt_result *r);

#endif
