/* export.h: an FMU's files from its description (describe.h):
 * modelDescription.xml (FMI 2.0 co-simulation: the variables with causality,
 * variability, start values and units, the unit definitions with their SI base
 * units, the model structure, the GUID) and the FMU archive itself, a zip of
 * stored entries. The caller writes the bytes (the binding: through the one
 * atomic writer). Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_FMU_EXPORT_H
#define HYD_FMU_EXPORT_H

#include <stddef.h>

#include "describe.h"

/* modelDescription.xml's text (malloc'd; NULL when out of memory). generator
 * goes to generationTool ("hydlua 0.1.0"). */
char *hyd_fmu_model_description(const hyd_fmu_desc *d, const char *generator);

/* One file of an archive. */
typedef struct hyd_zip_entry {
    const char *name;          /* the path inside the archive, '/'-separated */
    const unsigned char *data;
    size_t size;
    int executable;            /* 1: mode 0755 (a shared object), else 0644 */
} hyd_zip_entry;

/* A zip archive of the n entries, stored (no compression: every unzip and FMI
 * importer reads it), into a malloc'd buffer *out of *len bytes. 0, or -1 when
 * out of memory or past the 4 GB of a zip without its 64-bit extension. */
int hyd_zip_build(const hyd_zip_entry *e, size_t n, unsigned char **out, size_t *len);

#endif
