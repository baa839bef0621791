/* test_valve.c: the spool dynamics of src/model/valve.c and how the model lays
 * out its state: eq. (10) and its second-order form, the rate limit's switching
 * functions and modes, hyd_model_nstate. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/model.h"
#include "model/valve.h"

static void test_first_order(void)
{
    hyd_params p = table1();
    hyd_spool sp;
    double lo, hi;
    hyd_valve_spool(&p, 0, 0.1, 0.0, 0.3, &sp);
    CHECK_NEAR(0.2 / p.tau, sp.ydot, 1e-12);          /* eq. (10) */
    CHECK(sp.acc == 0.0);
    hyd_valve_rate_roots(&p, 0, &sp, &lo, &hi);       /* no limit: inactive */
    CHECK(lo == 1.0 && hi == 1.0);
    CHECK_INT(0, hyd_valve_rate_mode(&p, 0, 0.0, &sp));
    p.rate_limit = 5.0;                               /* 0.2/tau = 31.4 /s > 5 */
    hyd_valve_rate_roots(&p, 0, &sp, &lo, &hi);
    CHECK_NEAR(5.0 - 0.2 / p.tau, hi, 1e-12);
    CHECK_NEAR(0.2 / p.tau + 5.0, lo, 1e-12);
    CHECK_INT(1, hyd_valve_rate_mode(&p, 0, 0.0, &sp));
    hyd_valve_spool(&p, 1, 0.1, 0.0, 0.3, &sp);
    CHECK(sp.ydot == 5.0);                             /* limited: exactly R */
    CHECK_INT(1, hyd_valve_rate_mode(&p, 1, 0.0, &sp));
    hyd_valve_spool(&p, 1, 0.29, 0.0, 0.3, &sp);       /* 0.01/tau = 1.57 /s < R */
    CHECK_INT(0, hyd_valve_rate_mode(&p, 1, 0.0, &sp));
    hyd_valve_spool(&p, -1, 0.1, 0.0, -0.3, &sp);
    CHECK(sp.ydot == -5.0);
}

static void test_second_order(void)
{
    hyd_params p = table1();
    hyd_spool sp;
    double lo, hi, wn;
    p.vorder = 2; p.wn_hz = 60; p.zeta = 0.3;
    wn = 2 * 3.14159265358979323846 * 60;
    CHECK_NEAR(wn, hyd_valve_wn(&p), 1e-12);
    hyd_valve_spool(&p, 0, 0.1, 2.0, 0.3, &sp);        /* eq. (10') */
    CHECK(sp.ydot == 2.0 && sp.free == 2.0);
    CHECK_NEAR(wn * wn * 0.2 - 2 * 0.3 * wn * 2.0, sp.acc, 1e-9);
    p.rate_limit = 2.0;                                /* at the limit, pushed out */
    CHECK_INT(1, hyd_valve_rate_mode(&p, 0, 2.0, &sp));
    hyd_valve_rate_roots(&p, 1, &sp, &lo, &hi);
    CHECK(lo == 1.0);
    CHECK_NEAR(sp.acc, hi, 0);                         /* released when it turns back */
    hyd_valve_spool(&p, 1, 0.35, 2.0, 0.3, &sp);       /* past the command: pulled back */
    CHECK(sp.acc < 0);
    CHECK_INT(0, hyd_valve_rate_mode(&p, 1, 2.0, &sp));
}

static void test_layout(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    double s[HYD_NSTATE], f[HYD_NSTATE];
    char err[256];
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(6, hyd_model_nstate(&m));               /* the listing's states only */
    /* the model writes nothing beyond them: a sentinel survives */
    s[HYD_YVDOT] = f[HYD_YVDOT] = 12345.0;
    hyd_model_initial(&m, 0.3, s, &mode);
    hyd_model_rhs(&m, &mode, s, 0.3, f);
    CHECK(s[HYD_YVDOT] == 12345.0 && f[HYD_YVDOT] == 12345.0);
    p.vorder = 2; p.wn_hz = 60; p.zeta = 0.3;
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(7, hyd_model_nstate(&m));
    hyd_model_initial(&m, 0.3, s, &mode);
    CHECK(s[HYD_YVDOT] == 0.0);
    hyd_model_rhs(&m, &mode, s, 0.3, f);
    CHECK(f[HYD_YV] == 0.0);
    CHECK_NEAR(pow(hyd_valve_wn(&p), 2) * 0.3, f[HYD_YVDOT], 1e-9);
    p.wn_hz = 0;                                       /* order 2 needs wn_hz */
    CHECK_INT(-1, hyd_model_init(&m, &p, err, sizeof err));
    CHECK(strstr(err, "valve.wn_hz") != NULL);
}

/* valve.flow_curve: through its points, monotone between them (a table with a
 * steep and a flat stretch, where a plain cubic spline overshoots), C1 at a
 * point, linear past the last; two points are the line itself. */
static void test_flow_curve(void)
{
    hyd_curve c;
    double m[HYD_CURVE_MAX], prev = -1, o;
    int k, mono = 1;
    const double x[] = { 0, 0.1, 0.2, 0.6, 1.0 }, q[] = { 0, 0.02, 0.5, 0.55, 1.0 };
    memset(&c, 0, sizeof c);
    c.n = 5;
    for (k = 0; k < 5; k++) { c.x[k] = x[k]; c.q[k] = q[k]; }
    hyd_valve_curve_slopes(&c, m);
    for (k = 0; k < 5; k++) CHECK_NEAR(q[k], hyd_valve_curve(&c, m, x[k]), 1e-15);
    for (o = 0; o <= 1.0; o += 1e-3) {
        const double v = hyd_valve_curve(&c, m, o);
        if (v < prev - 1e-15) mono = 0;
        prev = v;
    }
    CHECK(mono);
    /* C1 at the point 0.2: one-sided slopes agree */
    CHECK_NEAR((hyd_valve_curve(&c, m, 0.2 + 1e-7) - 0.5) / 1e-7,
               (0.5 - hyd_valve_curve(&c, m, 0.2 - 1e-7)) / 1e-7, 1e-4);
    CHECK_NEAR(1.0 + m[4] * 0.05, hyd_valve_curve(&c, m, 1.05), 1e-15);
    c.n = 2; c.x[1] = 1; c.q[1] = 1;
    hyd_valve_curve_slopes(&c, m);
    CHECK(hyd_valve_curve(&c, m, 0.3) == 0.3);   /* the linear valve, exactly */
}

/* valve.lap: the openings of the four edges, which are open, and the refusals */
static void test_lap(void)
{
    hyd_params p = table1();
    hyd_derived d;
    double o[HYD_NEDGE], dd;
    char err[256];
    p.lap[HYD_EDGE_PA] = 0.02; p.lap[HYD_EDGE_PB] = -0.01;
    p.lap[HYD_EDGE_AT] = 0.0; p.lap[HYD_EDGE_BT] = -0.03;
    p.lap_given = 1;
    hyd_valve_openings(&p, 0.01, o);
    CHECK_NEAR(-0.01, o[HYD_EDGE_PA], 1e-15);
    CHECK_NEAR(0.0, o[HYD_EDGE_PB], 1e-15);
    CHECK_NEAR(-0.01, o[HYD_EDGE_AT], 1e-15);
    CHECK_NEAR(0.04, o[HYD_EDGE_BT], 1e-15);
    /* P->B exactly at its lap: open only if the spool moves to open it (down) */
    CHECK_INT(1 << HYD_EDGE_BT, hyd_valve_edges(&p, 0.01, 1.0));
    CHECK_INT(1 << HYD_EDGE_BT | 1 << HYD_EDGE_PB, hyd_valve_edges(&p, 0.01, -1.0));
    CHECK(!hyd_valve_lap_uniform(&p, &dd));
    p.lap[0] = p.lap[1] = p.lap[2] = p.lap[3] = 0.02;
    CHECK(hyd_valve_lap_uniform(&p, &dd) && dd == 0.02);
    p.lap[0] = p.lap[1] = p.lap[2] = p.lap[3] = -0.02;   /* uniform underlap: four edges */
    CHECK(!hyd_valve_lap_uniform(&p, &dd));
    p.lap[HYD_EDGE_AT] = 1.0;
    CHECK(hyd_params_derive(&p, &d, err, sizeof err) != 0);
    CHECK(strstr(err, "valve.lap.at = 1: expected a number in (-1, 1)") != NULL);
    p.lap[HYD_EDGE_AT] = 0;
    p.curve.n = 3;
    p.curve.x[0] = 0; p.curve.x[1] = 0.5; p.curve.x[2] = 1;
    p.curve.q[0] = 0; p.curve.q[1] = 0.6; p.curve.q[2] = 0.5;
    CHECK(hyd_params_derive(&p, &d, err, sizeof err) != 0);
    CHECK(strstr(err, "valve.flow_curve[3][2] = 0.5: expected at least valve.flow_curve[2][2] = 0.6") != NULL);
    p.curve.q[2] = 1;
    CHECK(hyd_params_derive(&p, &d, err, sizeof err) == 0);
}

int main(void)
{
    test_first_order();
    test_second_order();
    test_layout();
    test_flow_curve();
    test_lap();
    return check_summary();
}
