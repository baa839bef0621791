/* schema.h: the one table of the parameters (section, key, where the value lands
 * in hyd_params, unit, SI unit and factor, listing name, meaning, rule), the
 * cross-field rules, and the table of the quantities INITIAL derives. The C
 * reader (src/lua/l_schema.c), the validator (hyd_params_check, validate.c), hyd.params,
 * hyd.describe, the SI conversion (lua/hyd/units.lua) and the test of
 * docs/MODEL.md all read these tables; nothing else lists the fields. Plain C99. */
#ifndef HYD_SCHEMA_H
#define HYD_SCHEMA_H

#include <stddef.h>

#include "params.h"

/* A field's own rule. */
enum hyd_rule {
    HYD_RULE_ANY,     /* finite */
    HYD_RULE_POS,     /* finite and > 0 */
    HYD_RULE_NONNEG,  /* finite and >= 0 */
    HYD_RULE_FRAC,    /* in [0, 1) */
    HYD_RULE_GAMMA,   /* in (1, 2] */
    HYD_RULE_ANGLE,   /* in [-90, 90] (degrees above horizontal) */
    HYD_RULE_ORDER,   /* 1 or 2 (valve.order) */
    HYD_RULE_SEGMENTS,/* an integer in [1, HYD_LINE_NMAX] (piping.<line>.segments) */
    HYD_RULE_ENUM,    /* one of the names in choices (stored as its index, an int) */
    /* Table values (read by the binding, checked by hyd_params_check): */
    HYD_RULE_LAP,     /* { pa =, pb =, at =, bt = }, each in (-1, 1) (valve.lap) */
    HYD_RULE_CURVE    /* { {x, q}, ... } from {0, 0}, x increasing, q not decreasing;
                         absent = none (valve.flow_curve) */
};

/* How a given value lands in hyd_params. */
enum hyd_store {
    HYD_STORE_DOUBLE,   /* as is, a double at off */
    HYD_STORE_INV_2PI,  /* 1/(2 pi v) at off: a bandwidth f given for a time constant */
    HYD_STORE_INT,      /* the index of the choice, an int at off */
    HYD_STORE_LAP,      /* HYD_RULE_LAP: double[HYD_NEDGE] at off, and lap_given */
    HYD_STORE_CURVE     /* HYD_RULE_CURVE: a hyd_curve at off */
};

typedef struct hyd_param_field {
    const char *section, *key;
    const char *cfield;    /* the hyd_params member (off is its offset) */
    size_t off;
    int store;             /* enum hyd_store */
    const char *unit;      /* in the listing's inch-lbf-second units; "-" = none */
    const char *si_unit;
    double si_factor;      /* SI per unit; times the value of si_per when that is set */
    const char *si_per;    /* NULL, or the field (section.key) of the set whose value
                              scales the factor (the set's own gallon) */
    const char *listing;   /* the listing's name, "-" when it has none */
    const char *meaning;
    int rule;              /* enum hyd_rule */
    const char *alt;       /* NULL, or the key (same section) of the alternative: a set
                              gives exactly one of the two */
    const char *const *choices;  /* HYD_RULE_ENUM: NULL-terminated names; when the
                                    field is absent the first one applies */
} hyd_param_field;

extern const hyd_param_field hyd_param_fields[];

/* valve.lap's keys, by edge (HYD_EDGE_*): "pa", "pb", "at", "bt". */
extern const char *const hyd_lap_keys[HYD_NEDGE];
extern const size_t hyd_param_nfields;

/* The field section.key (or the dotted path "section.key"), or NULL. */
const hyd_param_field *hyd_param_find(const char *section, const char *key);
const hyd_param_field *hyd_param_find_path(const char *path);

/* The rule in words ("a finite number > 0", "\"listing\" or \"inelastic\"") into
 * buf; returns buf. rule_ok: v satisfies a numeric rule (false for ENUM and the
 * table rules). */
const char *hyd_param_rule_text(const hyd_param_field *f, char *buf, size_t n);
const char *hyd_rule_name(int rule);   /* "pos", "nonneg", ..., "enum" */
int hyd_rule_ok(int rule, double v);

/* Stores a numeric value v of field f into p (HYD_STORE_DOUBLE / INV_2PI), or
 * reads it back (the inverse of the store). For ENUM fields: the index. Table
 * fields (HYD_STORE_LAP, HYD_STORE_CURVE) are not numbers: no-op, and 0. */
void hyd_param_store(hyd_params *p, const hyd_param_field *f, double v);
double hyd_param_load(const hyd_params *p, const hyd_param_field *f);
/* A dotted key ("supply.length") is a field of the sub-table section.supply,
 * which a set gives whole or leaves out (then all its fields are 0). 1 when f
 * is such a field and its sub-table is left out. */
int hyd_param_sub_absent(const hyd_params *p, const hyd_param_field *f);
/* The index of name among f's choices, or -1. */
int hyd_param_choice(const hyd_param_field *f, const char *name);

/* What is wrong with a parameter set, for a message
 *   "<lhs> = <value>: expected <expect>[ <rhs> = <value>]<note>[ (<unit>)]"
 * (kind VALUE), "missing parameter <lhs> (<meaning>, <unit>)" (MISSING) or
 * "<lhs> = <v>, <rhs> = <v>: expected exactly one of them" (ALT). lhs and rhs
 * are field paths or expressions of them; lhs NULL stands for field's path. */
enum hyd_problem_kind { HYD_PROBLEM_VALUE, HYD_PROBLEM_MISSING, HYD_PROBLEM_ALT };
typedef struct hyd_param_problem {
    int kind;
    const hyd_param_field *field;  /* the field blamed, or NULL (a derived quantity) */
    const char *lhs;
    double lhs_value;
    const char *expect;
    const char *rhs;               /* NULL: no bound shown */
    double rhs_value;
    const char *note;              /* appended as is, or NULL */
    const char *unit;              /* appended in parentheses, or NULL */
    char text[96];                 /* storage for an expect built at run time */
} hyd_param_problem;

/* The message for pb into buf (size n). lv and rv show lhs_value and rhs_value
 * (the binding passes the values as Lua shows them); NULL formats the double
 * as the shortest decimal that reads back (hyd_numtext). */
void hyd_param_problem_format(const hyd_param_problem *pb, const char *lv, const char *rv,
                              char *buf, size_t n);

/* The cross-field rules in words, NULL-terminated, in the order they are checked
 * (for docs, hyd.params.cross_rules and messages). */
extern const char *const hyd_param_cross_rules[];

/* validate.c: checks every numeric field's rule, then the cross-field rules,
 * then that what INITIAL derives is usable. Returns 0, or -1 with the first
 * problem in *pb. */
int hyd_params_check(const hyd_params *p, hyd_param_problem *pb);

/* The quantities INITIAL derives (hyd_derived), for sys:derived() and the docs. */
typedef struct hyd_derived_field {
    const char *name;
    size_t off;            /* offsetof(hyd_derived, ...) */
    const char *unit;
    const char *listing;   /* the listing's line */
    const char *meaning;
} hyd_derived_field;

extern const hyd_derived_field hyd_derived_fields[];
extern const size_t hyd_derived_nfields;

#endif
