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
    const char *name;     /* the column's name, the field's path or the input's */
    const char *unit;     /* in the core's inch-lbf units ("-": none) */
    const char *meaning;
} hyd_fmu_var;

#define HYD_FMU_NAME_MAX 64
#define HYD_FMU_MAXVAR 512

typedef struct hyd_fmu_desc {
    char name[HYD_FMU_NAME_MAX];   /* modelIdentifier: the .so's name */
    char guid[40];                 /* "{8-4-4-4-12}" */
    hyd_params p;                  /* the parameters' start values */
    double rtol;                   /* CVODE's relative tolerance unless the importer's */
    size_t nvar;
    hyd_fmu_var var[HYD_FMU_MAXVAR];
    char paths[HYD_FMU_MAXVAR][48];   /* storage for the parameters' "section.key" */
} hyd_fmu_desc;

/* A description from the names (NULL-terminated lists): inputs among
 * hyd_fmu_input_names, outputs among the stored columns (not t, which is the
 * importer's time, nor an input), parameters among the schema's numeric fields
 * (not a kind or valve.order: they change the state vector). The GUID is a
 * digest of everything else, so the same export gives the same GUID. 0, or -1
 * with a message naming the offending name. */
int hyd_fmu_desc_make(hyd_fmu_desc *d, const char *name, const hyd_params *p, double rtol,
                      const char *const *inputs, const char *const *outputs,
                      const char *const *params, char *err, size_t n);

/* The variable of value reference vr, or NULL. */
const hyd_fmu_var *hyd_fmu_var_of(const hyd_fmu_desc *d, unsigned vr);

/* The resource file's text (malloc'd, NUL-terminated; NULL when out of memory),
 * and back: 0, or -1 with the line at fault in err. */
char *hyd_fmu_resource_text(const hyd_fmu_desc *d);
int hyd_fmu_resource_parse(hyd_fmu_desc *d, const char *text, char *err, size_t n);

/* The resource file's name inside resources/. */
#define HYD_FMU_RESOURCE "hydfmu.txt"

#endif
