/* test_roots.c: the live switching functions (hyd_model_root_live,
 * hyd_sys_live_roots), the only ones the CVODE loops give CVODE. A root that is
 * not live must be exactly 1 in every mode and state, or CVODE would miss its
 * crossings; and each live one must take another value somewhere, or the list
 * claims a part the model does not have. Checked on systems that between them
 * have every part a root belongs to (rate limit of either spool order, laminar
 * edges, pump with relief, compensator, four-edge valve, compliant stops,
 * several axes on an accumulator or on a pump), at random states in random
 * modes. The runs' bits are the regression fixture's (tests/fixtures). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/axes.h"
#include "model/model.h"
#include "model/states.h"
#include "model/supply.h"

typedef struct test_sys {
    const char *what;
    int naxes;              /* 0: a legacy model of p[0] */
    hyd_params p[3];
} test_sys;

static unsigned next(unsigned *seed)
{
    *seed = *seed * 1103515245u + 12345u;
    return *seed >> 8 & 0xffff;
}

static double uniform(unsigned *seed) { return (double)next(seed) / 32768.0 - 1.0; }

static int pick(unsigned *seed, int lo, int hi) { return lo + (int)(next(seed) % (unsigned)(hi - lo + 1)); }

/* Any mode the fields allow, consistent or not: roots_of must give the
 * constant in every one. */
static void random_mode(const hyd_model *m, unsigned *seed, hyd_mode *mode)
{
    int k;
    memset(mode, 0, sizeof *mode);
    mode->stuck = pick(seed, 0, 1);
    mode->stop = pick(seed, -1, 1);
    mode->fasf = m->p.fcol * uniform(seed);
    for (k = 0; k < HYD_NLIM; k++) mode->hold[k] = pick(seed, -1, 1);
    mode->region = pick(seed, -1, 1);
    mode->edges = pick(seed, 0, (1 << HYD_NEDGE) - 1);
    mode->contact = pick(seed, -1, 1);
    mode->rate = pick(seed, -1, 1);
    mode->relief = pick(seed, 0, 1);
    mode->comp = pick(seed, -1, 1);
}

/* INITIAL's state with every entry moved by up to 30 % of its scale, the spools
 * anywhere in their travel and the piston anywhere in its stroke. */
static void random_state(const hyd_model *m, unsigned *seed, double *y)
{
    hyd_mode mode[HYD_AXES_MAX];
    const double u[HYD_AXES_MAX] = { 0 };
    int i, a, axis;
    hyd_sys_initial(m, u, y, mode);
    for (i = 0; i < hyd_sys_nstate(m); i++)
        y[i] += 0.3 * hyd_states[hyd_sys_state_of(m, i, &axis)].scale * uniform(seed);
    for (a = 0; a < hyd_sys_naxes(m); a++) {
        y[hyd_sys_state_at(m, a, HYD_YV)] = 1.1 * uniform(seed);
        y[hyd_sys_state_at(m, a, HYD_X)] = 8.5 + 9.0 * uniform(seed);
    }
}

static int is_live(const int *live, int nlive, int k)
{
    int i;
    for (i = 0; i < nlive; i++)
        if (live[i] == k) return 1;
    return 0;
}

static void check_sys(const test_sys *t)
{
    static const char *const names[] = { "a0", "a1", "a2" };
    hyd_model m;
    hyd_axes *ax = NULL;
    char err[512];
    int live[HYD_SYS_NROOT], seen[HYD_SYS_NROOT] = { 0 };
    int nlive, nroot, k, j, sample, bad = 0;
    unsigned seed = 11;
    if (t->naxes > 0) {
        ax = malloc(sizeof *ax);
        k = ax ? hyd_model_init_axes(&m, ax, t->naxes, t->p, names, err, sizeof err) : -1;
    } else {
        k = hyd_model_init(&m, &t->p[0], err, sizeof err);
    }
    if (!CHECK(k == 0)) {
        fprintf(stderr, "  %s: %s\n", t->what, ax ? err : "out of memory");
        free(ax);
        return;
    }
    nroot = hyd_sys_nroot(&m);
    nlive = hyd_sys_live_roots(&m, live);
    CHECK(nlive > 0 && nlive <= nroot);
    for (k = 1; k < nlive; k++) CHECK(live[k] > live[k - 1]);   /* ascending, once each */
    for (sample = 0; sample < 4000; sample++) {
        hyd_mode mode[HYD_AXES_MAX];
        double y[HYD_SYS_NSTATE], g[HYD_SYS_NROOT], u[HYD_AXES_MAX];
        random_state(&m, &seed, y);
        for (j = 0; j < hyd_sys_naxes(&m); j++) {
            random_mode(hyd_sys_axis(&m, j), &seed, &mode[j]);
            u[j] = 1.2 * uniform(&seed);
        }
        hyd_sys_roots(&m, mode, y, u, g);
        for (k = 0; k < nroot; k++) {
            if (g[k] != 1.0) seen[k] = 1;
            if (!is_live(live, nlive, k) && g[k] != 1.0 && bad++ < 5)
                fprintf(stderr, "  %s: root %d (axis %d, %d) is not live but is %.17g\n",
                        t->what, k, k / HYD_NROOT, k % HYD_NROOT, g[k]);
        }
    }
    CHECK_INT(0, bad);
    for (k = 0; k < nlive; k++)
        if (!CHECK(seen[live[k]]))
            fprintf(stderr, "  %s: live root %d (axis %d, %d) was 1 in every sample\n", t->what,
                    live[k], live[k] / HYD_NROOT, live[k] % HYD_NROOT);
    free(ax);
}

static hyd_params lapped(double laminar_dp)
{
    hyd_params p = table1();
    p.lap[HYD_EDGE_PA] = 0.02; p.lap[HYD_EDGE_PB] = -0.01;
    p.lap[HYD_EDGE_AT] = 0.0; p.lap[HYD_EDGE_BT] = -0.03;
    p.lap_given = 1;
    p.laminar_dp = laminar_dp;
    return p;
}

static hyd_params pump(int compensated)
{
    hyd_params p = table1();
    p.supply_kind = HYD_SUPPLY_PUMP;
    if (compensated) { p.comp_p = 2900; p.comp_band = 200; p.comp_tau = 0.01; }
    return p;
}

int main(void)
{
    static test_sys sys[12];
    int s, n = 0;
    hyd_model m;
    char err[256];
    int live[HYD_SYS_NROOT], nlive;

    sys[n].what = "Table I"; sys[n++].p[0] = table1();
    sys[n].what = "the listing"; sys[n++].p[0] = listing();
    sys[n].what = "rate-limited spool"; sys[n].p[0] = table1(); sys[n++].p[0].rate_limit = 4.0;
    sys[n].what = "rate-limited order-2 spool"; sys[n].p[0] = table1();
    sys[n].p[0].rate_limit = 4.0; sys[n].p[0].vorder = 2; sys[n].p[0].wn_hz = 80;
    sys[n++].p[0].zeta = 0.7;
    sys[n].what = "laminar edges"; sys[n].p[0] = table1(); sys[n++].p[0].laminar_dp = 50.0;
    sys[n].what = "pump with relief"; sys[n++].p[0] = pump(0);
    sys[n].what = "compensated pump"; sys[n++].p[0] = pump(1);
    sys[n].what = "four-edge valve"; sys[n++].p[0] = lapped(0.0);
    sys[n].what = "four-edge valve, laminar"; sys[n++].p[0] = lapped(50.0);
    sys[n].what = "compliant stops"; sys[n].p[0] = table1();
    sys[n].p[0].end_stop = HYD_STOP_COMPLIANT; sys[n].p[0].kstop = 1e5; sys[n++].p[0].cstop = 20.0;
    sys[n].what = "3 axes on the accumulator: four-edge, rate-limited, Table I"; sys[n].naxes = 3;
    sys[n].p[0] = lapped(0.0); sys[n].p[1] = table1(); sys[n].p[1].rate_limit = 4.0;
    sys[n++].p[2] = table1();
    sys[n].what = "2 axes on a compensated pump"; sys[n].naxes = 2;
    sys[n].p[0] = pump(1); sys[n++].p[1] = pump(1);
    for (s = 0; s < n; s++) check_sys(&sys[s]);

    /* The paper's system: its valve has a deadband and square-root edges, no rate
     * limit, no pump, no four edges: half the roots are constants. */
    CHECK(hyd_model_init(&m, &sys[0].p[0], err, sizeof err) == 0);
    nlive = hyd_sys_live_roots(&m, live);
    CHECK(hyd_model_root_live(&m, HYD_ROOT_FIA) && hyd_model_root_live(&m, HYD_ROOT_DB_LO)
          && hyd_model_root_live(&m, HYD_ROOT_EDGE_A));
    CHECK(!hyd_model_root_live(&m, HYD_ROOT_RATE_LO) && !hyd_model_root_live(&m, HYD_ROOT_RELIEF)
          && !hyd_model_root_live(&m, HYD_ROOT_COMP_HI) && !hyd_model_root_live(&m, HYD_ROOT_OPEN));
    CHECK(nlive < HYD_NROOT);
    CHECK(!hyd_model_root_live(&m, -1) && !hyd_model_root_live(&m, HYD_NROOT));
    return check_summary();
}
