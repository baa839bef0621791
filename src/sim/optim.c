/* optim.c: hyd_optimize over NLopt. The objective and constraint callbacks go
 * through trampolines that count evaluations, poll the interrupt flag and turn a
 * failed callback into nlopt_force_stop (NLopt then returns NLOPT_FORCED_STOP and
 * frees what it holds); nothing ever jumps across NLopt's frames. */
#include "optim.h"
#include "dynlib.h"
#include "interrupt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const hyd_opt_method_names[HYD_OPT_NMETHOD] = { "neldermead", "bobyqa", "cobyla" };

typedef struct {
    const hyd_opt_problem *p;
    const hyd_nlopt *nl;     /* NLopt's routines (dynlib.h) */
    nlopt_opt opt;
    hyd_opt_result *r;
    int k;                   /* a constraint's index */
} tramp;

/* Stops NLopt after a failed callback or an interrupt; NLopt ignores the value. */
static double stop(tramp *t, int interrupted)
{
    if (interrupted) t->r->interrupted = 1; else t->r->failed = 1;
    t->nl->force_stop(t->opt);
    return HUGE_VAL;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    tramp *t = data;
    double v = HUGE_VAL;
    (void)n; (void)grad;    /* derivative-free methods only: grad is NULL */
    if (t->r->failed || t->r->interrupted) return HUGE_VAL;
    if (hyd_interrupted()) return stop(t, 1);
    t->r->evals++;
    if (t->p->f(t->p->ctx, x, &v) != 0) return stop(t, 0);
    return isnan(v) ? HUGE_VAL : v;   /* NaN would poison the simplex */
}

static double constraint(unsigned n, const double *x, double *grad, void *data)
{
    tramp *t = data;
    double v = HUGE_VAL;
    (void)n; (void)grad;
    if (t->r->failed || t->r->interrupted) return HUGE_VAL;
    if (hyd_interrupted()) return stop(t, 1);
    if (t->p->cons(t->p->ctx, t->k, x, &v) != 0) return stop(t, 0);
    return isnan(v) ? HUGE_VAL : v;
}

static const char *code_text(int code)
{
    switch (code) {
    case NLOPT_SUCCESS: return "converged";
    case NLOPT_STOPVAL_REACHED: return "the stop value was reached";
    case NLOPT_FTOL_REACHED: return "converged: f changed by less than ftol";
    case NLOPT_XTOL_REACHED: return "converged: x changed by less than xtol";
    case NLOPT_MAXEVAL_REACHED: return "max_evals reached";
    case NLOPT_MAXTIME_REACHED: return "the time limit was reached";
    case NLOPT_INVALID_ARGS: return "NLopt refused the arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "stopped: roundoff limited the progress";
    case NLOPT_FORCED_STOP: return "stopped";
    default: return "NLopt failed";
    }
}

int hyd_optimize(const hyd_opt_problem *p, double *x, hyd_opt_result *r)
{
    static const nlopt_algorithm algs[HYD_OPT_NMETHOD] = {
        NLOPT_LN_NELDERMEAD, NLOPT_LN_BOBYQA, NLOPT_LN_COBYLA };
    tramp t, *ct = NULL;
    nlopt_result res;
    double f = HUGE_VAL;
    int k;

    memset(r, 0, sizeof *r);
    r->f = HUGE_VAL;
    if (p->method < 0 || p->method >= HYD_OPT_NMETHOD || p->n < 1
        || (p->ncons > 0 && p->method != HYD_OPT_COBYLA)) {
        r->code = NLOPT_INVALID_ARGS;
        snprintf(r->msg, sizeof r->msg, "%s", code_text(r->code));
        return -1;
    }
    t.nl = hyd_nlopt_get();
    if (!t.nl) {
        r->unavailable = 1;
        snprintf(r->msg, sizeof r->msg, "%s", hyd_nlopt_error());
        return -1;
    }
    t.p = p; t.r = r; t.k = -1;
    t.opt = t.nl->create(algs[p->method], (unsigned)p->n);
    if (!t.opt) {
        r->code = NLOPT_OUT_OF_MEMORY;
        snprintf(r->msg, sizeof r->msg, "out of memory (nlopt_create)");
        return -1;
    }
    res = t.nl->set_lower_bounds(t.opt, p->lo);
    if (res > 0) res = t.nl->set_upper_bounds(t.opt, p->hi);
    if (res > 0) res = t.nl->set_min_objective(t.opt, objective, &t);
    if (res > 0) res = t.nl->set_maxeval(t.opt, p->max_evals > 0x7fffffffL ? 0x7fffffff
                                                : (int)p->max_evals);
    if (res > 0 && p->xtol_rel > 0) res = t.nl->set_xtol_rel(t.opt, p->xtol_rel);
    if (res > 0 && p->ftol_rel > 0) res = t.nl->set_ftol_rel(t.opt, p->ftol_rel);
    if (res > 0 && p->ftol_abs > 0) res = t.nl->set_ftol_abs(t.opt, p->ftol_abs);
    if (res > 0 && p->step) res = t.nl->set_initial_step(t.opt, p->step);
    if (res > 0 && p->ncons > 0) {
        ct = calloc((size_t)p->ncons, sizeof *ct);
        if (!ct) res = NLOPT_OUT_OF_MEMORY;
    }
    for (k = 0; res > 0 && k < p->ncons; k++) {
        ct[k] = t;
        ct[k].k = k;
        res = t.nl->add_inequality_constraint(t.opt, constraint, &ct[k], p->cons_tol);
    }
    if (res > 0) res = t.nl->optimize(t.opt, x, &f);
    t.nl->destroy(t.opt);
    free(ct);
    r->code = (int)res;
    r->f = f;
    r->ok = res > 0 && !r->failed && !r->interrupted;
    if (r->interrupted) snprintf(r->msg, sizeof r->msg, "interrupted");
    else if (r->failed) snprintf(r->msg, sizeof r->msg, "stopped: a callback failed");
    else snprintf(r->msg, sizeof r->msg, "%s", code_text(r->code));
    return r->ok ? 0 : -1;
}
