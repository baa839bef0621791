/* test_fmu_axes.c DIR: FMUs of sets with several axes on one supply, loaded as an
 * importer loads them (importer.h), against what DIR holds (tests/fmu/make_fmu.lua):
 *  - DIR/axes.fmu (two axes of 2 and 2.5 in bore on the paper's accumulator): its
 *    variables are named as the run's columns (aileron.ycmd, elevator.load_force,
 *    aileron.x, shared pacc, no plain x); each axis's command and the elevator's
 *    load held over 1 ms steps give sys:simulate's run (DIR/axes.csv) to solver
 *    tolerance, per axis and in pacc; fmi2Reset gives the run again bit for bit;
 *    a per-axis parameter set between steps keeps the run bit for bit up to there
 *    and moves that axis after; one a set would refuse is fmi2Error naming the
 *    axis's field;
 *  - DIR/ideal3.fmu (three identical axes on an ideal supply): every axis's
 *    outputs are the one-axis FMU's (DIR/ideal1.fmu), bit for bit, and a
 *    parameter of axis b set through fmi2SetReal moves axis b alone. */
#define _GNU_SOURCE
#include "importer.h"

#define NSTEP 1000
#define DT 1e-3

static double case1(int k) { return k >= 200 && k < 700 ? 0.3 : 0.0; }
static double pulse(int k) { return k >= 300 && k < 700 ? 0.2 : 0.0; }
static double load(int k) { return k >= 500 ? -400.0 : 0.0; }

static int start(fmi2Component c)
{
    return fmi.SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, 1.0) == fmi2OK
           && fmi.EnterInitializationMode(c) == fmi2OK;
}

static int set(fmi2Component c, const char *name, double v)
{
    fmi2ValueReference vr = vr_of(name);
    return fmi.SetReal(c, &vr, 1, &v) == fmi2OK;
}

/* --- two axes on the accumulator = sys:simulate ------------------------------- */

/* The columns make_fmu.lua wrote (axes.csv) and compared, with the absolute
 * tolerance of each at rtol 1e-6 (rtol x the state's scale, src/model/states.c). */
static const char *const names[] = {
    "pacc", "aileron.yv", "aileron.x", "aileron.xdot", "aileron.pcap", "aileron.prod",
    "elevator.yv", "elevator.x", "elevator.xdot", "elevator.pcap", "elevator.prod" };
static const double abstol[] = { 1e-3, 1e-6, 1e-6, 1e-5, 1e-3, 1e-3, 1e-6, 1e-6, 1e-5, 1e-3, 1e-3 };
#define NC ((int)(sizeof names / sizeof *names))

typedef struct run { double v[NSTEP + 1][NC]; } run;

/* make_fmu.lua's CSV of the columns compared into r: rows at 0, 1 ms, ... 1 s */
static int read_csv(const char *path, run *r)
{
    return read_csv_cols(path, names, NC, &r->v[0][0], NSTEP + 1);
}

static int run_two(fmi2Component c, run *r)
{
    fmi2ValueReference vr[NC];
    int i, k;
    for (i = 0; i < NC; i++) vr[i] = vr_of(names[i]);
    if (!CHECK(fmi.ExitInitializationMode(c) == fmi2OK)) return -1;
    CHECK(fmi.GetReal(c, vr, NC, r->v[0]) == fmi2OK);
    for (k = 0; k < NSTEP; k++) {
        if (!set(c, "aileron.ycmd", case1(k)) || !set(c, "elevator.ycmd", pulse(k))
            || !set(c, "elevator.load_force", load(k)) || fmi.DoStep(c, k * DT, DT, fmi2True) != fmi2OK)
            return -1;
        CHECK(fmi.GetReal(c, vr, NC, r->v[k + 1]) == fmi2OK);
    }
    return 0;
}

static void test_two(const char *dirarg)
{
    char tmpl[] = "/tmp/hydlua-fmu-XXXXXX", path[4200], cmd[4300];
    char *dir = mkdtemp(tmpl);
    static run ref, r1, r2;
    fmi2Component a;
    void *so;
    double w = 0, bore;
    int i, k;
    snprintf(path, sizeof path, "%s/axes.fmu", dirarg);
    if (!CHECK(dir != NULL) || !(so = open_fmu(path, dir))) return;
    /* the run's names: per axis prefixed, the supply's plain, no unprefixed x */
    CHECK(var_named("aileron.ycmd") && var_named("elevator.load_force") && var_named("pacc"));
    CHECK(var_named("aileron.x") && var_named("elevator.x") && !var_named("x") && !var_named("ycmd"));
    CHECK(var_named("axes.elevator.actuator.bore") && var_named("supply.pressure"));
    CHECK(strcmp(var_named("aileron.ycmd")->causality, "input") == 0);
    CHECK(strcmp(var_named("pacc")->causality, "output") == 0);
    CHECK_NEAR(2.5, var_named("axes.elevator.actuator.bore")->start, 0);
    CHECK_NEAR(2.0, var_named("axes.aileron.actuator.bore")->start, 0);
    CHECK(read_csv(strcat(strcpy(path, dirarg), "/axes.csv"), &ref) == 0);

    a = fmi.Instantiate("two", fmi2CoSimulation, md.guid, resources, &callbacks, fmi2False, fmi2False);
    CHECK(a && start(a));
    CHECK(run_two(a, &r1) == 0);
    for (i = 0; i < NC; i++) {   /* to solver tolerance: 500 atol, as test_fmu's one axis */
        double m = 0;
        for (k = 0; k <= NSTEP; k++) m = fmax(m, fabs(r1.v[k][i] - ref.v[k][i]));
        printf("two axes: %s max |FMU - simulate| = %.3g (%.0f atol)\n", names[i], m, m / abstol[i]);
        w = fmax(w, m / abstol[i]);
    }
    CHECK(w <= 500);
    CHECK(r1.v[NSTEP][2] > 5.0 && r1.v[700][7] > 2.0);   /* both pistons moved */
    CHECK(r1.v[700][0] < r1.v[0][0] - 50);               /* and drew the accumulator down */

    /* fmi2Reset: the same run, bit for bit */
    CHECK(fmi.Reset(a) == fmi2OK && start(a));
    CHECK(run_two(a, &r2) == 0);
    CHECK(memcmp(&r1, &r2, sizeof r1) == 0);

    /* a per-axis parameter set between steps: the run is the first up to there, bit
     * for bit, then that axis goes its own way (a lighter load: it rises faster) */
    CHECK(fmi.Reset(a) == fmi2OK && start(a) && fmi.ExitInitializationMode(a) == fmi2OK);
    {
        fmi2ValueReference vr[NC];
        for (i = 0; i < NC; i++) vr[i] = vr_of(names[i]);
        CHECK(fmi.GetReal(a, vr, NC, r2.v[0]) == fmi2OK);
        for (k = 0; k < NSTEP; k++) {
            if (k == 400) CHECK(set(a, "axes.elevator.actuator.weight_load", 500.0));
            CHECK(set(a, "aileron.ycmd", case1(k)) && set(a, "elevator.ycmd", pulse(k))
                  && set(a, "elevator.load_force", load(k)));
            CHECK(fmi.DoStep(a, k * DT, DT, fmi2True) == fmi2OK);
            CHECK(fmi.GetReal(a, vr, NC, r2.v[k + 1]) == fmi2OK);
        }
    }
    CHECK(memcmp(&r1, &r2, sizeof r1.v[0] * 401) == 0);
    printf("elevator's weight_load 2000 -> 500 lb at 0.4 s: elevator.x at 0.7 s %.4f in (was %.4f)\n",
           r2.v[700][7], r1.v[700][7]);
    CHECK(r2.v[700][7] > r1.v[700][7] + 0.01);

    /* a per-axis parameter a set would refuse: fmi2Error at the next step, by name */
    CHECK(fmi.GetReal(a, (fmi2ValueReference[]){ vr_of("axes.elevator.actuator.bore") }, 1, &bore)
          == fmi2OK);
    CHECK_NEAR(2.5, bore, 0);
    nerrors = 0;
    CHECK(set(a, "axes.elevator.actuator.rod", 1.5 * bore));
    CHECK(fmi.DoStep(a, NSTEP * DT, 0.0, fmi2True) == fmi2Error);
    CHECK(nerrors == 1 && strstr(last_log, "elevator") && strstr(last_log, "actuator.rod"));
    printf("refused: %s\n", last_log);
    fmi.FreeInstance(a);
    dlclose(so);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
}

/* --- N identical axes = the one-axis FMU --------------------------------------- */

#define MAXOUT 64
static struct one {
    int n;
    char name[MAXOUT][64];
    double v[(NSTEP + 1) * MAXOUT];   /* rows of n */
} one;

/* Steps the FMU's instance c through case 1 with the load of load() on every axis
 * (prefix: "" the one-axis FMU, else each axis's inputs "<axis>.ycmd"), the outputs
 * vr[0 .. n) into out (rows of stride n). */
static int run_ideal(fmi2Component c, const char *const *axes, int na, const fmi2ValueReference *vr,
                     int n, double *out)
{
    char name[96];
    int k, a;
    if (!CHECK(fmi.ExitInitializationMode(c) == fmi2OK)) return -1;
    CHECK(fmi.GetReal(c, vr, (size_t)n, out) == fmi2OK);
    for (k = 0; k < NSTEP; k++) {
        for (a = 0; a < na; a++) {
            snprintf(name, sizeof name, "%s%sycmd", axes[a], axes[a][0] ? "." : "");
            if (!set(c, name, case1(k))) return -1;
            snprintf(name, sizeof name, "%s%sload_force", axes[a], axes[a][0] ? "." : "");
            if (!set(c, name, 0.5 * load(k))) return -1;
        }
        if (fmi.DoStep(c, k * DT, DT, fmi2True) != fmi2OK) return -1;
        CHECK(fmi.GetReal(c, vr, (size_t)n, out + (size_t)(k + 1) * n) == fmi2OK);
    }
    return 0;
}

static void test_identical(const char *dirarg)
{
    static const char *const none[] = { "" }, *const abc[] = { "a", "b", "c" };
    char tmpl[] = "/tmp/hydlua-fmu-XXXXXX", path[4200], cmd[4300], name[96];
    static double out[(NSTEP + 1) * 3 * MAXOUT];
    fmi2ValueReference vr[3 * MAXOUT];
    char *dir = mkdtemp(tmpl);
    fmi2Component c;
    void *so;
    int i, a, k, n, r;
    double d[3] = { 0, 0, 0 }, ps, dac;

    /* the one-axis FMU: every output */
    snprintf(path, sizeof path, "%s/ideal1.fmu", dirarg);
    if (!CHECK(dir != NULL) || !(so = open_fmu(path, dir))) return;
    for (i = 0; i < md.nv && one.n < MAXOUT; i++)
        if (strcmp(md.v[i].causality, "output") == 0) {
            strcpy(one.name[one.n], md.v[i].name);
            vr[one.n++] = md.v[i].vr;
        }
    CHECK(one.n > 10);
    c = fmi.Instantiate("one", fmi2CoSimulation, md.guid, resources, &callbacks, fmi2False, fmi2False);
    CHECK(c && start(c) && run_ideal(c, none, 1, vr, one.n, one.v) == 0);
    fmi.FreeInstance(c);
    dlclose(so);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'/*", dir);
    CHECK(system(cmd) == 0);

    /* three identical axes: each axis's column, or the shared one where a column
     * is the supply's (pacc: the ideal supply's pressure) */
    snprintf(path, sizeof path, "%s/ideal3.fmu", dirarg);
    if (!(so = open_fmu(path, dir))) return;
    CHECK(!var_named("axes.a.valve.deadband") && var_named("axes.b.valve.deadband"));
    for (k = 0; k < 2; k++) {
        n = 0;
        for (a = 0; a < 3; a++)
            for (i = 0; i < one.n; i++) {
                snprintf(name, sizeof name, "%s.%s", abc[a], one.name[i]);
                vr[n++] = var_named(name) ? vr_of(name) : vr_of(one.name[i]);
            }
        c = fmi.Instantiate("three", fmi2CoSimulation, md.guid, resources, &callbacks, fmi2False,
                            fmi2False);
        CHECK(c && start(c));
        CHECK(fmi.GetReal(c, (fmi2ValueReference[]){ vr_of("supply.pressure") }, 1, &ps) == fmi2OK);
        CHECK_NEAR(3000.0, ps, 0);
        if (k) CHECK(set(c, "axes.b.valve.deadband", 0.05));   /* axis b alone changes */
        CHECK(run_ideal(c, abc, 3, vr, n, out) == 0);
        for (a = 0; a < 3; a++) {
            d[a] = 0;
            for (i = 0; i < one.n; i++)
                for (r = 0; r <= NSTEP; r++)
                    d[a] = fmax(d[a], fabs(out[(size_t)r * n + a * one.n + i]
                                           - one.v[(size_t)r * one.n + i]));
        }
        for (i = 0, dac = 0; i < one.n; i++)
            for (r = 0; r <= NSTEP; r++)
                dac = fmax(dac, fabs(out[(size_t)r * n + i] - out[(size_t)r * n + 2 * one.n + i]));
        printf("three identical axes%s: max |axis - one-axis FMU| over %d outputs: a %.3g, "
               "b %.3g, c %.3g; |a - c| %.3g\n", k ? " (b's deadband 0.05)" : "", one.n, d[0],
               d[1], d[2], dac);
        /* b's change moves b; a and c stay each other's, bit for bit (with b's the
         * steps change, the axes' norm being the largest axis's: a and c then
         * differ from the one-axis FMU within the tolerance only) */
        CHECK(k ? d[1] > 1.0 : d[0] == 0.0 && d[1] == 0.0);
        CHECK(dac == 0.0);
        fmi.FreeInstance(c);
    }
    dlclose(so);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_fmu_axes DIR (DIR from tests/fmu/make_fmu.lua)\n");
        return 2;
    }
    test_two(argv[1]);
    test_identical(argv[1]);
    xmlCleanupParser();
    return check_summary();
}
