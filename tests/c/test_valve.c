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

int main(void)
{
    test_first_order();
    test_second_order();
    test_layout();
    return check_summary();
}
