/* test_rk4.c: the fixed-step RK4 driver (src/sim/rk4.c) without Lua: agreement
 * with CVODE's BDF on case 1, located events (the switching function is ~0 at
 * each event), the step grid and its counts, and the dt check. Parameters:
 * Table I, by hand (as test_model.c). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "sim/signal.h"
#include "sim/simulate.h"
#include "fixtures.h"




int main(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128];
    hyd_signal *cmd = case1();
    hyd_input in = sig_input(cmd);
    double breaks[4];
    hyd_sim_opts o;
    hyd_result ref, r;
    size_t i, nb;
    double dx = 0.0;

    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    nb = hyd_signal_breakpoints(cmd, breaks, 4);
    CHECK(nb == 2);

    hyd_sim_defaults(&o);
    o.rtol = 1e-9;
    hyd_sim_atol_for(o.rtol, o.atol);
    CHECK(hyd_simulate(&m, &in, &o, &ref) == 0);

    /* dt = 1e-4: within 1e-5 in of BDF at rtol 1e-9 (tests/spec/solver_spec.lua
     * derives the bound), the same events */
    o.method = HYD_METHOD_RK4;
    o.dt = 1e-4;
    CHECK(hyd_simulate(&m, &in, &o, &r) == 0);
    CHECK_INT((long)ref.nrows, (long)r.nrows);
    for (i = 0; i < r.nrows && i < ref.nrows; i++)
        dx = fmax(dx, fabs(r.data[i * HYD_NCOL + HYD_COL_X] - ref.data[i * HYD_NCOL + HYD_COL_X]));
    CHECK(dx <= 1e-5);
    CHECK_INT(ref.stats.events, r.stats.events);
    CHECK_INT(0, r.stats.jac_evals);
    CHECK_INT(4 * r.stats.steps + r.stats.restarts + 1, r.stats.rhs_evals);
    CHECK(r.stats.steps >= 10000 && r.stats.steps <= 10000 + r.stats.restarts);
    /* breakaway located inside a step: the piston is stuck at 0.2 and free at 0.201 */
    CHECK(r.data[200 * HYD_NCOL + HYD_COL_STUCK] == 1.0);
    CHECK(r.data[201 * HYD_NCOL + HYD_COL_STUCK] == 0.0);
    CHECK(r.data[201 * HYD_NCOL + HYD_COL_XDOT] > 0.0);
    hyd_result_free(&r);

    /* a bad dt is a failed run with a message, not a crash */
    o.dt = 0.0;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "dt") != NULL);
    hyd_result_free(&r);
    o.dt = NAN;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    hyd_result_free(&r);

    /* max_steps stops the run with the rows so far */
    o.dt = 1e-3;
    o.max_steps = 100;
    CHECK(hyd_simulate(&m, &in, &o, &r) == -1);
    CHECK(strstr(r.msg, "max_steps") != NULL);
    CHECK(r.nrows > 50 && r.nrows < 200);
    hyd_result_free(&r);

    hyd_result_free(&ref);
    hyd_signal_release(cmd);
    return check_summary();
}
