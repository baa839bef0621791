/* l_system.c: the hyd.System userdata: a validated parameter set turned into a
 * hyd_model, and sys:simulate{...}, which runs the solver driver into a hyd.Run.
 * The parameter table was validated field by field in lua/hyd/params.lua; the
 * reads here are the last guard and name the field when something is missing. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"
#include "../sim/simulate.h"
#include "../sim/linear.h"
#include "../model/trim.h"

typedef struct {
    hyd_model m;
    int open;
} system_box;

/* Where each field of the Lua parameter table lands in hyd_params. */
static const struct pfield {
    const char *section, *key;
    size_t off;
} pfields[] = {
    { "valve", "rated_flow", offsetof(hyd_params, servfl) },
    { "valve", "rated_dp", offsetof(hyd_params, servpr) },
    { "valve", "deadband", offsetof(hyd_params, dband) },
    { "valve", "laminar_dp", offsetof(hyd_params, laminar_dp) },
    { "accumulator", "volume", offsetof(hyd_params, volacc) },
    { "accumulator", "precharge", offsetof(hyd_params, pn2chg) },
    { "accumulator", "gamma", offsetof(hyd_params, gamm) },
    { "piping", "k_supply", offsetof(hyd_params, kqsup) },
    { "piping", "k_return", offsetof(hyd_params, kqret) },
    { "piping", "k_cap", offsetof(hyd_params, kqcap) },
    { "piping", "k_rod", offsetof(hyd_params, kqrod) },
    { "supply", "pressure", offsetof(hyd_params, poilcg) },
    { "supply", "return_pressure", offsetof(hyd_params, pret) },
    { "fluid", "bulk_modulus", offsetof(hyd_params, bulk) },
    { "actuator", "length", offsetof(hyd_params, cystk) },
    { "actuator", "bore", offsetof(hyd_params, cydia) },
    { "actuator", "rod", offsetof(hyd_params, roddia) },
    { "actuator", "weight_piston", offsetof(hyd_params, wactr) },
    { "actuator", "weight_load", offsetof(hyd_params, wload) },
    { "actuator", "viscous", offsetof(hyd_params, kfv) },
    { "actuator", "stick_force", offsetof(hyd_params, fstk) },
    { "actuator", "coulomb", offsetof(hyd_params, fcol) },
    { "actuator", "leakage", offsetof(hyd_params, kqact) },
    { "actuator", "stroke_min", offsetof(hyd_params, all) },
    { "actuator", "stroke_max", offsetof(hyd_params, aul) },
    { "actuator", "x0", offsetof(hyd_params, ix) },
    { "limits", "p_min", offsetof(hyd_params, ll) },
    { "limits", "p_max", offsetof(hyd_params, ul) },
    { "constants", "atm", offsetof(hyd_params, atm) },
    { "constants", "g", offsetof(hyd_params, accg) },
    { "constants", "in3_per_gal", offsetof(hyd_params, inpgal) },
    { "constants", "in3s_per_gpm", offsetof(hyd_params, cnvrt) },
};

/* Pushes params[section][key] (nil when absent); raises if section is no table. */
static int pushfield(lua_State *L, int t, const char *section, const char *key)
{
    if (lua_getfield(L, t, section) != LUA_TTABLE)
        luaL_error(L, "hyd.system: parameter %s must be a table, got %s", section,
                   luaL_typename(L, -1));
    lua_getfield(L, -1, key);
    lua_remove(L, -2);
    return lua_type(L, -1);
}

static double getnum(lua_State *L, int t, const char *section, const char *key)
{
    double v;
    if (pushfield(L, t, section, key) != LUA_TNUMBER)
        luaL_error(L, "hyd.system: parameter %s.%s must be a number, got %s", section,
                   key, luaL_typename(L, -1));
    v = (double)lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v))
        luaL_error(L, "hyd.system: parameter %s.%s must be finite, got %f", section,
                   key, (lua_Number)v);
    return v;
}

static void read_params(lua_State *L, int t, hyd_params *p)
{
    size_t i;
    const char *stop;
    memset(p, 0, sizeof *p);
    for (i = 0; i < sizeof pfields / sizeof pfields[0]; i++)
        *(double *)((char *)p + pfields[i].off) = getnum(L, t, pfields[i].section, pfields[i].key);
    /* The listing gives TAU; Table I gives the bandwidth: tau = 1/(2 pi f). */
    if (pushfield(L, t, "valve", "tau") == LUA_TNUMBER) {
        p->tau = (double)lua_tonumber(L, -1);
        lua_pop(L, 1);
    } else {
        lua_pop(L, 1);
        p->tau = 1.0 / (2.0 * 3.14159265358979323846 * getnum(L, t, "valve", "bandwidth_hz"));
    }
    pushfield(L, t, "actuator", "end_stop");
    stop = lua_tostring(L, -1);
    if (!stop || strcmp(stop, "listing") == 0) p->end_stop = HYD_STOP_LISTING;
    else if (strcmp(stop, "inelastic") == 0) p->end_stop = HYD_STOP_INELASTIC;
    else luaL_error(L, "hyd.system: parameter actuator.end_stop must be \"listing\" or "
                    "\"inelastic\", got %s", stop);
    lua_pop(L, 1);
}

static system_box *system_check(lua_State *L, int idx)
{
    system_box *b = luaL_checkudata(L, idx, HYD_SYSTEM_MT);
    if (!b->open) luaL_error(L, "hyd.System: attempt to use a closed system");
    return b;
}

/* core.system(params): params already validated by lua/hyd/params.lua. The table
 * is kept in the user value so sys:params() can give it back. */
static int system_new(lua_State *L)
{
    system_box *b;
    hyd_params p;
    char err[256];
    luaL_checktype(L, 1, LUA_TTABLE);
    read_params(L, 1, &p);
    b = lua_newuserdatauv(L, sizeof *b, 1);
    b->open = 0;
    luaL_setmetatable(L, HYD_SYSTEM_MT);
    if (hyd_model_init(&b->m, &p, err, sizeof err) != 0)
        return luaL_error(L, "hyd.system: %s", err);
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1);
    b->open = 1;
    return 1;
}

/* --- simulate ---------------------------------------------------------- */

typedef struct {
    lua_State *L;
    hyd_signal *sig;       /* the command, when it is a signal */
    int fn;                /* registry ref of a Lua function command */
    char err[1024];
} cmd_ctx;

static int eval_signal(void *ctx, double t, double ts, double *v)
{
    *v = hyd_signal_eval_seg(((cmd_ctx *)ctx)->sig, t, ts);
    return 0;
}

/* A Lua function command, called through a protected call: an error is kept and
 * reported after the solver has returned, never thrown through CVODE. */
static int eval_function(void *ctx, double t, double ts, double *v)
{
    cmd_ctx *c = ctx;
    lua_State *L = c->L;
    int ok;
    (void)ts;
    lua_pushcfunction(L, run_traceback);
    lua_rawgeti(L, LUA_REGISTRYINDEX, c->fn);
    lua_pushnumber(L, t);
    ok = lua_pcall(L, 1, 1, -3) == LUA_OK;
    if (ok && lua_type(L, -1) == LUA_TNUMBER && isfinite(lua_tonumber(L, -1))) {
        *v = (double)lua_tonumber(L, -1);
        lua_pop(L, 2);
        return 0;
    }
    if (ok)
        snprintf(c->err, sizeof c->err, "command function returned %s at t = %.9g s, "
                 "expected a finite number", luaL_typename(L, -1), t);
    else
        snprintf(c->err, sizeof c->err, "command function failed at t = %.9g s: %s", t,
                 lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)");
    lua_pop(L, 2);
    return -1;
}

static const char *const sim_keys[] = { "command", "t_end", "output_dt", "solver", NULL };
static const char *const solver_keys[] = { "method", "rtol", "atol", "max_steps",
    "max_events", "h0", "hmax", "max_order", "dt", NULL };
/* CVODE's options, which the fixed-step RK4 has no use for. */
static const char *const cvode_only[] = { "rtol", "atol", "h0", "hmax", "max_order", NULL };
static const char *const state_names[HYD_NSTATE] = { "yv", "x", "xdot", "pcap", "prod", "delvol" };

/* Raises on a key of table t not in keys (LuaFileSystem's checkfieldnames). */
static void check_keys(lua_State *L, int t, const char *what, const char *const *keys)
{
    lua_pushnil(L);
    while (lua_next(L, t)) {
        int i, known = 0;
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING)
            for (i = 0; keys[i]; i++)
                if (strcmp(lua_tostring(L, -1), keys[i]) == 0) known = 1;
        if (!known) {
            luaL_Buffer b;
            luaL_buffinit(L, &b);
            for (i = 0; keys[i]; i++) {
                if (i) luaL_addstring(&b, ", ");
                luaL_addstring(&b, keys[i]);
            }
            luaL_pushresult(&b);
            luaL_error(L, "%s: unknown option '%s' (expected one of %s)", what,
                       luaL_tolstring(L, -2, NULL), lua_tostring(L, -1));
        }
    }
}

/* An optional number field of table t: positive (or >= 0 when zero_ok). */
static int opt_num(lua_State *L, int t, const char *what, const char *key, int zero_ok,
                   double *out)
{
    int ty = lua_getfield(L, t, key);
    double v;
    if (ty == LUA_TNIL) { lua_pop(L, 1); return 0; }
    if (ty != LUA_TNUMBER)
        luaL_error(L, "%s: %s must be a number, got %s", what, key, luaL_typename(L, -1));
    v = (double)lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v) || v < 0 || (v == 0 && !zero_ok))
        luaL_error(L, "%s: %s must be a finite number %s 0, got %f", what, key,
                   zero_ok ? ">=" : ">", (lua_Number)v);
    *out = v;
    return 1;
}

static void read_solver(lua_State *L, int t, hyd_sim_opts *o)
{
    const char *what = "simulate: solver";
    double v;
    int ty;
    check_keys(L, t, what, solver_keys);
    lua_getfield(L, t, "method");
    if (!lua_isnil(L, -1)) {
        const char *m = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
        if (strcmp(m, "bdf") == 0) o->method = HYD_METHOD_BDF;
        else if (strcmp(m, "adams") == 0) o->method = HYD_METHOD_ADAMS;
        else if (strcmp(m, "rk4") == 0) o->method = HYD_METHOD_RK4;
        else luaL_error(L, "%s: method must be \"bdf\", \"adams\" or \"rk4\", got %s", what,
                        luaL_tolstring(L, -1, NULL));
    }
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
        opt_num(L, t, what, "dt", 0, &o->dt);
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
        luaL_error(L, "%s: dt is used only by method \"rk4\" (CVODE chooses its steps)", what);
    } else {
        lua_pop(L, 1);
    }
    if (opt_num(L, t, what, "rtol", 0, &o->rtol)) hyd_sim_atol_for(o->rtol, o->atol);
    ty = lua_getfield(L, t, "atol");
    if (ty == LUA_TNUMBER) {
        int i;
        opt_num(L, t, what, "atol", 0, &v);
        for (i = 0; i < HYD_NSTATE; i++) o->atol[i] = v;
    } else if (ty == LUA_TTABLE) {
        int i, at = lua_gettop(L);
        check_keys(L, at, "simulate: solver.atol", state_names);
        for (i = 0; i < HYD_NSTATE; i++) opt_num(L, at, "simulate: solver.atol", state_names[i], 0, &o->atol[i]);
    } else if (ty != LUA_TNIL) {
        luaL_error(L, "%s: atol must be a number or a table of per-state values, got %s",
                   what, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    if (opt_num(L, t, what, "max_steps", 0, &v)) o->max_steps = (long)v;
    if (opt_num(L, t, what, "max_events", 0, &v)) o->max_events = (long)v;
    if (opt_num(L, t, what, "max_order", 0, &v)) {
        int maxo = o->method == HYD_METHOD_ADAMS ? 12 : 5;
        if (v != floor(v) || v > maxo)
            luaL_error(L, "%s: max_order must be an integer in [1, %d], got %f", what, maxo, (lua_Number)v);
        o->max_order = (int)v;
    }
    opt_num(L, t, what, "h0", 0, &o->h0);
    opt_num(L, t, what, "hmax", 0, &o->hmax);
}

/* sys:simulate{ command = sig|number|function, t_end = 1, output_dt = 1e-3,
 * solver = { method = "bdf"|"adams", rtol, atol, max_steps, max_events, h0, hmax,
 * max_order } or { method = "rk4", dt = 1e-4, max_steps, max_events } }
 * Returns a hyd.Run. A solver failure does not raise: the run carries
 * status "failed", the message, and the rows computed before it. */
static int system_simulate(lua_State *L)
{
    system_box *b = system_check(L, 1);
    hyd_sim_opts o;
    cmd_ctx c;
    hyd_input in;
    run_box *run;
    double *breaks = NULL;
    size_t nb = 0;
    int ok;

    luaL_checktype(L, 2, LUA_TTABLE);
    check_keys(L, 2, "simulate", sim_keys);
    hyd_sim_defaults(&o);
    opt_num(L, 2, "simulate", "t_end", 0, &o.t_end);
    o.output_dt = o.t_end / 1000.0;
    opt_num(L, 2, "simulate", "output_dt", 0, &o.output_dt);
    if (o.output_dt > o.t_end)
        luaL_error(L, "simulate: output_dt must be <= t_end (%f), got %f",
                   (lua_Number)o.t_end, (lua_Number)o.output_dt);
    if (o.t_end / o.output_dt > 1e8)
        luaL_error(L, "simulate: t_end / output_dt = %f samples is more than 1e8",
                   (lua_Number)(o.t_end / o.output_dt));
    if (lua_getfield(L, 2, "solver") == LUA_TTABLE) read_solver(L, lua_gettop(L), &o);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "simulate: solver must be a table, got %s", luaL_typename(L, -1));
    lua_pop(L, 1);

    memset(&c, 0, sizeof c);
    c.L = L;
    c.fn = LUA_NOREF;
    lua_getfield(L, 2, "command");
    if (lua_isfunction(L, -1)) {
        in.eval = eval_function;
    } else {
        if (lua_isnil(L, -1)) luaL_error(L, "simulate: command is required (a signal, number or function)");
        c.sig = signal_take(L, -1, "command");
        in.eval = eval_signal;
    }
    in.ctx = &c;

    /* The run exists (closed) before anything is allocated: an error from here on
     * is collected by its __gc. The signal is parked in its user value. */
    run = run_push(L, c.sig);
    if (c.sig) {
        size_t n = hyd_signal_breakpoints(c.sig, NULL, 0);
        breaks = n ? malloc(n * sizeof *breaks) : NULL;
        if (n && !breaks) return luaL_error(L, "simulate: not enough memory");
        nb = hyd_signal_breakpoints(c.sig, breaks, n);
    } else {
        lua_pushvalue(L, -2);                       /* the function */
        c.fn = luaL_ref(L, LUA_REGISTRYINDEX);
    }
    o.breaks = breaks;
    o.nbreaks = nb;
    hyd_simulate(&b->m, &in, &o, &run->r);
    free(breaks);
    if (c.fn != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, c.fn);
    ok = c.err[0] == 0;
    if (!ok) {
        hyd_result_free(&run->r);
        return luaL_error(L, "simulate: %s", c.err);
    }
    run_finish(L, run, o.t_end);
    return 1;
}

static int system_params(lua_State *L)
{
    system_check(L, 1);
    lua_getiuservalue(L, 1, 1);
    return 1;
}

/* Derived quantities of the INITIAL section, for scripts and specs. */
static int system_derived(lua_State *L)
{
    system_box *b = system_check(L, 1);
    const hyd_derived *d = &b->m.d;
    lua_createtable(L, 0, 10);
#define F(name, v) (lua_pushnumber(L, (v)), lua_setfield(L, -2, name))
    F("acap", d->acap); F("arod", d->arod); F("fstat", d->fstat); F("mtotl", d->mtotl);
    F("kqser", d->kqser); F("vln20", d->vln20); F("kaccm", d->kaccm);
    F("iprod", d->iprod); F("ipcap", d->ipcap); F("x0", d->x0); F("tau", b->m.p.tau);
#undef F
    return 1;
}

/* Reads { x =, ycmd = 0, direction = 1 } and trims; raises naming the problem. */
static void trim_args(lua_State *L, int t, const char *what, system_box *b, double *s,
                      hyd_mode *mode, double *u)
{
    static const char *const keys[] = { "x", "ycmd", "direction", NULL };
    double x, dir = 1;
    char err[512];
    luaL_checktype(L, t, LUA_TTABLE);
    check_keys(L, t, what, keys);
    if (lua_getfield(L, t, "x") != LUA_TNUMBER)
        luaL_error(L, "%s: x (the operating position, in) must be a number, got %s", what,
                   luaL_typename(L, -1));
    x = (double)lua_tonumber(L, -1);
    lua_pop(L, 1);
    *u = 0.0;
    if (lua_getfield(L, t, "ycmd") == LUA_TNUMBER) *u = (double)lua_tonumber(L, -1);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "%s: ycmd must be a number, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    if (lua_getfield(L, t, "direction") == LUA_TNUMBER) dir = (double)lua_tonumber(L, -1);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "%s: direction must be 1 or -1, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    if (dir != 1 && dir != -1) luaL_error(L, "%s: direction must be 1 or -1, got %f", what, (lua_Number)dir);
    if (!isfinite(x) || !isfinite(*u))
        luaL_error(L, "%s: x and ycmd must be finite numbers", what);
    if (hyd_model_trim(&b->m, x, *u, (int)dir, s, mode, err, sizeof err) != 0)
        luaL_error(L, "%s: %s", what, err);
}

static void push_state(lua_State *L, const double *s, double u)
{
    int i;
    lua_createtable(L, 0, HYD_NSTATE + 1);
    for (i = 0; i < HYD_NSTATE; i++) {
        lua_pushnumber(L, s[i]);
        lua_setfield(L, -2, state_names[i]);
    }
    lua_pushnumber(L, u);
    lua_setfield(L, -2, "ycmd");
}

/* sys:trim{ x = 8.5, ycmd = 0 }: the state at rest there (see trim.h). */
static int system_trim(lua_State *L)
{
    system_box *b = system_check(L, 1);
    double s[HYD_NSTATE], u;
    hyd_mode mode;
    trim_args(L, 2, "trim", b, s, &mode, &u);
    push_state(L, s, u);
    return 1;
}

/* sys:_jacobian{ x =, ycmd =, direction = }: operating point, A (rows), B and the
 * state names, for lua/hyd/linear.lua to assemble the linear model from. */
static int system_jacobian(lua_State *L)
{
    system_box *b = system_check(L, 1);
    double s[HYD_NSTATE], u, A[HYD_NSTATE * HYD_NSTATE], B[HYD_NSTATE];
    hyd_mode mode;
    int i, j;
    trim_args(L, 2, "linearize", b, s, &mode, &u);
    hyd_jacobian(&b->m, &mode, s, u, A, B);
    lua_createtable(L, 0, 5);
    push_state(L, s, u);
    lua_setfield(L, -2, "op");
    lua_createtable(L, HYD_NSTATE, 0);
    for (i = 0; i < HYD_NSTATE; i++) {
        lua_createtable(L, HYD_NSTATE, 0);
        for (j = 0; j < HYD_NSTATE; j++) {
            lua_pushnumber(L, A[i * HYD_NSTATE + j]);
            lua_rawseti(L, -2, j + 1);
        }
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "A");
    lua_createtable(L, HYD_NSTATE, 0);
    for (i = 0; i < HYD_NSTATE; i++) {
        lua_pushnumber(L, B[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "B");
    lua_createtable(L, HYD_NSTATE, 0);
    for (i = 0; i < HYD_NSTATE; i++) {
        lua_pushstring(L, state_names[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "states");
    lua_pushinteger(L, mode.region);
    lua_setfield(L, -2, "region");
    return 1;
}

static int system_close(lua_State *L)
{
    system_box *b = luaL_checkudata(L, 1, HYD_SYSTEM_MT);
    b->open = 0;
    return 0;
}

static int system_tostring(lua_State *L)
{
    system_box *b = luaL_checkudata(L, 1, HYD_SYSTEM_MT);
    if (!b->open) lua_pushstring(L, "hyd.System (closed)");
    else lua_pushfstring(L, "hyd.System (%p)", (void *)b);
    return 1;
}

static const luaL_Reg system_methods[] = {
    { "simulate", system_simulate },
    { "params", system_params },
    { "derived", system_derived },
    { "trim", system_trim },
    { "_jacobian", system_jacobian },
    { "close", system_close },
    { NULL, NULL }
};

static const luaL_Reg system_meta[] = {
    { "__gc", system_close },
    { "__close", system_close },
    { "__tostring", system_tostring },
    { NULL, NULL }
};

int system_open(lua_State *L)
{
    luaL_newmetatable(L, HYD_SYSTEM_MT);
    luaL_setfuncs(L, system_meta, 0);
    luaL_newlib(L, system_methods);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "__index");
    /* core.System: the method table, so lua/hyd adds the methods written in Lua */
    lua_setfield(L, -3, "System");
    lua_pop(L, 1);
    lua_pushcfunction(L, system_new);
    lua_setfield(L, -2, "system");
    return 0;
}
