/* test_linsol.c: CVODE's band and sparse linear solvers (solver.linear_solver,
 * src/sim/linsol.c) on systems with segmented lines: the model's Jacobian
 * pattern (src/model/pattern.c) covers the Jacobian of every mode (against
 * central differences), the colouring and the band ordering are valid, the
 * coloured differences are the column-by-column ones, the band LU solves as the
 * dense one does, and runs with dense, band and sparse agree within the
 * solver's tolerance (and "auto" is dense, bit for bit, on the paper's system). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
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
    return hyd_states[hyd_model_state_of(m, i)].scale;
}

/* A state away from rest: INITIAL's, each entry moved by up to 20 % of its
 * scale (a fixed pseudo-random sequence), the spool open by yv. */
static void state_near(const hyd_model *m, double yv, unsigned *seed, double *y)
{
    hyd_mode mode;
    int i;
    hyd_model_initial(m, 0.0, y, &mode);
    for (i = 0; i < hyd_model_nstate(m); i++) {
        *seed = *seed * 1103515245u + 12345u;
        y[i] += 0.2 * scale_of(m, i) * ((double)(*seed >> 8 & 0xffff) / 32768.0 - 1.0);
    }
    y[HYD_YV] = yv;
    y[HYD_X] = 8.0;
}

/* Checks that dep covers the central-difference Jacobian of m in mode at y;
 * counts the nonzeros found between a non-line state and a line's (*cross). */
static void covers(const hyd_model *m, const unsigned char *dep, const hyd_mode *mode,
                   const double *y0, const char *what, long *cross)
{
    const int n = hyd_model_nstate(m);
    double y[HYD_NSTATE], fp[HYD_NSTATE], fm[HYD_NSTATE];
    double *jn = malloc((size_t)n * n * sizeof *jn), *rowmax = calloc((size_t)n, sizeof *rowmax);
    int i, j, missing = 0;
    memcpy(y, y0, (size_t)n * sizeof *y);
    for (j = 0; j < n; j++) {   /* d(y_i / s_i) / d(y_j / s_j): units cancel */
        const double h = 1e-6 * fmax(fabs(y[j]), scale_of(m, j));
        y[j] = y0[j] + h;
        hyd_model_rhs(m, mode, y, 0.0, fp);
        y[j] = y0[j] - h;
        hyd_model_rhs(m, mode, y, 0.0, fm);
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
            if (!(v > 1e-9 * rowmax[i] && v > 0)) continue;
            if ((hyd_model_state_of(m, i) >= HYD_LINE0) != (hyd_model_state_of(m, j) >= HYD_LINE0))
                ++*cross;
            if (!dep[(size_t)j * n + i] && missing++ < 5)
                fprintf(stderr, "  %s: d f[%d] / d y[%d] = %g is outside the pattern\n", what, i,
                        j, jn[(size_t)j * n + i]);
        }
    CHECK_INT(0, missing);
    free(jn);
    free(rowmax);
}

/* The pattern covers the Jacobian in every mode we can set: each spool region
 * (or each set of open edges of a lapped valve), stuck or moving, relief and
 * compensator states, at a few states each; symmetric, with the diagonal. */
static void test_pattern(void)
{
    struct { const char *what; hyd_params p; } sys[6];
    int s, nsys = 0;
    sys[nsys].what = "4 lines x 3";  sys[nsys++].p = lines(0xf, 3);
    sys[nsys].what = "4 lines x 1";  sys[nsys++].p = lines(0xf, 1);
    sys[nsys].what = "supply x 5, rod x 2, order-2 spool";
    sys[nsys].p = lines(1u << HYD_LINE_SUPPLY, 5);
    sys[nsys].p.line[HYD_LINE_ROD] = lines(1u << HYD_LINE_ROD, 2).line[HYD_LINE_ROD];
    sys[nsys].p.vorder = 2; sys[nsys].p.wn_hz = 80; sys[nsys++].p.zeta = 0.7;
    sys[nsys].what = "compensated pump, cap x 4, return x 2";
    sys[nsys].p = lines(1u << HYD_LINE_CAP, 4);
    sys[nsys].p.line[HYD_LINE_RETURN] = lines(1u << HYD_LINE_RETURN, 2).line[HYD_LINE_RETURN];
    sys[nsys].p.supply_kind = HYD_SUPPLY_PUMP;
    sys[nsys].p.comp_p = 2900; sys[nsys].p.comp_band = 200; sys[nsys++].p.comp_tau = 0.01;
    sys[nsys].what = "lapped valve, 4 lines x 2";
    sys[nsys].p = lines(0xf, 2);
    sys[nsys].p.lap[HYD_EDGE_PA] = 0.02; sys[nsys].p.lap[HYD_EDGE_PB] = -0.01;
    sys[nsys].p.lap[HYD_EDGE_AT] = 0.0; sys[nsys].p.lap[HYD_EDGE_BT] = -0.03;
    sys[nsys++].p.lap_given = 1;
    for (s = 0; s < nsys; s++) {
        hyd_model m;
        char err[256];
        unsigned char *dep;
        unsigned seed = 7;
        long cross = 0;
        int n, i, j, region, stuck, edges, pt, relief;
        if (!CHECK(hyd_model_init(&m, &sys[s].p, err, sizeof err) == 0)) {
            fprintf(stderr, "  %s: %s\n", sys[s].what, err);
            continue;
        }
        n = hyd_model_nstate(&m);
        dep = malloc((size_t)n * n);
        hyd_model_pattern(&m, dep);
        for (i = 0; i < n; i++) {
            CHECK(dep[(size_t)i * n + i]);
            for (j = 0; j < n; j++) CHECK(dep[(size_t)j * n + i] == dep[(size_t)i * n + j]);
        }
        for (pt = 0; pt < 3; pt++) {
            double y[HYD_NSTATE];
            state_near(&m, pt == 0 ? 0.3 : pt == 1 ? -0.3 : 0.05, &seed, y);
            for (region = -1; region <= 1; region++)
                for (stuck = 0; stuck <= 1; stuck++)
                    for (edges = 0; edges < (m.lapped ? 1 << HYD_NEDGE : 1); edges++)
                        for (relief = 0; relief <= 1; relief++) {
                            hyd_mode mode;
                            hyd_model_initial(&m, 0.0, y, &mode);   /* y: only the mode */
                            state_near(&m, pt == 0 ? 0.3 : pt == 1 ? -0.3 : 0.05, &seed, y);
                            mode.region = region;
                            mode.stuck = stuck;
                            mode.fasf = -m.p.fcol;
                            mode.edges = edges;
                            mode.relief = relief;
                            mode.comp = region;
                            covers(&m, dep, &mode, y, sys[s].what, &cross);
                        }
        }
        /* the check sees the couplings between the lines and the rest */
        if (!CHECK(cross > 0)) fprintf(stderr, "  %s: no line coupling seen\n", sys[s].what);
        free(dep);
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
    test_auto();
    return check_summary();
}
