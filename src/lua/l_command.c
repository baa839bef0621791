/* l_command.c: the command (or reference) of a run as the solver's hyd_input: a
 * C signal, handed to the driver as it is (it evaluates it and finds its
 * breakpoints itself), or a Lua function, called through a protected call; and
 * hyd.signal.fn(f, { breakpoints =, max_step = }), a function with the
 * breakpoints and the step cap its author declares (a hyd.Fn userdata). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"

#define HYD_FN_MT "hyd.Fn"

/* A hyd.Fn: its function is user value 1. */
typedef struct fn_box {
    int open;              /* 0 once closed: the function is dropped */
    double max_step;       /* 0: the driver's default (the output interval) */
    size_t n;
    double breaks[];       /* sorted */
} fn_box;

/* An error is kept and reported after the solver has returned, never thrown
 * through CVODE. Only the thread that owns c->L may call it. */
static int cmd_eval_function(void *ctx, double t, double *v)
{
    cmd_ctx *c = ctx;
    lua_State *L = c->L;
    int ok;
    if (hyd_interrupted()) return -1;   /* stopping: the binding reports it */
    lua_pushcfunction(L, hydL_run_traceback);
    lua_rawgeti(L, LUA_REGISTRYINDEX, c->fn);
    lua_pushnumber(L, t);
    ok = lua_pcall(L, 1, 1, -3) == LUA_OK;
    if (ok && lua_type(L, -1) == LUA_TNUMBER && isfinite(lua_tonumber(L, -1))) {
        *v = c->scale * (double)lua_tonumber(L, -1);
        lua_pop(L, 2);
        return 0;
    }
    if (ok)
        snprintf(c->err, sizeof c->err, "%s function returned %s at t = %.9g s, "
                 "expected a finite number", c->what, luaL_typename(L, -1), t);
    else
        snprintf(c->err, sizeof c->err, "%s function failed at t = %.9g s: %s", c->what, t,
                 lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)");
    lua_pop(L, 2);
    return -1;
}

void hydL_cmd_read(lua_State *L, int idx, const char *what, cmd_ctx *c, hyd_input *in)
{
    fn_box *f = NULL;
    idx = lua_absindex(L, idx);
    memset(c, 0, sizeof *c);
    memset(in, 0, sizeof *in);
    c->L = L;
    c->fn = LUA_NOREF;
    c->what = what;
    c->idx = idx;
    c->scale = 1.0;
    if (lua_isfunction(L, idx) || (f = luaL_testudata(L, idx, HYD_FN_MT)) != NULL) {
        in->fn = cmd_eval_function;
        in->ctx = c;
        if (f && !f->open)
            luaL_error(L, "bad %s: hyd.Fn is closed", what);
        if (f) {
            in->breaks = f->breaks;     /* the box stays on the stack, at idx */
            in->nbreaks = f->n;
            in->max_step = f->max_step;
        }
        return;
    }
    if (lua_type(L, idx) != LUA_TNUMBER && !luaL_testudata(L, idx, HYD_SIGNAL_MT))
        luaL_error(L, "bad %s: expected a signal, number or function, got %s", what,
                   luaL_typename(L, idx));
    in->sig = c->sig = hydL_signal_take(L, idx, what);
}

void hydL_cmd_scale(lua_State *L, cmd_ctx *c, hyd_input *in, double k)
{
    if (k == 1.0) return;
    c->scale = k;                        /* a function's values */
    if (c->sig) {                        /* a signal's: times the same factor */
        hyd_signal *ks = hyd_signal_const(k);
        hyd_signal *s = ks ? hyd_signal_mul(ks, c->sig) : NULL;
        hyd_signal_release(ks);
        hyd_signal_release(c->sig);
        in->sig = c->sig = s;
        if (!s) luaL_error(L, "not enough memory");
    }
}

void hydL_cmd_ref(lua_State *L, cmd_ctx *c)
{
    if (c->sig || c->fn != LUA_NOREF) return;
    if (lua_isfunction(L, c->idx)) lua_pushvalue(L, c->idx);
    else lua_getiuservalue(L, c->idx, 1);
    c->fn = luaL_ref(L, LUA_REGISTRYINDEX);
}

void hydL_cmd_unref(lua_State *L, cmd_ctx *c)
{
    if (c->fn == LUA_NOREF) return;
    luaL_unref(L, LUA_REGISTRYINDEX, c->fn);
    c->fn = LUA_NOREF;
}

/* --- hyd.signal.fn ------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* hyd.signal.fn(f [, { breakpoints = { t, ... }, max_step = s }]): f itself
 * without options; with them a hyd.Fn, which simulate stops at each declared
 * breakpoint for (as at a signal's) and steps at most max_step through
 * (default: the run's output_dt; see README). */
static int fn_new(lua_State *L)
{
    static const char *const keys[] = { "breakpoints", "max_step", NULL };
    fn_box *f;
    size_t n = 0, i;
    double max_step = 0;
    if (!lua_isfunction(L, 1))
        return luaL_error(L, "hyd.signal.fn: expected a function(t) returning a number, got %s",
                          luaL_typename(L, 1));
    if (lua_isnoneornil(L, 2)) {
        lua_settop(L, 1);
        return 1;
    }
    if (!lua_istable(L, 2))
        return luaL_error(L, "hyd.signal.fn: options must be a table { breakpoints =, "
                          "max_step = }, got %s", luaL_typename(L, 2));
    lua_settop(L, 2);
    hydL_opts_check_keys(L, 2, "hyd.signal.fn", keys);
    hydL_opts_num(L, 2, "hyd.signal.fn", "max_step", 0, &max_step);
    switch (lua_getfield(L, 2, "breakpoints")) {
    case LUA_TNIL: break;
    case LUA_TTABLE: n = (size_t)luaL_len(L, 3); break;
    default:
        return luaL_error(L, "hyd.signal.fn: breakpoints must be an array of times, got %s",
                          luaL_typename(L, 3));
    }
    f = lua_newuserdatauv(L, sizeof *f + n * sizeof f->breaks[0], 1);
    f->open = 0;
    f->max_step = max_step;
    f->n = 0;
    for (i = 0; i < n; i++) {
        int ok = lua_rawgeti(L, 3, (lua_Integer)i + 1) == LUA_TNUMBER;
        double t = (double)lua_tonumber(L, -1);
        if (!ok || !isfinite(t))
            return luaL_error(L, "hyd.signal.fn: breakpoints[%d] must be a finite number, got %s",
                              (int)i + 1, ok ? lua_tostring(L, -1) : luaL_typename(L, -1));
        lua_pop(L, 1);
        f->breaks[f->n++] = t;
    }
    qsort(f->breaks, f->n, sizeof f->breaks[0], cmp_double);
    luaL_setmetatable(L, HYD_FN_MT);
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1);
    f->open = 1;
    return 1;
}

static fn_box *fn_check(lua_State *L)
{
    fn_box *f = luaL_checkudata(L, 1, HYD_FN_MT);
    if (!f->open) luaL_error(L, "hyd.Fn: the function is closed");
    return f;
}

/* fn:close(), __gc, __close: drops the function (idempotent); nothing else is held. */
static int fn_close(lua_State *L)
{
    fn_box *f = luaL_checkudata(L, 1, HYD_FN_MT);
    if (f->open) {
        f->open = 0;
        lua_pushnil(L);
        lua_setiuservalue(L, 1, 1);
    }
    return 0;
}

/* fn(t) calls the function, as the bare function would be called. */
static int fn_call(lua_State *L)
{
    fn_check(L);
    lua_getiuservalue(L, 1, 1);
    lua_replace(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

/* fn:breakpoints() -> the declared breakpoints, sorted. */
static int fn_breakpoints(lua_State *L)
{
    fn_box *f = fn_check(L);
    size_t i;
    lua_createtable(L, (int)f->n, 0);
    for (i = 0; i < f->n; i++) {
        lua_pushnumber(L, f->breaks[i]);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

/* fn:max_step() -> the declared cap, or nil (the run's output_dt). */
static int fn_max_step(lua_State *L)
{
    fn_box *f = fn_check(L);
    if (f->max_step > 0) lua_pushnumber(L, f->max_step);
    else lua_pushnil(L);
    return 1;
}

static int fn_tostring(lua_State *L)
{
    fn_box *f = luaL_checkudata(L, 1, HYD_FN_MT);
    if (!f->open)
        lua_pushliteral(L, "hyd.Fn (closed)");
    else if (f->max_step > 0)
        lua_pushfstring(L, "hyd.Fn (%d breakpoints, max_step = %f s)", (int)f->n,
                        (lua_Number)f->max_step);
    else
        lua_pushfstring(L, "hyd.Fn (%d breakpoints)", (int)f->n);
    return 1;
}

int hydL_fn_open(lua_State *L)
{
    static const luaL_Reg methods[] = {
        { "breakpoints", fn_breakpoints }, { "max_step", fn_max_step }, { "close", fn_close },
        { NULL, NULL }
    };
    static const luaL_Reg metamethods[] = {
        { "__call", fn_call }, { "__tostring", fn_tostring }, { "__gc", fn_close },
        { "__close", fn_close }, { NULL, NULL }
    };
    luaL_newmetatable(L, HYD_FN_MT);
    luaL_setfuncs(L, metamethods, 0);
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
    lua_getfield(L, -1, "signal");
    lua_pushcfunction(L, fn_new);
    lua_setfield(L, -2, "fn");
    lua_pop(L, 1);
    return 0;
}
