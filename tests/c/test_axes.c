/* test_axes.c: several axes on one supply (src/model/axes.c and the drivers).
 * N identical axes with one command on an ideal supply are N copies of the
 * one-axis run; on the accumulator the oil it delivered is what the axes'
 * cap chambers took (volume, compression, leakage); two axes draw it down
 * further than either alone; the supply couples the axes' linear modes; bad
 * construction is refused by name. Counts come from the tables, never typed. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/supply.h"
#include "sim/drive.h"      /* hyd_sim_fault_at: fault injection */
#include "sim/linear.h"

static const char *const NAMES[HYD_AXES_MAX] = {
    "a0", "a1", "a2", "a3", "a4", "a5", "a6", "a7",
    "a8", "a9", "a10", "a11", "a12", "a13", "a14", "a15"
};

/* A system of n axes, each with p[k]; the axes' storage on the heap. */
static hyd_axes *build(hyd_model *m, int n, const hyd_params *p)
{
    hyd_axes *ax = axes_new(m, n, p, NAMES);
    CHECK(ax != NULL);
    return ax;
}

static void opts(hyd_sim_opts *o, int method)
{
    hyd_sim_defaults(o);
    o->method = method;
    o->dt = 1e-4;   /* rk4 */
    /* the dense LU with cvode.c's one-axis increments (auto takes KLU from 24
     * states: six axes' 36; within tolerance, not bit for bit one axis's) */
    o->linsol = HYD_LINSOL_DENSE;
}

/* The largest |difference| of column src between axis k of a multi-axis run
 * and the legacy run (same rows). */
static double max_diff(const hyd_model *m, const hyd_result *r, int k, const hyd_result *r1,
                       int src)
{
    double d = 0.0;
    size_t i;
    for (i = 0; i < r->nrows && i < r1->nrows; i++) {
        double a = r->data[i * (size_t)r->stride + hyd_sys_col(m, k, src)];
        double b = r1->data[i * (size_t)r1->stride + src];
        if (fabs(a - b) > d || a != a) d = a != a ? HUGE_VAL : fabs(a - b);
    }
    return d;
}

/* ---- N identical axes on an ideal supply = the one-axis run ---------------- */

static void test_identical(int method)
{
    static const int ns[] = { 1, 2, 6 };
    hyd_params p = table1();
    hyd_params ps[HYD_AXES_MAX];
    hyd_model m1, m;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r1, r;
    hyd_signal *s = case1();
    hyd_input cmd1 = sig_input(s), cmds[HYD_AXES_MAX];
    char err[256];
    int j, k;
    p.supply_kind = HYD_SUPPLY_IDEAL;
    CHECK(hyd_model_init(&m1, &p, err, sizeof err) == 0);
    opts(&o, method);
    CHECK(hyd_simulate(&m1, &cmd1, &o, &r1) == 0);
    CHECK(r1.stride == HYD_NCOL);
    /* the piston moved (the comparison is not of two runs at rest) */
    CHECK(r1.data[(r1.nrows - 1) * HYD_NCOL + HYD_COL_X] > 5.0);
    for (j = 0; j < (int)(sizeof ns / sizeof ns[0]); j++) {
        const int n = ns[j];
        double dx = 0.0, dp = 0.0, dq = 0.0;
        size_t i;
        for (k = 0; k < n; k++) { ps[k] = p; cmds[k] = cmd1; }
        if (!(ax = build(&m, n, ps))) continue;
        if (!CHECK(hyd_simulate(&m, cmds, &o, &r) == 0)) fprintf(stderr, "  %s\n", r.msg);
        CHECK(r.stride == (1 + n) * HYD_NCOL);
        CHECK_INT((long)r1.nrows, (long)r.nrows);
        for (k = 0; k < n; k++) {
            dx = fmax(dx, max_diff(&m, &r, k, &r1, HYD_COL_X));
            dp = fmax(dp, max_diff(&m, &r, k, &r1, HYD_COL_PCAP));
        }
        if (!CHECK_NEAR(0.0, dx, 1e-9))
            fprintf(stderr, "  N = %d method %d: x off by %g in; steps %ld, one axis %ld\n", n,
                    method, dx, r.stats.steps, r1.stats.steps);
        /* each axis steps as the one axis does */
        CHECK_INT(r1.stats.steps, r.stats.steps);
        CHECK_NEAR(0.0, dp, 1e-6);
        /* the shared block: the supply's flow is the axes' total, its oil N times */
        for (i = 0; i < r.nrows; i++)
            dq = fmax(dq, fabs(r.data[i * (size_t)r.stride + HYD_COL_QSUP]
                               - n * r1.data[i * HYD_NCOL + HYD_COL_QSUP]));
        CHECK_NEAR(0.0, dq, 1e-6 * n);
        CHECK_REL(n * r1.data[(r1.nrows - 1) * HYD_NCOL + HYD_COL_DELVOL],
                  r.data[(r.nrows - 1) * (size_t)r.stride + HYD_COL_DELVOL], 1e-8);
        /* the same events in every axis: N times the one axis's */
        CHECK_INT(r1.stats.events, r.stats.events);
        hyd_result_free(&r);
        free(ax);
    }
    hyd_result_free(&r1);
    hyd_signal_release(s);
}

/* ---- the accumulator's oil is the cap chambers' ----------------------------- */

/* With the four-edge valve (valve.lap, unequal laps) the supply flow is the
 * metered flow QSUP = Q_PA + Q_PB (model.c, meter_edges). A command >= 0 with
 * a first-order spool keeps yv >= 0: P->B and A->T never open, so QSUP = Q_PA
 * = QVC, and eq. (7) gives QVC = QCAP + QL + (VCAP/B) dPCAP/dt. Over the run
 * the oil out of the accumulator, DELVOL (eq. 16, the SUM of the axes' QSUP),
 * is then sum_k [ ACAP_k (x_k(T) - x_k(0)) + int QL_k dt + int VCAP_k/B dPCAP_k ]
 * (x never moving into a stop, which is inelastic; pcap inside its limits: checked),
 * until the command steps down at 0.7 s (the listing's leakage then lets the
 * loads sink onto their stops). The two integrals by the trapezoid rule on
 * 0.1 ms rows. */
static void test_accumulator_oil(void)
{
    hyd_params ps[2];
    hyd_model m;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r;
    hyd_signal *s = case1();
    hyd_input cmds[2];
    double sum = 0.0, delvol;
    int k;
    for (k = 0; k < 2; k++) {
        ps[k] = listing();   /* KQACT = 0.01: the piston seals leak */
        ps[k].end_stop = HYD_STOP_INELASTIC;   /* on its stop the piston is at rest */
        ps[k].dband = 0.0;
        ps[k].lap_given = 1;
        ps[k].lap[HYD_EDGE_PA] = 0.02; ps[k].lap[HYD_EDGE_PB] = 0.03;
        ps[k].lap[HYD_EDGE_AT] = 0.03; ps[k].lap[HYD_EDGE_BT] = 0.01;
        cmds[k] = sig_input(s);
    }
    ps[1].cydia = 2.5;   /* a larger second actuator */
    if (!(ax = build(&m, 2, ps))) return;
    CHECK(ax->ax[0].lapped && ax->ax[1].lapped);
    hyd_sim_defaults(&o);
    o.rtol = 1e-9;
    hyd_sim_atol_for(o.rtol, o.atol);
    o.output_dt = 1e-4;
    o.t_end = 0.65;
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    for (k = 0; k < 2; k++) {
        const hyd_model *mk = hyd_sys_axis(&m, k);
        const double acap = mk->d.acap, b = mk->p.bulk;
        double ql = 0.0, comp = 0.0, pmin = HUGE_VAL, pmax = -HUGE_VAL, pushed = 0.0;
        size_t i;
#define AT(i, c) r.data[(i) * (size_t)r.stride + hyd_sys_col(&m, k, (c))]
        for (i = 0; i + 1 < r.nrows; i++) {
            const double dt = AT(i + 1, HYD_COL_T) - AT(i, HYD_COL_T);
            const double v0 = acap * AT(i, HYD_COL_X), v1 = acap * AT(i + 1, HYD_COL_X);
            ql += 0.5 * dt * (AT(i, HYD_COL_QL) + AT(i + 1, HYD_COL_QL));
            comp += 0.5 * (v0 + v1) / b * (AT(i + 1, HYD_COL_PCAP) - AT(i, HYD_COL_PCAP));
            pmin = fmin(pmin, AT(i, HYD_COL_PCAP));
            pmax = fmax(pmax, AT(i, HYD_COL_PCAP));
            if (AT(i, HYD_COL_X) <= mk->p.all) pushed = fmin(pushed, AT(i, HYD_COL_XDOT));
        }
        if (!CHECK(pmin > mk->p.ll && pmax < mk->p.ul)) fprintf(stderr, "  pcap %g .. %g\n", pmin, pmax);
        if (!CHECK(pushed > -1e-3)) fprintf(stderr, "  pushed %g\n", pushed);   /* at rest on the lower stop */
        CHECK(AT(r.nrows - 1, HYD_COL_X) > 3.0);
        CHECK(ql > 0.0);                             /* the seals did leak */
        sum += acap * (AT(r.nrows - 1, HYD_COL_X) - AT(0, HYD_COL_X)) + ql + comp;
        /* each axis's own supply flow column integrates to its share */
#undef AT
    }
    delvol = r.data[(r.nrows - 1) * (size_t)r.stride + HYD_COL_DELVOL];
    CHECK(delvol > 10.0);
    if (!CHECK_NEAR(delvol, sum, 2e-5 * delvol))
        fprintf(stderr, "  delvol %.9g, chambers %.9g\n", delvol, sum);
    hyd_result_free(&r);
    free(ax);
    hyd_signal_release(s);
}

/* ---- two axes draw the accumulator down further than either alone ----------- */

static double min_pacc(const hyd_model *m, const hyd_result *r)
{
    double v = HUGE_VAL;
    size_t i;
    for (i = 0; i < r->nrows; i++)
        v = fmin(v, r->data[i * (size_t)r->stride + hyd_sys_col(m, -1, HYD_COL_PACC)]);
    return v;
}

static void test_drawdown(void)
{
    hyd_params ps[2] = { table1(), table1() };
    hyd_model m, m1;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r;
    hyd_signal *s = case2();
    hyd_input cmds[2], none;
    double both, only0, only1, legacy;
    char err[256];
    ps[1].cydia = 2.5;
    memset(&none, 0, sizeof none);   /* neither sig nor fn: the valve at neutral */
    if (!(ax = build(&m, 2, ps))) return;
    hyd_sim_defaults(&o);
    cmds[0] = cmds[1] = sig_input(s);
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    both = min_pacc(&m, &r);
    hyd_result_free(&r);
    cmds[1] = none;
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    only0 = min_pacc(&m, &r);
    /* the idle axis stays where INITIAL put it */
    CHECK_NEAR(0.5, r.data[(r.nrows - 1) * (size_t)r.stride + hyd_sys_col(&m, 1, HYD_COL_X)], 1e-9);
    hyd_result_free(&r);
    cmds[0] = none;
    cmds[1] = sig_input(s);
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    only1 = min_pacc(&m, &r);
    hyd_result_free(&r);
    CHECK(both < only0 - 1.0);
    CHECK(both < only1 - 1.0);
    CHECK(only1 < only0);   /* the larger bore takes more oil */
    /* axis 0 alone is the paper's case 2: its 2872.0 psig (to tolerance) */
    CHECK(hyd_model_init(&m1, &ps[0], err, sizeof err) == 0);
    cmds[0] = sig_input(s);
    CHECK(hyd_simulate(&m1, cmds, &o, &r) == 0);
    legacy = min_pacc(&m1, &r);
    CHECK_NEAR(legacy, only0, 0.01);
    CHECK_NEAR(2872.0, legacy, 0.05);
    hyd_result_free(&r);
    free(ax);
    hyd_signal_release(s);
}

/* Two axes on a pump's node (pump.c): the node's continuity takes their total
 * flow, (V/B) dPNODE/dt = QP - QR - (QSUP_0 + QSUP_1); its pressure dips
 * further than with one axis moving; and at every row the node's own oil
 * balance holds: the rate the node pressure changes (differenced over the
 * 0.1 ms rows) times V/B is what the pump gives less what the relief and the
 * axes take. */
static void test_pump_node(void)
{
    hyd_params ps[2] = { table1(), table1() };
    hyd_model m;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r;
    hyd_signal *s = case1();
    hyd_input cmds[2], none;
    double both, one, worst = 0.0, scale = 0.0;
    size_t i;
    int k;
    for (k = 0; k < 2; k++) ps[k].supply_kind = HYD_SUPPLY_PUMP;
    memset(&none, 0, sizeof none);
    if (!(ax = build(&m, 2, ps))) return;
    hyd_sim_defaults(&o);
    o.output_dt = 1e-4;
    o.rtol = 1e-8;
    hyd_sim_atol_for(o.rtol, o.atol);
    cmds[0] = cmds[1] = sig_input(s);
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    both = min_pacc(&m, &r);
    {
        const double c = ps[0].node_vol / ps[0].bulk;
#define SH(i, col) r.data[(i) * (size_t)r.stride + hyd_sys_col(&m, -1, (col))]
        for (i = 1; i + 1 < r.nrows; i++) {
            const double dt = SH(i + 1, HYD_COL_T) - SH(i - 1, HYD_COL_T);
            const double lhs = c * (SH(i + 1, HYD_COL_PNODE) - SH(i - 1, HYD_COL_PNODE)) / dt;
            const double rhs = SH(i, HYD_COL_QPUMP) - SH(i, HYD_COL_QRELIEF) - SH(i, HYD_COL_QSUP);
            const double own = r.data[i * (size_t)r.stride + hyd_sys_col(&m, 0, HYD_COL_QSUP)]
                             + r.data[i * (size_t)r.stride + hyd_sys_col(&m, 1, HYD_COL_QSUP)];
            CHECK_NEAR(own, SH(i, HYD_COL_QSUP), 1e-12 * (fabs(own) + 1.0));  /* the total */
            /* smooth stretches only: a central difference across an event's corner
             * (a valve edge, the relief cracking) is no derivative */
            if (fabs(SH(i + 1, HYD_COL_QSUP) - 2 * SH(i, HYD_COL_QSUP) + SH(i - 1, HYD_COL_QSUP)) < 0.05
                && fabs(SH(i + 1, HYD_COL_QRELIEF) - 2 * SH(i, HYD_COL_QRELIEF) + SH(i - 1, HYD_COL_QRELIEF)) < 0.05)
                worst = fmax(worst, fabs(lhs - rhs));
            scale = fmax(scale, fabs(SH(i, HYD_COL_QPUMP)));
        }
#undef SH
    }
    CHECK(scale > 10.0);
    if (!CHECK(worst < 1e-3 * scale)) fprintf(stderr, "  node balance off by %g in^3/s\n", worst);
    hyd_result_free(&r);
    cmds[1] = none;
    CHECK(hyd_simulate(&m, cmds, &o, &r) == 0);
    one = min_pacc(&m, &r);
    hyd_result_free(&r);
    CHECK(both < one - 1.0);
    free(ax);
    hyd_signal_release(s);
}

/* ---- linearisation: the supply node couples the axes ------------------------- */

/* The closest eigenvalue of (wr, wi)[0..n) to (a, b). */
static double nearest(int n, const double *wr, const double *wi, double a, double b)
{
    double d = HUGE_VAL;
    int i;
    for (i = 0; i < n; i++) d = fmin(d, hypot(wr[i] - a, wi[i] - b));
    return d;
}

/* The oscillatory eigenvalue (wi > 1) of a one-axis model at state s (its
 * layout), mode md, command u: 0 and *re, *im, or -1 (no LAPACK, or none). */
static int one_axis_mode(const hyd_model *m1, const hyd_mode *md, const double *s, double u,
                         double *re, double *im)
{
    double *A = calloc(HYD_NSTATE * HYD_NSTATE, sizeof *A), B[HYD_NSTATE];
    double wr[HYD_NSTATE], wi[HYD_NSTATE];
    const int n = hyd_model_nstate(m1);
    int i, rc = -1;
    if (!A) return -1;
    hyd_jacobian(m1, md, s, u, A, B);
    for (i = 0; i < n; i++) memmove(A + i * n, A + i * HYD_NSTATE, sizeof(double) * (size_t)n);
    if (hyd_eig(n, A, wr, wi) == 0)
        for (i = 0; i < n; i++)
            if (wi[i] > 1.0) { *re = wr[i]; *im = wi[i]; rc = 0; }
    free(A);
    return rc;
}

/* Two identical axes on a pump's node (20 in^3 of oil: a stiff supply),
 * linearised moving with the valve open. Only the node joins them: each
 * axis's cap pressure feels the node, the node each axis's draw. Their
 * hydraulic mode splits in two: axes moving against each other leave the node
 * alone, as if on an ideal supply; moving together they load it twice, as one
 * axis on half the node with half the pump and relief (the continuity
 * C dP/dt = QP - QR - ACAP (xdot1 + xdot2) over two).
 * Both one-axis systems, linearised at the same point, predict the two. */
static void test_coupling(void)
{
    hyd_params ps[2], pi, ph;
    hyd_model m, mi, mh;
    hyd_axes *ax;
    hyd_mode mode[2];
    double y[HYD_SYS_NSTATE], s1[HYD_NSTATE], u[2] = { 0.2, 0.2 };
    double *A, *B, wr[HYD_SYS_NSTATE], wi[HYD_SYS_NSTATE], ri, ii, rh, ih;
    char err[256];
    int k, n, node, pc0, pc1, xd0, xd1, info;
    for (k = 0; k < 2; k++) {
        ps[k] = table1();
        ps[k].supply_kind = HYD_SUPPLY_PUMP;
    }
    pi = ph = ps[0];
    pi.supply_kind = HYD_SUPPLY_IDEAL;
    ph.node_vol = 0.5 * ps[0].node_vol;   /* half of everything the node has: */
    ph.pump_flow = 0.5 * ps[0].pump_flow; /* the relief's gain QP / (PF - PC) too */
    if (!(ax = build(&m, 2, ps))) return;
    CHECK(hyd_model_init(&mi, &pi, err, sizeof err) == 0);
    CHECK(hyd_model_init(&mh, &ph, err, sizeof err) == 0);
    n = hyd_sys_nstate(&m);
    CHECK_INT(2L * hyd_model_nstate(&mh) - ax->nshared, n);
    /* an operating point: mid stroke, moving, the valve open */
    hyd_sys_initial(&m, u, y, mode);
    for (k = 0; k < 2; k++) {
        mode[k].stuck = 0;
        mode[k].region = 1;
        y[hyd_sys_state_at(&m, k, HYD_X)] = 8.0;
        y[hyd_sys_state_at(&m, k, HYD_XDOT)] = 2.0;
        y[hyd_sys_state_at(&m, k, HYD_YV)] = 0.2;
    }
    A = calloc((size_t)n * n, sizeof *A);
    B = calloc((size_t)n * 2, sizeof *B);
    if (!CHECK(A && B)) goto done;
    hyd_sys_jacobian(&m, mode, y, u, A, B);
    node = hyd_sys_state_find(&m, "pnode");
    pc0 = hyd_sys_state_find(&m, "a0.pcap");
    pc1 = hyd_sys_state_find(&m, "a1.pcap");
    xd0 = hyd_sys_state_find(&m, "a0.xdot");
    xd1 = hyd_sys_state_find(&m, "a1.xdot");
    if (!CHECK(node >= 0 && pc0 >= 0 && pc1 >= 0 && xd0 >= 0 && xd1 >= 0)) goto done;
    CHECK(A[pc0 * n + node] > 0 && A[pc1 * n + node] > 0);
    CHECK(A[node * n + xd0] < 0 && A[node * n + xd1] < 0);
    CHECK(A[pc0 * n + xd1] == 0.0 && A[pc1 * n + xd0] == 0.0);   /* nothing else between them */
    {   /* each valve moves its own axis's spool */
        const int yv0 = hyd_sys_state_find(&m, "a0.yv");
        CHECK(yv0 >= 0 && B[yv0 * 2 + 0] > 0 && B[yv0 * 2 + 1] == 0.0);
    }
    info = hyd_eig(n, A, wr, wi);
    if (info == HYD_NO_LAPACK) goto done;
    CHECK_INT(0, info);
    hyd_sys_axis_state(&m, 0, y, s1);   /* axis 0's view; the ideal system's first states */
    if (!CHECK(one_axis_mode(&mi, &mode[0], s1, u[0], &ri, &ii) == 0
               && one_axis_mode(&mh, &mode[0], s1, u[0], &rh, &ih) == 0)) goto done;
    CHECK(hypot(ri - rh, ii - ih) > 0.01 * hypot(ri, ii));   /* the split is real */
    CHECK(nearest(n, wr, wi, ri, ii) < 1e-5 * hypot(ri, ii));   /* against each other */
    CHECK(nearest(n, wr, wi, rh, ih) < 1e-5 * hypot(rh, ih));   /* together */
done:
    free(A);
    free(B);
    free(ax);
}

/* ---- names, layout ------------------------------------------------------------ */

static void test_layout(void)
{
    hyd_params ps[3] = { table1(), table1(), table1() };
    hyd_model m;
    hyd_axes *ax;
    char name[64];
    int i, n, shared = 0;
    ps[1].vorder = 2; ps[1].wn_hz = 80; ps[1].zeta = 0.7;   /* one more state */
    if (!(ax = build(&m, 3, ps))) return;
    n = hyd_sys_nstate(&m);
    CHECK_INT(hyd_model_nstate(&ax->ax[0]) + hyd_model_nstate(&ax->ax[1])
              + hyd_model_nstate(&ax->ax[2]) - 2 * ax->nshared, n);
    CHECK_INT(3L * HYD_NROOT, hyd_sys_nroot(&m));
    CHECK_INT(4L * HYD_NCOL, hyd_sys_stride(&m));
    for (i = 0; i < n; i++) {   /* every entry named once, and found by its name */
        int axis, t = hyd_sys_state_of(&m, i, &axis);
        CHECK(t >= 0);
        hyd_sys_state_name(&m, i, name, sizeof name);
        CHECK_INT(i, hyd_sys_state_find(&m, name));
        if (axis < 0) { shared++; CHECK(strchr(name, '.') == NULL); }
        else CHECK(strncmp(name, NAMES[axis], strlen(NAMES[axis])) == 0);
    }
    CHECK_INT(ax->nshared, shared);
    CHECK(hyd_sys_state_find(&m, "a1.yvdot") >= 0);
    CHECK(hyd_sys_state_find(&m, "a0.yvdot") < 0);
    CHECK(hyd_sys_state_find(&m, "x") < 0);          /* whose x? */
    CHECK(hyd_sys_state_find(&m, "a0.delvol") >= 0); /* the oil axis a0 drew */
    CHECK(hyd_sys_state_find(&m, "delvol") < 0);     /* no shared one (the sum) */
    CHECK(hyd_sys_state_find(&m, "zz.x") < 0);
    CHECK_INT(2, hyd_sys_axis_find(&m, "a2"));
    /* a legacy model is one axis, named as always */
    {
        hyd_model m1;
        char err[128];
        CHECK(hyd_model_init(&m1, &ps[0], err, sizeof err) == 0);
        CHECK_INT(1, hyd_sys_naxes(&m1));
        CHECK_INT(HYD_NCOL, hyd_sys_stride(&m1));
        CHECK_INT(hyd_model_state_at(&m1, HYD_X), hyd_sys_state_find(&m1, "x"));
        CHECK_INT(HYD_COL_X, hyd_sys_col(&m1, 0, HYD_COL_X));
    }
    /* every column has a scope; the supply's columns are few and per-axis the rest */
    for (i = 0; i < HYD_NCOLUMN; i++)
        CHECK(hyd_columns[i].scope >= HYD_SCOPE_AXIS && hyd_columns[i].scope <= HYD_SCOPE_TOTAL);
    CHECK_INT(HYD_SCOPE_SHARED, hyd_columns[hyd_column_find("pacc")].scope);
    CHECK_INT(HYD_SCOPE_TOTAL, hyd_columns[hyd_column_find("qsup")].scope);
    CHECK_INT(HYD_SCOPE_AXIS, hyd_columns[hyd_column_find("x")].scope);
    free(ax);
}

/* ---- bad construction, refused by name ---------------------------------------- */

static int refused(int n, const hyd_params *p, const char *const *names, const char *frag)
{
    hyd_model m;
    hyd_axes *ax = malloc(sizeof *ax);
    char err[512] = "";
    int rc;
    if (!ax) return 0;
    rc = hyd_model_init_axes(&m, ax, n, p, names, err, sizeof err);
    free(ax);
    if (rc == 0 || !strstr(err, frag)) {
        fprintf(stderr, "  rc %d, message \"%s\", expected \"%s\" in it\n", rc, err, frag);
        return 0;
    }
    return 1;
}

static void test_refused(void)
{
    hyd_params ps[HYD_AXES_MAX + 1];
    const char *names[HYD_AXES_MAX + 1];
    int k;
    for (k = 0; k <= HYD_AXES_MAX; k++) { ps[k] = table1(); names[k] = NAMES[k % HYD_AXES_MAX]; }
    CHECK(refused(0, ps, names, "0 axes, expected 1 to"));
    CHECK(refused(HYD_AXES_MAX + 1, ps, names, "expected 1 to"));
    names[1] = "a0";
    CHECK(refused(2, ps, names, "two axes are named \"a0\""));
    names[1] = "";
    CHECK(refused(2, ps, names, "empty name"));
    names[1] = "left.aileron";
    CHECK(refused(2, ps, names, "\"left.aileron\""));
    names[1] = "a1";
    ps[1].poilcg = 2000.0;
    CHECK(refused(2, ps, names, "axes.a1: supply.pressure = 2000 differs from axis a0's 3000"));
    ps[1] = table1();
    ps[1].volacc = 2.0;
    CHECK(refused(2, ps, names, "accumulator.volume"));
    ps[1] = table1();
    ps[1].cydia = -2.0;   /* the single-axis checks, with the axis's name */
    CHECK(refused(2, ps, names, "axes.a1: "));
    CHECK(refused(2, ps, names, "actuator.bore"));
    ps[1] = table1();
    ps[1].cydia = 3.0;    /* per-axis fields may differ */
    {
        hyd_model m;
        hyd_axes *ax = build(&m, 2, ps);
        free(ax);
    }
}

/* Closed loop, one PID per axis: two identical axes (ideal supply) with the same reference
 * follow it as the one-axis loop does (each its own controller and state);
 * an axis left open (update NULL) with no command stays at rest. */
static void test_closed(void)
{
    hyd_params ps[3] = { table1(), table1(), table1() };
    hyd_model m, m1;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r, r1;
    hyd_pid_cfg cfg;
    hyd_controller c, cs[3];
    hyd_signal *ref = hyd_signal_const(6.0);
    hyd_input in = sig_input(ref), ins[3];
    char err[128];
    int k;
    for (k = 0; k < 3; k++) ps[k].supply_kind = HYD_SUPPLY_IDEAL;   /* no coupling */
    hyd_pid_defaults(&cfg);
    cfg.kp = 0.5;
    cfg.rate_hz = 500;
    hyd_pid_controller(&cfg, &c);
    hyd_sim_defaults(&o);
    CHECK(hyd_model_init(&m1, &ps[0], err, sizeof err) == 0);
    o.ctl = &c;
    CHECK(hyd_simulate(&m1, &in, &o, &r1) == 0);
    CHECK_NEAR(6.0, r1.data[(r1.nrows - 1) * HYD_NCOL + HYD_COL_X], 0.05);   /* it got there */
    if (!(ax = build(&m, 3, ps))) goto done;
    cs[0] = cs[1] = c;
    memset(&cs[2], 0, sizeof cs[2]);   /* axis a2: open loop, valve at neutral */
    ins[0] = ins[1] = in;
    memset(&ins[2], 0, sizeof ins[2]);
    o.ctl = cs;
    CHECK(hyd_simulate(&m, ins, &o, &r) == 0);
    CHECK_INT((long)r1.nrows, (long)r.nrows);
    CHECK(r.xstride == 3 * HYD_NXCOL);
    CHECK_INT(2 * r1.stats.samples, r.stats.samples);
    for (k = 0; k < 2; k++) {
        double dx = max_diff(&m, &r, k, &r1, HYD_COL_X), du = 0.0;
        size_t i;
        CHECK_NEAR(0.0, dx, 1e-9);
        for (i = 0; i < r.nrows; i++)
            du = fmax(du, fabs(r.xdata[i * (size_t)r.xstride + k * HYD_NXCOL + HYD_XCOL_U]
                               - r1.xdata[i * HYD_NXCOL + HYD_XCOL_U]));
        CHECK_NEAR(0.0, du, 1e-9);
    }
    CHECK_NEAR(0.5, r.data[(r.nrows - 1) * (size_t)r.stride + hyd_sys_col(&m, 2, HYD_COL_X)], 1e-12);
    hyd_result_free(&r);
done:
    hyd_result_free(&r1);
    free(ax);
    hyd_signal_release(ref);
}

/* Trim: each axis at rest where it is asked to be, the derivatives 0 there
 * (its own equilibrium: nothing flows from the supply); a position outside an
 * axis's stroke is refused by that axis's name. */
static void test_trim(void)
{
    hyd_params ps[2] = { table1(), table1() };
    hyd_model m;
    hyd_axes *ax;
    hyd_mode mode[2];
    double y[HYD_SYS_NSTATE], f[HYD_SYS_NSTATE], x[2] = { 4.0, 10.0 }, u[2] = { 0.0, 0.0 };
    int dir[2] = { 1, 1 }, i, n;
    char err[512] = "";
    ps[1].cydia = 2.5;
    ps[1].wload = 4000.0;
    if (!(ax = build(&m, 2, ps))) return;
    n = hyd_sys_nstate(&m);
    if (!CHECK(hyd_sys_trim(&m, x, u, dir, y, mode, err, sizeof err) == 0))
        fprintf(stderr, "  %s\n", err);
    CHECK_INT(HYD_RHS_OK, hyd_sys_rhs(&m, mode, y, u, f));
    CHECK_NEAR(4.0, y[hyd_sys_state_find(&m, "a0.x")], 0.0);
    CHECK_NEAR(10.0, y[hyd_sys_state_find(&m, "a1.x")], 0.0);
    for (i = 0; i < n; i++) {
        int axis, k = hyd_sys_state_of(&m, i, &axis);
        if (k == HYD_XDOT) CHECK_NEAR(0.0, f[i], 1e-9);      /* forces balance */
        if (k == HYD_PCAP || k == HYD_PROD) CHECK_NEAR(0.0, f[i], 1e-9);
    }
    x[1] = 20.0;
    CHECK(hyd_sys_trim(&m, x, u, dir, y, mode, err, sizeof err) != 0);
    CHECK(strstr(err, "axes.a1: x = 20") != NULL);
    free(ax);
}

/* A one-axis set is the legacy set, bit for bit: its axis's block of every row
 * is the legacy row, and the steps and events are the same, for each method, on
 * each supply, with and without a load force (drive.c evaluates a one-axis set
 * without a pump as the legacy model: hyd_sys_one_axis; with a load force, the
 * run's copy's fext). */
static void test_one_axis_bits(void)
{
    static const int methods[] = { HYD_METHOD_BDF, HYD_METHOD_RK4, HYD_METHOD_ERK };
    static const int supplies[] = { HYD_SUPPLY_ACCUMULATOR, HYD_SUPPLY_IDEAL, HYD_SUPPLY_PUMP };
    hyd_signal *s = case1(), *k = hyd_signal_const(-500.0), *st = hyd_signal_step(0.3);
    hyd_signal *f = hyd_signal_mul(k, st);
    hyd_input cmd = sig_input(s), load = sig_input(f);
    int mi, si, li, pair;
    hyd_signal_release(k);
    hyd_signal_release(st);
    for (mi = 0; mi < 3; mi++)
    for (si = 0; si < 3; si++)
    for (li = 0; li < 2; li++)
    for (pair = 0; pair < (methods[mi] == HYD_METHOD_ERK ? 2 : 1); pair++) {
        hyd_params p = table1();
        hyd_model m1, m;
        hyd_axes *ax;
        hyd_sim_opts o;
        hyd_result r1, r;
        char err[256];
        size_t i, bad = 0;
        int c;
        p.supply_kind = supplies[si];
        if (!CHECK(hyd_model_init(&m1, &p, err, sizeof err) == 0)) continue;
        if (!(ax = build(&m, 1, &p))) continue;
        opts(&o, methods[mi]);
        o.pair = pair;
        o.load = li ? &load : NULL;
        CHECK(hyd_simulate(&m1, &cmd, &o, &r1) == 0);
        CHECK(hyd_simulate(&m, &cmd, &o, &r) == 0);
        CHECK_INT(r1.stats.steps, r.stats.steps);
        CHECK_INT(r1.stats.events, r.stats.events);
        CHECK_INT((long)r1.nrows, (long)r.nrows);
        for (i = 0; i < r.nrows && i < r1.nrows; i++)
            for (c = 0; c < HYD_NCOL; c++)
                bad += memcmp(&r.data[i * (size_t)r.stride + hyd_sys_col(&m, 0, c)],
                              &r1.data[i * HYD_NCOL + c], sizeof(double)) != 0;
        if (!CHECK_INT(0, (long)bad))
            fprintf(stderr, "  method %d pair %d supply %d load %d: %zu values differ\n",
                    methods[mi], pair, supplies[si], li, bad);
        /* the piston moved: not two runs at rest */
        CHECK(r1.data[(r1.nrows - 1) * HYD_NCOL + HYD_COL_X] > 1.0);
        hyd_result_free(&r1);
        hyd_result_free(&r);
        free(ax);
    }
    hyd_signal_release(s);
    hyd_signal_release(f);
}

/* Out of memory at each allocation a run of several axes makes (its copy of the
 * axes for the load forces, each controller's state, the rows, the solver's):
 * the run fails with the words "out of memory (", no crash, its rows finite. */
static void test_oom(int method)
{
    hyd_params ps[2] = { table1(), table1() };
    hyd_model m;
    hyd_axes *ax;
    hyd_sim_opts o;
    hyd_result r;
    hyd_pid_cfg cfg;
    hyd_controller cs[2];
    hyd_signal *ref = hyd_signal_const(6.0), *f = hyd_signal_const(-100.0);
    hyd_input ins[2], loads[2];
    long n, i;
    if (!(ax = build(&m, 2, ps))) goto done;
    hyd_pid_defaults(&cfg);
    cfg.kp = 0.5;
    hyd_pid_controller(&cfg, &cs[0]);
    memset(&cs[1], 0, sizeof cs[1]);   /* axis a1 open loop */
    ins[0] = sig_input(ref);
    ins[1] = sig_input(ref);           /* its valve command: full opening, clipped at 1 */
    loads[0] = loads[1] = sig_input(f);
    hyd_sim_defaults(&o);
    o.method = method;
    o.dt = 1e-3;
    o.t_end = 0.05;
    o.ctl = cs;
    o.load = loads;
    hyd_sim_fault_at = LONG_MAX;
    hyd_sim_fault_n = 0;
    CHECK(hyd_simulate(&m, ins, &o, &r) == 0);
    n = hyd_sim_fault_n;
    hyd_sim_fault_at = 0;
    hyd_result_free(&r);
    CHECK(n >= 3);   /* the rows, the axes' copy, the controller's state at least */
    for (i = 1; i <= n; i++) {
        size_t j;
        int finite = 1;
        hyd_sim_fault_at = i;
        hyd_sim_fault_n = 0;
        if (!CHECK(hyd_simulate(&m, ins, &o, &r) != 0 && strncmp(r.msg, "out of memory (", 15) == 0))
            fprintf(stderr, "  method %d, allocation %ld of %ld: status %d, %s\n", method, i, n,
                    r.status, r.msg);
        for (j = 0; j < r.nrows * (size_t)r.stride; j++) finite &= isfinite(r.data[j]) != 0;
        CHECK(finite);
        hyd_result_free(&r);
    }
    hyd_sim_fault_at = 0;
done:
    free(ax);
    hyd_signal_release(ref);
    hyd_signal_release(f);
}

int main(void)
{
    test_identical(HYD_METHOD_BDF);
    test_identical(HYD_METHOD_RK4);
    test_identical(HYD_METHOD_ADAMS);
    test_identical(HYD_METHOD_ERK);
    test_one_axis_bits();
    test_accumulator_oil();
    test_drawdown();
    test_pump_node();
    test_coupling();
    test_layout();
    test_refused();
    test_closed();
    test_trim();
    test_oom(HYD_METHOD_BDF);
    test_oom(HYD_METHOD_RK4);
    return check_summary();
}
