/* l_options.c: the run options that sys:simulate and hyd.sweep share (t_end,
 * output_dt, the solver table), read and checked in one place, and the checks
 * every option table uses (unknown keys, positive numbers, counts). The one
 * checker of option keys: C tables here, Lua's through core.option_error
 * (lua/hyd/options.lua), both with "did you mean" (suggest.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../model/numtext.h"
#include "suggest.h"

static const char *const solver_keys[] = { "method", "rtol", "atol", "max_steps",
    "max_events", "h0", "hmax", "max_order", "dt", "pair", "linear_solver", NULL };
/* CVODE's options, which the fixed-step RK4 has no use for. */
static const char *const cvode_only[] = { "rtol", "atol", "h0", "hmax", "max_order", NULL };
/* solver.atol's keys: the state names of the table of states (states.c),
 * NULL-terminated as hydL_opts_check_keys walks them. */
static void state_keys(const char *keys[HYD_NSTATE + 1])
{
    int i;
    for (i = 0; i < HYD_NSTATE; i++) keys[i] = hyd_states[i].name;
    keys[HYD_NSTATE] = NULL;
}

/* A list longer than this shows its LIST_NEAREST names nearest the key: the
 * atol keys and the parameter paths run to well over a hundred. */
#define LIST_MAX 24
#define LIST_NEAREST 6

/* Adds the LIST_NEAREST names of keys nearest to name (by edit distance, ties in
 * the list's order) to b, comma-separated. */
static void add_nearest(luaL_Buffer *b, const char *name, const char *const *keys, size_t n)
{
    size_t pick[LIST_NEAREST], dist[LIST_NEAREST], np = 0, i, j;
    for (i = 0; i < n; i++) {
        size_t d = name ? hyd_edit_distance(name, keys[i]) : (size_t)-1;
        if (np == LIST_NEAREST && d >= dist[np - 1]) continue;
        if (np < LIST_NEAREST) np++;
        for (j = np - 1; j > 0 && dist[j - 1] > d; j--) {   /* insert, keeping ties in order */
            pick[j] = pick[j - 1];
            dist[j] = dist[j - 1];
        }
        pick[j] = i;
        dist[j] = d;
    }
    for (i = 0; i < np; i++) {
        if (i) luaL_addstring(b, ", ");
        luaL_addstring(b, keys[pick[i]]);
    }
}

const char *hydL_opts_push_unknown_see(lua_State *L, int key, const char *what, const char *noun,
                                       const char *const *keys, size_t n, const char *see)
{
    int top = lua_gettop(L);
    const char *near = NULL, *k, *name = NULL;
    key = lua_absindex(L, key);
    if (lua_type(L, key) == LUA_TSTRING) near = hyd_suggest(name = lua_tostring(L, key), keys, n);
    k = luaL_tolstring(L, key, NULL);
    if (near) {
        lua_pushfstring(L, "%s: unknown %s '%s'; did you mean %s?", what, noun, k, near);
    } else {
        luaL_Buffer b;
        size_t i;
        luaL_buffinit(L, &b);
        if (n <= LIST_MAX) {
            for (i = 0; i < n; i++) {
                if (i) luaL_addstring(&b, ", ");
                luaL_addstring(&b, keys[i]);
            }
        } else {
            add_nearest(&b, name, keys, n);
            lua_pushfstring(L, " and %d more%s%s", (int)(n - LIST_NEAREST), see ? "; see " : "",
                            see ? see : "");
            luaL_addvalue(&b);
        }
        luaL_pushresult(&b);
        lua_pushfstring(L, "%s: unknown %s '%s' (expected one of %s)", what, noun, k,
                        lua_tostring(L, -1));
    }
    lua_replace(L, top + 1);
    lua_settop(L, top + 1);
    return lua_tostring(L, -1);
}

const char *hydL_opts_push_unknown(lua_State *L, int key, const char *what, const char *noun,
                              const char *const *keys, size_t n)
{
    return hydL_opts_push_unknown_see(L, key, what, noun, keys, n, NULL);
}

/* The first key of table t that is not a string in keys[0..n), pushed; 0 (and
 * nothing pushed) when every key is known. */
static int opts_find_unknown(lua_State *L, int t, const char *const *keys, size_t n)
{
    t = lua_absindex(L, t);
    lua_pushnil(L);
    while (lua_next(L, t)) {
        size_t i;
        int known = 0;
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING)
            for (i = 0; i < n && !known; i++) known = strcmp(lua_tostring(L, -1), keys[i]) == 0;
        if (!known) return 1;
    }
    return 0;
}

/* Raises on a key of table t not in keys (LuaFileSystem's checkfieldnames). */
static void check_keys_see(lua_State *L, int t, const char *what, const char *const *keys,
                           const char *see)
{
    size_t n = 0;
    while (keys[n]) n++;
    if (opts_find_unknown(L, t, keys, n)) {
        hydL_opts_push_unknown_see(L, -1, what, "option", keys, n, see);
        lua_error(L);
    }
}

void hydL_opts_check_keys(lua_State *L, int t, const char *what, const char *const *keys)
{
    check_keys_see(L, t, what, keys, NULL);
}

/* The names a Lua caller allows, from the table at idx: a list of strings (in its
 * order), or a set { name = true, ... } (sorted). A NULL-terminated array in a new
 * userdata on the stack; the strings are the table's. */
static int name_cmp(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static const char **opts_names(lua_State *L, int idx, size_t *n)
{
    size_t len = lua_rawlen(L, idx), cap = len, i;
    const char **names;
    idx = lua_absindex(L, idx);
    if (len == 0) {
        lua_pushnil(L);
        while (lua_next(L, idx)) { cap++; lua_pop(L, 1); }
    }
    names = lua_newuserdatauv(L, (cap + 1) * sizeof *names, 0);
    *n = 0;
    if (len > 0) {
        for (i = 1; i <= len; i++) {
            if (lua_rawgeti(L, idx, (lua_Integer)i) == LUA_TSTRING) names[(*n)++] = lua_tostring(L, -1);
            lua_pop(L, 1);   /* the table keeps the string alive */
        }
    } else {
        lua_pushnil(L);
        while (lua_next(L, idx)) {
            if (lua_type(L, -2) == LUA_TSTRING && lua_toboolean(L, -1) && *n < cap)
                names[(*n)++] = lua_tostring(L, -2);
            lua_pop(L, 1);
        }
        qsort(names, *n, sizeof *names, name_cmp);
    }
    names[*n] = NULL;
    return names;
}

/* core.option_error(t, allowed, what [, noun]): the message for the first key of
 * t not allowed (a list or a set of names), as the C checker words it, or nil.
 * lua/hyd/options.lua raises it. */
static int options_error(lua_State *L)
{
    const char *what = luaL_checkstring(L, 3), *noun = luaL_optstring(L, 4, "option");
    const char **names;
    size_t n;
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TTABLE);
    names = opts_names(L, 2, &n);
    if (!opts_find_unknown(L, 1, names, n)) {
        lua_pushnil(L);
        return 1;
    }
    hydL_opts_push_unknown(L, -1, what, noun, names, n);
    return 1;
}

/* core.suggest(name, candidates): the candidate nearest to name (a list or a set
 * of names) if near enough for "did you mean" (suggest.h), else nil. */
static int options_suggest(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1), *near;
    const char **names;
    size_t n;
    luaL_checktype(L, 2, LUA_TTABLE);
    names = opts_names(L, 2, &n);
    near = hyd_suggest(name, names, n);
    if (near) lua_pushstring(L, near);
    else lua_pushnil(L);
    return 1;
}

int hydL_options_open(lua_State *L)
{
    lua_pushcfunction(L, options_error);
    lua_setfield(L, -2, "option_error");
    lua_pushcfunction(L, options_suggest);
    lua_setfield(L, -2, "suggest");
    return 0;
}

/* An optional finite number field of table t (any sign): 1 and *out, or 0 when
 * the field is absent. */
int hydL_opts_finite(lua_State *L, int t, const char *what, const char *key, double *out)
{
    int ty = lua_getfield(L, t, key);
    double v;
    if (ty == LUA_TNIL) { lua_pop(L, 1); return 0; }
    if (ty != LUA_TNUMBER)
        luaL_error(L, "%s: %s must be a number, got %s", what, key, luaL_typename(L, -1));
    v = (double)lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v)) luaL_error(L, "%s: %s must be a finite number, got %f", what, key, (lua_Number)v);
    *out = v;
    return 1;
}

/* An optional number field of table t: positive (or >= 0 when zero_ok). */
int hydL_opts_num(lua_State *L, int t, const char *what, const char *key, int zero_ok,
             double *out)
{
    double v;
    if (lua_getfield(L, t, key) == LUA_TNUMBER && !isfinite(lua_tonumber(L, -1)))
        luaL_error(L, "%s: %s must be a finite number %s 0, got %f", what, key,
                   zero_ok ? ">=" : ">", (lua_Number)lua_tonumber(L, -1));
    lua_pop(L, 1);
    if (!hydL_opts_finite(L, t, what, key, &v)) return 0;
    if (v < 0 || (v == 0 && !zero_ok))
        luaL_error(L, "%s: %s must be a finite number %s 0, got %f", what, key,
                   zero_ok ? ">=" : ">", (lua_Number)v);
    *out = v;
    return 1;
}

/* An optional count: an integer in [1, 2^53], so the cast to long is exact. */
int hydL_opts_count(lua_State *L, int t, const char *what, const char *key, double *out)
{
    if (!hydL_opts_num(L, t, what, key, 0, out)) return 0;
    if (*out != floor(*out) || *out > 9007199254740992.0)
        luaL_error(L, "%s: %s must be an integer in [1, 2^53], got %f", what, key, (lua_Number)*out);
    return 1;
}

/* An optional string field of table t that must be one of names (NULL-terminated,
 * a C table's): its index into *out; else an error listing them, with the
 * nearest when a string is a small edit away ("did you mean", suggest.h). */
static void opts_choice(lua_State *L, int t, const char *what, const char *key,
                        const char *const *names, int *out)
{
    luaL_Buffer b;
    int i, n;
    const char *v;
    if (lua_getfield(L, t, key) == LUA_TNIL) { lua_pop(L, 1); return; }
    v = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    for (i = 0; names[i]; i++)
        if (v && strcmp(v, names[i]) == 0) { *out = i; lua_pop(L, 1); return; }
    n = i;
    luaL_buffinit(L, &b);
    for (i = 0; i < n; i++) {
        lua_pushfstring(L, "%s\"%s\"", i == 0 ? "" : i + 1 == n ? " or " : ", ", names[i]);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    {
        const char *list = lua_tostring(L, -1), *got = luaL_tolstring(L, -2, NULL);
        const char *near = v ? hyd_suggest(v, names, (size_t)n) : NULL;
        if (near) luaL_error(L, "%s: %s must be %s, got %s; did you mean %s?", what, key, list, got, near);
        luaL_error(L, "%s: %s must be %s, got %s", what, key, list, got);
    }
}

static void read_solver(lua_State *L, int t, const char *run_what, hyd_sim_opts *o)
{
    char what[64], atol_what[80];
    double v;
    int ty;
    snprintf(what, sizeof what, "%s: solver", run_what);
    snprintf(atol_what, sizeof atol_what, "%s: solver.atol", run_what);
    hydL_opts_check_keys(L, t, what, solver_keys);
    opts_choice(L, t, what, "method", hyd_method_names, &o->method);
    if (o->method == HYD_METHOD_ERK) {
        opts_choice(L, t, what, "pair", hyd_erk_pair_names, &o->pair);
        if (lua_getfield(L, t, "max_order") != LUA_TNIL)
            luaL_error(L, "%s: max_order is not used by method \"erk\" (its pair sets the "
                       "order: pair = \"bs3\" or \"dp5\")", what);
        lua_pop(L, 1);
    } else if (lua_getfield(L, t, "pair") != LUA_TNIL) {
        luaL_error(L, "%s: pair is used only by method \"erk\"", what);
    } else {
        lua_pop(L, 1);
    }
    /* CVODE's Newton iteration: the RK methods solve no linear systems */
    if (o->method == HYD_METHOD_BDF || o->method == HYD_METHOD_ADAMS)
        opts_choice(L, t, what, "linear_solver", hyd_linsol_names, &o->linsol);
    else if (lua_getfield(L, t, "linear_solver") != LUA_TNIL)
        luaL_error(L, "%s: linear_solver is used only by methods \"bdf\" and \"adams\" (method "
                   "\"%s\" solves no linear systems)", what, hyd_method_names[o->method]);
    else
        lua_pop(L, 1);
    if (o->method == HYD_METHOD_RK4) {
        int i;
        for (i = 0; cvode_only[i]; i++) {
            if (lua_getfield(L, t, cvode_only[i]) != LUA_TNIL)
                luaL_error(L, "%s: %s is not used by method \"rk4\" (a fixed step: set dt)",
                           what, cvode_only[i]);
            lua_pop(L, 1);
        }
        o->dt = o->t_end < 1e-4 ? o->t_end : 1e-4;     /* ACSL-like default */
        hydL_opts_num(L, t, what, "dt", 0, &o->dt);
        if (o->dt > o->t_end)
            luaL_error(L, "%s: dt must be <= t_end (%f), got %f", what, (lua_Number)o->t_end,
                       (lua_Number)o->dt);
        if (o->t_end / o->dt > 1e9)
            luaL_error(L, "%s: t_end / dt = %f steps is more than 1e9", what,
                       (lua_Number)(o->t_end / o->dt));
        /* the default budget covers the grid (the user's max_steps, read below, wins) */
        if (o->max_steps < (long)(o->t_end / o->dt) + 1000)
            o->max_steps = (long)(o->t_end / o->dt) + 1000;
    } else if (lua_getfield(L, t, "dt") != LUA_TNIL) {
        luaL_error(L, "%s: dt is used only by method \"rk4\" (the others choose their steps)", what);
    } else {
        lua_pop(L, 1);
    }
    if (hydL_opts_num(L, t, what, "rtol", 0, &o->rtol)) hyd_sim_atol_for(o->rtol, o->atol);
    ty = lua_getfield(L, t, "atol");
    if (ty == LUA_TNUMBER) {
        int i;
        hydL_opts_num(L, t, what, "atol", 0, &v);
        for (i = 0; i < HYD_NSTATE; i++) o->atol[i] = v;
    } else if (ty == LUA_TTABLE) {
        int i, at = lua_gettop(L);
        const char *keys[HYD_NSTATE + 1];
        state_keys(keys);
        check_keys_see(L, at, atol_what, keys, "hyd.states");
        for (i = 0; i < HYD_NSTATE; i++) hydL_opts_num(L, at, atol_what, hyd_states[i].name, 0, &o->atol[i]);
    } else if (ty != LUA_TNIL) {
        luaL_error(L, "%s: atol must be a number or a table of per-state values, got %s",
                   what, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    if (hydL_opts_count(L, t, what, "max_steps", &v)) o->max_steps = (long)v;
    if (hydL_opts_count(L, t, what, "max_events", &v)) o->max_events = (long)v;
    if (hydL_opts_num(L, t, what, "max_order", 0, &v)) {
        int maxo = o->method == HYD_METHOD_ADAMS ? 12 : 5;
        if (v != floor(v) || v > maxo)
            luaL_error(L, "%s: max_order must be an integer in [1, %d], got %f", what, maxo, (lua_Number)v);
        o->max_order = (int)v;
    }
    hydL_opts_num(L, t, what, "h0", 0, &o->h0);
    hydL_opts_num(L, t, what, "hmax", 0, &o->hmax);
}

/* t_end (default 1 s), output_dt (default t_end / 1000) and the solver table of an
 * options table, with what ("simulate", "hyd.sweep") naming the caller in errors. */
void hydL_opts_read_run(lua_State *L, int t, const char *what, hyd_sim_opts *o)
{
    hyd_sim_defaults(o);
    hydL_opts_num(L, t, what, "t_end", 0, &o->t_end);
    o->output_dt = o->t_end / 1000.0;
    hydL_opts_num(L, t, what, "output_dt", 0, &o->output_dt);
    if (o->output_dt > o->t_end)
        luaL_error(L, "%s: output_dt must be <= t_end (%f), got %f", what,
                   (lua_Number)o->t_end, (lua_Number)o->output_dt);
    if (!(o->output_dt > 0)) {   /* t_end / 1000 underflowed (t_end = 5e-324) */
        char te[HYD_NUMTEXT_SIZE];
        hyd_numtext(te, o->t_end);
        luaL_error(L, "%s: t_end = %s s is too short to sample: its output_dt (t_end / 1000) "
                   "is 0; expected t_end >= 1e-300 s, or an output_dt > 0", what, te);
    }
    if (!(o->t_end / o->output_dt <= 1e8)) {   /* also when the quotient overflows */
        char te[HYD_NUMTEXT_SIZE], dt[HYD_NUMTEXT_SIZE];
        hyd_numtext(te, o->t_end);
        hyd_numtext(dt, o->output_dt);
        luaL_error(L, "%s: t_end = %s s with output_dt = %s s is more than 1e8 samples; "
                   "expected output_dt >= t_end / 1e8", what, te, dt);
    }
    if (lua_getfield(L, t, "solver") == LUA_TTABLE) read_solver(L, lua_gettop(L), what, o);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "%s: solver must be a table, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
}
