/* describe.h: what an exported FMU is: its name, GUID, the parameter set it
 * starts from, its solver tolerance and its variables (inputs, outputs, tunable
 * parameters, each with its value reference). The exporter (export.c) writes it
 * as modelDescription.xml and as the resource file resources/hydfmu.txt; the
 * FMU's binary (fmi2.c) reads the resource file back at fmi2Instantiate. One
 * binary serves every export: what differs lives in the resource. The names
 * come from the C tables (columns.c, schema.c). Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_FMU_DESCRIBE_H
#define HYD_FMU_DESCRIBE_H

#include <stddef.h>

#include "../model/axes.h"
#include "../model/params.h"

/* The FMU's inputs, in value-reference order among the inputs. */
enum { HYD_FMU_IN_YCMD, HYD_FMU_IN_LOAD, HYD_FMU_NIN };
extern const char *const hyd_fmu_input_names[HYD_FMU_NIN];

enum hyd_fmu_kind { HYD_FMU_INPUT, HYD_FMU_OUTPUT, HYD_FMU_PARAM };

typedef struct hyd_fmu_var {
    unsigned vr;          /* value reference: its position in the list + 1 */
    int kind;             /* enum hyd_fmu_kind */
    int index;            /* input: HYD_FMU_IN_*; output: HYD_COL_*; parameter:
                           * the row of hyd_param_fields */
    int axis;             /* a set with axes: the axis of a per-axis variable
                           * ("aileron.ycmd", "aileron.x", "axes.aileron.valve.tau");
                           * -1 for a shared one ("pacc", "supply.pressure": every
                           * axis's). 0 without axes. */
    const char *name;     /* the column's name, the field's path or the input's */
    const char *unit;     /* in the core's inch-lbf units ("-": none) */
    const char *meaning;
} hyd_fmu_var;

#define HYD_FMU_NAME_MAX 64
#define HYD_FMU_MAXVAR 2048
#define HYD_FMU_PATH_MAX 96    /* "axes.<axis>.<section>.<key>" */

typedef struct hyd_fmu_desc {
    char name[HYD_FMU_NAME_MAX];   /* modelIdentifier: the .so's name */
    char guid[40];                 /* "{8-4-4-4-12}" */
    /* 0: a set without axes, its variables unprefixed; else several axes on one
     * supply (axes.h), their names */
    int naxes;
    char axis[HYD_AXES_MAX][HYD_AXIS_NAME_MAX];
    hyd_params p[HYD_AXES_MAX];    /* the parameters' start values: each axis's
                                    * complete set (without axes p[0] alone) */
    double rtol;                   /* CVODE's relative tolerance unless the importer's */
    size_t nvar;
    hyd_fmu_var var[HYD_FMU_MAXVAR];
    char paths[HYD_FMU_MAXVAR][HYD_FMU_PATH_MAX];   /* storage for the names built */
} hyd_fmu_desc;

/* A description from the names (NULL-terminated lists): inputs among
 * hyd_fmu_input_names, outputs among the stored columns (not t, which is the
 * importer's time, nor an input), parameters among the schema's numeric fields
 * (not a kind or valve.order: they change the state vector). naxes = 0: p is
 * one set without axes; else p and axis_names have naxes entries, each axis's
 * complete set (hyd_model_init_axes's), and the names are a run's: inputs
 * "<axis>.ycmd", "<axis>.load_force"; outputs "<axis>.<column>" for a column of
 * each axis (scope axis or total, columns.h), the plain name for a shared or a
 * total one ("pacc", "qsup"); parameters "axes.<axis>.<section>.<key>" for a
 * per-axis section, "<section>.<key>" for a shared one (every axis's). The GUID
 * is a digest of everything else, so the same export gives the same GUID. 0, or
 * -1 with a message naming the offending name. */
int hyd_fmu_desc_make(hyd_fmu_desc *d, const char *name, int naxes, const hyd_params *p,
                      const char *const *axis_names, double rtol,
                      const char *const *inputs, const char *const *outputs,
                      const char *const *params, char *err, size_t n);

/* The variable of value reference vr, or NULL. */
const hyd_fmu_var *hyd_fmu_var_of(const hyd_fmu_desc *d, unsigned vr);

/* The parameter set of axis k that v's value lives in (a shared one's: axis 0's). */
#define HYD_FMU_VAR_AXIS(v) ((v)->axis < 0 ? 0 : (v)->axis)

/* The resource file's text (malloc'd, NUL-terminated; NULL when out of memory),
 * and back: 0, or -1 with the line at fault in err. */
char *hyd_fmu_resource_text(const hyd_fmu_desc *d);
int hyd_fmu_resource_parse(hyd_fmu_desc *d, const char *text, char *err, size_t n);

/* The resource file's name inside resources/. */
#define HYD_FMU_RESOURCE "hydfmu.txt"

#endif
