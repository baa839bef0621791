/* describe.c: an FMU's description (describe.h): its variables from the C
 * tables, its GUID, and the resource file that carries it to the binary. */
#include "describe.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../model/columns.h"
#include "../model/numtext.h"
#include "../model/schema.h"

const char *const hyd_fmu_input_names[HYD_FMU_NIN] = { "ycmd", "load_force" };

static const char *const input_units[HYD_FMU_NIN] = { "-", "lbf" };
static const char *const input_meanings[HYD_FMU_NIN] = {
    "servovalve command, fraction of full opening (held over each step)",
    "external force on the rod, + along +x (a motor: load torque, lbf in; held over each step)",
};

static const char *const kind_names[] = { "input", "output", "parameter" };

/* The stored column named name (HYD_COL_*), or -1. */
static int stored_column(const char *name)
{
    int c = hyd_column_find(name);
    return c >= 0 && hyd_columns[c].src < HYD_NCOL ? hyd_columns[c].src : -1;
}

static const hyd_column *column_of(int col)
{
    int c;
    for (c = 0; c < HYD_NCOLUMN; c++)
        if (hyd_columns[c].src == col) return &hyd_columns[c];
    return NULL;
}

static int find_var(const hyd_fmu_desc *d, const char *name)
{
    size_t i;
    for (i = 0; i < d->nvar; i++)
        if (strcmp(d->var[i].name, name) == 0) return 1;
    return 0;
}

/* The axes' names, for a message: "aileron, elevator". */
static const char *axis_list(const hyd_fmu_desc *d, char *buf, size_t n)
{
    int k;
    buf[0] = '\0';
    for (k = 0; k < d->naxes; k++)
        snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", k ? ", " : "", d->axis[k]);
    return buf;
}

/* A set with axes: the axis that name's prefix "<axis>." names (*rest: after its
 * dot), -1 when it has no dot, -2 (the message in err, of kind and full, the
 * whole name) when the prefix names none. */
static int axis_prefix(const hyd_fmu_desc *d, const char *kind, const char *full,
                       const char *name, const char **rest, char *err, size_t n)
{
    const char *dot = strchr(name, '.');
    char list[HYD_AXES_MAX * HYD_AXIS_NAME_MAX];
    int k;
    *rest = name;
    if (!dot) return -1;
    for (k = 0; k < d->naxes; k++)
        if (strlen(d->axis[k]) == (size_t)(dot - name) && strncmp(d->axis[k], name, (size_t)(dot - name)) == 0) {
            *rest = dot + 1;
            return k;
        }
    snprintf(err, n, "%s '%s': no axis '%.*s' (the set's axes: %s)", kind, full, (int)(dot - name),
             name, axis_list(d, list, sizeof list));
    return -2;
}

/* An input: axis k's (-1: without axes) named base. 0, or -1 with the reason. */
static int input_var(hyd_fmu_desc *d, hyd_fmu_var *v, int k, const char *name, const char *base,
                     char *err, size_t n)
{
    int i;
    for (i = 0; i < HYD_FMU_NIN && strcmp(hyd_fmu_input_names[i], base) != 0; i++) {}
    if (i == HYD_FMU_NIN || (d->naxes && k < 0)) {
        if (d->naxes)
            snprintf(err, n, "input '%s': expected '<axis>.ycmd' or '<axis>.load_force' (one of "
                     "each per axis, e.g. '%s.ycmd')", name, d->axis[0]);
        else
            snprintf(err, n, "input '%s': expected \"ycmd\" or \"load_force\"", name);
        return -1;
    }
    v->index = i;
    v->name = d->naxes ? name : hyd_fmu_input_names[i];
    v->unit = input_units[i];
    v->meaning = input_meanings[i];
    return 0;
}

/* An output: column base of axis k (-1: a shared or total one, or without axes). */
static int output_var(hyd_fmu_desc *d, hyd_fmu_var *v, int k, const char *name, const char *base,
                      char *err, size_t n)
{
    const hyd_column *c;
    int col = stored_column(base);
    if (col < 0 || col == HYD_COL_T) {
        snprintf(err, n, "output '%s': expected a column of a run (hyd.columns; not t, "
                 "the importer's time, nor an SI or closed-loop column)", name);
        return -1;
    }
    c = column_of(col);
    if (d->naxes && k >= 0 && c->scope == HYD_SCOPE_SHARED) {
        snprintf(err, n, "output '%s': %s is the supply's, shared by the axes: expected '%s'",
                 name, c->name, c->name);
        return -1;
    }
    if (d->naxes && k < 0 && c->scope == HYD_SCOPE_AXIS) {
        snprintf(err, n, "output '%s': a column of each axis: expected '<axis>.%s' (e.g. '%s.%s')",
                 name, c->name, d->axis[0], c->name);
        return -1;
    }
    v->index = col;
    v->name = d->naxes ? name : c->name;
    v->unit = c->unit;
    v->meaning = c->meaning;
    return 0;
}

/* Adds the variable kind/name: 0, or -1 with the reason in err. */
static int add_var(hyd_fmu_desc *d, int kind, const char *name, char *err, size_t n)
{
    hyd_fmu_var *v;
    const char *base = name;
    int k = -1;
    if (d->nvar == HYD_FMU_MAXVAR) {
        snprintf(err, n, "more than %d variables", HYD_FMU_MAXVAR);
        return -1;
    }
    if (find_var(d, name)) {
        snprintf(err, n, "%s '%s' given twice (or as an input and an output)", kind_names[kind], name);
        return -1;
    }
    if (strlen(name) >= HYD_FMU_PATH_MAX) {
        snprintf(err, n, "%s '%.40s...': longer than %d characters", kind_names[kind], name,
                 HYD_FMU_PATH_MAX - 1);
        return -1;
    }
    v = &d->var[d->nvar];
    v->kind = kind;
    v->vr = (unsigned)d->nvar + 1;
    if (d->naxes) {   /* the name kept (and the axis's prefix read) */
        snprintf(d->paths[d->nvar], sizeof d->paths[0], "%s", name);
        name = d->paths[d->nvar];
        if (kind == HYD_FMU_PARAM && strncmp(name, "axes.", 5) == 0) {
            k = axis_prefix(d, kind_names[kind], name, name + 5, &base, err, n);
            if (k == -1) {
                snprintf(err, n, "parameter '%s': expected axes.<axis>.<section>.<key>", name);
                return -1;
            }
        } else if (kind != HYD_FMU_PARAM) {
            k = axis_prefix(d, kind_names[kind], name, name, &base, err, n);
        }
        if (k == -2) return -1;
    }
    v->axis = d->naxes ? k : 0;
    if (kind == HYD_FMU_INPUT) {
        if (input_var(d, v, k, name, base, err, n)) return -1;
    } else if (kind == HYD_FMU_OUTPUT) {
        if (output_var(d, v, k, name, base, err, n)) return -1;
    } else {
        const hyd_param_field *f = hyd_param_find_path(base);
        if (!f) {
            snprintf(err, n, "parameter '%s': expected a field of the schema (%s, "
                     "hyd.params.schema)", name,
                     d->naxes ? "axes.<axis>.section.key for a section of each axis, section.key "
                     "for the supply's" : "section.key");
            return -1;
        }
        if (d->naxes && (k >= 0) != !hyd_axes_shared_section(f->section)) {
            snprintf(err, n, k >= 0 ? "parameter '%s': %s is a section the axes share: "
                     "expected '%s.%s'" : "parameter '%s': %s is a section of each axis: expected "
                     "'axes.<axis>.%s.%s'", name, f->section, f->section, f->key);
            return -1;
        }
        if (f->store == HYD_STORE_LAP || f->store == HYD_STORE_CURVE) {
            snprintf(err, n, "parameter '%s': a table, not a real", name);
            return -1;
        }
        if (f->store == HYD_STORE_INT || f->rule == HYD_RULE_ORDER) {
            snprintf(err, n, "parameter '%s': a choice that changes the system's states "
                     "cannot be an FMU parameter (set it in the exported set)", name);
            return -1;
        }
        v->index = (int)(f - hyd_param_fields);
        if (!d->naxes) snprintf(d->paths[d->nvar], sizeof d->paths[0], "%s.%s", f->section, f->key);
        v->name = d->paths[d->nvar];
        v->unit = f->unit;
        v->meaning = f->meaning;
    }
    d->nvar++;
    return 0;
}

static int add_list(hyd_fmu_desc *d, int kind, const char *const *names, char *err, size_t n)
{
    for (; names && *names; names++)
        if (add_var(d, kind, *names, err, n)) return -1;
    return 0;
}

/* FNV-1a, 64 bits, from a given basis. */
static unsigned long long fnv(const char *s, unsigned long long h)
{
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 1099511628211ULL;
    }
    return h;
}

int hyd_fmu_desc_make(hyd_fmu_desc *d, const char *name, int naxes, const hyd_params *p,
                      const char *const *axis_names, double rtol,
                      const char *const *inputs, const char *const *outputs,
                      const char *const *params, char *err, size_t n)
{
    char *text;
    unsigned long long a, b;
    int k;
    memset(d, 0, sizeof *d);
    if (naxes < 0 || naxes > HYD_AXES_MAX) {
        snprintf(err, n, "%d axes: expected 0 (a set without axes) to %d", naxes, HYD_AXES_MAX);
        return -1;
    }
    for (k = 0; k < naxes; k++) {   /* hyd_model_init_axes checked them; the lengths again */
        if (strlen(axis_names[k]) >= sizeof d->axis[0]) {
            snprintf(err, n, "axis name '%s': longer than %d characters", axis_names[k],
                     HYD_AXIS_NAME_MAX - 1);
            return -1;
        }
        strcpy(d->axis[k], axis_names[k]);
    }
    d->naxes = naxes;
    if (strlen(name) >= sizeof d->name) {
        snprintf(err, n, "name '%s': longer than %d characters", name, HYD_FMU_NAME_MAX - 1);
        return -1;
    }
    strcpy(d->name, name);
    /* the resource holds one number per field: a table field would be lost */
    for (k = 0; k < (naxes ? naxes : 1); k++) {
        if (p[k].lap_given || p[k].curve.n) {
            snprintf(err, n, "%s%s%s is a table, which an FMU does not carry yet (give "
                     "valve.deadband, no valve.flow_curve)", naxes ? "axes." : "",
                     naxes ? d->axis[k] : "", p[k].lap_given ? (naxes ? ".valve.lap" : "valve.lap")
                     : (naxes ? ".valve.flow_curve" : "valve.flow_curve"));
            return -1;
        }
        d->p[k] = p[k];
    }
    d->rtol = rtol;
    if (add_list(d, HYD_FMU_INPUT, inputs, err, n) || add_list(d, HYD_FMU_OUTPUT, outputs, err, n)
        || add_list(d, HYD_FMU_PARAM, params, err, n))
        return -1;
    /* the GUID: a digest of the resource (with no GUID yet) */
    text = hyd_fmu_resource_text(d);
    if (!text) {
        snprintf(err, n, "out of memory");
        return -1;
    }
    a = fnv(text, 14695981039346656037ULL);
    b = fnv(text, a ^ 0x9e3779b97f4a7c15ULL);
    free(text);
    snprintf(d->guid, sizeof d->guid, "{%08lx-%04lx-%04lx-%04lx-%012llx}",
             (unsigned long)(a >> 32), (unsigned long)((a >> 16) & 0xffff),
             (unsigned long)(0x4000 | (a & 0x0fff)), (unsigned long)(0x8000 | ((b >> 48) & 0x3fff)),
             b & 0xffffffffffffULL);
    return 0;
}

const hyd_fmu_var *hyd_fmu_var_of(const hyd_fmu_desc *d, unsigned vr)
{
    return vr >= 1 && vr <= d->nvar ? &d->var[vr - 1] : NULL;
}

/* --- the resource file ------------------------------------------------------
 *   hydfmu 1
 *   name <modelIdentifier>
 *   guid <GUID>
 *   rtol <number>
 *   param <section.key> <number>     every field of the set (not the alternative
 *                                    forms, such as valve.bandwidth_hz for tau)
 *   var <input|output|parameter> <name>     value reference = its position
 * A set with axes: "axis <name>" lines (in order) before the parameters, which are
 * then the shared sections' fields once as above and each axis's own fields as
 * "param axes.<name>.<section.key> <number>". A set without axes: no axis lines
 * (the file is what it was before axes). 
 * Numbers as the shortest decimal that reads back (numtext.c). */

typedef struct buf { char *s; size_t len, cap; int oom; } buf;

static void put(buf *b, const char *fmt, const char *s1, const char *s2)
{
    size_t need = strlen(fmt) + strlen(s1) + (s2 ? strlen(s2) : 0) + 1;
    if (b->oom) return;
    if (b->len + need > b->cap) {
        size_t cap = 2 * (b->len + need);
        char *q = realloc(b->s, cap);
        if (!q) { b->oom = 1; return; }
        b->s = q;
        b->cap = cap;
    }
    b->len += (size_t)sprintf(b->s + b->len, fmt, s1, s2 ? s2 : "");
}

char *hyd_fmu_resource_text(const hyd_fmu_desc *d)
{
    buf b = { NULL, 0, 0, 0 };
    char num[HYD_NUMTEXT_SIZE], path[HYD_FMU_PATH_MAX];
    size_t i;
    int k;
    put(&b, "hydfmu 1\nname %s\n%s", d->name, "");
    if (d->guid[0]) put(&b, "guid %s\n%s", d->guid, "");
    hyd_numtext(num, d->rtol);
    put(&b, "rtol %s\n%s", num, "");
    for (k = 0; k < d->naxes; k++) put(&b, "axis %s\n%s", d->axis[k], "");
    for (k = 0; k < (d->naxes ? d->naxes : 1); k++)
        for (i = 0; i < hyd_param_nfields; i++) {
            const hyd_param_field *f = &hyd_param_fields[i];
            const int shared = hyd_axes_shared_section(f->section);
            if (f->store == HYD_STORE_INV_2PI) continue;   /* its alternative holds it */
            if (d->naxes && shared && k) continue;         /* axis 0's is every axis's */
            hyd_numtext(num, hyd_param_load(&d->p[k], f));
            if (d->naxes && !shared)
                snprintf(path, sizeof path, "axes.%s.%s.%s", d->axis[k], f->section, f->key);
            else
                snprintf(path, sizeof path, "%s.%s", f->section, f->key);
            put(&b, "param %s %s\n", path, num);
        }
    for (i = 0; i < d->nvar; i++) put(&b, "var %s %s\n", kind_names[d->var[i].kind], d->var[i].name);
    if (b.oom) { free(b.s); return NULL; }
    return b.s;
}

int hyd_fmu_resource_parse(hyd_fmu_desc *d, const char *text, char *err, size_t n)
{
    const char *line = text;
    int lineno = 0, version = 0;
    memset(d, 0, sizeof *d);
    while (*line) {
        char word[16], a[HYD_FMU_PATH_MAX], b[64], *end;
        const char *nl = strchr(line, '\n');
        size_t len = nl ? (size_t)(nl - line) : strlen(line);
        char l[256];
        int k;
        l[0] = '\0';
        lineno++;
        if (len >= sizeof l) goto bad;
        memcpy(l, line, len);
        l[len] = '\0';
        line += len + (nl != NULL);
        k = sscanf(l, "%15s %95s %63s", word, a, b);
        if (k <= 0) continue;
        if (strcmp(word, "hydfmu") == 0 && k == 2) {
            version = atoi(a);
            if (version != 1) goto bad;
        } else if (strcmp(word, "name") == 0 && k == 2 && strlen(a) < sizeof d->name) {
            strcpy(d->name, a);
        } else if (strcmp(word, "guid") == 0 && k == 2 && strlen(a) < sizeof d->guid) {
            strcpy(d->guid, a);
        } else if (strcmp(word, "rtol") == 0 && k == 2) {
            d->rtol = strtod(a, &end);
            if (*end || !(d->rtol > 0)) goto bad;
        } else if (strcmp(word, "axis") == 0 && k == 2 && d->naxes < HYD_AXES_MAX
                   && strlen(a) < sizeof d->axis[0] && d->nvar == 0) {
            strcpy(d->axis[d->naxes++], a);
        } else if (strcmp(word, "param") == 0 && k == 3) {
            const char *path = a;
            const int ax = d->naxes && strncmp(a, "axes.", 5) == 0
                           ? axis_prefix(d, "param", a, a + 5, &path, err, n) : -1;
            const hyd_param_field *f = hyd_param_find_path(path);
            double v = strtod(b, &end);
            if (!f || *end || ax == -2) goto bad;
            if (ax >= 0) {
                hyd_param_store(&d->p[ax], f, v);
            } else {   /* a shared field (or a set without axes): every axis's */
                int j;
                for (j = 0; j < (d->naxes ? d->naxes : 1); j++) hyd_param_store(&d->p[j], f, v);
            }
        } else if (strcmp(word, "var") == 0 && k == 3) {
            int kind;
            for (kind = 0; kind < 3 && strcmp(kind_names[kind], a) != 0; kind++) {}
            if (kind == 3 || add_var(d, kind, b, err, n)) goto bad;
        } else {
            goto bad;
        }
        continue;
bad:
        snprintf(err, n, "%s line %d: '%.60s' is not what an FMU of hydlua reads",
                 HYD_FMU_RESOURCE, lineno, l);
        return -1;
    }
    if (version != 1 || !d->name[0] || !d->guid[0] || !(d->rtol > 0)) {
        snprintf(err, n, "%s: no hydfmu 1, name, guid or rtol line", HYD_FMU_RESOURCE);
        return -1;
    }
    return 0;
}
