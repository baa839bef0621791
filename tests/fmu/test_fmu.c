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
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "check.h"
#include "fmu/fmi2FunctionTypes.h"

#define NSTEP 1000
#define DT 1e-3

/* --- what modelDescription.xml says ------------------------------------------- */

#define MAXV 512
typedef struct var {
    char name[64], causality[16], variability[16], initial[16], unit[32];
    unsigned vr;
    int has_start;
    double start;
} var;

static struct md {
    char guid[64], id[64], version[8];
    int cosim;
    var v[MAXV];
    int nv;
    char units[MAXV][32];
    int nunits;
    int outputs[MAXV], noutputs, initial_unknowns[MAXV], ninitial;
} md;

static void attr(xmlNode *n, const char *name, char *out, size_t cap)
{
    xmlChar *s = xmlGetProp(n, (const xmlChar *)name);
    out[0] = '\0';
    if (s) {
        snprintf(out, cap, "%s", (const char *)s);
        xmlFree(s);
    }
}

static xmlNode *child(xmlNode *n, const char *name)
{
    for (n = n ? n->children : NULL; n; n = n->next)
        if (n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0) return n;
    return NULL;
}

static void read_indices(xmlNode *list, int *out, int *n)
{
    xmlNode *u;
    char t[16];
    for (u = list ? list->children : NULL; u; u = u->next)
        if (u->type == XML_ELEMENT_NODE && strcmp((const char *)u->name, "Unknown") == 0) {
            attr(u, "index", t, sizeof t);
            out[(*n)++] = atoi(t);
        }
}

static int read_md(const char *path)
{
    xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
    xmlNode *root, *n, *ms;
    char t[64];
    if (!doc) return -1;
    root = xmlDocGetRootElement(doc);
    CHECK(strcmp((const char *)root->name, "fmiModelDescription") == 0);
    attr(root, "fmiVersion", md.version, sizeof md.version);
    attr(root, "guid", md.guid, sizeof md.guid);
    n = child(root, "CoSimulation");
    md.cosim = n != NULL;
    if (n) attr(n, "modelIdentifier", md.id, sizeof md.id);
    for (n = child(child(root, "UnitDefinitions"), "Unit"); n; n = n->next)
        if (n->type == XML_ELEMENT_NODE) attr(n, "name", md.units[md.nunits++], sizeof md.units[0]);
    for (n = child(child(root, "ModelVariables"), "ScalarVariable"); n && md.nv < MAXV; n = n->next) {
        var *v = &md.v[md.nv];
        xmlNode *real;
        if (n->type != XML_ELEMENT_NODE) continue;
        attr(n, "name", v->name, sizeof v->name);
        attr(n, "valueReference", t, sizeof t);
        v->vr = (unsigned)strtoul(t, NULL, 10);
        attr(n, "causality", v->causality, sizeof v->causality);
        attr(n, "variability", v->variability, sizeof v->variability);
        attr(n, "initial", v->initial, sizeof v->initial);
        real = child(n, "Real");
        CHECK(real != NULL);   /* this FMU has Real variables only */
        if (real) {
            attr(real, "unit", v->unit, sizeof v->unit);
            attr(real, "start", t, sizeof t);
            v->has_start = t[0] != '\0';
            v->start = atof(t);
        }
        md.nv++;
    }
    ms = child(root, "ModelStructure");
    read_indices(child(ms, "Outputs"), md.outputs, &md.noutputs);
    read_indices(child(ms, "InitialUnknowns"), md.initial_unknowns, &md.ninitial);
    xmlFreeDoc(doc);
    return 0;
}

static const var *var_named(const char *name)
{
    int i;
    for (i = 0; i < md.nv; i++)
        if (strcmp(md.v[i].name, name) == 0) return &md.v[i];
    return NULL;
}

static unsigned vr_of(const char *name)
{
    const var *v = var_named(name);
    if (!v) fprintf(stderr, "modelDescription.xml has no variable %s\n", name);
    return v ? v->vr : 0xffffffffu;
}

/* The FMI 2.0 rules (the standard, section 2.2.7, table of causality x variability
 * and of initial) that an importer depends on. */
static void check_rules(void)
{
    int i, j;
    CHECK(strcmp(md.version, "2.0") == 0);
    CHECK(md.cosim && md.id[0]);
    CHECK(strlen(md.guid) == 38 && md.guid[0] == '{' && md.guid[37] == '}');
    CHECK(md.nv > 3);
    for (i = 0; i < md.nv; i++) {
        const var *v = &md.v[i];
        int in = strcmp(v->causality, "input") == 0, out = strcmp(v->causality, "output") == 0,
            par = strcmp(v->causality, "parameter") == 0;
        for (j = 0; j < i; j++) {
            if (!CHECK(md.v[j].vr != v->vr)) fprintf(stderr, "  vr %u twice\n", v->vr);
            if (!CHECK(strcmp(md.v[j].name, v->name) != 0)) fprintf(stderr, "  %s twice\n", v->name);
        }
        CHECK(in || out || par);
        if (in) CHECK(strcmp(v->variability, "continuous") == 0 && v->has_start && !v->initial[0]);
        if (par) CHECK((strcmp(v->variability, "tunable") == 0 || strcmp(v->variability, "fixed") == 0)
                       && v->has_start && (!v->initial[0] || strcmp(v->initial, "exact") == 0));
        if (out) {
            int listed = 0;
            CHECK(strcmp(v->variability, "continuous") == 0 || strcmp(v->variability, "discrete") == 0);
            /* calculated: no start value */
            CHECK(strcmp(v->initial, "calculated") == 0 && !v->has_start);
            for (j = 0; j < md.noutputs; j++) listed += md.outputs[j] == i + 1;
            CHECK(listed == 1);
            for (j = listed = 0; j < md.ninitial; j++) listed += md.initial_unknowns[j] == i + 1;
            CHECK(listed == 1);
        }
        if (v->unit[0]) {
            int declared = 0;
            for (j = 0; j < md.nunits; j++) declared |= strcmp(md.units[j], v->unit) == 0;
            if (!CHECK(declared)) fprintf(stderr, "  unit %s of %s not declared\n", v->unit, v->name);
        }
    }
    for (i = 0; i < md.noutputs; i++) {
        CHECK(md.outputs[i] >= 1 && md.outputs[i] <= md.nv);
        if (i) CHECK(md.outputs[i] > md.outputs[i - 1]);   /* ascending */
        if (md.outputs[i] >= 1 && md.outputs[i] <= md.nv)
            CHECK(strcmp(md.v[md.outputs[i] - 1].causality, "output") == 0);
    }
    for (i = 0; i < md.nunits; i++)
        for (j = 0; j < i; j++) CHECK(strcmp(md.units[i], md.units[j]) != 0);
}

/* --- the FMU's functions ------------------------------------------------------- */

static struct api {
    fmi2GetVersionTYPE *GetVersion;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2DoStepTYPE *DoStep;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetFMUstateTYPE *GetFMUstate;
} fmi;

static int nerrors;
static char last_log[2048];

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    va_list ap;
    (void)env; (void)category;
    va_start(ap, message);
    vsnprintf(last_log, sizeof last_log, message, ap);
    va_end(ap);
    if (status >= fmi2Error) nerrors++;
    if (getenv("FMU_LOG")) fprintf(stderr, "[%s] %d %s\n", instance, (int)status, last_log);
}

static const fmi2CallbackFunctions callbacks = { logger, calloc, free, NULL, NULL };

static char resources[4200];

static fmi2Component instantiate(const char *name)
{
    fmi2Component c = fmi.Instantiate(name, fmi2CoSimulation, md.guid, resources, &callbacks,
                                      fmi2False, fmi2False);
    CHECK(c != NULL);
    return c;
}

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

/* A CSV of make_fmu.lua into r: "name [unit]" headers, rows at 0, 1 ms, ... 1 s. */
static int read_csv(const char *path, run *r)
{
    FILE *f = fopen(path, "r");
    char line[4096], *tok, *save;
    int col[NC], ncol = 0, k = 0, i, j;
    if (!f || !fgets(line, sizeof line, f)) return -1;
    for (tok = strtok_r(line, ",\n", &save), j = 0; tok; tok = strtok_r(NULL, ",\n", &save), j++)
        for (i = 0; i < NC; i++)
            if (strncmp(tok, names[i], strlen(names[i])) == 0 && tok[strlen(names[i])] == ' ') {
                col[i] = j;
                ncol++;
            }
    if (ncol != NC) { fclose(f); return -1; }
    while (k <= NSTEP && fgets(line, sizeof line, f)) {
        for (tok = strtok_r(line, ",\n", &save), j = 0; tok; tok = strtok_r(NULL, ",\n", &save), j++)
            for (i = 0; i < NC; i++)
                if (col[i] == j) r->v[k][i] = strtod(tok, NULL);
        k++;
    }
    fclose(f);
    return k == NSTEP + 1 ? 0 : -1;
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
    int k, rc_unzip;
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
    snprintf(cmd, sizeof cmd, "unzip -q '%s/actuator.fmu' -d '%s'", argv[1], dir);
    rc_unzip = system(cmd);
    CHECK(rc_unzip == 0);
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!CHECK(read_md(path) == 0)) return check_summary();
    check_rules();
    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, md.id);
    so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!CHECK(so != NULL)) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return check_summary();
    }
#define SYM(f) CHECK((*(void **)&fmi.f = dlsym(so, "fmi2" #f)) != NULL)
    SYM(GetVersion); SYM(GetTypesPlatform); SYM(Instantiate); SYM(FreeInstance);
    SYM(SetupExperiment); SYM(EnterInitializationMode); SYM(ExitInitializationMode);
    SYM(Terminate); SYM(Reset); SYM(GetReal); SYM(SetReal); SYM(GetInteger); SYM(DoStep);
    SYM(GetRealStatus); SYM(GetFMUstate);
    CHECK_STR("2.0", fmi.GetVersion());
    CHECK_STR("default", fmi.GetTypesPlatform());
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
