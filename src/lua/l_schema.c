/* l_schema.c: the parameter schema (src/model/schema.h) at the Lua edge: reading
 * a parameter table into hyd_params through it, the messages of the validator
 * with the values as Lua shows them, and hyd.core.schema(), the table that
 * lua/hyd/params.lua, units.lua and tools.lua build on. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../model/schema.h"
#include "../model/axes.h"

/* Pushes t[section][key], or nil; never raises (a section that is no table has no
 * fields). A dotted key "sub.leaf" is t[section][sub][leaf] (a sub-table, such
 * as piping.supply). Returns the value's type. */
static int push_field(lua_State *L, int t, const char *section, const char *key)
{
    const char *dot = strchr(key, '.');
    t = lua_absindex(L, t);
    if (lua_getfield(L, t, section) != LUA_TTABLE) {
        lua_pop(L, 1);
        lua_pushnil(L);
        return LUA_TNIL;
    }
    if (dot) {
        lua_pushlstring(L, key, (size_t)(dot - key));
        if (lua_gettable(L, -2) != LUA_TTABLE) {
            lua_pop(L, 2);
            lua_pushnil(L);
            return LUA_TNIL;
        }
        lua_remove(L, -2);
        key = dot + 1;
    }
    lua_getfield(L, -1, key);
    lua_remove(L, -2);
    return lua_type(L, -1);
}

/* 1 when f is a field of a sub-table (a dotted key) that t leaves out. */
static int sub_absent(lua_State *L, int t, const hyd_param_field *f)
{
    const char *dot = strchr(f->key, '.');
    int absent;
    if (!dot) return 0;
    if (lua_getfield(L, t, f->section) != LUA_TTABLE) {
        lua_pop(L, 1);
        return 0;                         /* the section's own problem */
    }
    lua_pushlstring(L, f->key, (size_t)(dot - f->key));
    absent = lua_gettable(L, -2) == LUA_TNIL;
    lua_pop(L, 2);
    return absent;
}

/* Pushes the value at idx as hyd.params shows values: strings quoted, NaN as
 * "nan" whatever its sign bit, everything else as tostring. Returns it. */
static const char *show_value(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) == LUA_TSTRING) return lua_pushfstring(L, "\"%s\"", lua_tostring(L, idx));
    if (lua_type(L, idx) == LUA_TNUMBER && isnan(lua_tonumber(L, idx))) {
        lua_pushliteral(L, "nan");
        return lua_tostring(L, -1);
    }
    return luaL_tolstring(L, idx, NULL);
}

/* Pushes the value at path `what` of table t, dotted names and [i] indices
 * ("valve.lap.pa", "valve.flow_curve[3][2]"), nil where it leads nowhere; 0
 * (nothing pushed) unless its first name is a table of t. Never raises. */
static int push_path(lua_State *L, int t, const char *what)
{
    char name[64];
    const char *s = what;
    size_t n = strcspn(s, ".[");
    if (n == 0 || n >= sizeof name || strchr(what, ' ')) return 0;
    memcpy(name, s, n);
    name[n] = 0;
    if (lua_getfield(L, t, name) != LUA_TTABLE) { lua_pop(L, 1); return 0; }
    for (s += n; *s; ) {
        if (*s == '.') {
            n = strcspn(s + 1, ".[");
            if (n == 0 || n >= sizeof name) break;
            memcpy(name, s + 1, n);
            name[n] = 0;
            s += n + 1;
            if (lua_type(L, -1) == LUA_TTABLE) lua_getfield(L, -1, name); else lua_pushnil(L);
        } else if (*s == '[') {
            char *end;
            long i = strtol(s + 1, &end, 10);
            if (*end != ']') break;
            s = end + 1;
            if (lua_type(L, -1) == LUA_TTABLE) lua_rawgeti(L, -1, i); else lua_pushnil(L);
        } else {
            break;
        }
        lua_remove(L, -2);
    }
    return 1;
}

/* Pushes how the message shows `what` of table t: a field path or a section
 * shows the table's own value (2, not 2.0, for an integer); an expression of
 * fields shows v as a Lua float. Returns it. */
static const char *show_path(lua_State *L, int t, const char *what, double v)
{
    const hyd_param_field *f = what ? hyd_param_find_path(what) : NULL;
    const char *s;
    if (f) {
        push_field(L, t, f->section, f->key);
    } else if (what && push_path(L, t, what)) {
        /* inside a table field: valve.lap.pa, valve.flow_curve[2][1] */
    } else if (what && !strchr(what, '.') && !strchr(what, ' ') && what[0]) {
        lua_getfield(L, t, what);
    } else {
        lua_pushnumber(L, v);
    }
    s = show_value(L, -1);
    lua_remove(L, -2);
    return s;
}

/* Pushes the message for pb about table t. */
static const char *push_problem(lua_State *L, int t, const hyd_param_problem *pb)
{
    char buf[1024];
    const char *lhs = pb->lhs;
    char path[128];
    if (!lhs && pb->field) {
        snprintf(path, sizeof path, "%s.%s", pb->field->section, pb->field->key);
        lhs = path;
    }
    show_path(L, t, lhs, pb->lhs_value);
    show_path(L, t, pb->rhs, pb->rhs_value);
    hyd_param_problem_format(pb, lua_tostring(L, -2), lua_tostring(L, -1), buf, sizeof buf);
    lua_pop(L, 2);
    return lua_pushstring(L, buf);
}

/* A problem with the table field f's value: kind VALUE, naming lhs (a path
 * under f, built in pb->text) or f itself; returns -1. */
static int table_problem(hyd_param_problem *pb, const hyd_param_field *f, const char *lhs,
                         const char *expect)
{
    memset(pb, 0, sizeof *pb);
    pb->kind = HYD_PROBLEM_VALUE;
    pb->field = f;
    if (lhs) {
        snprintf(pb->text, sizeof pb->text, "%s", lhs);
        pb->lhs = pb->text;
        pb->expect = expect;
    } else {
        pb->expect = hyd_param_rule_text(f, pb->text, sizeof pb->text);
    }
    return -1;
}

/* valve.lap (HYD_STORE_LAP): { pa =, pb =, at =, bt = }, numbers, no other key;
 * the range is hyd_params_check's. */
static int read_lap(lua_State *L, int idx, hyd_params *p, const hyd_param_field *f,
                    hyd_param_problem *pb)
{
    const char *const *keys = hyd_lap_keys;
    double *lap = (double *)((char *)p + f->off);
    char path[96];
    int e;
    if (!lua_istable(L, idx)) return table_problem(pb, f, NULL, NULL);
    for (e = 0; e < HYD_NEDGE; e++) {
        int ty = lua_getfield(L, idx, keys[e]);
        lap[e] = lua_tonumber(L, -1);
        lua_pop(L, 1);
        if (ty != LUA_TNUMBER) {
            snprintf(path, sizeof path, "%s.%s.%s", f->section, f->key, keys[e]);
            return table_problem(pb, f, path, "a number in (-1, 1) (+ overlap, - underlap, fraction of full opening)");
        }
    }
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
        int known = 0;
        for (e = 0; k && e < HYD_NEDGE; e++) known |= strcmp(k, keys[e]) == 0;
        lua_pop(L, 1);
        if (!known) {
            lua_pop(L, 1);
            if (!k) return table_problem(pb, f, NULL, NULL);
            snprintf(path, sizeof path, "%s.%s.%s", f->section, f->key, k);
            return table_problem(pb, f, path, "only the edges pa, pb, at, bt as keys");
        }
    }
    p->lap_given = 1;
    return 0;
}

/* valve.flow_curve (HYD_STORE_CURVE): an array of 2 to HYD_CURVE_MAX points
 * { opening, fraction }; their order is hyd_params_check's. */
static int read_curve(lua_State *L, int idx, hyd_params *p, const hyd_param_field *f,
                      hyd_param_problem *pb)
{
    hyd_curve *c = (hyd_curve *)((char *)p + f->off);
    char path[96];
    lua_Integer i, n;
    if (!lua_istable(L, idx)) return table_problem(pb, f, NULL, NULL);
    n = (lua_Integer)lua_rawlen(L, idx);
    if (n < 2 || n > HYD_CURVE_MAX) return table_problem(pb, f, NULL, NULL);
    for (i = 1; i <= n; i++) {
        int ok = lua_rawgeti(L, idx, i) == LUA_TTABLE && lua_rawlen(L, -1) == 2;
        if (ok) {
            ok = lua_rawgeti(L, -1, 1) == LUA_TNUMBER && lua_rawgeti(L, -2, 2) == LUA_TNUMBER;
            c->x[i - 1] = lua_tonumber(L, -2);
            c->q[i - 1] = lua_tonumber(L, -1);
            lua_pop(L, 2);
        }
        lua_pop(L, 1);
        if (!ok) {
            snprintf(path, sizeof path, "%s.%s[%d]", f->section, f->key, (int)i);
            return table_problem(pb, f, path, "a point { opening, fraction } of two numbers");
        }
    }
    c->n = (int)n;
    return 0;
}

/* Reads table t into p through the schema, in the schema's order: each field given
 * (or its alternative), of the right type, within its own rule. Returns 0, or -1
 * with the first problem in *pb (a missing alternative after every field's own
 * problem). Raises only for memory. */
static int params_read(lua_State *L, int t, hyd_params *p, hyd_param_problem *pb)
{
    size_t i;
    int alt_bad = 0;
    hyd_param_problem alt;
    t = lua_absindex(L, t);
    memset(p, 0, sizeof *p);
    memset(pb, 0, sizeof *pb);
    memset(&alt, 0, sizeof alt);
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        int ty = push_field(L, t, f->section, f->key);
        double v = 0;
        if (f->alt) {
            const hyd_param_field *g = hyd_param_find(f->section, f->alt);
            int other = push_field(L, t, f->section, f->alt) != LUA_TNIL;
            lua_pop(L, 1);
            /* one problem for the pair, named from its second member */
            if ((ty == LUA_TNIL) == !other && g < f && !alt_bad) {
                alt_bad = 1;
                alt.kind = HYD_PROBLEM_ALT;
                alt.field = f;
                alt.lhs = NULL;
                snprintf(alt.text, sizeof alt.text, "%s.%s", g->section, g->key);
                alt.rhs = alt.text;
            }
            if (ty == LUA_TNIL) { lua_pop(L, 1); continue; }
        }
        if (f->rule == HYD_RULE_ENUM) {
            int k = ty == LUA_TNIL ? 0 : ty == LUA_TSTRING ? hyd_param_choice(f, lua_tostring(L, -1)) : -1;
            lua_pop(L, 1);
            if (k < 0) {
                pb->kind = HYD_PROBLEM_VALUE;
                pb->field = f;
                pb->expect = hyd_param_rule_text(f, pb->text, sizeof pb->text);
                return -1;
            }
            hyd_param_store(p, f, k);
            continue;
        }
        if (ty == LUA_TNIL && sub_absent(L, t, f)) {   /* stays 0: none given */
            lua_pop(L, 1);
            continue;
        }
        if (f->store == HYD_STORE_LAP || f->store == HYD_STORE_CURVE) {   /* absent: none */
            int r = ty == LUA_TNIL ? 0 : f->store == HYD_STORE_LAP
                  ? read_lap(L, lua_gettop(L), p, f, pb) : read_curve(L, lua_gettop(L), p, f, pb);
            lua_pop(L, 1);
            if (r) return -1;
            continue;
        }
        if (ty == LUA_TNIL) {
            lua_pop(L, 1);
            pb->kind = HYD_PROBLEM_MISSING;
            pb->field = f;
            pb->unit = f->unit;
            return -1;
        }
        if (ty == LUA_TNUMBER) v = (double)lua_tonumber(L, -1);
        lua_pop(L, 1);
        if (ty != LUA_TNUMBER || !hyd_rule_ok(f->rule, v)) {
            pb->kind = HYD_PROBLEM_VALUE;
            pb->field = f;
            pb->lhs_value = v;
            pb->expect = hyd_param_rule_text(f, pb->text, sizeof pb->text);
            pb->unit = f->unit;
            return -1;
        }
        hyd_param_store(p, f, v);
    }
    if (alt_bad) {
        *pb = alt;
        pb->rhs = pb->text;   /* the copy's own storage */
        return -1;
    }
    return 0;
}

void hydL_read_params(lua_State *L, int t, hyd_params *p)
{
    hyd_param_problem pb;
    t = lua_absindex(L, t);
    if (params_read(L, t, p, &pb) != 0)
        luaL_error(L, "hyd.system: %s", push_problem(L, t, &pb));
}

int hydL_params_check(lua_State *L, int t, hyd_params *p)
{
    hyd_param_problem pb;
    t = lua_absindex(L, t);
    if (params_read(L, t, p, &pb) == 0 && hyd_params_check(p, &pb) == 0) return 0;
    push_problem(L, t, &pb);
    return -1;
}

/* core.check_params(t) -> nil, or the message naming the first bad field. */
static int schema_check(lua_State *L)
{
    hyd_params p;
    luaL_checktype(L, 1, LUA_TTABLE);
    if (hydL_params_check(L, 1, &p) == 0) lua_pushnil(L);
    return 1;
}


/* core.schema() -> { params = { {section, key, ...}, ... }, sections = {...},
 * cross_rules = {...}, derived = { {name, unit, listing, meaning}, ... } }, a
 * fresh table each call. */
static int schema_table(lua_State *L)
{
    size_t i, ns = 0;
    int k;
    char buf[96];
    lua_createtable(L, 0, 4);
    lua_createtable(L, (int)hyd_param_nfields, 0);
    lua_createtable(L, 8, 0);                        /* sections, in order */
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        lua_createtable(L, 0, 16);
        hydL_setstr(L, "section", f->section);
        hydL_setstr(L, "key", f->key);
        lua_pushfstring(L, "%s.%s", f->section, f->key);
        lua_setfield(L, -2, "path");
        hydL_setstr(L, "cfield", f->cfield);
        lua_pushinteger(L, (lua_Integer)f->off);
        lua_setfield(L, -2, "offset");
        hydL_setstr(L, "unit", f->unit);
        hydL_setstr(L, "si_unit", f->si_unit);
        lua_pushnumber(L, f->si_factor);
        lua_setfield(L, -2, "si_factor");
        hydL_setstr(L, "si_per", f->si_per);
        hydL_setstr(L, "listing", f->listing);
        hydL_setstr(L, "meaning", f->meaning);
        hydL_setstr(L, "rule", hyd_rule_name(f->rule));
        hydL_setstr(L, "rule_text", hyd_param_rule_text(f, buf, sizeof buf));
        hydL_setstr(L, "alt", f->alt);
        /* one supply for every axis (axes.h): its sections sit at a set's top level */
        lua_pushboolean(L, hyd_axes_shared_section(f->section));
        lua_setfield(L, -2, "shared");
        lua_pushboolean(L, f->alt != NULL || f->choices != NULL || strchr(f->key, '.') != NULL
                        || f->store == HYD_STORE_CURVE);
        lua_setfield(L, -2, "optional");
        if (f->choices) {
            lua_newtable(L);
            for (k = 0; f->choices[k]; k++) {
                lua_pushstring(L, f->choices[k]);
                lua_rawseti(L, -2, k + 1);
            }
            lua_setfield(L, -2, "choices");
            hydL_setstr(L, "default", f->choices[0]);
        }
        lua_rawseti(L, -3, (lua_Integer)i + 1);
        if (i == 0 || strcmp(f->section, hyd_param_fields[i - 1].section) != 0) {
            lua_pushstring(L, f->section);
            lua_rawseti(L, -2, (lua_Integer)++ns);
        }
    }
    lua_setfield(L, -3, "sections");
    lua_setfield(L, -2, "params");
    lua_newtable(L);
    for (k = 0; hyd_param_cross_rules[k]; k++) {
        lua_pushstring(L, hyd_param_cross_rules[k]);
        lua_rawseti(L, -2, k + 1);
    }
    lua_setfield(L, -2, "cross_rules");
    lua_createtable(L, (int)hyd_derived_nfields, 0);
    for (i = 0; i < hyd_derived_nfields; i++) {
        const hyd_derived_field *d = &hyd_derived_fields[i];
        lua_createtable(L, 0, 4);
        hydL_setstr(L, "name", d->name);
        hydL_setstr(L, "unit", d->unit);
        hydL_setstr(L, "listing", d->listing);
        hydL_setstr(L, "meaning", d->meaning);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    lua_setfield(L, -2, "derived");
    return 1;
}

/* core.schema_keys() -> sections, keys: row i's section and key (the rows of
 * core.schema(), in order), all that hyd.params needs to check a set's names:
 * the full rows are built only when asked for. */
static int schema_keys(lua_State *L)
{
    size_t i;
    lua_createtable(L, (int)hyd_param_nfields, 0);
    lua_createtable(L, (int)hyd_param_nfields, 0);
    for (i = 0; i < hyd_param_nfields; i++) {
        lua_pushstring(L, hyd_param_fields[i].section);
        lua_rawseti(L, -3, (lua_Integer)i + 1);
        lua_pushstring(L, hyd_param_fields[i].key);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 2;
}

/* Pushes a table field's value as the reader takes it, or nothing (0) when it
 * was not given. */
static int push_table_field(lua_State *L, const hyd_params *p, const hyd_param_field *f)
{
    const char *const *keys = hyd_lap_keys;
    int i;
    if (f->store == HYD_STORE_LAP) {
        const double *lap = (const double *)((const char *)p + f->off);
        if (!p->lap_given) return 0;
        lua_createtable(L, 0, HYD_NEDGE);
        for (i = 0; i < HYD_NEDGE; i++) hydL_setnum(L, keys[i], lap[i]);
        return 1;
    }
    {
        const hyd_curve *c = (const hyd_curve *)((const char *)p + f->off);
        if (c->n == 0) return 0;
        lua_createtable(L, c->n, 0);
        for (i = 0; i < c->n; i++) {
            lua_createtable(L, 2, 0);
            lua_pushnumber(L, c->x[i]);
            lua_rawseti(L, -2, 1);
            lua_pushnumber(L, c->q[i]);
            lua_rawseti(L, -2, 2);
            lua_rawseti(L, -2, i + 1);
        }
        return 1;
    }
}

void hydL_params_push(lua_State *L, const hyd_params *p)
{
    size_t i;
    lua_newtable(L);
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        const char *key = f->key, *dot = strchr(key, '.');
        if (hyd_param_sub_absent(p, f)) continue;   /* a sub-table left out */
        if (lua_getfield(L, -1, f->section) != LUA_TTABLE) {
            lua_pop(L, 1);
            lua_newtable(L);
            lua_pushvalue(L, -1);
            lua_setfield(L, -3, f->section);
        }
        if (dot) {   /* section.sub.leaf */
            lua_pushlstring(L, key, (size_t)(dot - key));
            if (lua_rawget(L, -2) != LUA_TTABLE) {
                lua_pop(L, 1);
                lua_newtable(L);
                lua_pushlstring(L, key, (size_t)(dot - key));
                lua_pushvalue(L, -2);
                lua_rawset(L, -4);
            }
            lua_remove(L, -2);
            key = dot + 1;
        }
        if (f->store == HYD_STORE_LAP || f->store == HYD_STORE_CURVE) {
            if (!push_table_field(L, p, f)) { lua_pop(L, 1); continue; }   /* not given */
        } else if (f->rule == HYD_RULE_ENUM)
            lua_pushstring(L, f->choices[(int)hyd_param_load(p, f)]);
        else
            lua_pushnumber(L, hyd_param_load(p, f));
        lua_setfield(L, -2, key);
        lua_pop(L, 1);
    }
}

void hydL_derived_push(lua_State *L, const hyd_derived *d)
{
    size_t i;
    lua_createtable(L, 0, (int)hyd_derived_nfields + 1);
    for (i = 0; i < hyd_derived_nfields; i++) {
        lua_pushnumber(L, *(const double *)((const char *)d + hyd_derived_fields[i].off));
        lua_setfield(L, -2, hyd_derived_fields[i].name);
    }
}

int hydL_schema_open(lua_State *L)
{
    lua_pushcfunction(L, schema_table);
    lua_setfield(L, -2, "schema");
    lua_pushcfunction(L, schema_keys);
    lua_setfield(L, -2, "schema_keys");
    lua_pushcfunction(L, schema_check);
    lua_setfield(L, -2, "check_params");
    return 0;
}
