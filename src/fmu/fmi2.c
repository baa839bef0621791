/* fmi2.c: the FMI 2.0 co-simulation interface of the exported FMU (the standard's
 * chapters 2 and 4), over a stepping session (src/sim/session.h). The binary is
 * the same for every export: fmi2Instantiate reads what the export chose (the
 * variables, the parameter set, the GUID) from resources/hydfmu.txt
 * (describe.h). Each instance owns everything it uses: instances never share
 * state. No Lua. Failures are fmi2Error with a message through the importer's
 * logger, never a crash. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "describe.h"
#include "../model/axes.h"
#include "../model/model.h"
#include "../model/schema.h"
#include "../sim/session.h"

/* The standard's states of an instance (section 4.2.4), those a slave has. */
enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR };

typedef struct fmu {
    fmi2CallbackFunctions cb;
    char *name;
    int logging;
    int state;
    hyd_fmu_desc desc;     /* the export: variables and start values */
    int nsets;             /* parameter sets: one per axis (1 without axes) */
    hyd_params p[HYD_AXES_MAX];   /* the parameters now, each axis's */
    int params_changed;    /* since the session's model was built */
    double in[HYD_AXES_MAX][HYD_FMU_NIN];   /* each axis's inputs (HYD_FMU_IN_*) */
    hyd_model m;           /* the model last built (build_model), its axes in *ax */
    hyd_axes *ax;          /* a set with axes: the storage the model is built in */
    double t0, tstop, rtol;
    int stop_defined;
    double last_ok;        /* fmi2LastSuccessfulTime */
    hyd_session *s;
} fmu;

/* --- logging ------------------------------------------------------------------ */

/* The importer's logger takes a format: our text goes with its % doubled. */
static void vlog(fmu *f, fmi2Status status, const char *category, const char *fmt, va_list ap)
{
    char text[1024], esc[2048];
    size_t i, j = 0;
    if (!f || !f->cb.logger) return;
    if (status == fmi2OK && !f->logging) return;
    vsnprintf(text, sizeof text, fmt, ap);
    for (i = 0; text[i] && j + 2 < sizeof esc; i++) {
        if (text[i] == '%') esc[j++] = '%';
        esc[j++] = text[i];
    }
    esc[j] = '\0';
    f->cb.logger(f->cb.componentEnvironment, f->name, status, category, esc);
}

static void logf_(fmu *f, fmi2Status status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlog(f, status, status == fmi2OK ? "logAll" : "logStatusError", fmt, ap);
    va_end(ap);
}

/* An error: logged, the status returned. */
static fmi2Status error(fmu *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlog(f, fmi2Error, "logStatusError", fmt, ap);
    va_end(ap);
    return fmi2Error;
}

/* c must be an instance in one of the states of mask (1 << ST_*). */
static int usable(fmu *f, const char *fn, unsigned mask)
{
    if (!f) return 0;
    if (mask & (1u << f->state)) return 1;
    error(f, "%s: not allowed %s", fn,
          f->state == ST_INSTANTIATED ? "before fmi2EnterInitializationMode"
          : f->state == ST_INIT ? "in initialization mode"
          : f->state == ST_STEP ? "after fmi2ExitInitializationMode"
          : f->state == ST_TERMINATED ? "after fmi2Terminate" : "after an error");
    return 0;
}
#define ANY ((1u << ST_INSTANTIATED) | (1u << ST_INIT) | (1u << ST_STEP) | (1u << ST_TERMINATED) \
             | (1u << ST_ERROR))

/* --- the platform ---------------------------------------------------------- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    fmu *f = c;
    (void)nCategories; (void)categories;   /* the categories are logAll, logStatusError */
    if (!usable(f, "fmi2SetDebugLogging", ANY)) return fmi2Error;
    f->logging = loggingOn != fmi2False;
    return fmi2OK;
}

/* --- instances ---------------------------------------------------------------- */

/* The resource directory's path from its URI (file:///dir, file:/dir,
 * file://localhost/dir; %XX decoded) into out. 0, or -1. */
static int uri_path(const char *uri, char *out, size_t n)
{
    size_t j = 0;
    if (strncmp(uri, "file://localhost/", 17) == 0) uri += 16;
    else if (strncmp(uri, "file:///", 8) == 0) uri += 7;
    else if (strncmp(uri, "file:/", 6) == 0) uri += 5;
    else if (uri[0] != '/') return -1;           /* a plain path, as some importers pass */
    for (; *uri && j + 1 < n; uri++) {
        unsigned v;
        if (uri[0] == '%' && sscanf(uri + 1, "%2x", &v) == 1) {
            out[j++] = (char)v;
            uri += 2;
        } else {
            out[j++] = *uri;
        }
    }
    out[j] = '\0';
    return *uri ? -1 : 0;
}

/* The resource file read into desc: 0, or -1 with the reason logged. */
static int read_resource(fmu *f, const char *location)
{
    char dir[4096], path[4200], err[256];
    char *text;
    long len;
    FILE *in;
    int rc;
    if (!location || uri_path(location, dir, sizeof dir)) {
        error(f, "fmi2Instantiate: fmuResourceLocation '%s' is not a file: URI", location ? location : "(null)");
        return -1;
    }
    snprintf(path, sizeof path, "%s/%s", dir, HYD_FMU_RESOURCE);
    in = fopen(path, "rb");
    if (!in) {
        error(f, "fmi2Instantiate: cannot read %s", path);
        return -1;
    }
    if (fseek(in, 0, SEEK_END) != 0 || (len = ftell(in)) < 0 || fseek(in, 0, SEEK_SET) != 0
        || !(text = malloc((size_t)len + 1))) {
        fclose(in);
        error(f, "fmi2Instantiate: cannot read %s", path);
        return -1;
    }
    rc = fread(text, 1, (size_t)len, in) == (size_t)len ? 0 : -1;
    fclose(in);
    text[len] = '\0';
    if (rc == 0 && hyd_fmu_resource_parse(&f->desc, text, err, sizeof err) != 0) {
        error(f, "fmi2Instantiate: %s", err);
        rc = -1;
    } else if (rc) {
        error(f, "fmi2Instantiate: cannot read %s", path);
    }
    free(text);
    return rc;
}

static void start_values(fmu *f)
{
    memcpy(f->p, f->desc.p, sizeof f->p);
    f->params_changed = 0;
    memset(f->in, 0, sizeof f->in);
    f->t0 = 0.0;
    f->tstop = 0.0;
    f->stop_defined = 0;
    f->rtol = f->desc.rtol;
    f->last_ok = 0.0;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    fmu *f;
    (void)visible;
    if (!functions || !functions->logger) return NULL;   /* no way to say why */
    f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->cb = *functions;
    f->name = malloc(strlen(instanceName ? instanceName : "") + 1);
    if (!f->name) { free(f); return NULL; }
    strcpy(f->name, instanceName ? instanceName : "");
    f->logging = loggingOn != fmi2False;
    if (fmuType != fmi2CoSimulation) {
        error(f, "fmi2Instantiate: this FMU is for co-simulation only");
        goto fail;
    }
    if (read_resource(f, fmuResourceLocation)) goto fail;
    if (!fmuGUID || strcmp(fmuGUID, f->desc.guid) != 0) {
        error(f, "fmi2Instantiate: GUID %s is not this FMU's (%s): modelDescription.xml and "
              "resources/%s come from different exports", fmuGUID ? fmuGUID : "(null)",
              f->desc.guid, HYD_FMU_RESOURCE);
        goto fail;
    }
    f->nsets = f->desc.naxes ? f->desc.naxes : 1;
    if (f->desc.naxes && !(f->ax = malloc(sizeof *f->ax))) {
        error(f, "fmi2Instantiate: out of memory (the axes)");
        goto fail;
    }
    start_values(f);
    f->state = ST_INSTANTIATED;
    logf_(f, fmi2OK, "fmi2Instantiate: %s, %zu variables", f->desc.name, f->desc.nvar);
    return f;
fail:
    free(f->name);
    free(f);
    return NULL;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu *f = c;
    if (!f) return;
    hyd_session_free(f->s);
    free(f->ax);
    free(f->name);
    free(f);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu *f = c;
    if (!usable(f, "fmi2SetupExperiment", 1u << ST_INSTANTIATED)) return fmi2Error;
    if (toleranceDefined && !(tolerance > 0 && tolerance < 1))
        return error(f, "fmi2SetupExperiment: tolerance = %g: expected a number in (0, 1)", tolerance);
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime)))
        return error(f, "fmi2SetupExperiment: startTime = %g, stopTime = %g: expected finite, "
                     "start <= stop", startTime, stopTime);
    if (toleranceDefined) f->rtol = tolerance;
    f->t0 = f->last_ok = startTime;
    f->stop_defined = stopTimeDefined != fmi2False;
    f->tstop = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu *f = c;
    if (!usable(f, "fmi2EnterInitializationMode", 1u << ST_INSTANTIATED)) return fmi2Error;
    f->state = ST_INIT;
    return fmi2OK;
}

/* The model of the parameters now into f->m: 0, or -1 with the message logged. */
static int build_model(fmu *f, const char *fn)
{
    char err[512];
    const char *names[HYD_AXES_MAX];
    int k;
    for (k = 0; k < f->desc.naxes; k++) names[k] = f->desc.axis[k];
    if ((f->desc.naxes ? hyd_model_init_axes(&f->m, f->ax, f->desc.naxes, f->p, names, err,
                                             sizeof err)
                       : hyd_model_init(&f->m, &f->p[0], err, sizeof err)) == 0)
        return 0;
    error(f, "%s: %s", fn, err);
    return -1;
}

/* Each axis's input i (HYD_FMU_IN_*) into v. */
static void inputs_of(const fmu *f, int i, double *v)
{
    int k;
    for (k = 0; k < f->nsets; k++) v[k] = f->in[k][i];
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *f = c;
    hyd_sim_opts o;
    double u[HYD_AXES_MAX], load[HYD_AXES_MAX];
    char err[512];
    if (!usable(f, "fmi2ExitInitializationMode", 1u << ST_INIT)) return fmi2Error;
    if (build_model(f, "fmi2ExitInitializationMode")) return fmi2Error;
    hyd_sim_defaults(&o);
    o.rtol = f->rtol;
    hyd_sim_atol_for(o.rtol, o.atol);
    inputs_of(f, HYD_FMU_IN_YCMD, u);
    inputs_of(f, HYD_FMU_IN_LOAD, load);
    f->s = hyd_session_new(&f->m, &o, f->t0, u, load, err, sizeof err);
    if (!f->s) return error(f, "fmi2ExitInitializationMode: %s", err);
    f->params_changed = 0;
    f->last_ok = f->t0;
    f->state = ST_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *f = c;
    if (!usable(f, "fmi2Terminate", (1u << ST_STEP) | (1u << ST_ERROR))) return fmi2Error;
    f->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *f = c;
    if (!usable(f, "fmi2Reset", ANY)) return fmi2Error;
    hyd_session_free(f->s);
    f->s = NULL;
    start_values(f);
    f->state = ST_INSTANTIATED;
    return fmi2OK;
}

/* --- values ---------------------------------------------------------------------- */

/* The output row before the session exists (initialization mode): the INITIAL
 * state's, each axis's load balanced. */
static int initial_row(fmu *f, double *row)
{
    hyd_mode mode[HYD_AXES_MAX];
    double y[HYD_SYS_NSTATE], u[HYD_AXES_MAX];
    int k;
    if (build_model(f, "fmi2GetReal")) return -1;
    if (f->desc.naxes)
        for (k = 0; k < f->nsets; k++) f->ax->ax[k].fext = f->in[k][HYD_FMU_IN_LOAD];
    else
        f->m.fext = f->in[0][HYD_FMU_IN_LOAD];
    inputs_of(f, HYD_FMU_IN_YCMD, u);
    hyd_sys_initial(&f->m, u, y, mode);
    hyd_sys_outputs(&f->m, mode, f->t0, y, u, row);
    return 0;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    fmu *f = c;
    double row[(1 + HYD_AXES_MAX) * HYD_NCOL];
    int have_row = 0;
    size_t i;
    if (!usable(f, "fmi2GetReal", (1u << ST_INIT) | (1u << ST_STEP) | (1u << ST_TERMINATED)
                | (1u << ST_ERROR)))
        return fmi2Error;
    if (nvr && (!vr || !value)) return error(f, "fmi2GetReal: NULL array");
    if (f->s) {
        hyd_session_outputs(f->s, row);
        have_row = 1;
    }
    for (i = 0; i < nvr; i++) {
        const hyd_fmu_var *v = hyd_fmu_var_of(&f->desc, vr[i]);
        if (!v) return error(f, "fmi2GetReal: no variable has value reference %u", vr[i]);
        if (v->kind == HYD_FMU_INPUT) {
            value[i] = f->in[HYD_FMU_VAR_AXIS(v)][v->index];
        } else if (v->kind == HYD_FMU_PARAM) {
            value[i] = hyd_param_load(&f->p[HYD_FMU_VAR_AXIS(v)], &hyd_param_fields[v->index]);
        } else {
            if (!have_row && initial_row(f, row)) return fmi2Error;
            have_row = 1;
            /* where the column sits in the row (axes.h): -1 the shared block */
            value[i] = row[hyd_sys_col(&f->m, f->desc.naxes ? v->axis : 0, v->index)];
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    fmu *f = c;
    size_t i;
    if (!usable(f, "fmi2SetReal", (1u << ST_INSTANTIATED) | (1u << ST_INIT) | (1u << ST_STEP)))
        return fmi2Error;
    if (nvr && (!vr || !value)) return error(f, "fmi2SetReal: NULL array");
    for (i = 0; i < nvr; i++) {
        const hyd_fmu_var *v = hyd_fmu_var_of(&f->desc, vr[i]);
        if (!v) return error(f, "fmi2SetReal: no variable has value reference %u", vr[i]);
        if (v->kind == HYD_FMU_OUTPUT)
            return error(f, "fmi2SetReal: %s (value reference %u) is an output", v->name, vr[i]);
        if (!isfinite(value[i]))
            return error(f, "fmi2SetReal: %s = %g: expected a finite number", v->name, value[i]);
        if (v->kind == HYD_FMU_INPUT) {
            const int k = HYD_FMU_VAR_AXIS(v);
            f->in[k][v->index] = value[i];
            if (f->s && v->index == HYD_FMU_IN_YCMD) hyd_session_set_command(f->s, k, value[i]);
            if (f->s && v->index == HYD_FMU_IN_LOAD) hyd_session_set_load(f->s, k, value[i]);
        } else {
            const hyd_param_field *pf = &hyd_param_fields[v->index];
            if (!hyd_rule_ok(pf->rule, value[i])) {
                char rule[128];
                return error(f, "fmi2SetReal: %s = %g: expected %s", v->name, value[i],
                             hyd_param_rule_text(pf, rule, sizeof rule));
            }
            int k;
            /* a shared field (axis -1) is every axis's: their sets must agree */
            for (k = 0; k < f->nsets; k++)
                if (v->axis < 0 || v->axis == k) hyd_param_store(&f->p[k], pf, value[i]);
            f->params_changed = 1;   /* checked as a set where it is used */
        }
    }
    return fmi2OK;
}

/* Integer, Boolean and String variables: this FMU has none. */
static fmi2Status no_such(fmu *f, const char *fn, size_t nvr, const fmi2ValueReference vr[])
{
    if (!usable(f, fn, ANY)) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    return error(f, "%s: no variable has value reference %u (this FMU has Real variables only)",
                 fn, vr ? vr[0] : 0u);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    (void)value;
    return no_such(c, "fmi2GetInteger", nvr, vr);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    (void)value;
    return no_such(c, "fmi2GetBoolean", nvr, vr);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)value;
    return no_such(c, "fmi2GetString", nvr, vr);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    (void)value;
    return no_such(c, "fmi2SetInteger", nvr, vr);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    (void)value;
    return no_such(c, "fmi2SetBoolean", nvr, vr);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)value;
    return no_such(c, "fmi2SetString", nvr, vr);
}

/* --- what modelDescription.xml says this FMU cannot do ------------------------- */

static fmi2Status unsupported(fmi2Component c, const char *fn, const char *flag)
{
    fmu *f = c;
    if (!f) return fmi2Error;
    return error(f, "%s: not supported (modelDescription.xml: %s=\"false\")", fn, flag);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)state;
    return unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    (void)state;
    return unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)state;
    return unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)state; (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[],
                                 size_t size)
{
    (void)state; (void)serializedState; (void)size;
    return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *state)
{
    (void)serializedState; (void)size; (void)state;
    return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr; (void)nvr; (void)order; (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[], fmi2Real value[])
{
    (void)vr; (void)nvr; (void)order; (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\", i.e.");
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep", "canRunAsynchronuously");
}

/* --- stepping -------------------------------------------------------------------- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    fmu *f = c;
    double t, tend, eps;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!usable(f, "fmi2DoStep", 1u << ST_STEP)) return fmi2Error;
    t = hyd_session_time(f->s);
    eps = 1e-9 * fmax(1.0, fabs(t));
    if (!(fabs(currentCommunicationPoint - t) <= eps))
        return error(f, "fmi2DoStep: currentCommunicationPoint = %.17g, but the FMU is at "
                     "t = %.17g", currentCommunicationPoint, t);
    if (!(communicationStepSize >= 0) || !isfinite(communicationStepSize))
        return error(f, "fmi2DoStep: communicationStepSize = %g: expected >= 0",
                     communicationStepSize);
    tend = currentCommunicationPoint + communicationStepSize;
    if (f->stop_defined && tend > f->tstop + eps)
        return error(f, "fmi2DoStep: a step to t = %.17g passes stopTime = %.17g", tend, f->tstop);
    if (f->params_changed) {
        if (build_model(f, "fmi2DoStep")) return fmi2Error;
        if (hyd_session_set_model(f->s, &f->m))
            return error(f, "fmi2DoStep: %s", hyd_session_message(f->s));
        f->params_changed = 0;
    }
    if (hyd_session_advance(f->s, tend) != 0) {
        f->last_ok = hyd_session_time(f->s);
        f->state = ST_ERROR;
        return error(f, "fmi2DoStep: the step from t = %.17g s to %.17g s failed at t = %.17g s: %s",
                     currentCommunicationPoint, tend, f->last_ok, hyd_session_message(f->s));
    }
    f->last_ok = tend;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    fmu *f = c;
    if (!usable(f, "fmi2GetStatus", ANY)) return fmi2Error;
    (void)s; (void)value;   /* DoStep never returns fmi2Pending: nothing to ask */
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu *f = c;
    if (!usable(f, "fmi2GetRealStatus", ANY)) return fmi2Error;
    if (s != fmi2LastSuccessfulTime || !value) return fmi2Discard;
    *value = f->last_ok;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    fmu *f = c;
    (void)s; (void)value;
    if (!usable(f, "fmi2GetIntegerStatus", ANY)) return fmi2Error;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    fmu *f = c;
    if (!usable(f, "fmi2GetBooleanStatus", ANY)) return fmi2Error;
    if (s != fmi2Terminated || !value) return fmi2Discard;
    *value = fmi2False;   /* the slave never asks to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    fmu *f = c;
    (void)s; (void)value;
    if (!usable(f, "fmi2GetStringStatus", ANY)) return fmi2Error;
    return fmi2Discard;
}
