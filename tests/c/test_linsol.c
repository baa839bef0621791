/* test_linsol.c: CVODE's band and sparse linear solvers (solver.linear_solver,
 * src/sim/linsol.c) on systems with segmented lines: the model's Jacobian
 * pattern (src/model/pattern.c) covers the Jacobian of every mode (against
 * central differences), the colouring and the band ordering are valid, the
 * coloured differences are the column-by-column ones, the band LU solves as the
 * dense one does, and runs with dense, band and sparse agree within the
 * solver's tolerance, one axis or several (and "auto" is dense, bit for bit, on
 * the paper's system). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/model.h"
#include "model/pattern.h"
#include "model/supply.h"
#include "sim/band.h"
#include "sim/dense.h"
#include "sim/jacobian.h"
#include "sim/simulate.h"

/* table1() with lines l in mask (bit l: enum hyd_line_kind) of nseg segments. */
static hyd_params lines(unsigned mask, int nseg)
{
    hyd_params p = table1();
    int l;
    for (l = 0; l < HYD_NLINE; l++)
        if (mask & (1u << l)) {
            p.line[l].length = 120.0 + 40.0 * l;
            p.line[l].diameter = 0.5;
            p.line[l].segments = nseg;
        }
    return p;
}

static double scale_of(const hyd_model *m, int i)
{
    int axis;
    return hyd_states[hyd_sys_state_of(m, i, &axis)].scale;
}

/* A state away from rest: INITIAL's, each entry moved by up to 20 % of its
 * scale (a fixed pseudo-random sequence), each axis's spool open by yv. */
static void state_near(const hyd_model *m, double yv, unsigned *seed, double *y)
{
    hyd_mode mode[HYD_AXES_MAX];
    const double u[HYD_AXES_MAX] = { 0 };
    int i, a;
    hyd_sys_initial(m, u, y, mode);
    for (i = 0; i < hyd_sys_nstate(m); i++) {
        *seed = *seed * 1103515245u + 12345u;
        y[i] += 0.2 * scale_of(m, i) * ((double)(*seed >> 8 & 0xffff) / 32768.0 - 1.0);
    }
    for (a = 0; a < hyd_sys_naxes(m); a++) {
        y[hyd_sys_state_at(m, a, HYD_YV)] = a % 2 ? -yv : yv;
        y[hyd_sys_state_at(m, a, HYD_X)] = 8.0;
    }
}

/* Checks that dep covers the central-difference Jacobian of m in mode (one per
 * axis) at y; counts the nonzeros found between a non-line state and a line's
 * (*cross), and those of one axis's derivative in another's state other than
 * its DELVOL (which sets the accumulator's pressure) (*axes). */
static void covers(const hyd_model *m, const unsigned char *dep, const hyd_mode *mode,
                   const double *y0, const char *what, long *cross, long *axes)
{
    const int n = hyd_sys_nstate(m);
    const double u[HYD_AXES_MAX] = { 0 };
    double *y = malloc((size_t)n * 3 * sizeof *y), *fp = y + n, *fm = y + 2 * n;
    double *jn = malloc((size_t)n * n * sizeof *jn), *rowmax = calloc((size_t)n, sizeof *rowmax);
    int i, j, missing = 0;
    memcpy(y, y0, (size_t)n * sizeof *y);
    for (j = 0; j < n; j++) {   /* d(y_i / s_i) / d(y_j / s_j): units cancel */
        const double h = 1e-6 * fmax(fabs(y[j]), scale_of(m, j));
        y[j] = y0[j] + h;
        hyd_sys_rhs(m, mode, y, u, fp);
        y[j] = y0[j] - h;
        hyd_sys_rhs(m, mode, y, u, fm);
        y[j] = y0[j];
        for (i = 0; i < n; i++) {
            const double v = (fp[i] - fm[i]) / (2 * h) * scale_of(m, j) / scale_of(m, i);
            jn[(size_t)j * n + i] = isfinite(v) ? v : 0.0;
            if (fabs(jn[(size_t)j * n + i]) > rowmax[i]) rowmax[i] = fabs(jn[(size_t)j * n + i]);
        }
    }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            const double v = fabs(jn[(size_t)j * n + i]);
            int ai, aj;
            const int ki = hyd_sys_state_of(m, i, &ai), kj = hyd_sys_state_of(m, j, &aj);
            if (!(v > 1e-9 * rowmax[i] && v > 0)) continue;
            if ((ki >= HYD_LINE0) != (kj >= HYD_LINE0)) ++*cross;
            if (ai >= 0 && aj >= 0 && ai != aj && kj != HYD_DELVOL) ++*axes;
            if (!dep[(size_t)j * n + i] && missing++ < 5)
                fprintf(stderr, "  %s: d f[%d] / d y[%d] = %g is outside the pattern\n", what, i,
                        j, jn[(size_t)j * n + i]);
        }
    CHECK_INT(0, missing);
    free(y);
    free(jn);
    free(rowmax);
}

typedef struct test_sys {
    const char *what;
    int naxes;              /* 0: a legacy model of p[0] */
    hyd_params p[3];
} test_sys;

/* The pattern covers the Jacobian in every mode we can set: each spool region
 * (or each set of open edges of a lapped valve), stuck or moving, relief and
 * compensator states, at a few states each; with the diagonal. Legacy systems
 * and several axes (each its own DELVOL on the accumulator, or a shared pump
 * node). */
static void test_pattern(void)
{
    static test_sys sys[9];
    static const char *const names[] = { "a0", "a1", "a2" };
    int s, nsys = 0, k;
    sys[nsys].what = "4 lines x 3";  sys[nsys++].p[0] = lines(0xf, 3);
    sys[nsys].what = "4 lines x 1";  sys[nsys++].p[0] = lines(0xf, 1);
    sys[nsys].what = "supply x 5, rod x 2, order-2 spool";
    sys[nsys].p[0] = lines(1u << HYD_LINE_SUPPLY, 5);
    sys[nsys].p[0].line[HYD_LINE_ROD] = lines(1u << HYD_LINE_ROD, 2).line[HYD_LINE_ROD];
    sys[nsys].p[0].vorder = 2; sys[nsys].p[0].wn_hz = 80; sys[nsys++].p[0].zeta = 0.7;
    sys[nsys].what = "compensated pump, cap x 4, return x 2";
    sys[nsys].p[0] = lines(1u << HYD_LINE_CAP, 4);
    sys[nsys].p[0].line[HYD_LINE_RETURN] = lines(1u << HYD_LINE_RETURN, 2).line[HYD_LINE_RETURN];
    sys[nsys].p[0].supply_kind = HYD_SUPPLY_PUMP;
    sys[nsys].p[0].comp_p = 2900; sys[nsys].p[0].comp_band = 200; sys[nsys++].p[0].comp_tau = 0.01;
    sys[nsys].what = "lapped valve, 4 lines x 2";
    sys[nsys].p[0] = lines(0xf, 2);
    sys[nsys].p[0].lap[HYD_EDGE_PA] = 0.02; sys[nsys].p[0].lap[HYD_EDGE_PB] = -0.01;
    sys[nsys].p[0].lap[HYD_EDGE_AT] = 0.0; sys[nsys].p[0].lap[HYD_EDGE_BT] = -0.03;
    sys[nsys++].p[0].lap_given = 1;
    sys[nsys].what = "3 axes on the accumulator, lines x 2, 1, none";
    sys[nsys].naxes = 3;
    sys[nsys].p[0] = lines(0xf, 2); sys[nsys].p[1] = lines(0x5, 1); sys[nsys++].p[2] = table1();
    sys[nsys].what = "2 axes on a compensated pump, lines x 2";
    sys[nsys].naxes = 2;
    sys[nsys].p[0] = sys[3].p[0];
    sys[nsys].p[0].line[HYD_LINE_SUPPLY] = lines(1u << HYD_LINE_SUPPLY, 2).line[HYD_LINE_SUPPLY];
    sys[nsys].p[1] = sys[nsys].p[0];
    sys[nsys++].p[1].line[HYD_LINE_CAP] = table1().line[HYD_LINE_CAP];   /* none */
    sys[nsys].what = "2 axes on a pump with its accumulator on the node";
    sys[nsys].naxes = 2;
    sys[nsys].p[0] = lines(0x3, 2);
    sys[nsys].p[0].supply_kind = HYD_SUPPLY_PUMP;
    sys[nsys].p[0].pump_acc = 1;
    sys[nsys].p[1] = sys[nsys].p[0];
    nsys++;
    for (s = 0; s < nsys; s++) {
        hyd_model m;
        hyd_axes *ax = NULL;
        char err[512];
        unsigned char *dep;
        unsigned seed = 7;
        long cross = 0, across = 0;
        int n, i, region, stuck, edges, pt, relief, lapped = 0;
        if (sys[s].naxes > 0) {
            ax = malloc(sizeof *ax);
            k = hyd_model_init_axes(&m, ax, sys[s].naxes, sys[s].p, names, err, sizeof err);
        } else {
            k = hyd_model_init(&m, &sys[s].p[0], err, sizeof err);
        }
        if (!CHECK(k == 0)) {
            fprintf(stderr, "  %s: %s\n", sys[s].what, err);
            free(ax);
            continue;
        }
        for (k = 0; k < hyd_sys_naxes(&m); k++) lapped |= hyd_sys_axis(&m, k)->lapped;
        n = hyd_sys_nstate(&m);
        dep = malloc((size_t)n * n);
        hyd_model_pattern(&m, dep);
        for (i = 0; i < n; i++) CHECK(dep[(size_t)i * n + i]);
        for (pt = 0; pt < 3; pt++) {
            double y[HYD_SYS_NSTATE];
            for (region = -1; region <= 1; region++)
                for (stuck = 0; stuck <= 1; stuck++)
                    for (edges = 0; edges < (lapped ? 1 << HYD_NEDGE : 1); edges++)
                        for (relief = 0; relief <= 1; relief++) {
                            hyd_mode mode[HYD_AXES_MAX];
                            const double u[HYD_AXES_MAX] = { 0 };
                            hyd_sys_initial(&m, u, y, mode);
                            state_near(&m, pt == 0 ? 0.3 : pt == 1 ? -0.3 : 0.05, &seed, y);
                            for (k = 0; k < hyd_sys_naxes(&m); k++) {
                                mode[k].region = k % 2 ? -region : region;
                                mode[k].stuck = stuck;
                                mode[k].fasf = -hyd_sys_axis(&m, k)->p.fcol;
                                mode[k].edges = edges;
                                mode[k].relief = relief;
                                mode[k].comp = region;
                            }
                            covers(&m, dep, mode, y, sys[s].what, &cross, &across);
                        }
        }
        /* the check sees the couplings between the lines and the rest */
        if (!CHECK(cross > 0)) fprintf(stderr, "  %s: no line coupling seen\n", sys[s].what);
        /* several axes: they meet in the supply only (DELVOL, the pump's node) */
        CHECK_INT(0, across);
        free(dep);
        free(ax);
    }
}

/* The structure: a valid colouring, a permutation whose band holds every entry,
 * and for the 4 x 16 system a band far narrower than the model's layout. */
static void test_structure(void)
{
    hyd_params p = lines(0xf, 16);
    hyd_model m;
    hyd_jac jc;
    char err[256];
    int *seen, *color, i, j, k, c, a;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK(hyd_jac_init(&jc, &m) == 0);
    CHECK_INT(hyd_model_nstate(&m), jc.n);
    seen = calloc((size_t)jc.n, sizeof *seen);
    color = calloc((size_t)jc.n, sizeof *color);
    for (k = 0; k < jc.n; k++) seen[jc.perm[k]]++, CHECK_INT(k, jc.iperm[jc.perm[k]]);
    for (i = 0; i < jc.n; i++) CHECK_INT(1, seen[i]);
    CHECK_INT(jc.n, jc.cstart[jc.ncolor]);
    for (c = 0; c < jc.ncolor; c++)
        for (a = jc.cstart[c]; a < jc.cstart[c + 1]; a++) color[jc.cols[a]] = c;
    for (j = 0; j < jc.n; j++)
        for (k = jc.colptr[j]; k < jc.colptr[j + 1]; k++) {
            const int d = jc.iperm[jc.rowind[k]] - jc.iperm[j];
            CHECK(d <= jc.ml && -d <= jc.mu);
            /* no other column of j's colour has a row of column j */
            for (i = 0; i < jc.n; i++) {
                int b;
                if (i == j || color[i] != color[j]) continue;
                for (b = jc.colptr[i]; b < jc.colptr[i + 1]; b++)
                    if (jc.rowind[b] == jc.rowind[k]) CHECK(0);
            }
        }
    /* the lines' ends sit far from the states they feed in the layout */
    CHECK(jc.ml + jc.mu < (jc.ml0 + jc.mu0) / 4);
    CHECK(jc.ncolor < jc.n / 4);
    fprintf(stderr, "  4 x 16: n %d, nnz %d, %d colours, ml+mu %d (layout %d)\n", jc.n, jc.nnz,
            jc.ncolor, jc.ml + jc.mu, jc.ml0 + jc.mu0);
    free(seen);
    free(color);
    hyd_jac_free(&jc);
}

static int rhs_of(void *ctx, const double *y, double *f)
{
    const hyd_model *m = ctx;
    hyd_mode mode;
    double y0[HYD_NSTATE];
    hyd_model_initial(m, 0.0, y0, &mode);
    mode.region = 1;
    mode.stuck = 0;
    mode.fasf = -m->p.fcol;
    return hyd_model_rhs(m, &mode, y, 0.0, f);
}

/* One RHS per colour gives each column's forward difference, with the same
 * increments. */
static void test_fd(void)
{
    hyd_params p = lines(0xf, 5);
    hyd_model m;
    hyd_jac jc;
    char err[256];
    unsigned seed = 3;
    double y[HYD_NSTATE], f0[HYD_NSTATE], f1[HYD_NSTATE], ytmp[HYD_NSTATE], ftmp[HYD_NSTATE];
    double ewt[HYD_NSTATE];
    int i, j, k;
    const double mininc = 1e-10;
    CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
    CHECK(hyd_jac_init(&jc, &m) == 0);
    state_near(&m, 0.3, &seed, y);
    for (i = 0; i < jc.n; i++) ewt[i] = 1.0 / (1e-6 * scale_of(&m, i));
    rhs_of(&m, y, f0);
    memcpy(ytmp, y, sizeof y);
    CHECK_INT(0, hyd_jac_fd(&jc, rhs_of, &m, y, f0, ewt, mininc, ytmp, ftmp));
    CHECK(memcmp(ytmp, y, (size_t)jc.n * sizeof *y) == 0);
    for (j = 0; j < jc.n; j++) {
        const double inc = fmax(sqrt(DBL_EPSILON) * fabs(y[j]), mininc / ewt[j]);
        memcpy(ytmp, y, sizeof y);
        ytmp[j] += inc;
        rhs_of(&m, ytmp, f1);
        for (k = jc.colptr[j]; k < jc.colptr[j + 1]; k++) {
            const int r = jc.rowind[k];
            const double want = (f1[r] - f0[r]) / (ytmp[j] - y[j]);
            CHECK_NEAR(want, jc.vals[k], 1e-12 * fabs(want));
        }
    }
    hyd_jac_free(&jc);
}

enum { N = 40, ML = 5, MU = 3, SMU = MU + ML, LD = SMU + ML + 1 };

/* A random N x N matrix of bandwidths ML, MU, dg added to its diagonal, in band
 * storage (bc) and dense (fc). */
static void banded(realtype **bc, realtype **fc, double dg)
{
    unsigned seed = 11;
    int i, j;
    for (j = 0; j < N; j++) {
        memset(bc[j], 0, LD * sizeof **bc);
        memset(fc[j], 0, N * sizeof **fc);
        for (i = j - MU; i <= j + ML; i++) {
            double v;
            if (i < 0 || i >= N) continue;
            seed = seed * 1103515245u + 12345u;
            v = (double)(seed >> 8 & 0xffff) / 65536.0 - 0.5 + (i == j ? dg : 0.0);
            bc[j][i - j + SMU] = v;
            fc[j][i] = v;
        }
    }
}

/* The band LU solves a random banded system as the dense LU does. */
static void test_band_lu(void)
{
    static realtype band[N * LD], full[N * N];
    realtype *bc[N], *fc[N], x[N], b[N];
    sunindextype pb[N], pf[N], ub;
    int i, j, k;
    for (j = 0; j < N; j++) {
        bc[j] = band + j * LD;
        fc[j] = full + j * N;
    }
    for (k = 0; k < 2; k++) {   /* pivoting (random), then none (diagonally dominant) */
        banded(bc, fc, k == 0 ? 0.1 : 10.0);
        for (i = 0; i < N; i++) b[i] = x[i] = sin(i + 1.0);
        CHECK_INT(0, hyd_band_factor(bc, N, MU, ML, SMU, pb, &ub));
        CHECK(k == 0 ? ub > MU && ub <= SMU : ub == MU);   /* U's band: mu + the pivots' reach */
        CHECK_INT(0, hyd_lu_factor(fc, N, pf));
        hyd_band_solve(bc, N, ML, SMU, ub, pb, x);
        hyd_lu_solve(fc, N, pf, b);
        for (i = 0; i < N; i++) CHECK_NEAR(b[i], x[i], 1e-10 * (1 + fabs(b[i])));
    }
    /* a zero column is a zero pivot, named by its index */
    memset(band, 0, sizeof band);
    for (j = 0; j < N; j++) bc[j][SMU] = j == 7 ? 0.0 : 1.0;
    CHECK_INT(8, hyd_band_factor(bc, N, MU, ML, SMU, pb, &ub));
}

static double col_at(const hyd_result *r, size_t row, int col)
{
    return r->data[row * HYD_NCOL + col];
}

/* Runs with each solver on the largest system (4 lines x 16 segments) and a
 * smaller one agree within the solver's tolerance, event for event. */
static void test_runs(void)
{
    static const struct { unsigned mask; int nseg; } sys[] = { { 0xf, 16 }, { 0x5, 4 } };
    hyd_signal *cmds[2];
    size_t s, c;
    cmds[0] = case1();
    cmds[1] = case2();
    for (s = 0; s < sizeof sys / sizeof sys[0]; s++)
        for (c = 0; c < 2; c++) {
            hyd_params p = lines(sys[s].mask, sys[s].nseg);
            hyd_model m;
            hyd_input in = sig_input(cmds[c]);
            hyd_sim_opts o;
            hyd_result r[HYD_NLINSOL];
            char err[256];
            int ls;
            double dx = 0, dp = 0;
            hyd_jac jc;
            CHECK(hyd_model_init(&m, &p, err, sizeof err) == 0);
            CHECK(hyd_jac_init(&jc, &m) == 0);
            hyd_sim_defaults(&o);
            o.t_end = c == 0 ? 1.0 : 1.2;
            for (ls = HYD_LINSOL_DENSE; ls < HYD_NLINSOL; ls++) {
                size_t k;
                o.linsol = ls;
                CHECK_INT(0, hyd_simulate(&m, &in, &o, &r[ls]));
                CHECK(r[ls].stats.jac_evals > 0);
                if (ls == HYD_LINSOL_DENSE) continue;
                CHECK_INT(r[HYD_LINSOL_DENSE].nrows, r[ls].nrows);
                CHECK_INT(r[HYD_LINSOL_DENSE].stats.events, r[ls].stats.events);
                /* a Jacobian costs one RHS per colour, not one per state */
                CHECK(jc.ncolor < jc.n);
                CHECK_INT(r[ls].stats.jac_evals * jc.ncolor, r[ls].stats.lin_rhs_evals);
                for (k = 0; k < r[ls].nrows && k < r[HYD_LINSOL_DENSE].nrows; k++) {
                    dx = fmax(dx, fabs(col_at(&r[ls], k, HYD_COL_X) - col_at(&r[HYD_LINSOL_DENSE], k, HYD_COL_X)));
                    dp = fmax(dp, fabs(col_at(&r[ls], k, HYD_COL_PCAP) - col_at(&r[HYD_LINSOL_DENSE], k, HYD_COL_PCAP)));
                }
            }
            /* rtol 1e-6: x within 1e-4 in, pressures within 1 psi of each other */
            if (!CHECK(dx < 1e-4 && dp < 1.0))
                fprintf(stderr, "  lines %#x x %d, case %zu: |dx| %g in, |dpcap| %g psi\n",
                        sys[s].mask, sys[s].nseg, c + 1, dx, dp);
            for (ls = HYD_LINSOL_DENSE; ls < HYD_NLINSOL; ls++) hyd_result_free(&r[ls]);
            hyd_jac_free(&jc);
        }
    hyd_signal_release(cmds[0]);
    hyd_signal_release(cmds[1]);
}

/* Several axes on the accumulator (two with lines, one without; different
 * commands): band and sparse give dense's run within the tolerance, event for
 * event, every axis's x and pcap. */
static void test_runs_axes(void)
{
    static const char *const names[] = { "a0", "a1", "a2" };
    hyd_params p[3];
    hyd_model m;
    hyd_axes *ax = malloc(sizeof *ax);
    hyd_signal *c1 = case1(), *c2 = case2();
    hyd_input in[3];
    hyd_sim_opts o;
    hyd_result r[HYD_NLINSOL];
    char err[512];
    int ls, a;
    p[0] = lines(0xf, 4);
    p[1] = lines(0x5, 8);
    p[2] = table1();
    in[0] = sig_input(c1);
    in[1] = sig_input(c2);
    in[2] = sig_input(c1);
    if (!CHECK(ax && hyd_model_init_axes(&m, ax, 3, p, names, err, sizeof err) == 0)) {
        fprintf(stderr, "  %s\n", err);
        free(ax);
        return;
    }
    CHECK(hyd_sys_nstate(&m) >= HYD_LINSOL_AUTO_MIN);
    hyd_sim_defaults(&o);
    o.t_end = 1.2;
    for (ls = HYD_LINSOL_DENSE; ls < HYD_NLINSOL; ls++) {
        size_t k;
        double dx = 0, dp = 0;
        o.linsol = ls;
        if (!CHECK_INT(0, hyd_simulate(&m, in, &o, &r[ls]))) fprintf(stderr, "  %s\n", r[ls].msg);
        if (ls == HYD_LINSOL_DENSE) continue;
        /* the same events but at most one: dense's run meets axis a0's lower
         * stroke limit 0.5 ms after it breaks free there (x a fraction of atol
         * below ALL after a loose step: docs/MODEL.md 5.5), the others do not */
        CHECK(labs(r[HYD_LINSOL_DENSE].stats.events - r[ls].stats.events) <= 1);
        CHECK(r[ls].stats.lin_rhs_evals < r[HYD_LINSOL_DENSE].stats.lin_rhs_evals);
        for (a = 0; a < 3; a++)
            for (k = 0; k < r[ls].nrows && k < r[HYD_LINSOL_DENSE].nrows; k++) {
                const double *u = r[ls].data + k * (size_t)r[ls].stride;
                const double *v = r[HYD_LINSOL_DENSE].data + k * (size_t)r[HYD_LINSOL_DENSE].stride;
                dx = fmax(dx, fabs(u[hyd_sys_col(&m, a, HYD_COL_X)] - v[hyd_sys_col(&m, a, HYD_COL_X)]));
                dp = fmax(dp, fabs(u[hyd_sys_col(&m, a, HYD_COL_PCAP)]
                                   - v[hyd_sys_col(&m, a, HYD_COL_PCAP)]));
            }
        if (!CHECK(dx < 1e-4 && dp < 1.0))
            fprintf(stderr, "  3 axes, %s: |dx| %g in, |dpcap| %g psi\n", hyd_linsol_names[ls], dx, dp);
    }
    for (ls = HYD_LINSOL_DENSE; ls < HYD_NLINSOL; ls++) hyd_result_free(&r[ls]);
    hyd_signal_release(c1);
    hyd_signal_release(c2);
    free(ax);
}

/* "auto": dense for the paper's system (bit for bit), band or sparse for the
 * large one, exactly as asked for by name. */
static void test_auto(void)
{
    hyd_params ps[2];
    hyd_signal *cmd = case2();
    hyd_input in = sig_input(cmd);
    int s;
    ps[0] = table1();
    ps[1] = lines(0xf, 16);
    for (s = 0; s < 2; s++) {
        hyd_model m;
        hyd_sim_opts o;
        hyd_result a, b;
        char err[256];
        CHECK(hyd_model_init(&m, &ps[s], err, sizeof err) == 0);
        hyd_sim_defaults(&o);
        o.t_end = 1.2;
        CHECK_INT(HYD_LINSOL_AUTO, o.linsol);
        CHECK_INT(0, hyd_simulate(&m, &in, &o, &a));
        o.linsol = hyd_linsol_pick(HYD_LINSOL_AUTO, hyd_model_nstate(&m));
        CHECK_INT(s == 0 ? HYD_LINSOL_DENSE : o.linsol, o.linsol);
        CHECK(s == 0 || o.linsol != HYD_LINSOL_DENSE);
        CHECK_INT(0, hyd_simulate(&m, &in, &o, &b));
        CHECK(a.nrows == b.nrows && memcmp(a.data, b.data, a.nrows * HYD_NCOL * sizeof *a.data) == 0);
        CHECK(a.stats.steps == b.stats.steps && a.stats.jac_evals == b.stats.jac_evals);
        hyd_result_free(&a);
        hyd_result_free(&b);
    }
    hyd_signal_release(cmd);
}

int main(void)
{
    test_pattern();
    test_structure();
    test_fd();
    test_band_lu();
    test_runs();
    test_runs_axes();
    test_auto();
    return check_summary();
}
