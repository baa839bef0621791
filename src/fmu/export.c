/* export.c: modelDescription.xml of an FMU (export.h), FMI 2.0 co-simulation.
 * The variables, units and meanings come from the description, hence from the
 * C tables (columns.c, schema.c); the SI base units of the unit definitions
 * from the tables' SI units and factors (units.h). */
#include "export.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../model/columns.h"
#include "../model/numtext.h"
#include "../model/schema.h"
#include "../model/units.h"

typedef struct buf { char *s; size_t len, cap; int oom; } buf;

static void add(buf *b, const char *s, size_t n)
{
    if (b->oom) return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = 2 * (b->len + n + 1) + 4096;
        char *q = realloc(b->s, cap);
        if (!q) { b->oom = 1; return; }
        b->s = q;
        b->cap = cap;
    }
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = '\0';
}

static void str(buf *b, const char *s) { add(b, s, strlen(s)); }

/* s as XML attribute text */
static void esc(buf *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': str(b, "&amp;"); break;
        case '<': str(b, "&lt;"); break;
        case '>': str(b, "&gt;"); break;
        case '"': str(b, "&quot;"); break;
        default: add(b, s, 1);
        }
    }
}

static void num(buf *b, double v)
{
    char t[HYD_NUMTEXT_SIZE];
    hyd_numtext(t, v);
    str(b, t);
}

/* --- units -----------------------------------------------------------------
 * The SI units the tables name, as exponents of FMI's base units (kg, m, s, rad). */
typedef struct si_dim { const char *name; int kg, m, s, rad; } si_dim;
static const si_dim si_dims[] = {
    { "m", 0, 1, 0, 0 }, { "m/s", 0, 1, -1, 0 }, { "m/s^2", 0, 1, -2, 0 },
    { "Pa", 1, -1, -2, 0 }, { "N", 1, 1, -2, 0 }, { "m^3", 0, 3, 0, 0 },
    { "m^3/s", 0, 3, -1, 0 }, { "s", 0, 0, 1, 0 }, { "1/s", 0, 0, -1, 0 },
    { "Hz", 0, 0, -1, 0 }, { "rad", 0, 0, 0, 1 }, { "rad/s", 0, 0, -1, 1 },
    { "N m", 1, 2, -2, 0 }, { "N s/m", 1, 0, -1, 0 }, { "N/m", 1, 0, -2, 0 },
    { "kg m^2", 1, 2, 0, 0 }, { "N m s/rad", 1, 2, -1, -1 }, { "m^5/(N s)", -1, 4, 1, 0 },
    { "m^3/rad", 0, 3, 0, -1 }, { "Pa s^2/m^6", 1, -7, 0, 0 },
};

/* The SI unit (its leading words: "Pa (gauge)" is Pa) and factor of unit u:
 * the tables' own, with the set's gallon (si_per) where they use it, and the
 * three the tables keep as they are (g, rpm, deg) converted here (constants:
 * a section the axes share, so axis 0's set says it). 0 when u has
 * no SI base units (a dimensionless "-", a ratio of gallons). */
static const si_dim *unit_si(const hyd_fmu_desc *d, const char *u, double *factor)
{
    char si[32];
    size_t i;
    const char *s = NULL;
    if (strcmp(u, "g") == 0) { *factor = d->p[0].accg * HYD_M_PER_IN; s = "m/s^2"; }
    else if (strcmp(u, "rpm") == 0) { *factor = 2 * 3.14159265358979323846 / 60; s = "rad/s"; }
    else if (strcmp(u, "deg") == 0) { *factor = 3.14159265358979323846 / 180; s = "rad"; }
    for (i = 0; !s && i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        if (strcmp(f->unit, u) != 0) continue;
        s = f->si_unit;
        *factor = f->si_factor;
        if (f->si_per) *factor *= hyd_param_load(&d->p[0], hyd_param_find_path(f->si_per));
    }
    for (i = 0; !s && i < HYD_NCOLUMN; i++)
        if (hyd_columns[i].unit && strcmp(hyd_columns[i].unit, u) == 0
            && strcmp(hyd_columns[i].si_unit, u) != 0) {
            s = hyd_columns[i].si_unit;
            *factor = hyd_columns[i].si_factor;
        }
    if (!s) return NULL;
    snprintf(si, sizeof si, "%s", s);
    if (strchr(si, '(') && strchr(si, '(') > si && strchr(si, '(')[-1] == ' ')
        strchr(si, '(')[-1] = '\0';
    for (i = 0; i < sizeof si_dims / sizeof *si_dims; i++)
        if (strcmp(si_dims[i].name, si) == 0) return &si_dims[i];
    return NULL;
}

static void exponent(buf *b, const char *name, int e)
{
    char t[32];
    if (!e) return;
    snprintf(t, sizeof t, " %s=\"%d\"", name, e);
    str(b, t);
}

static int has_unit(const char *u) { return u && strcmp(u, "-") != 0; }

static void unit_definitions(buf *b, const hyd_fmu_desc *d)
{
    size_t i, j;
    str(b, "  <UnitDefinitions>\n");
    for (i = 0; i < d->nvar; i++) {
        const char *u = d->var[i].unit;
        const si_dim *dim;
        double factor = 1;
        if (!has_unit(u)) continue;
        for (j = 0; j < i && !(has_unit(d->var[j].unit) && strcmp(d->var[j].unit, u) == 0); j++) {}
        if (j < i) continue;                       /* defined already */
        str(b, "    <Unit name=\"");
        esc(b, u);
        dim = unit_si(d, u, &factor);
        if (!dim) {
            str(b, "\"/>\n");
            continue;
        }
        str(b, "\">\n      <BaseUnit");
        exponent(b, "kg", dim->kg);
        exponent(b, "m", dim->m);
        exponent(b, "s", dim->s);
        exponent(b, "rad", dim->rad);
        str(b, " factor=\"");
        num(b, factor);
        str(b, "\"/>\n    </Unit>\n");
    }
    str(b, "  </UnitDefinitions>\n");
}

/* --- the variables ----------------------------------------------------------- */

static const char *const causality[] = { "input", "output", "parameter" };
static const char *const variability[] = { "continuous", "continuous", "tunable" };

static void variable(buf *b, const hyd_fmu_desc *d, const hyd_fmu_var *v)
{
    char vr[16];
    snprintf(vr, sizeof vr, "%u", v->vr);
    str(b, "    <ScalarVariable name=\"");
    esc(b, v->name);
    str(b, "\" valueReference=\"");
    str(b, vr);
    str(b, "\" causality=\"");
    str(b, causality[v->kind]);
    str(b, "\" variability=\"");
    str(b, variability[v->kind]);
    if (v->kind == HYD_FMU_OUTPUT) str(b, "\" initial=\"calculated");
    str(b, "\" description=\"");
    esc(b, v->meaning ? v->meaning : "");
    str(b, "\">\n      <Real");
    if (has_unit(v->unit)) {
        str(b, " unit=\"");
        esc(b, v->unit);
        str(b, "\"");
    }
    if (v->kind != HYD_FMU_OUTPUT) {   /* inputs and parameters: start values */
        str(b, " start=\"");
        num(b, v->kind == HYD_FMU_PARAM ? hyd_param_load(&d->p[HYD_FMU_VAR_AXIS(v)], &hyd_param_fields[v->index]) : 0.0);
        str(b, "\"");
    }
    str(b, "/>\n    </ScalarVariable>\n");
}

/* <Outputs> and <InitialUnknowns>: every output (its index: its position in
 * ModelVariables, 1-based: the value reference); dependencies not declared
 * (each output may depend on every input). */
static void unknowns(buf *b, const hyd_fmu_desc *d, const char *tag)
{
    size_t i;
    int any = 0;
    for (i = 0; i < d->nvar; i++) any |= d->var[i].kind == HYD_FMU_OUTPUT;
    if (!any) return;
    str(b, "    <");
    str(b, tag);
    str(b, ">\n");
    for (i = 0; i < d->nvar; i++) {
        char t[64];
        if (d->var[i].kind != HYD_FMU_OUTPUT) continue;
        snprintf(t, sizeof t, "      <Unknown index=\"%zu\"/>\n", i + 1);
        str(b, t);
    }
    str(b, "    </");
    str(b, tag);
    str(b, ">\n");
}

char *hyd_fmu_model_description(const hyd_fmu_desc *d, const char *generator)
{
    buf b = { NULL, 0, 0, 0 };
    size_t i;
    str(&b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"");
    esc(&b, d->name);
    str(&b, "\" guid=\"");
    str(&b, d->guid);
    str(&b, "\"\n  description=\"Servovalve-controlled hydraulic actuator of NASA TM-101644 "
            "(Babcock, 1990): hydlua's C core integrated by SUNDIALS CVODES (BDF), events "
            "located by root finding; inch-lbf-second units\"\n  generationTool=\"");
    esc(&b, generator);
    str(&b, "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n");
    str(&b, "  <CoSimulation modelIdentifier=\"");
    esc(&b, d->name);
    str(&b, "\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\"\n"
            "    canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" "
            "canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
            "    canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" "
            "canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n");
    unit_definitions(&b, d);
    str(&b, "  <LogCategories>\n"
            "    <Category name=\"logStatusError\" description=\"errors: refused calls, "
            "parameters, solver failures\"/>\n"
            "    <Category name=\"logAll\" description=\"everything else (with loggingOn)\"/>\n"
            "  </LogCategories>\n");
    str(&b, "  <DefaultExperiment startTime=\"0\" stopTime=\"1\" tolerance=\"");
    num(&b, d->rtol);
    str(&b, "\" stepSize=\"0.001\"/>\n  <ModelVariables>\n");
    for (i = 0; i < d->nvar; i++) variable(&b, d, &d->var[i]);
    str(&b, "  </ModelVariables>\n  <ModelStructure>\n");
    unknowns(&b, d, "Outputs");
    unknowns(&b, d, "InitialUnknowns");
    str(&b, "  </ModelStructure>\n</fmiModelDescription>\n");
    if (b.oom) { free(b.s); return NULL; }
    return b.s;
}
