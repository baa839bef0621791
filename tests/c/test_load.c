/* test_load.c: the load on the rod (src/model/load.c) in the force balance of
 * eq. (9): gravity along the rod at the mounting angle, the external force, the
 * spring and the damper; and INITIAL's chamber pressures balancing them.
 * Expected values are worked out here from the equations. */
#include <math.h>

#include "check.h"
#include "model/model.h"
#include "model/trim.h"
#include "fixtures.h"

static const double PI = 3.14159265358979323846;

static hyd_model model_of(const hyd_params *p)
{
    hyd_model m;
    char err[256] = "";
    int rc = hyd_model_init(&m, p, err, sizeof err);
    if (!CHECK(rc == 0)) fprintf(stderr, "  %s\n", err);
    return m;
}

/* Gravity along the rod is W sin(angle); the mass W/g does not change. */
static void test_angle(void)
{
    hyd_params p = table1();
    hyd_model m;
    p.angle = 90.0;
    m = model_of(&p);
    CHECK(m.d.fstat == 2050.0);                  /* exactly the listing's FSTAT */
    CHECK(m.d.mtotl == 2050.0 / 386.4);
    p.angle = 30.0;
    m = model_of(&p);
    CHECK_NEAR(1025.0, m.d.fstat, 1e-9);         /* 2050 sin 30 */
    CHECK(m.d.mtotl == 2050.0 / 386.4);
    p.angle = 0.0;
    m = model_of(&p);
    CHECK(m.d.fstat == 0.0);
    p.angle = -90.0;                             /* hanging: gravity pulls it out */
    m = model_of(&p);
    CHECK(m.d.fstat == -2050.0);
}

/* FTOTL = FCYL - FVISC - FSTAT + FEXT - k (x - x0) - c xdot, each term by hand. */
static void test_force_balance(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode md;
    hyd_vars v;
    double s[HYD_NSTATE] = { 0.0, 6.0, 2.5, 1500.0, 900.0, 0.0 };
    double acap = PI, arod = PI - PI / 4 * 1.375 * 1.375, fcyl;
    p.angle = 60.0; p.kspr = 120.0; p.xspr = 4.0; p.cdamp = 7.0;
    m = model_of(&p);
    m.fext = -333.0;
    memset(&md, 0, sizeof md);
    hyd_model_eval(&m, &md, s, 0.0, &v);
    fcyl = 1500.0 * acap - 900.0 * arod;
    CHECK_NEAR(-2050.0 * sin(PI / 3), v.load.fgrav, 1e-9);
    CHECK_NEAR(-333.0, v.load.fext, 0);
    CHECK_NEAR(-120.0 * 2.0, v.load.fspring, 1e-12);
    CHECK_NEAR(-7.0 * 2.5, v.load.fdamp, 1e-12);
    CHECK_NEAR(fcyl - 50.0 * 2.5 - 2050.0 * sin(PI / 3) - 333.0 - 240.0 - 17.5, v.ftotl, 1e-9);
    /* moving (FASF = -FCOL for xdot > 0): XDDOT = (FTOTL + FCF)/M, eq. (9) */
    md.fasf = -50.0;
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR((v.ftotl - 50.0) / (2050.0 / 386.4), v.xddot, 1e-9);
}

/* INITIAL: the chambers hold the piston at rest against gravity along the rod,
 * the spring at x0 and the run's external force at t = 0: FTOTL = 0 there, and
 * PCAP + PROD = POILCG as IPCAP/IPROD split it. */
static void test_initial_balance(void)
{
    const double fexts[] = { 0.0, -2050.0, 800.0 };
    hyd_params p = table1();
    size_t i;
    p.ix = 3.0; p.kspr = 50.0; p.xspr = 1.0; p.angle = 45.0;
    for (i = 0; i < sizeof fexts / sizeof fexts[0]; i++) {
        hyd_model m = model_of(&p);
        hyd_mode md;
        hyd_vars v;
        double s[HYD_NSTATE];
        m.fext = fexts[i];
        hyd_model_initial(&m, 0.0, s, &md);
        hyd_model_eval(&m, &md, s, 0.0, &v);
        CHECK_NEAR(0.0, v.ftotl, 1e-9);
        CHECK_NEAR(3000.0, s[HYD_PCAP] + s[HYD_PROD], 1e-9);
        CHECK_NEAR(2050.0 * sin(PI / 4) + 50.0 * 2.0 - fexts[i],
                   s[HYD_PCAP] * m.d.acap - s[HYD_PROD] * m.d.arod, 1e-9);
        CHECK(md.stuck == 1);
    }
}

/* The vertical paper case and a horizontal rod pushed by a constant -2050 lbf
 * give the same force balance bit for bit (same mass, same net load). */
static void test_vertical_is_horizontal_plus_force(void)
{
    hyd_params pv = table1(), ph = table1();
    hyd_model mv, mh;
    hyd_mode md;
    hyd_vars a, b;
    double sv[HYD_NSTATE], sh[HYD_NSTATE];
    ph.angle = 0.0;
    mv = model_of(&pv);
    mh = model_of(&ph);
    mh.fext = -2050.0;
    hyd_model_initial(&mv, 0.0, sv, &md);
    hyd_model_initial(&mh, 0.0, sh, &md);
    CHECK(sv[HYD_PCAP] == sh[HYD_PCAP] && sv[HYD_PROD] == sh[HYD_PROD]);
    sv[HYD_XDOT] = sh[HYD_XDOT] = 3.0;
    sv[HYD_PCAP] = sh[HYD_PCAP] = 1700.0;
    memset(&md, 0, sizeof md);
    hyd_model_eval(&mv, &md, sv, 0.0, &a);
    hyd_model_eval(&mh, &md, sh, 0.0, &b);
    CHECK(a.ftotl == b.ftotl && a.xddot == b.xddot);
}

/* The trim holds the static load at its x: W sin(angle) + k (x - x_s). With
 * leakage the chambers equalise, and equal areas (double rod) then hold no load. */
static void test_trim(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode md;
    double s[HYD_NSTATE];
    char err[256] = "";
    p.kspr = 100.0; p.xspr = 6.0;
    m = model_of(&p);
    CHECK(hyd_model_trim(&m, 9.0, 0.0, 1, s, &md, err, sizeof err) == 0);
    CHECK_NEAR(2050.0 + 300.0, s[HYD_PCAP] * m.d.acap - s[HYD_PROD] * m.d.arod, 1e-9);
    p.kqact = 0.01;                      /* leakage: PCAP = PROD, the rod section carries it */
    m = model_of(&p);
    CHECK(hyd_model_trim(&m, 9.0, 0.0, 1, s, &md, err, sizeof err) == 0);
    CHECK_NEAR(s[HYD_PCAP], s[HYD_PROD], 0);
    CHECK_NEAR(2350.0 / (m.d.acap - m.d.arod), s[HYD_PCAP], 1e-9);
    p.rodcap = p.roddia; p.angle = 0.0; p.kspr = 0.0;   /* double rod, nothing to hold */
    m = model_of(&p);
    CHECK(m.d.acap == m.d.arod);
    CHECK(hyd_model_trim(&m, 9.0, 0.0, 1, s, &md, err, sizeof err) == 0);
    CHECK_NEAR(1500.0, s[HYD_PCAP], 1e-9);
    p.angle = 90.0;                      /* ... but the weight: no equilibrium */
    p.ix = 8.0;
    m.p = p;
    hyd_params_initial(&m.p, &m.d);
    CHECK(hyd_model_trim(&m, 9.0, 0.0, 1, s, &md, err, sizeof err) != 0);
    CHECK(strstr(err, "no equilibrium") != NULL);
}

/* The compliant stop: F = K (ALL - x) - C xdot below ALL, -K (x - AUL) - C xdot
 * above AUL; contact switches at the X roots, and the force is in FTOTL. */
static void test_compliant_stop(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode md;
    hyd_vars v, v0;
    double s[HYD_NSTATE] = { 0.0, 0.49, -3.0, 1500.0, 1400.0, 0.0 };
    int dir[HYD_NROOT];
    p.end_stop = HYD_STOP_COMPLIANT; p.kstop = 1e5; p.cstop = 20.0;
    m = model_of(&p);
    CHECK_NEAR(1e5 * 0.01 + 20.0 * 3.0, hyd_stop_force(&p, -1, 0.49, -3.0), 1e-9);
    CHECK_NEAR(-1e5 * 0.02 - 20.0 * 3.0, hyd_stop_force(&p, 1, 16.52, 3.0), 1e-9);
    CHECK(hyd_stop_force(&p, 0, 0.49, -3.0) == 0.0);
    memset(&md, 0, sizeof md);
    hyd_model_eval(&m, &md, s, 0.0, &v0);
    memset(dir, 0, sizeof dir);
    dir[HYD_ROOT_LIM + 2 * HYD_LIM_X] = -1;          /* x - ALL fell through 0 */
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK(md.contact == -1);
    CHECK(md.hold[HYD_LIM_X] == 0 && s[HYD_X] == 0.49);   /* not held: x moves on */
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(1060.0, v.fstop, 1e-9);
    CHECK_NEAR(v0.ftotl + 1060.0, v.ftotl, 1e-9);
    s[HYD_X] = 0.6; s[HYD_XDOT] = 2.0;                 /* back inside: leaves contact */
    dir[HYD_ROOT_LIM + 2 * HYD_LIM_X] = 1;
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK(md.contact == 0);
}

int main(void)
{
    test_trim();
    test_compliant_stop();
    test_angle();
    test_force_balance();
    test_initial_balance();
    test_vertical_is_horizontal_plus_force();
    return check_summary();
}
