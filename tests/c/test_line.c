/* test_line.c: the segmented line of src/model/line.c (docs/MODEL.md section 13):
 * its resistance law (Hagen-Poiseuille, the cubic transition, Blasius), one
 * segment's equations, and how the model lays the lines' states out. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/line.h"
#include "model/model.h"

static const double PI = 3.14159265358979323846;

static hyd_params with_line(int l, double len, double dia, int n)
{
    hyd_params p = table1();
    p.line[l].length = len;
    p.line[l].diameter = dia;
    p.line[l].segments = n;
    return p;
}

static void test_drop(void)
{
    hyd_params p = with_line(HYD_LINE_SUPPLY, 240.0, 0.5, 4);
    hyd_line_coef c;
    const double d = 0.5, a = PI / 4 * d * d, ls = 60.0, mu = p.rho * p.nu;
    double q, re, v, k;
    hyd_line_coefs(&p, HYD_LINE_SUPPLY, &c);
    CHECK_INT(4, c.n);
    CHECK_NEAR(a * ls / p.bulk, c.cap, 1e-18);                /* V / B */
    CHECK_NEAR(p.rho * ls / a, c.inert, 1e-15);               /* rho L / A */
    /* laminar, Re = 1000: 128 mu Ls q / (pi D^4) */
    q = 1000.0 / c.re_per_q;
    CHECK_NEAR(1000.0, 4 * q / (PI * d * p.nu), 1e-9);
    CHECK_NEAR(128 * mu * ls * q / (PI * pow(d, 4)), hyd_line_drop(&c, q), 1e-12);
    CHECK(hyd_line_drop(&c, -q) == -hyd_line_drop(&c, q));
    /* turbulent, Re = 10^4: Blasius f = 0.3164 Re^-1/4, dp = f (Ls/D) rho v^2/2 */
    re = 1e4;
    q = re / c.re_per_q;
    v = q / a;
    CHECK_NEAR(0.3164 * pow(re, -0.25) * ls / d * p.rho * v * v / 2, hyd_line_drop(&c, q),
               1e-10 * hyd_line_drop(&c, q));
    /* the transition: continuous in value and slope at Re = 2000 and 4000, rising */
    for (k = 2000.0; k <= 4000.0; k += 2000.0) {
        const double qk = k / c.re_per_q, h = 1e-7 * qk;
        const double lo = hyd_line_drop(&c, qk - h), hi = hyd_line_drop(&c, qk + h);
        const double s_lo = (hyd_line_drop(&c, qk - h) - hyd_line_drop(&c, qk - 2 * h)) / h;
        const double s_hi = (hyd_line_drop(&c, qk + 2 * h) - hyd_line_drop(&c, qk + h)) / h;
        CHECK_NEAR(lo, hi, 1e-6 * fabs(hi));
        CHECK_NEAR(s_lo, s_hi, 1e-4 * fabs(s_hi));
    }
    for (q = 0, k = -1; q < 6000.0 / c.re_per_q; q += 10.0 / c.re_per_q) {
        CHECK(hyd_line_drop(&c, q) > k);
        k = hyd_line_drop(&c, q);
    }
}

/* One segment blocked at the valve: I q' = p_end - p1 - R q, (C/2) p1' = q. */
static void test_segment(void)
{
    hyd_params p = with_line(HYD_LINE_SUPPLY, 100.0, 0.25, 1);
    hyd_line_coef c;
    double y[2] = { 2900.0, 1e-3 }, dy[2];
    hyd_line_coefs(&p, HYD_LINE_SUPPLY, &c);
    hyd_line_rhs(&c, y, 3000.0, 0.0, dy);
    CHECK_NEAR(y[1] / (0.5 * c.cap), dy[0], 1e-9);
    CHECK_NEAR((3000.0 - 2900.0 - c.rlam * y[1]) / c.inert, dy[1], 1e-6);
    hyd_line_rhs(&c, y, 3000.0, 2e-3, dy);                  /* the valve draws more */
    CHECK_NEAR(-1e-3 / (0.5 * c.cap), dy[0], 1e-9);
}

static void test_layout(void)
{
    hyd_params p = with_line(HYD_LINE_SUPPLY, 240.0, 0.5, 3);
    hyd_model m;
    hyd_mode mode;
    char err[256];
    double s[HYD_NSTATE], f[HYD_NSTATE];
    int i;
    p.line[HYD_LINE_ROD].length = 50.0;
    p.line[HYD_LINE_ROD].diameter = 0.375;
    p.line[HYD_LINE_ROD].segments = 2;
    p.vorder = 2; p.wn_hz = 80; p.zeta = 0.7;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK_INT(6 + 1 + 6 + 4, hyd_model_nstate(&m));
    CHECK_INT(7, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_SUPPLY, 0, 0)));
    CHECK_INT(12, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_SUPPLY, 2, 1)));
    CHECK_INT(-1, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_SUPPLY, 3, 0)));
    CHECK_INT(-1, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_RETURN, 0, 0)));
    CHECK_INT(13, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_ROD, 0, 0)));
    for (i = 0; i < hyd_model_nstate(&m); i++)
        CHECK_INT(i, hyd_model_state_at(&m, hyd_model_state_of(&m, i)));
    CHECK_INT(-1, hyd_model_state_of(&m, hyd_model_nstate(&m)));
    /* INITIAL: each line at its far end's pressure, no flow, nothing moving */
    hyd_model_initial(&m, 0.0, s, &mode);
    CHECK(s[7] == m.p.poilcg && s[11] == m.p.poilcg && s[8] == 0.0);
    CHECK(s[13] == s[HYD_PROD] && s[15] == s[HYD_PROD]);
    hyd_model_rhs(&m, &mode, s, 0.0, f);
    for (i = 7; i < hyd_model_nstate(&m); i++) CHECK(f[i] == 0.0);
    /* the paper's set keeps its six */
    p = table1();
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK_INT(6, hyd_model_nstate(&m));
    CHECK_INT(-1, hyd_model_state_at(&m, HYD_LINE_STATE(HYD_LINE_SUPPLY, 0, 0)));
}

/* Refused by name: a sub-table given with a zero diameter or too many segments. */
static void test_refusals(void)
{
    hyd_model m;
    char err[256];
    hyd_params p = with_line(HYD_LINE_CAP, 240.0, 0.0, 4);
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "piping.cap.diameter = 0"));
    p = with_line(HYD_LINE_RETURN, 240.0, 0.5, HYD_LINE_NMAX + 1);
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "piping.return.segments = 17"));
    p = with_line(HYD_LINE_RETURN, 240.0, 0.5, 0);
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1 && strstr(err, "piping.return.segments = 0"));
}

int main(void)
{
    test_drop();
    test_segment();
    test_layout();
    test_refusals();
    return check_summary();
}
