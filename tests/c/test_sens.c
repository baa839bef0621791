/* test_sens.c: forward sensitivities (src/sim/sens.c) against what the equations
 * give by hand: INITIAL's pressure split, and the jump at a breakaway whose time
 * moves with the breakaway force (a horizontal piston, valve shut, under a load
 * ramp: tau = t0 + FSTK/rate, so dtau/dFSTK = 1/rate and d(xdot)/dFSTK jumps to
 * -(FSTK - FCOL)/(M rate)); the parameters refused; a failed run's rows and
 * sensitivities kept and freed (ASan/valgrind in .ci/run watch this binary);
 * three identical axes on an ideal supply: each axis's own parameter gives the
 * one-axis sensitivity there and exactly 0 elsewhere, a shared one the one-axis
 * sensitivity in every axis. */
#include <stdlib.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/model.h"
#include "model/schema.h"
#include "model/supply.h"
#include "sim/sens.h"

static double sens_at(const hyd_sens_result *sr, const hyd_sens_opts *so, size_t row, int q, int j)
{
    return sr->data[row * (size_t)sr->width + (size_t)(q * so->np + j)];
}

static void opts_for(hyd_sens_opts *so, const char *path)
{
    memset(so, 0, sizeof *so);
    so->np = 1;
    so->par[0] = hyd_param_find_path(path);
    so->ncol = 3;
    so->col[0] = HYD_COL_X;
    so->col[1] = HYD_COL_XDOT;
    so->col[2] = HYD_COL_PCAP;
}

/* IPROD = (POILCG ACAP - FSTAT)/(AROD + ACAP), IPCAP = POILCG - IPROD: one more
 * lbf of load raises PCAP(0) by 1/(ACAP + AROD) (eq. of section 3, vertical rod). */
static void test_initial(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_sens_opts so;
    hyd_sens_result sr;
    hyd_result r;
    hyd_sim_opts o;
    char err[128];
    hyd_signal *zero = hyd_signal_const(0.0);
    hyd_input in = sig_input(zero);
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    opts_for(&so, "actuator.weight_load");
    hyd_sim_defaults(&o);
    o.t_end = 0.01;
    o.output_dt = 1e-3;
    CHECK_INT(0, hyd_sensitivity(&m, &in, &o, &so, &r, &sr));
    CHECK_INT((long)r.nrows, (long)sr.nrows);
    CHECK_NEAR(1.0 / (m.d.acap + m.d.arod), sens_at(&sr, &so, 0, 2, 0), 1e-8 / (m.d.acap + m.d.arod));
    CHECK_NEAR(0.0, sens_at(&sr, &so, 0, 0, 0), 0);   /* x0 = ALL whatever the load */
    hyd_result_free(&r);
    hyd_sens_result_free(&sr);
    hyd_signal_release(zero);
}

static void test_breakaway_jump(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_sens_opts so;
    hyd_sens_result sr;
    hyd_result r;
    hyd_sim_opts o;
    char err[128];
    const double rate = 200.0, t0 = 0.1;
    hyd_signal *zero = hyd_signal_const(0.0), *k = hyd_signal_const(rate),
               *ramp = hyd_signal_ramp(t0), *load = hyd_signal_mul(k, ramp);
    hyd_input in = sig_input(zero), lin = sig_input(load);
    double tau, mass, expect;
    size_t i, after = 0;
    p.angle = 0.0;   /* horizontal: FTOTL = the load force while stuck */
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    tau = t0 + p.fstk / rate;
    mass = m.d.mtotl;
    opts_for(&so, "actuator.stick_force");
    hyd_sim_defaults(&o);
    o.rtol = 1e-10;
    hyd_sim_atol_for(o.rtol, o.atol);
    o.t_end = 0.5;
    o.output_dt = 1e-4;
    o.load = &lin;
    CHECK_INT(0, hyd_sensitivity(&m, &in, &o, &so, &r, &sr));
    CHECK(sr.jumps >= 2 && sr.nondiff == 0);
    for (i = 0; i < r.nrows; i++) {
        double t = r.data[i * HYD_NCOL + HYD_COL_T];
        if (t < tau - 1e-9) {           /* stuck: nothing depends on FSTK yet */
            if (sens_at(&sr, &so, i, 1, 0) != 0 || sens_at(&sr, &so, i, 2, 0) != 0) break;
        } else if (!after && t > tau) {
            after = i;
        }
    }
    CHECK(i == r.nrows);
    CHECK(after > 0);
    /* xdot = (FSTK - FCOL)(t - tau)/M + ... just after: its derivative in FSTK is
     * -(FSTK - FCOL)/M dtau/dFSTK + (t - tau)/M, to (t - tau)^2 */
    {
        double t = r.data[after * HYD_NCOL + HYD_COL_T];
        expect = -(p.fstk - p.fcol) / (mass * rate) + (t - tau) / mass;
        CHECK_NEAR(expect, sens_at(&sr, &so, after, 1, 0), 1e-3 * fabs(expect));
    }
    hyd_result_free(&r);
    hyd_sens_result_free(&sr);
    hyd_signal_release(zero);
    hyd_signal_release(k);
    hyd_signal_release(ramp);
    hyd_signal_release(load);
}

static void test_refused(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[256];
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("fluid.bulk_modulus"), err, sizeof err) == 0);
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("valve.bandwidth_hz"), err, sizeof err) == 0);
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("valve.order"), err, sizeof err) == -1
          && strstr(err, "not a continuous parameter"));
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("actuator.end_stop"), err, sizeof err) == -1);
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("valve.rate_limit"), err, sizeof err) == -1
          && strstr(err, "switches it off"));
    CHECK(hyd_sens_param_check(&m, hyd_param_find_path("pump.compensator_pressure"), err, sizeof err) == -1);
}

/* A run out of steps: status -1, its rows with their sensitivities, all freed. */
static void test_failure_keeps_rows(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_sens_opts so;
    hyd_sens_result sr;
    hyd_result r;
    hyd_sim_opts o;
    char err[128];
    hyd_signal *k = hyd_signal_const(0.3), *s = hyd_signal_step(0.2), *cmd = hyd_signal_mul(k, s);
    hyd_input in = sig_input(cmd);
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    opts_for(&so, "fluid.bulk_modulus");
    hyd_sim_defaults(&o);
    o.max_steps = 200;
    CHECK_INT(-1, hyd_sensitivity(&m, &in, &o, &so, &r, &sr));
    CHECK(r.nrows > 1 && r.nrows == sr.nrows && strstr(r.msg, "max_steps") != NULL);
    hyd_result_free(&r);
    hyd_sens_result_free(&sr);
    hyd_signal_release(k);
    hyd_signal_release(s);
    hyd_signal_release(cmd);
}

/* Three copies of the paper's axis on an ideal supply, one command (the valve
 * moves: limits, stick/slip): the parameters valve.rated_flow of axis 1 and the
 * shared fluid.bulk_modulus against the one-axis run of both. Each axis is held
 * to its one-axis tolerance (nvec.h) with its one-axis Jacobian columns
 * (linsol.c), and axis 1's events are differentiated on their own (sens.c), so
 * the agreement is to rounding (bit for bit today). */
static void test_identical_axes(void)
{
    static const char *const names[] = { "a0", "a1", "a2" };
    enum { NA = 3 };
    hyd_params p = table1(), ps[NA];
    hyd_model m1, m;
    hyd_axes *ax = malloc(sizeof *ax);
    hyd_sens_opts *so1 = calloc(1, sizeof *so1), *so = calloc(1, sizeof *so);
    hyd_sens_result sr1, sr;
    hyd_result r1, r;
    hyd_sim_opts o;
    char err[512];
    hyd_signal *k = hyd_signal_const(0.3), *s0 = hyd_signal_step(0.2), *s1 = hyd_signal_step(0.6),
               *d = hyd_signal_sub(s0, s1), *cmd = hyd_signal_mul(k, d);
    hyd_input in1 = sig_input(cmd), in[NA];
    const int cols[] = { HYD_COL_X, HYD_COL_XDOT, HYD_COL_PCAP };
    const int nc = (int)(sizeof cols / sizeof cols[0]);
    double worst_own = 0, worst_shared = 0, size = 0, other = 0;
    size_t i;
    int a, q, j;
    if (!CHECK(ax && so1 && so)) goto out;
    p.supply_kind = HYD_SUPPLY_IDEAL;
    for (a = 0; a < NA; a++) {
        ps[a] = p;
        in[a] = in1;
    }
    CHECK(hyd_model_init(&m1, &p, err, sizeof err) == 0);
    if (!CHECK(hyd_model_init_axes(&m, ax, NA, ps, names, err, sizeof err) == 0)) goto out;
    so1->np = so->np = 2;
    so1->par[0] = so->par[0] = hyd_param_find_path("valve.rated_flow");
    so1->par[1] = so->par[1] = hyd_param_find_path("fluid.bulk_modulus");
    so->axis[0] = 1;
    so->axis[1] = -1;
    so1->ncol = nc;
    so->ncol = nc * NA;
    for (q = 0; q < nc; q++) {
        so1->col[q] = cols[q];
        for (a = 0; a < NA; a++) {
            so->col[a * nc + q] = cols[q];
            so->col_axis[a * nc + q] = a;
        }
    }
    hyd_sim_defaults(&o);
    o.t_end = 1.0;
    o.output_dt = 1e-3;
    CHECK_INT(0, hyd_sensitivity(&m1, &in1, &o, so1, &r1, &sr1));
    CHECK_INT(0, hyd_sensitivity(&m, in, &o, so, &r, &sr));
    CHECK_INT(r1.stats.steps, r.stats.steps);
    CHECK(r1.stats.events > 0 && sr.jumps == sr1.jumps && sr.nondiff == sr1.nondiff);
    CHECK(r.nrows == r1.nrows && sr.nrows == r.nrows);
    for (i = 0; i < r.nrows && i < r1.nrows; i++)
        for (q = 0; q < nc; q++)
            for (a = 0; a < NA; a++)
                for (j = 0; j < 2; j++) {
                    const double one = sens_at(&sr1, so1, i, q, j);
                    const double v = sens_at(&sr, so, i, a * nc + q, j);
                    if (j == 0 && a != 1) other = fmax(other, fabs(v));
                    else if (j == 0) worst_own = fmax(worst_own, fabs(v - one));
                    else worst_shared = fmax(worst_shared, fabs(v - one) / fmax(fabs(one), 1e-300));
                    if (j == 0 && q == 0) size = fmax(size, fabs(one));
                }
    CHECK(size > 0);
    CHECK(worst_own <= 1e-12 * size);   /* axis 1's x, xdot, pcap: the one-axis ones */
    CHECK(worst_shared <= 1e-12);       /* every axis's response to the shared one */
    CHECK(other == 0);                  /* the ideal supply couples nothing */
    hyd_result_free(&r1);
    hyd_result_free(&r);
    hyd_sens_result_free(&sr1);
    hyd_sens_result_free(&sr);
out:
    free(ax);
    free(so1);
    free(so);
    hyd_signal_release(k);
    hyd_signal_release(s0);
    hyd_signal_release(s1);
    hyd_signal_release(d);
    hyd_signal_release(cmd);
}

int main(void)
{
    test_initial();
    test_breakaway_jump();
    test_refused();
    test_failure_keeps_rows();
    test_identical_axes();
    return check_summary();
}
