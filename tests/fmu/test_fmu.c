/* test_fmu.c DIR: loads DIR/actuator.fmu as an FMI 2.0 importer does (unzip to
 * a temporary directory, modelDescription.xml read with libxml2, the binary
 * dlopen'ed, its functions looked up by name) and checks:
 *  - modelDescription.xml keeps the FMI 2.0 rules that matter: fmiVersion,
 *    co-simulation, unique names and value references, every unit used
 *    declared, valid causality/variability/initial combinations with start
 *    values where required, every output in ModelStructure;
 *  - case 1 stepped at 1 ms equals sys:simulate's run (DIR/case1.csv) to solver
 *    tolerance; a parameter set through fmi2SetReal (DIR/change.txt) equals the
 *    same change made in Lua (DIR/case1_changed.csv);
 *  - two instances in one process stepped in turn give each its own run;
 *  - fmi2Reset reproduces the first run bit for bit;
 *  - refusals are fmi2Error with a logged message (a wrong GUID, a step from
 *    the wrong time, an output set, an Integer asked for), and a solver failure
 *    too, with fmi2LastSuccessfulTime.
 * DIR is written by tests/fmu/make_fmu.lua (ctest's fixture fmu.export). Knows
 * nothing of hydlua but what modelDescription.xml says. */
#define _GNU_SOURCE
#include "importer.h"

#define NSTEP 1000
#define DT 1e-3

/* --- runs -------------------------------------------------------------------------- */

/* The columns compared, as make_fmu.lua writes them, and the absolute
 * tolerance of each at rtol 1e-6 (rtol x the state's scale, src/model/states.c). */
static const char *const names[] = { "yv", "x", "xdot", "pcap", "prod", "pacc" };
static const double abstol[] = { 1e-6, 1e-6, 1e-5, 1e-3, 1e-3, 1e-3 };
#define NC 6

typedef struct run { double v[NSTEP + 1][NC]; } run;

static double case1(int k) { return k >= 200 && k < 700 ? 0.3 : 0.0; }

/* Initialises c (after fmi2Instantiate or fmi2Reset) and steps case 1 to 1 s. */
static int start(fmi2Component c)
{
    return fmi.SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, 1.0) == fmi2OK
           && fmi.EnterInitializationMode(c) == fmi2OK;
}

static void outputs(fmi2Component c, run *r, int k)
{
    fmi2ValueReference vr[NC];
    int i;
    for (i = 0; i < NC; i++) vr[i] = vr_of(names[i]);
    CHECK(fmi.GetReal(c, vr, NC, r->v[k]) == fmi2OK);
}

static int step(fmi2Component c, int k, double u)
{
    fmi2ValueReference vu = vr_of("ycmd");
    return fmi.SetReal(c, &vu, 1, &u) == fmi2OK && fmi.DoStep(c, k * DT, DT, fmi2True) == fmi2OK;
}

static int run_case1(fmi2Component c, run *r)
{
    int k;
    if (!CHECK(fmi.ExitInitializationMode(c) == fmi2OK)) return -1;
    outputs(c, r, 0);
    for (k = 0; k < NSTEP; k++) {
        if (!step(c, k, case1(k))) return -1;
        outputs(c, r, k + 1);
    }
    return 0;
}

/* make_fmu.lua's CSV of the columns compared into r: rows at 0, 1 ms, ... 1 s */
static int read_csv(const char *path, run *r)
{
    return read_csv_cols(path, names, NC, &r->v[0][0], NSTEP + 1);
}

/* max over the run of |a - b| / atol, per column; the largest of them */
static double worst(const run *a, const run *b, const char *what)
{
    double w = 0;
    int i, k;
    for (i = 0; i < NC; i++) {
        double m = 0;
        for (k = 0; k <= NSTEP; k++) {
            double d = fabs(a->v[k][i] - b->v[k][i]);
            if (!(d <= m)) m = d;
        }
        printf("%s: %s max |FMU - simulate| = %.3g (%.0f atol)\n", what, names[i], m, m / abstol[i]);
        if (!(m / abstol[i] <= w)) w = m / abstol[i];
    }
    return w;
}

int main(int argc, char **argv)
{
    char tmpl[] = "/tmp/hydlua-fmu-XXXXXX", cmd[8400], path[4200], change[128];
    char *dir;
    double value, t;
    void *so;
    fmi2Component a, b, c1, c2;
    static run ref, refc, r1, r2, r3, rc;
    int k;
    fmi2ValueReference vp, vo, vr;
    fmi2Integer iv;
    FILE *f;

    if (argc != 2) {
        fprintf(stderr, "usage: test_fmu DIR (DIR from tests/fmu/make_fmu.lua)\n");
        return 2;
    }
    /* unzip, as an importer does */
    dir = mkdtemp(tmpl);
    if (!CHECK(dir != NULL)) return check_summary();
    snprintf(path, sizeof path, "%s/actuator.fmu", argv[1]);
    if (!(so = open_fmu(path, dir))) return check_summary();
    CHECK(read_csv(strcat(strcpy(path, argv[1]), "/case1.csv"), &ref) == 0);
    CHECK(read_csv(strcat(strcpy(path, argv[1]), "/case1_changed.csv"), &refc) == 0);
    f = fopen(strcat(strcpy(path, argv[1]), "/change.txt"), "r");
    CHECK(f && fscanf(f, "%127s %lf", change, &value) == 2);
    if (f) fclose(f);

    /* case 1 at 1 ms steps = sys:simulate, to solver tolerance */
    a = instantiate("a");
    CHECK(start(a));
    CHECK(run_case1(a, &r1) == 0);
    CHECK(worst(&r1, &ref, "case 1") <= 500);
    CHECK(fmi.GetRealStatus(a, fmi2LastSuccessfulTime, &t) == fmi2OK);
    CHECK_NEAR(1.0, t, 1e-12);

    /* a parameter set through the FMU = the same change made in Lua */
    vp = vr_of(change);
    b = instantiate("b");
    CHECK(start(b));
    CHECK(fmi.SetReal(b, &vp, 1, &value) == fmi2OK);
    CHECK(run_case1(b, &rc) == 0);
    CHECK(worst(&rc, &refc, "changed") <= 500);
    CHECK(worst(&rc, &ref, "changed vs case 1") > 1e4);   /* the change shows */
    fmi.FreeInstance(b);

    /* a tunable parameter set between steps: the run is case 1's up to there, bit for
     * bit, and its own after; a set hyd.system would refuse is fmi2Error at the next
     * step, naming the field */
    b = instantiate("t");
    CHECK(start(b) && fmi.ExitInitializationMode(b) == fmi2OK);
    outputs(b, &r3, 0);
    for (k = 0; k < NSTEP; k++) {
        if (k == NSTEP / 2) CHECK(fmi.SetReal(b, &vp, 1, &value) == fmi2OK);
        CHECK(step(b, k, case1(k)));
        outputs(b, &r3, k + 1);
    }
    CHECK(memcmp(&r1, &r3, sizeof r1.v[0] * (NSTEP / 2 + 1)) == 0);
    CHECK(fabs(r3.v[NSTEP][1] - r1.v[NSTEP][1]) > 1e-3);   /* x moved on its own way */
    {
        fmi2ValueReference vrod = vr_of("actuator.rod"), vbore = vr_of("actuator.bore");
        double bore;
        CHECK(fmi.GetReal(b, &vbore, 1, &bore) == fmi2OK);
        bore *= 1.5;   /* a rod wider than the bore */
        nerrors = 0;
        CHECK(fmi.SetReal(b, &vrod, 1, &bore) == fmi2OK);
        CHECK(fmi.DoStep(b, NSTEP * DT, 0.0, fmi2True) == fmi2Error);   /* checked at the next step */
        CHECK(nerrors == 1 && strstr(last_log, "actuator.rod") != NULL);
        printf("refused mid-run: %s\n", last_log);
    }
    fmi.FreeInstance(b);

    /* fmi2Reset: the first run again, bit for bit */
    CHECK(fmi.Reset(a) == fmi2OK);
    CHECK(start(a));
    CHECK(run_case1(a, &r2) == 0);
    CHECK(memcmp(&r1, &r2, sizeof r1) == 0);

    /* two instances stepped in turn, the second with the changed parameter: each
     * gives, bit for bit, the run it gives alone */
    c1 = instantiate("c1");
    c2 = instantiate("c2");
    CHECK(start(c1) && start(c2));
    CHECK(fmi.SetReal(c2, &vp, 1, &value) == fmi2OK);
    CHECK(fmi.ExitInitializationMode(c1) == fmi2OK && fmi.ExitInitializationMode(c2) == fmi2OK);
    outputs(c1, &r3, 0);
    outputs(c2, &r2, 0);
    for (k = 0; k < NSTEP; k++) {
        CHECK(step(c2, k, case1(k)));
        CHECK(step(c1, k, case1(k)));
        outputs(c1, &r3, k + 1);
        outputs(c2, &r2, k + 1);
    }
    CHECK(memcmp(&r1, &r3, sizeof r1) == 0);
    CHECK(memcmp(&rc, &r2, sizeof rc) == 0);
    fmi.FreeInstance(c2);

    /* refusals: fmi2Error and a message */
    nerrors = 0;
    CHECK(fmi.DoStep(c1, 0.5, DT, fmi2True) == fmi2Error);          /* not at 0.5 */
    CHECK(nerrors == 1 && strstr(last_log, "currentCommunicationPoint") != NULL);
    vo = vr_of("x");
    value = 1.0;
    CHECK(fmi.SetReal(c1, &vo, 1, &value) == fmi2Error && strstr(last_log, "output") != NULL);
    vr = 99999;
    CHECK(fmi.GetReal(c1, &vr, 1, &value) == fmi2Error && strstr(last_log, "99999") != NULL);
    CHECK(fmi.GetInteger(c1, &vo, 1, &iv) == fmi2Error);
    CHECK(fmi.GetFMUstate(c1, NULL) == fmi2Error && strstr(last_log, "not supported") != NULL);
    CHECK(nerrors == 5);
    CHECK(fmi.Terminate(c1) == fmi2OK);
    CHECK(fmi.DoStep(c1, 1.0, DT, fmi2True) == fmi2Error);
    fmi.FreeInstance(c1);
    nerrors = 0;
    CHECK(fmi.Instantiate("g", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                          resources, &callbacks, fmi2False, fmi2False) == NULL);
    CHECK(nerrors == 1 && strstr(last_log, "GUID") != NULL);
    CHECK(fmi.Instantiate("m", fmi2ModelExchange, md.guid, resources, &callbacks, fmi2False,
                          fmi2False) == NULL);

    /* a solver failure: fmi2Error, the message, the last successful time */
    CHECK(fmi.Reset(a) == fmi2OK && start(a) && fmi.ExitInitializationMode(a) == fmi2OK);
    nerrors = 0;
    {
        fmi2ValueReference vl = vr_of("load_force");
        fmi2Status st = fmi2OK;
        /* lbf, down, against the valve wide open to extend: the oil is driven back
         * into the accumulator until its gas is gone (sys:simulate fails there too) */
        double load = -1e6;
        CHECK(fmi.SetReal(a, &vl, 1, &load) == fmi2OK);
        for (k = 0; k < NSTEP && st == fmi2OK; k++) st = step(a, k, 1.0) ? fmi2OK : fmi2Error;
        CHECK(st == fmi2Error);
        CHECK(nerrors == 1 && strstr(last_log, "failed") != NULL);
        printf("solver failure after %d steps: %s\n", k, last_log);
        CHECK(fmi.GetRealStatus(a, fmi2LastSuccessfulTime, &t) == fmi2OK);
        CHECK(t >= (k - 1) * DT - 1e-12 && t <= k * DT);
        CHECK(fmi.DoStep(a, t, DT, fmi2True) == fmi2Error);   /* it stays failed ... */
        CHECK(fmi.Reset(a) == fmi2OK && start(a));             /* ... until reset */
        CHECK(run_case1(a, &r2) == 0 && memcmp(&r1, &r2, sizeof r1) == 0);
    }
    fmi.FreeInstance(a);

    dlclose(so);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
    xmlCleanupParser();
    return check_summary();
}
