/* simulate.c: the public face of the solver driver (simulate.h): defaults,
 * tolerances, the result's lifetime, and hyd_simulate, which hands the run to
 * the CVODE loop (cvode.c), the RK4 loop (rk4.c) or the embedded Runge-Kutta
 * loop (erk.c). The discrete side they share is drive.c. */
#include "drive.h"
#include "rowbuf.h"

#include <stdlib.h>
#include <string.h>

const char *const hyd_method_names[HYD_NMETHOD + 1] = { "bdf", "adams", "rk4", "erk", NULL };

void hyd_sim_atol_for(double rtol, double *atol)
{
    int i;
    for (i = 0; i < HYD_NSTATE; i++) atol[i] = rtol * hyd_states[i].scale;  /* states.c */
}

void hyd_sim_defaults(hyd_sim_opts *o)
{
    memset(o, 0, sizeof *o);
    o->t_end = 1.0;
    o->output_dt = 1e-3;
    o->method = HYD_METHOD_BDF;
    o->rtol = 1e-6;
    hyd_sim_atol_for(o->rtol, o->atol);
    o->max_steps = 1000000;
    o->max_events = 100000;
}

int hyd_simulate(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                 hyd_result *r)
{
    memset(r, 0, sizeof *r);
    if (o->method == HYD_METHOD_RK4) hyd_rk4_run(m, cmd, o, r);
    else if (o->method == HYD_METHOD_ERK) hyd_erk_run(m, cmd, o, r);
    else hyd_cvode_run(m, cmd, o, r);
    if (r->interrupted) {   /* the loop's poll (drive.c) stopped it: not a failure */
        r->status = HYD_STATUS_INTERRUPTED;
        r->flag = 0;
    }
    return r->status;
}

void hyd_result_free(hyd_result *r)
{
    hyd_rowbuf_put(r->data);   /* kept for the next run (rowbuf.h) */
    free(r->xdata);
    r->data = NULL;
    r->xdata = NULL;
    r->nrows = r->cap = 0;
}
