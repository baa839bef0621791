/* l_optim.c: core.optimize(opts), the C half of hyd.optimize: checks the options,
 * runs src/sim/optim.c (NLopt) with the objective and the constraints as Lua
 * functions, each called through a protected call. A Lua error stops NLopt by
 * nlopt_force_stop (no longjmp crosses NLopt's frames); once NLopt has returned
 * and freed what it holds, the error is raised here, with the point it failed at.
 * lua/hyd/optimize.lua adds the parameter-path form on top. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"
#include "../model/numtext.h"
#include "../sim/optim.h"

static const char *const opt_keys[] = { "f", "x0", "lo", "hi", "method", "constraints",
    "max_evals", "xtol", "ftol", "ftol_abs", "step", "constraint_tol", NULL };

/* What the callbacks need: the state of this call, the stack slots of f and of
 * the constraints' array, and the first error (a registry ref to its message). */
typedef struct {
    lua_State *L;
    int f, cons, n;
    int err;                 /* LUA_NOREF until a callback fails */
    int failed_k;            /* -1: the objective failed, else the constraint */
} opt_ctx;

/* Reads the array of n numbers at field key of table t into out (n < 0: any
 * length, returned). Raises naming the field. */
static int read_vec(lua_State *L, int t, const char *key, double *out, int n, int required)
{
    int i, len;
    if (lua_getfield(L, t, key) == LUA_TNIL) {
        if (required) luaL_error(L, "hyd.optimize: %s is required (an array of numbers)", key);
        lua_pop(L, 1);
        return 0;
    }
    if (!lua_istable(L, -1))
        luaL_error(L, "hyd.optimize: %s must be an array of numbers, got %s", key,
                   luaL_typename(L, -1));
    len = (int)luaL_len(L, -1);
    if (n >= 0 && len != n)
        luaL_error(L, "hyd.optimize: %s has %d entries, x0 has %d", key, len, n);
    if (len < 1) luaL_error(L, "hyd.optimize: %s is empty", key);
    for (i = 0; i < len; i++) {
        int isnum;
        double v;
        lua_rawgeti(L, -1, i + 1);
        v = (double)lua_tonumberx(L, -1, &isnum);
        if (!isnum || !isfinite(v))
            luaL_error(L, "hyd.optimize: %s[%d] = %s: expected a finite number", key, i + 1,
                       luaL_tolstring(L, -1, NULL));
        if (out) out[i] = v;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return len;
}

/* v as the shortest text that reads back (numtext.c), pushed and returned: for
 * messages, 3 not 3.0. */
static const char *num(lua_State *L, double v)
{
    char buf[HYD_NUMTEXT_SIZE];
    hyd_numtext(buf, v);
    lua_pushstring(L, buf);
    return lua_tostring(L, -1);
}

/* Calls the function at stack slot fn (or cons[k]) with a fresh copy of x, through
 * a protected call with a traceback. On failure keeps the message and returns -1. */
static int call_lua(opt_ctx *c, int k, const double *x, double *value)
{
    lua_State *L = c->L;
    int base, isnum;
    lua_pushcfunction(L, hydL_run_traceback);
    base = lua_gettop(L);
    if (k < 0) lua_pushvalue(L, c->f);
    else lua_rawgeti(L, c->cons, k + 1);
    hydL_push_vec(L, x, c->n);
    if (lua_pcall(L, 1, 1, base) == LUA_OK) {
        *value = (double)lua_tonumberx(L, -1, &isnum);
        if (isnum) { lua_pop(L, 2); return 0; }
        lua_pushfstring(L, "returned %s, expected a number", luaL_typename(L, -1));
        lua_remove(L, -2);
    } else if (!lua_isstring(L, -1)) {
        lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, -1));
        lua_remove(L, -2);
    }
    c->err = luaL_ref(L, LUA_REGISTRYINDEX);   /* the message */
    c->failed_k = k;
    lua_pop(L, 1);                             /* the traceback handler */
    return -1;
}

static int objective_cb(void *ctx, const double *x, double *value)
{
    return call_lua(ctx, -1, x, value);
}

static int constraint_cb(void *ctx, int k, const double *x, double *value)
{
    return call_lua(ctx, k, x, value);
}

static const char *const method_names[] = { "neldermead", "bobyqa", "cobyla", NULL };

/* core.optimize{ f, x0, lo, hi, method = "neldermead", constraints = { g1, ... },
 * max_evals = 1000, xtol, ftol, ftol_abs, step, constraint_tol = 0 } -> { x, f,
 * evals, status = "ok" | "max_evals" | "failed", message, code }. Raises on bad
 * options before any evaluation, and with the error of f or a constraint (after
 * NLopt has returned) when one fails. */
static int optimize(lua_State *L)
{
    const char *what = "hyd.optimize";
    hyd_opt_problem p;
    hyd_opt_result r;
    opt_ctx c;
    double *x0, *lo, *hi, *step = NULL, v;
    int n, i, method = HYD_OPT_NELDERMEAD;

    luaL_checktype(L, 1, LUA_TTABLE);
    lua_settop(L, 1);
    hydL_opts_check_keys(L, 1, what, opt_keys);
    memset(&p, 0, sizeof p);
    if (lua_getfield(L, 1, "f") != LUA_TFUNCTION)          /* slot 2 */
        luaL_error(L, "%s: f must be a function(x) returning the objective, got %s", what,
                   luaL_typename(L, -1));
    n = read_vec(L, 1, "x0", NULL, -1, 1);
    x0 = lua_newuserdatauv(L, 4 * (size_t)n * sizeof *x0, 0);   /* slot 3, freed by the GC */
    lo = x0 + n; hi = lo + n;
    read_vec(L, 1, "x0", x0, n, 1);
    read_vec(L, 1, "lo", lo, n, 1);
    read_vec(L, 1, "hi", hi, n, 1);
    for (i = 0; i < n; i++) {
        if (!(lo[i] < hi[i]))
            luaL_error(L, "%s: lo[%d] = %s >= hi[%d] = %s: expected lo < hi", what, i + 1,
                       num(L, lo[i]), i + 1, num(L, hi[i]));
        if (!(x0[i] >= lo[i] && x0[i] <= hi[i]))
            luaL_error(L, "%s: x0[%d] = %s is outside [lo, hi] = [%s, %s]", what, i + 1,
                       num(L, x0[i]), num(L, lo[i]), num(L, hi[i]));
    }
    if (read_vec(L, 1, "step", hi + n, n, 0)) {
        step = hi + n;
        for (i = 0; i < n; i++)
            if (!(step[i] > 0))
                luaL_error(L, "%s: step[%d] = %s: expected > 0", what, i + 1, num(L, step[i]));
    }
    if (lua_getfield(L, 1, "method") != LUA_TNIL) {
        const char *m = lua_tostring(L, -1);
        for (method = 0; m && method_names[method]; method++)
            if (strcmp(m, method_names[method]) == 0) break;
        if (!m || !method_names[method])
            luaL_error(L, "%s: method = %s: expected \"neldermead\", \"bobyqa\" or \"cobyla\"",
                       what, luaL_tolstring(L, -1, NULL));
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 1, "constraints") != LUA_TNIL) {   /* slot 4 */
        if (!lua_istable(L, -1))
            luaL_error(L, "%s: constraints must be an array of functions(x) (feasible where "
                       "<= 0), got %s", what, luaL_typename(L, -1));
        p.ncons = (int)luaL_len(L, -1);
        for (i = 0; i < p.ncons; i++) {
            if (lua_rawgeti(L, -1, i + 1) != LUA_TFUNCTION)
                luaL_error(L, "%s: constraints[%d] must be a function(x), got %s", what, i + 1,
                           luaL_typename(L, -1));
            lua_pop(L, 1);
        }
        if (p.ncons > 0 && method != HYD_OPT_COBYLA)
            luaL_error(L, "%s: constraints need method = \"cobyla\" (got \"%s\")", what,
                       method_names[method]);
    }
    p.max_evals = 1000;
    if (hydL_opts_count(L, 1, what, "max_evals", &v)) {
        if (v < 1) luaL_error(L, "%s: max_evals must be >= 1, got %f", what, (lua_Number)v);
        p.max_evals = v > 1e9 ? 1000000000L : (long)v;
    }
    hydL_opts_num(L, 1, what, "xtol", 0, &p.xtol_rel);
    hydL_opts_num(L, 1, what, "ftol", 0, &p.ftol_rel);
    hydL_opts_num(L, 1, what, "ftol_abs", 0, &p.ftol_abs);
    hydL_opts_num(L, 1, what, "constraint_tol", 1, &p.cons_tol);
    if (p.xtol_rel == 0 && p.ftol_rel == 0 && p.ftol_abs == 0) p.xtol_rel = 1e-6;

    c.L = L; c.f = 2; c.cons = 4; c.n = n; c.err = LUA_NOREF; c.failed_k = -1;
    p.method = method; p.n = n; p.lo = lo; p.hi = hi; p.step = step;
    p.f = objective_cb; p.cons = constraint_cb; p.ctx = &c;
    hydL_interrupt_begin(L);
    hyd_optimize(&p, x0, &r);
    if (hydL_interrupt_end(L) && !r.failed)
        return luaL_error(L, "%s: interrupted", what);
    if (r.unavailable) return luaL_error(L, "%s: %s", what, r.msg);   /* no NLopt */
    if (r.failed) {
        char who[48];
        if (c.failed_k < 0) snprintf(who, sizeof who, "f");
        else snprintf(who, sizeof who, "constraints[%d]", c.failed_k + 1);
        lua_rawgeti(L, LUA_REGISTRYINDEX, c.err);
        luaL_unref(L, LUA_REGISTRYINDEX, c.err);
        return luaL_error(L, "%s: %s failed (evaluation %d): %s", what, who, (int)r.evals,
                          lua_tostring(L, -1));
    }
    lua_createtable(L, 0, 6);
    hydL_push_vec(L, x0, n);
    lua_setfield(L, -2, "x");
    hydL_setnum(L, "f", r.f);
    hydL_setint(L, "evals", r.evals);
    hydL_setstr(L, "status", r.ok ? (r.code == 5 ? "max_evals" : "ok") : "failed");
    hydL_setstr(L, "message", r.msg);
    hydL_setint(L, "code", r.code);
    return 1;
}

int hydL_optim_open(lua_State *L)
{
    int i;
    lua_pushcfunction(L, optimize);
    lua_setfield(L, -2, "optimize");
    lua_createtable(L, HYD_OPT_NMETHOD, 0);
    for (i = 0; i < HYD_OPT_NMETHOD; i++) {
        lua_pushstring(L, hyd_opt_method_names[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "optimize_methods");
    return 0;
}
