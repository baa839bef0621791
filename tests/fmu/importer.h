/* importer.h: what the FMU tests (test_fmu.c, test_fmu_axes.c) do as an FMI
 * 2.0 importer does: modelDescription.xml read with libxml2 into md and checked
 * against the standard's rules that matter (check_rules), the FMU unzipped to a
 * temporary directory and its binary dlopen'ed, its functions looked up by name
 * (open_fmu), instances made with a logger that counts errors. One FMU at a time
 * (md and fmi are this file's). */
#ifndef HYD_TEST_FMU_IMPORTER_H
#define HYD_TEST_FMU_IMPORTER_H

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

/* --- what modelDescription.xml says ------------------------------------------- */

#define MAXV 1024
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

static inline fmi2Component instantiate(const char *name)
{
    fmi2Component c = fmi.Instantiate(name, fmi2CoSimulation, md.guid, resources, &callbacks,
                                      fmi2False, fmi2False);
    CHECK(c != NULL);
    return c;
}

/* A CSV of make_fmu.lua: the columns names[0 .. nc) (nc <= 32; "name [unit]"
 * headers) of its first nrows rows into v (row k at v + k nc). 0, or -1. */
static int read_csv_cols(const char *path, const char *const *names, int nc, double *v, int nrows)
{
    FILE *f = fopen(path, "r");
    char line[8192], *tok, *save;
    int col[32], ncol = 0, k = 0, i, j;
    if (nc > 32 || !f || !fgets(line, sizeof line, f)) {
        if (f) fclose(f);
        return -1;
    }
    for (tok = strtok_r(line, ",\n", &save), j = 0; tok; tok = strtok_r(NULL, ",\n", &save), j++)
        for (i = 0; i < nc; i++)
            if (strncmp(tok, names[i], strlen(names[i])) == 0 && tok[strlen(names[i])] == ' ') {
                col[i] = j;
                ncol++;
            }
    if (ncol != nc) { fclose(f); return -1; }
    while (k < nrows && fgets(line, sizeof line, f)) {
        for (tok = strtok_r(line, ",\n", &save), j = 0; tok; tok = strtok_r(NULL, ",\n", &save), j++)
            for (i = 0; i < nc; i++)
                if (col[i] == j) v[(size_t)k * nc + i] = strtod(tok, NULL);
        k++;
    }
    fclose(f);
    return k == nrows ? 0 : -1;
}

/* Unzips the FMU at fmu into dir (an empty directory), reads and checks its
 * modelDescription.xml into md, dlopens its binary and looks up fmi's
 * functions; the handle, or NULL (checks failed). */
static void *open_fmu(const char *fmu, const char *dir)
{
    char cmd[8400], path[4200];
    void *so;
    int rc_unzip;
    memset(&md, 0, sizeof md);
    snprintf(cmd, sizeof cmd, "unzip -q '%s' -d '%s'", fmu, dir);
    rc_unzip = system(cmd);
    CHECK(rc_unzip == 0);
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!CHECK(read_md(path) == 0)) return NULL;
    check_rules();
    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, md.id);
    so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!CHECK(so != NULL)) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return NULL;
    }
#define SYM(f) CHECK((*(void **)&fmi.f = dlsym(so, "fmi2" #f)) != NULL)
    SYM(GetVersion); SYM(GetTypesPlatform); SYM(Instantiate); SYM(FreeInstance);
    SYM(SetupExperiment); SYM(EnterInitializationMode); SYM(ExitInitializationMode);
    SYM(Terminate); SYM(Reset); SYM(GetReal); SYM(SetReal); SYM(GetInteger); SYM(DoStep);
    SYM(GetRealStatus); SYM(GetFMUstate);
#undef SYM
    CHECK_STR("2.0", fmi.GetVersion());
    CHECK_STR("default", fmi.GetTypesPlatform());
    return so;
}

#endif
