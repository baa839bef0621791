/* test_model.c: unit tests of src/model (params.c, model.c), one function per
 * component. Expected values are worked out here from TM-101644's formulas
 * (section 2 and the ACSL listing), not copied from program output.
 * Parameters: Table I (the default preset, lua/hyd/presets.lua), built by hand. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "model/supply.h"
#include "fixtures.h"

static const double PI = 3.14159265358979323846;


static hyd_model model_of(const hyd_params *p)
{
    hyd_model m;
    char err[128] = "";
    CHECK(hyd_model_init(&m, p, err, sizeof err) == 0);
    return m;
}

/* A free, moving-capable mode: not stuck, nothing held, spool region given. */
static hyd_mode free_mode(int region)
{
    hyd_mode md;
    memset(&md, 0, sizeof md);
    md.region = region;
    return md;
}

/* A mid-stroke state at rest: spool at yv, x = 8 in, accumulator at precharge. */
static void state(double *s, double yv, double x, double xdot, double pcap, double prod)
{
    s[HYD_YV] = yv; s[HYD_X] = x; s[HYD_XDOT] = xdot;
    s[HYD_PCAP] = pcap; s[HYD_PROD] = prod; s[HYD_DELVOL] = 0.0;
}

/* Hand-worked constants. */
#define ACAP (PI / 4.0 * 2.0 * 2.0)                        /* = pi */
#define AROD (PI - PI / 4.0 * 1.375 * 1.375)
#define KQSER (3.85 * 40.0 / sqrt(1000.0))                 /* eq. (13) */
#define FSTAT 2050.0
#define MTOTL (2050.0 / 386.4)

/* cap pressure giving FTOTL = f at xdot = 0 with rod pressure prod */
static double pcap_for_force(double f, double prod)
{
    return (f + FSTAT + prod * AROD) / ACAP;
}

/* ---- INITIAL ------------------------------------------------------------- */

static void test_derived(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    double vln20 = 5.0 * 231.0 * 1800.0 / (3000.0 + 14.7);

    CHECK_NEAR(PI, m.d.acap, 1e-12);                       /* ACAP = pi/4 CYDIA^2 */
    CHECK_NEAR(PI - PI / 4.0 * 1.890625, m.d.arod, 1e-12); /* 1.375^2 = 1.890625 */
    CHECK_NEAR(1.6566992, m.d.arod, 1e-6);
    CHECK_NEAR(2050.0, m.d.fstat, 1e-12);                  /* FSTAT = WACTR + WLOAD */
    CHECK_NEAR(2050.0 / 386.4, m.d.mtotl, 1e-12);          /* MTOTL = FSTAT/ACCG */
    CHECK_NEAR(154.0 / 31.6227766017, m.d.kqser, 1e-9);    /* eq. (13) */
    CHECK_NEAR(4.87, m.d.kqser, 0.005);                    /* the paper's rounding */
    CHECK_NEAR(4.869907, m.d.kqser, 1e-6);
    CHECK_NEAR(vln20, m.d.vln20, 1e-9);                    /* VLN20, isothermal precharge */
    CHECK_NEAR(689.6208, m.d.vln20, 1e-3);
    CHECK_REL(3014.7 * pow(vln20, 1.4), m.d.kaccm, 1e-14); /* KACCM = P V^GAMM */
    /* IX = 0 is below ALL = 0.5: the X integrator starts at its bound. */
    CHECK_NEAR(0.5, m.d.x0, 0.0);
    p.ix = 16.8; m = model_of(&p);          /* in the cylinder, above AUL */
    CHECK_NEAR(16.5, m.d.x0, 0.0);
    p.ix = 3.0; m = model_of(&p);
    CHECK_NEAR(3.0, m.d.x0, 0.0);
}

/* IPROD = (POILCG ACAP - FSTAT)/(AROD + ACAP), IPCAP = POILCG - IPROD: then
 * IPCAP ACAP - IPROD AROD = POILCG ACAP - IPROD (ACAP + AROD) = FSTAT exactly. */
static void test_static_balance(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    double iprod = (3000.0 * ACAP - FSTAT) / (AROD + ACAP), s[HYD_NSTATE], dydt[HYD_NSTATE];
    hyd_mode md;
    hyd_vars v;

    CHECK_NEAR(iprod, m.d.iprod, 1e-9);
    CHECK_NEAR(1536.96, m.d.iprod, 0.01);
    CHECK_NEAR(3000.0 - iprod, m.d.ipcap, 1e-9);
    CHECK_NEAR(1463.04, m.d.ipcap, 0.01);
    CHECK_NEAR(FSTAT, m.d.ipcap * ACAP - m.d.iprod * AROD, 1e-9);

    hyd_model_initial(&m, 0.0, s, &md);
    CHECK_NEAR(0.5, s[HYD_X], 0.0);
    CHECK(s[HYD_XDOT] == 0.0 && s[HYD_YV] == 0.0 && s[HYD_DELVOL] == 0.0);
    CHECK_INT(1, md.stuck);                                /* STUCK = XDOT .EQ. 0.0 */
    CHECK_INT(0, md.region);
    CHECK(md.hold[HYD_LIM_X] == 0 && md.hold[HYD_LIM_PCAP] == 0 && md.hold[HYD_LIM_PROD] == 0);
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(0.0, v.ftotl, 1e-9);                        /* force zero at t = 0 */
    CHECK_NEAR(0.0, v.xddot, 1e-12);
    hyd_model_rhs(&m, &md, s, 0.0, dydt);
    CHECK(dydt[HYD_X] == 0.0 && dydt[HYD_XDOT] == 0.0 && dydt[HYD_DELVOL] == 0.0);
    CHECK_NEAR(0.0, dydt[HYD_PCAP], 0.0);                  /* no valve flow, no leakage */

    /* the listing's 2500 lb: IPROD = 1443.17, IPCAP = 1556.83 */
    p.wactr = 500.0; m = model_of(&p);
    CHECK_NEAR(1443.17, m.d.iprod, 0.01);
    CHECK_NEAR(2500.0, m.d.ipcap * ACAP - m.d.iprod * AROD, 1e-9);
}

static void test_derive_rejects(void)
{
    hyd_params p = table1();
    hyd_model m;
    char err[128] = "";
    p.roddia = 2.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1);
    CHECK(strstr(err, "rod") != NULL);
    p = table1(); p.aul = 18.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1);
    p = table1(); p.pn2chg = 3100.0;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == -1);
}

/* ---- accumulator, eqs. (14)-(18) ---------------------------------------- */

static void test_accumulator(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE], vln20 = 5.0 * 231.0 * 1800.0 / 3014.7, dydt[HYD_NSTATE];
    hyd_vars v;

    state(s, 0.3, 8.0, 0.0, 1000.0, 500.0);
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK_NEAR(3000.0, v.pacc, 1e-9);                      /* PACC(0) = POILCG */

    s[HYD_DELVOL] = 100.0;                                 /* 100 in^3 delivered */
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK_NEAR(3014.7 * pow(vln20 / (vln20 + 100.0), 1.4) - 14.7, v.pacc, 1e-9);
    CHECK_NEAR(2479.4, v.pacc, 0.05);                      /* 3014.7*0.87336^1.4 - 14.7 */

    /* DELVOL = INTEG(QSUP): QSUP = QCAP for Y > 0, -QROD for Y < 0, 0 inside */
    s[HYD_XDOT] = 10.0;
    hyd_model_rhs(&m, &md, s, 0.3, dydt);
    CHECK_NEAR(10.0 * ACAP, dydt[HYD_DELVOL], 1e-12);
    md.region = -1; s[HYD_YV] = -0.3; s[HYD_XDOT] = -10.0;
    hyd_model_rhs(&m, &md, s, -0.3, dydt);
    CHECK_NEAR(10.0 * AROD, dydt[HYD_DELVOL], 1e-12);
    md.region = 0; s[HYD_YV] = 0.0;
    hyd_model_rhs(&m, &md, s, 0.0, dydt);
    CHECK(dydt[HYD_DELVOL] == 0.0);

    {   /* supply.c remembers the last power: repeats, and the same DELVOL under
         * another GAMM or VLN20, give eq. (18)'s bits */
        const double dv[] = { 0.0, 100.0, 100.0, 0.0, 0.0, -3.5, 100.0, -3.5 };
        hyd_params q = p;
        hyd_model m2;
        int i, bad = 0;
        q.gamm = 1.3;
        m2 = model_of(&q);
        for (i = 0; i < (int)(sizeof dv / sizeof dv[0]); i++) {
            const hyd_model *mm = i % 3 == 2 ? &m2 : &m;
            const double want = mm->d.kaccm / pow(mm->d.vln20 + dv[i], mm->p.gamm) - mm->p.atm;
            const double got = hyd_supply_pressure(&mm->p, &mm->d, dv[i], 0.0);
            bad += memcmp(&want, &got, sizeof got) != 0;
        }
        q = p;
        q.pn2chg = 1.25 * p.pn2chg;   /* another VLN20 */
        m2 = model_of(&q);
        for (i = 0; i < 4; i++) {
            const hyd_model *mm = i % 2 ? &m2 : &m;
            const double want = mm->d.kaccm / pow(mm->d.vln20 + 100.0, mm->p.gamm) - mm->p.atm;
            const double got = hyd_supply_pressure(&mm->p, &mm->d, 100.0, 0.0);
            bad += memcmp(&want, &got, sizeof got) != 0;
        }
        CHECK_INT(0, bad);
    }
}

/* ---- servovalve: eq. (10), DEAD, eqs. (11)-(13) --------------------------- */

static void test_spool(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE], dydt[HYD_NSTATE];
    hyd_vars v;

    state(s, 0.1, 8.0, 0.0, 1500.0, 1500.0);
    hyd_model_rhs(&m, &md, s, 0.3, dydt);
    CHECK_NEAR((0.3 - 0.1) * 2.0 * PI * 25.0, dydt[HYD_YV], 1e-9);  /* (YCMD - YV)/TAU */

    /* DEAD(-DBAND, DBAND, YV) with the side chosen by the frozen region */
    md.region = 0; s[HYD_YV] = 0.01;
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK(v.y == 0.0);
    md.region = 1; s[HYD_YV] = 0.05;
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(0.05 - 0.02, v.y, 1e-15);
    md.region = -1; s[HYD_YV] = -0.05;
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(-0.05 + 0.02, v.y, 1e-15);
    /* inside the deadband neither metering edge passes oil */
    md.region = 0; s[HYD_YV] = 0.015;
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK(v.qvc == 0.0 && v.qvr == 0.0 && v.qsup == 0.0 && v.qret == 0.0);
}

/* Region classification at a restart and the deadband root functions. */
static void test_spool_region(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE], g[HYD_NROOT];

    state(s, 0.02, 8.0, 0.0, 1500.0, 1500.0);
    md.stuck = 1;
    hyd_model_refresh(&m, &md, s, 0.3);                    /* at +DBAND, opening */
    CHECK_INT(1, md.region);
    hyd_model_refresh(&m, &md, s, 0.0);                    /* at +DBAND, closing */
    CHECK_INT(0, md.region);
    s[HYD_YV] = -0.02;
    hyd_model_refresh(&m, &md, s, -0.3);
    CHECK_INT(-1, md.region);
    s[HYD_YV] = 0.5;
    hyd_model_refresh(&m, &md, s, 0.5);
    CHECK_INT(1, md.region);

    s[HYD_YV] = 0.013;
    hyd_model_roots(&m, &md, s, 0.5, g);
    CHECK_NEAR(0.013 + 0.02, g[HYD_ROOT_DB_LO], 1e-15);
    CHECK_NEAR(0.013 - 0.02, g[HYD_ROOT_DB_HI], 1e-15);
}

/* Flows through the valve at xdot = 0, where every line loss is zero, so the
 * valve sees the chamber, accumulator and return pressures directly. */
static void test_orifice_signs(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE], y = 0.3 - 0.02;
    hyd_vars v;

    /* region +1: supply -> cap (FLOW1), rod -> return (FLOW3) */
    state(s, 0.3, 8.0, 0.0, 1000.0, 500.0);
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK(v.psrvp == 3000.0 && v.psrvb == 1000.0 && v.psrva == 500.0 && v.psrvt == 25.0);
    CHECK(v.qvc > 0 && v.qvr < 0);
    CHECK_NEAR(y * KQSER * sqrt(3000.0 - 1000.0), v.qvc, 1e-9);
    CHECK_NEAR(-y * KQSER * sqrt(500.0 - 25.0), v.qvr, 1e-9);
    CHECK_NEAR(3000.0 - 1000.0, v.dp_a, 1e-9);
    CHECK_NEAR(500.0 - 25.0, v.dp_b, 1e-12);
    /* reversed drops: cap above supply, rod below return -> flows reverse */
    s[HYD_PCAP] = 3500.0; s[HYD_PROD] = 10.0;
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK(v.qvc < 0 && v.qvr > 0);
    CHECK_NEAR(-y * KQSER * sqrt(500.0), v.qvc, 1e-9);
    CHECK_NEAR(y * KQSER * sqrt(15.0), v.qvr, 1e-9);

    /* region -1: supply -> rod (FLOW4), cap -> return (FLOW2); Y < 0 */
    md.region = -1; y = -0.3 + 0.02;
    state(s, -0.3, 8.0, 0.0, 1000.0, 500.0);
    hyd_model_eval(&m, &md, s, -0.3, &v);
    CHECK(v.qvr > 0 && v.qvc < 0);
    CHECK_NEAR(-y * KQSER * sqrt(3000.0 - 500.0), v.qvr, 1e-9);
    CHECK_NEAR(y * KQSER * sqrt(1000.0 - 25.0), v.qvc, 1e-9);
    CHECK_NEAR(3000.0 - 500.0, v.dp_a, 1e-9);
    CHECK_NEAR(1000.0 - 25.0, v.dp_b, 1e-12);
    s[HYD_PROD] = 3200.0; s[HYD_PCAP] = 10.0;
    hyd_model_eval(&m, &md, s, -0.3, &v);
    CHECK(v.qvr < 0 && v.qvc > 0);
    CHECK_NEAR(y * KQSER * sqrt(200.0), v.qvr, 1e-9);
    CHECK_NEAR(-y * KQSER * sqrt(15.0), v.qvc, 1e-9);
}

/* DP = K Q|Q| on each line, eqs. (19)-(22), with QCAP = ACAP XDOT, QROD = AROD
 * XDOT (listing signs) and QSUP/QRET taken from them by the valve region. */
static void test_line_losses(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(1);
    const double K = 0.0125, y = 0.28;
    double s[HYD_NSTATE], qc = ACAP * 10.0, qr = AROD * 10.0, ps, pb;
    hyd_vars v;

    state(s, 0.3, 8.0, 10.0, 1000.0, 500.0);               /* extending at 10 in/s */
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK_NEAR(qc, v.qcap, 1e-12);
    CHECK_NEAR(qr, v.qrod, 1e-12);
    CHECK_NEAR(qc, v.qsup, 1e-12);
    CHECK_NEAR(qr, v.qret, 1e-12);
    ps = 3000.0 - K * qc * qc;                             /* PSRVP = PACC - DPPSUP */
    pb = 1000.0 + K * qc * qc;                             /* PSRVB = PCAP + DPPCAP */
    CHECK_NEAR(ps, v.psrvp, 1e-9);
    CHECK_NEAR(pb, v.psrvb, 1e-9);
    CHECK_NEAR(500.0 - K * qr * qr, v.psrva, 1e-9);        /* PSRVA = PROD - DPPROD */
    CHECK_NEAR(25.0 + K * qr * qr, v.psrvt, 1e-9);         /* PSRVT = PRET + DPPRET */
    CHECK_NEAR(y * KQSER * sqrt(ps - pb), v.qvc, 1e-9);
    CHECK_NEAR(-y * KQSER * sqrt((500.0 - K * qr * qr) - (25.0 + K * qr * qr)), v.qvr, 1e-9);

    /* retracting at 10 in/s with Y < 0: QSUP = -QROD > 0, QRET = -QCAP > 0; the
     * cap and rod losses change sign with the flow (SIGN(1, Q)). */
    md.region = -1;
    state(s, -0.3, 8.0, -10.0, 1000.0, 500.0);
    hyd_model_eval(&m, &md, s, -0.3, &v);
    CHECK_NEAR(qr, v.qsup, 1e-12);
    CHECK_NEAR(qc, v.qret, 1e-12);
    CHECK_NEAR(3000.0 - K * qr * qr, v.psrvp, 1e-9);
    CHECK_NEAR(25.0 + K * qc * qc, v.psrvt, 1e-9);
    CHECK_NEAR(1000.0 - K * qc * qc, v.psrvb, 1e-9);
    CHECK_NEAR(500.0 + K * qr * qr, v.psrva, 1e-9);
    CHECK_NEAR(0.28 * KQSER * sqrt((3000.0 - K * qr * qr) - (500.0 + K * qr * qr)), v.qvr, 1e-9);
}

/* Chamber continuity, eqs. (7)-(8), with leakage QL = KQACT (PCAP - PROD), eq. (1). */
static void test_chambers(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE], dydt[HYD_NSTATE], ql = 0.01 * (1000.0 - 500.0);
    double vcap = ACAP * 8.0, vrod = AROD * (17.0 - 8.0);
    hyd_vars v;

    p.kqact = 0.01;                                        /* the listing's KQACT */
    m = model_of(&p);
    state(s, 0.3, 8.0, 10.0, 1000.0, 500.0);
    hyd_model_eval(&m, &md, s, 0.3, &v);
    CHECK_NEAR(ql, v.ql, 1e-12);
    CHECK_NEAR(vcap, v.vcap, 1e-12);
    CHECK_NEAR(vrod, v.vrod, 1e-12);
    CHECK_NEAR((v.qvc - ACAP * 10.0 - ql) * 1e5 / vcap, v.pdcap, 1e-6);
    CHECK_NEAR((v.qvr + AROD * 10.0 + ql) * 1e5 / vrod, v.pdrod, 1e-6);
    hyd_model_rhs(&m, &md, s, 0.3, dydt);
    CHECK(dydt[HYD_PCAP] == v.pdcap && dydt[HYD_PROD] == v.pdrod);
    CHECK(dydt[HYD_X] == 10.0);
}

/* Laminar transition: Q = Y KQSER dp/(dp^2 + dp_t^2)^(1/4). */
static double laminar_qvc(hyd_model *m, double dp, hyd_vars *v)
{
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE];
    state(s, 0.3, 8.0, 0.0, 3000.0 - dp, 500.0);           /* xdot = 0: dp = PACC - PCAP */
    hyd_model_eval(m, &md, s, 0.3, v);
    return v->qvc;
}

static void test_laminar(void)
{
    hyd_params p = table1();
    hyd_model m;
    const double dpt = 50.0, c = 0.28 * KQSER;
    double q, qp, qm, g[HYD_NROOT], s[HYD_NSTATE];
    hyd_vars v;
    hyd_mode md = free_mode(1);

    p.laminar_dp = dpt;
    m = model_of(&p);
    CHECK(laminar_qvc(&m, 0.0, &v) == 0.0);                /* no flow at dp = 0 */
    /* continuous and odd through dp = 0, with a finite slope c/sqrt(dp_t) */
    qp = laminar_qvc(&m, 1e-6, &v);
    qm = laminar_qvc(&m, -1e-6, &v);
    CHECK(qp > 0 && qm < 0);
    CHECK_NEAR(-qp, qm, 1e-12);
    CHECK_REL(c / sqrt(dpt), (qp - qm) / 2e-6, 1e-4);
    /* the exact law at dp = dp_t: c sqrt(dp_t) / 2^(1/4) */
    q = laminar_qvc(&m, dpt, &v);
    CHECK_REL(c * sqrt(dpt) / pow(2.0, 0.25), q, 1e-12);
    /* limits: linear for dp << dp_t, the square root law for dp >> dp_t */
    q = laminar_qvc(&m, 0.05, &v);
    CHECK_REL(c * v.dp_a / sqrt(dpt), q, 1e-6);            /* rel. error (dp/dp_t)^2/4 */
    q = laminar_qvc(&m, 2000.0, &v);
    CHECK_REL(c * sqrt(2000.0), q, 2e-4);                  /* (1 + (50/2000)^2)^(-1/4) */
    CHECK_REL(c * 2000.0 / pow(2000.0 * 2000.0 + dpt * dpt, 0.25), q, 1e-12);
    q = laminar_qvc(&m, -2000.0, &v);
    CHECK_REL(-c * sqrt(2000.0), q, 2e-4);
    /* the edge roots (restarts at dp = 0) are off: the law is smooth there */
    state(s, 0.3, 8.0, 0.0, 3000.0, 500.0);
    hyd_model_roots(&m, &md, s, 0.3, g);
    CHECK(g[HYD_ROOT_EDGE_A] == 1.0 && g[HYD_ROOT_EDGE_B] == 1.0);
    /* pure square root law: the edge roots are the two pressure drops */
    p.laminar_dp = 0.0; m = model_of(&p);
    s[HYD_PCAP] = 2990.0;
    hyd_model_roots(&m, &md, s, 0.3, g);
    CHECK_NEAR(10.0, g[HYD_ROOT_EDGE_A], 1e-9);
    CHECK_NEAR(475.0, g[HYD_ROOT_EDGE_B], 1e-12);
    md.region = 0; s[HYD_YV] = 0.0;
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK(g[HYD_ROOT_EDGE_A] == 1.0 && g[HYD_ROOT_EDGE_B] == 1.0);
}

/* ---- actuator: eq. (9), FCF = RSW(STUCK, -FTOTL, FASF) -------------------- */

static void test_forces(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE];
    double ftotl = 1800.0 * ACAP - 900.0 * AROD - 50.0 * 4.0 - FSTAT;
    hyd_vars v;

    state(s, 0.0, 8.0, 4.0, 1800.0, 900.0);
    md.fasf = -50.0;                                       /* moving up: Coulomb down */
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(1800.0 * ACAP - 900.0 * AROD, v.fcyl, 1e-9);
    CHECK_NEAR(200.0, v.fvisc, 1e-12);                     /* KFV XDOT */
    CHECK_NEAR(ftotl, v.ftotl, 1e-9);
    CHECK(v.fcf == -50.0);
    CHECK_NEAR((ftotl - 50.0) / MTOTL, v.xddot, 1e-9);
}

static void test_sticking(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE], dydt[HYD_NSTATE];
    hyd_vars v;

    md.stuck = 1;
    state(s, 0.0, 8.0, 0.0, 2500.0, 300.0);                /* far from balance */
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK(fabs(v.ftotl) > 4000.0);
    CHECK(v.fcf == -v.ftotl);
    CHECK(v.xddot == 0.0);                                 /* exactly */
    hyd_model_rhs(&m, &md, s, 0.0, dydt);
    CHECK(dydt[HYD_XDOT] == 0.0 && dydt[HYD_X] == 0.0);
}

/* FIA = RSW(STUCK, ABS(FTOTL) - FSTK, XDOT) */
static void test_fia_root(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE], g[HYD_NROOT];

    md.stuck = 1;
    state(s, 0.0, 8.0, 0.0, pcap_for_force(-40.0, 1000.0), 1000.0);
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK_NEAR(40.0 - 75.0, g[HYD_ROOT_FIA], 1e-9);
    s[HYD_PCAP] = pcap_for_force(120.0, 1000.0);
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK_NEAR(120.0 - 75.0, g[HYD_ROOT_FIA], 1e-9);

    md.stuck = 0;
    s[HYD_XDOT] = -2.5;
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK(g[HYD_ROOT_FIA] == -2.5);
}

/* DISCRETE STICK: STUCK = .NOT.STUCK .AND. |FTOTL| < FSTK;
 * FASF = RSW(STUCK, 0, SIGN(FCOL, -FTOTL)); XDOT = 0. */
static void test_stick_event(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE];
    int dir[HYD_NROOT] = { 0 };
    hyd_vars v;

    /* stuck, |FTOTL| crosses FSTK upward: breaks free, friction opposes FTOTL */
    md.stuck = 1;
    state(s, 0.0, 8.0, 0.0, pcap_for_force(75.0 + 1e-9, 1000.0), 1000.0);
    dir[HYD_ROOT_FIA] = 1;
    CHECK(hyd_model_event(&m, &md, s, 0.0, dir) >= 1);
    CHECK_INT(0, md.stuck);
    CHECK(md.fasf == -50.0);
    CHECK(s[HYD_XDOT] == 0.0);
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR((75.0 - 50.0) / MTOTL, v.xddot, 1e-6);      /* accelerates upward */

    md.stuck = 1; md.fasf = 0.0;
    s[HYD_PCAP] = pcap_for_force(-75.0 - 1e-9, 1000.0);
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK_INT(0, md.stuck);
    CHECK(md.fasf == 50.0);

    /* moving, XDOT crosses zero with |FTOTL| < FSTK: sticks, XDOT reset to 0 */
    md = free_mode(0); md.fasf = -50.0;
    s[HYD_XDOT] = -1e-10;
    s[HYD_PCAP] = pcap_for_force(30.0, 1000.0);
    dir[HYD_ROOT_FIA] = -1;
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK_INT(1, md.stuck);
    CHECK(md.fasf == 0.0);
    CHECK(s[HYD_XDOT] == 0.0);

    /* moving, XDOT crosses zero with |FTOTL| > FSTK: reverses, friction flips */
    md = free_mode(0); md.fasf = -50.0;
    s[HYD_XDOT] = -1e-10;
    s[HYD_PCAP] = pcap_for_force(-200.0, 1000.0);
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK_INT(0, md.stuck);
    CHECK(md.fasf == 50.0);
    CHECK(s[HYD_XDOT] == 0.0);

    /* a restart finds a stuck piston past breakaway (no crossing seen): freed */
    md = free_mode(0); md.stuck = 1;
    s[HYD_PCAP] = pcap_for_force(300.0, 1000.0);
    CHECK(hyd_model_refresh(&m, &md, s, 0.0) >= 1);
    CHECK_INT(0, md.stuck);
    CHECK(md.fasf == -50.0);
}

/* LIMINT(PDCAP, IPCAP, LL, UL): held at LL while PDCAP < 0, released when > 0. */
static void test_pressure_limint(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(0);
    double s[HYD_NSTATE], dydt[HYD_NSTATE], g[HYD_NROOT];
    int dir[HYD_NROOT] = { 0 };
    const int glo = HYD_ROOT_LIM + 2 * HYD_LIM_PCAP;
    hyd_vars v;

    /* free: the limit roots are the distances to the bounds */
    state(s, 0.0, 8.0, 5.0, 1000.0, 1000.0);
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK_NEAR(1000.0 - 5.0, g[glo], 1e-12);
    CHECK_NEAR(5000.0 - 1000.0, g[glo + 1], 1e-12);

    /* the root: cap pressure falls through LL while the piston extends */
    s[HYD_PCAP] = 5.0 - 1e-7;
    dir[glo] = -1;
    hyd_model_event(&m, &md, s, 0.0, dir);
    CHECK_INT(-1, md.hold[HYD_LIM_PCAP]);
    CHECK(s[HYD_PCAP] == 5.0);                             /* put on the bound */
    hyd_model_eval(&m, &md, s, 0.0, &v);
    CHECK_NEAR(-ACAP * 5.0 * 1e5 / (ACAP * 8.0), v.pdcap, 1e-6);
    hyd_model_rhs(&m, &md, s, 0.0, dydt);
    CHECK(dydt[HYD_PCAP] == 0.0);                          /* held */
    CHECK(dydt[HYD_PROD] != 0.0);
    hyd_model_roots(&m, &md, s, 0.0, g);
    CHECK(g[glo] == v.pdcap);                              /* release root: the derivative */
    CHECK(g[glo + 1] == 1.0);

    /* a restart while still pushed outward keeps it held */
    CHECK_INT(0, hyd_model_refresh(&m, &md, s, 0.0));
    CHECK_INT(-1, md.hold[HYD_LIM_PCAP]);

    /* the piston reverses: PDCAP > 0, released at the restart */
    s[HYD_XDOT] = -5.0;
    CHECK(hyd_model_refresh(&m, &md, s, 0.0) >= 1);
    CHECK_INT(0, md.hold[HYD_LIM_PCAP]);
    hyd_model_rhs(&m, &md, s, 0.0, dydt);
    CHECK_NEAR(ACAP * 5.0 * 1e5 / (ACAP * 8.0), dydt[HYD_PCAP], 1e-6);

    /* the refresh alone holds a state found at its bound and pushed outward */
    md = free_mode(0);
    s[HYD_XDOT] = 5.0; s[HYD_PCAP] = 5.0;
    hyd_model_refresh(&m, &md, s, 0.0);
    CHECK_INT(-1, md.hold[HYD_LIM_PCAP]);
}

/* X = LIMINT(XDOT, IX, ALL, AUL) as the listing has it: x held, XDOT integrates. */
static void test_listing_end_stop(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE], dydt[HYD_NSTATE], g[HYD_NROOT];
    int dir[HYD_NROOT] = { 0 };
    const int ghi = HYD_ROOT_LIM + 2 * HYD_LIM_X + 1;

    md.fasf = -50.0;
    state(s, 0.3, 16.5 + 1e-9, 16.0, 1200.0, 450.0);
    dir[ghi] = -1;
    hyd_model_event(&m, &md, s, 0.3, dir);
    CHECK_INT(1, md.hold[HYD_LIM_X]);
    CHECK(s[HYD_X] == 16.5);
    CHECK(s[HYD_XDOT] == 16.0);                            /* velocity kept */
    hyd_model_rhs(&m, &md, s, 0.3, dydt);
    CHECK(dydt[HYD_X] == 0.0);
    CHECK(dydt[HYD_XDOT] != 0.0);
    hyd_model_roots(&m, &md, s, 0.3, g);
    CHECK(g[ghi] == 16.0);                                 /* released when XDOT < 0 */
}

/* actuator.end_stop = "inelastic": the velocity is zeroed at impact and the
 * piston rests on the stop until pulled away by more than FSTK. */
static void test_inelastic_end_stop(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode md = free_mode(-1);
    double s[HYD_NSTATE], dydt[HYD_NSTATE], g[HYD_NROOT];
    int dir[HYD_NROOT] = { 0 };
    const int glo = HYD_ROOT_LIM + 2 * HYD_LIM_X;

    p.end_stop = HYD_STOP_INELASTIC;
    m = model_of(&p);
    md.fasf = 50.0;                                        /* moving down */
    state(s, -0.3, 0.5 - 1e-9, -12.0, 800.0, 2000.0);
    hyd_model_roots(&m, &md, s, -0.3, g);
    CHECK_NEAR(-1e-9, g[glo], 1e-12);                      /* x - ALL */
    dir[glo] = -1;
    hyd_model_event(&m, &md, s, -0.3, dir);
    CHECK(s[HYD_X] == 0.5);
    CHECK(s[HYD_XDOT] == 0.0);                             /* inelastic impact */
    CHECK_INT(1, md.stuck);
    CHECK_INT(-1, md.stop);
    CHECK(md.fasf == 0.0);
    hyd_model_rhs(&m, &md, s, -0.3, dydt);
    CHECK(dydt[HYD_X] == 0.0 && dydt[HYD_XDOT] == 0.0);
    /* resting on the lower stop: only an upward pull beyond FSTK frees it */
    s[HYD_PCAP] = pcap_for_force(-500.0, 2000.0);
    hyd_model_roots(&m, &md, s, -0.3, g);
    CHECK_NEAR(-500.0 - 75.0, g[HYD_ROOT_FIA], 1e-9);
    CHECK(g[glo] == 1.0 && g[glo + 1] == 1.0);
    s[HYD_PCAP] = pcap_for_force(100.0, 2000.0);
    hyd_model_roots(&m, &md, s, -0.3, g);
    CHECK_NEAR(100.0 - 75.0, g[HYD_ROOT_FIA], 1e-9);
    memset(dir, 0, sizeof dir);
    dir[HYD_ROOT_FIA] = 1;
    s[HYD_YV] = 0.3;
    hyd_model_event(&m, &md, s, 0.3, dir);
    CHECK_INT(0, md.stuck);
    CHECK_INT(0, md.stop);
    CHECK(md.fasf == -50.0);
    CHECK(s[HYD_X] == 0.5);

    /* an impact while the force already pulls away by more than FSTK: the piston
     * does not stay on the stop (there is no FIA crossing to wait for) */
    md = free_mode(-1); md.fasf = 50.0;
    state(s, -0.3, 0.5 - 1e-9, -12.0, pcap_for_force(400.0, 2000.0), 2000.0);
    memset(dir, 0, sizeof dir);
    dir[glo] = -1;
    hyd_model_event(&m, &md, s, -0.3, dir);
    CHECK(s[HYD_X] == 0.5);
    CHECK(s[HYD_XDOT] == 0.0);
    CHECK_INT(0, md.stuck);
    CHECK_INT(0, md.stop);
    CHECK(md.fasf == -50.0);

    /* the listing's stop, same impact: x held, velocity kept */
    p.end_stop = HYD_STOP_LISTING;
    m = model_of(&p);
    md = free_mode(-1); md.fasf = 50.0;
    state(s, -0.3, 0.5 - 1e-9, -12.0, 800.0, 2000.0);
    memset(dir, 0, sizeof dir);
    dir[glo] = -1;
    hyd_model_event(&m, &md, s, -0.3, dir);
    CHECK(s[HYD_X] == 0.5);
    CHECK(s[HYD_XDOT] == -12.0);
    CHECK_INT(-1, md.hold[HYD_LIM_X]);
    CHECK_INT(0, md.stuck);
}

/* Output columns: cylinder flows positive into the chamber, gpm = in^3/s / 3.85. */
static void test_outputs(void)
{
    hyd_params p = table1();
    hyd_model m = model_of(&p);
    hyd_mode md = free_mode(1);
    double s[HYD_NSTATE], row[HYD_NCOL];
    hyd_vars v;

    md.fasf = -50.0;
    state(s, 0.3, 8.0, 10.0, 1200.0, 450.0);
    hyd_model_eval(&m, &md, s, 0.3, &v);
    hyd_model_outputs(&m, &md, 0.25, s, 0.3, row);
    CHECK(row[HYD_COL_T] == 0.25);
    CHECK_STR("gpm", hyd_columns[hyd_column_find("qrodg")].unit);
    CHECK(hyd_columns[hyd_column_find("qrodg")].src == HYD_COL_QRODG);
    CHECK_NEAR(ACAP * 10.0, row[HYD_COL_QCAP], 1e-12);
    CHECK_NEAR(-AROD * 10.0, row[HYD_COL_QROD], 1e-12);   /* listing QROD = +AROD XDOT */
    CHECK_NEAR(ACAP * 10.0 / 3.85, row[HYD_COL_QCAPG], 1e-12);
    CHECK_NEAR(-AROD * 10.0 / 3.85, row[HYD_COL_QRODG], 1e-12);
    CHECK_NEAR(ACAP * 10.0 / 3.85, row[HYD_COL_QSUPG], 1e-12);
    CHECK_NEAR(AROD * 10.0 / 3.85, row[HYD_COL_QRETG], 1e-12);
    CHECK_NEAR(v.xddot / 386.4, row[HYD_COL_XG], 1e-15);
    CHECK_NEAR(0.28, row[HYD_COL_Y], 1e-15);
    CHECK(row[HYD_COL_STUCK] == 0.0);
    CHECK_NEAR(3000.0, row[HYD_COL_PACC], 1e-9);
}

int main(void)
{
    test_derived();
    test_static_balance();
    test_derive_rejects();
    test_accumulator();
    test_spool();
    test_spool_region();
    test_orifice_signs();
    test_line_losses();
    test_chambers();
    test_laminar();
    test_forces();
    test_sticking();
    test_fia_root();
    test_stick_event();
    test_pressure_limint();
    test_listing_end_stop();
    test_inelastic_end_stop();
    test_outputs();
    return check_summary();
}
