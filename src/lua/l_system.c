/* l_system.c: the hyd.System userdata: a validated parameter set turned into a
 * hyd_model, and sys:simulate{...}, which runs the solver driver into a hyd.Run.
 * The parameter table is read and checked through the schema (l_schema.c), the
 * same check hyd.params.validate makes, so the core is its own last guard. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_controller.h"
#include "l_run.h"
#include "l_axes.h"
#include "../model/units.h"
#include "../sim/simulate.h"
#include "../sim/linear.h"
#include "../model/trim.h"

/* A system with axes keeps its hyd_axes storage right after the box, in the same
 * userdata (m.axes points to it; a userdata never moves). */
typedef struct {
    hyd_model m;
    int open;
    int si;          /* the parameter set was given in SI: runs come back in SI */
} system_box;

static system_box *system_check(lua_State *L, int idx)
{
    system_box *b = luaL_checkudata(L, idx, HYD_SYSTEM_MT);
    if (!b->open) luaL_error(L, "hyd.System: attempt to use a closed system");
    return b;
}

const hyd_model *hydL_system_model(lua_State *L, int idx, int *si)
{
    system_box *b = system_check(L, idx);
    *si = b->si;
    return &b->m;
}

/* core.system(params [, "in-lbf" | "si"]): params already validated by
 * lua/hyd/params.lua, in the core's inch-lbf units (hyd.system converts an SI set
 * first). The table is kept in the user value so sys:params() can give it back. */
/* core.system(sets, units, names [, whole]): several axes on one supply
 * (src/model/axes.h). sets[k] is axis k's complete single-axis set (inch-lbf, the
 * shared sections copied in: lua/hyd/axes.lua), names[k] its name, and whole the
 * set with axes, kept for sys:params(). */
static int system_new_axes(lua_State *L, int si)
{
    const int n = (int)luaL_len(L, 1);
    const char *names[HYD_AXES_MAX];
    hyd_params *p;
    system_box *b;
    char err[512];
    int k;
    luaL_checktype(L, 3, LUA_TTABLE);
    if (n < 1 || n > HYD_AXES_MAX || luaL_len(L, 3) != n)
        return luaL_error(L, "hyd.system: expected 1 to %d axes with a name each, got %d sets "
                          "and %d names", HYD_AXES_MAX, n, (int)luaL_len(L, 3));
    p = lua_newuserdatauv(L, sizeof *p * (size_t)n, 0);   /* collected whatever raises */
    for (k = 0; k < n; k++) {
        int top = lua_gettop(L);
        if (lua_rawgeti(L, 3, k + 1) != LUA_TSTRING)
            return luaL_error(L, "hyd.system: axis %d's name must be a string", k + 1);
        names[k] = lua_tostring(L, -1);     /* the names table (argument 3) keeps it */
        if (lua_rawgeti(L, 1, k + 1) != LUA_TTABLE)
            return luaL_error(L, "hyd.system: axis %s's parameters must be a table", names[k]);
        if (hydL_params_check(L, lua_gettop(L), &p[k]) != 0)
            return luaL_error(L, "hyd.system: axis %s: %s", names[k], lua_tostring(L, -1));
        lua_settop(L, top);
    }
    b = lua_newuserdatauv(L, sizeof *b + sizeof(hyd_axes), 1);
    memset(b, 0, sizeof *b + sizeof(hyd_axes));
    b->si = si;
    luaL_setmetatable(L, HYD_SYSTEM_MT);
    if (hyd_model_init_axes(&b->m, (hyd_axes *)(void *)(b + 1), n, p, names, err, sizeof err) != 0)
        return luaL_error(L, "hyd.system: %s", err);
    lua_pushvalue(L, lua_istable(L, 4) ? 4 : 1);
    lua_setiuservalue(L, -2, 1);
    b->open = 1;
    return 1;
}

static int system_new(lua_State *L)
{
    static const char *const unit_names[] = { "in-lbf", "si", NULL };
    system_box *b;
    hyd_params p;
    char err[256];
    int si;
    luaL_checktype(L, 1, LUA_TTABLE);
    /* core.system(params [, units]): params in inch-lbf; "si" makes its runs SI */
    si = luaL_checkoption(L, 2, "in-lbf", unit_names);
    if (!lua_isnoneornil(L, 3)) return system_new_axes(L, si);
    lua_settop(L, 1);
    if (hydL_params_check(L, 1, &p) != 0)
        return luaL_error(L, "hyd.system: %s", lua_tostring(L, -1));
    b = lua_newuserdatauv(L, sizeof *b, 1);
    memset(b, 0, sizeof *b);
    b->si = si;
    luaL_setmetatable(L, HYD_SYSTEM_MT);
    if (hyd_model_init(&b->m, &p, err, sizeof err) != 0)
        return luaL_error(L, "hyd.system: %s", err);
    lua_pushvalue(L, 1);
    lua_setiuservalue(L, -2, 1);
    b->open = 1;
    return 1;
}

/* --- simulate ---------------------------------------------------------- */

static const char *const sim_keys[] = { "command", "reference", "controller", "t_end",
    "output_dt", "solver", "load_force", "load_torque", NULL };
/* sys:simulate{ command = sig|number|function|hyd.Fn, t_end = 1, output_dt = 1e-3,
 * solver = { method = "bdf"|"adams", rtol, atol, max_steps, max_events, h0, hmax,
 * max_order }, { method = "rk4", dt = 1e-4, max_steps, max_events } or
 * { method = "erk", pair = "bs3"|"dp5", rtol, atol, max_steps, max_events, h0, hmax } }
 * Closed loop: reference = sig|number|function and controller = hyd.PID or
 * { rate_hz, init, update } instead of command.
 * load_force = sig|number|function|hyd.Fn: an external force on the rod (lbf, N
 * for an SI system), + along +x; its breakpoints are stop times as well. A rotary
 * actuator takes load_torque instead (lbf in, N m), + along +theta.
 * Returns a hyd.Run. A solver failure does not raise: the run carries
 * status "failed", the message, and the rows computed before it. */
static int system_simulate(lua_State *L)
{
    system_box *b = system_check(L, 1);
    hyd_sim_opts o;
    cmd_ctx c, lc;
    ctl_ctx *cc = NULL;
    hyd_controller ctl;
    hyd_input in, lin;
    run_box *run;
    int ok, closed, src, ictl, iload;
    const int rotary = b->m.p.kind == HYD_ACT_ROTARY;

    if (b->m.axes) return hydL_axes_simulate(L, &b->m, b->si);
    luaL_checktype(L, 2, LUA_TTABLE);
    hydL_opts_check_keys(L, 2, "simulate", sim_keys);
    hydL_opts_read_run(L, 2, "simulate", &o);

    /* Open loop: command. Closed loop: reference and controller, not command. */
    lua_getfield(L, 2, "controller");
    ictl = lua_gettop(L);
    closed = !lua_isnil(L, ictl);
    lua_getfield(L, 2, closed ? "reference" : "command");
    src = lua_gettop(L);
    if (closed) {
        if (lua_getfield(L, 2, "command") != LUA_TNIL)
            luaL_error(L, "simulate: give either command (open loop) or reference and "
                       "controller (closed loop), not both");
        lua_pop(L, 1);
        if (lua_isnil(L, src))
            luaL_error(L, "simulate: a controller needs a reference (the position to "
                       "follow: a signal, number or function)");
        /* userdata, not a Lua local: freed by the GC whatever raises later */
        cc = lua_newuserdatauv(L, sizeof *cc, 0);
        memset(cc, 0, sizeof *cc);
        cc->L = L;
        hyd_columns_scale(b->si, cc->scale);
        hydL_ctl_read(L, ictl, cc, &ctl);
        if (o.t_end * ctl.rate_hz > 1e7)
            luaL_error(L, "simulate: t_end * controller rate_hz = %f samples is more than 1e7",
                       (lua_Number)(o.t_end * ctl.rate_hz));
        o.ctl = &ctl;
    } else {
        if (lua_getfield(L, 2, "reference") != LUA_TNIL)
            luaL_error(L, "simulate: reference needs a controller (closed loop); an open "
                       "loop takes command");
        lua_pop(L, 1);
        if (lua_isnil(L, src))
            luaL_error(L, "simulate: command is required (a signal, number or function)");
    }

    /* a motor's load is a torque, a cylinder's a force: the other is refused (before
     * the command's signal is taken: from there until the run owns it nothing raises) */
    if (lua_getfield(L, 2, rotary ? "load_force" : "load_torque") != LUA_TNIL)
        luaL_error(L, rotary ? "simulate: load_force (%s) is for a linear actuator; "
                   "actuator.kind = \"rotary\" takes load_torque (lbf in, N m in SI)"
                   : "simulate: load_torque (%s) is for a rotary actuator (actuator.kind = "
                   "\"rotary\"); a linear one takes load_force", luaL_typename(L, -1));
    lua_pop(L, 1);
    hydL_cmd_read(L, src, closed ? "reference" : "command", &c, &in);
    /* A reference is a position: into the core's inches as x comes out of it. */
    if (cc) hydL_cmd_scale(L, &c, &in, 1.0 / cc->scale[HYD_COL_X]);
    lua_getfield(L, 2, rotary ? "load_torque" : "load_force");
    iload = lua_gettop(L);

    /* The run exists (closed) before anything is allocated: an error from here on
     * is collected by its __gc. The signal is parked in its user value. */
    run = hydL_run_push(L, c.sig);
    run->si = b->si;
    run->rotary = rotary | (b->m.nline ? HYD_KIND_LINES : 0);   /* column kinds */
    memset(&lc, 0, sizeof lc);
    if (hydL_load_read_as(L, iload, rotary ? "load_torque" : "load_force",
                     b->si ? (rotary ? HYD_N_PER_LBF * HYD_M_PER_IN : HYD_N_PER_LBF) : 0,
                     &lc, &lin)) {
        run->load = lc.sig;             /* owned by the run from here on */
        o.load = &lin;
    }
    hydL_cmd_ref(L, &c);
    if (o.load) hydL_cmd_ref(L, &lc);
    if (cc) hydL_ctl_ref(L, ictl, cc);
    hydL_interrupt_begin(L);
    hyd_simulate(&b->m, &in, &o, &run->r);
    hydL_cmd_unref(L, &c);
    if (o.load) hydL_cmd_unref(L, &lc);
    if (cc) hydL_ctl_unref(L, cc);
    /* Interrupted: the rows so far, status "interrupted", even when the signal
     * reached a Lua command as an error ("interrupted!" from the host's hook). */
    if (hydL_interrupt_end(L)) {
        run->r.status = HYD_STATUS_INTERRUPTED;
        c.err[0] = lc.err[0] = '\0';
        if (cc) cc->err[0] = '\0';
    }
    ok = c.err[0] == 0 && lc.err[0] == 0 && !(cc && cc->err[0]);
    if (!ok) {
        hyd_result_free(&run->r);
        return luaL_error(L, "simulate: %s", c.err[0] ? c.err : lc.err[0] ? lc.err : cc->err);
    }
    hydL_run_finish(L, run, o.t_end);
    return 1;
}

/* sys:units(): "si" when the system was built from an SI set (its runs are SI). */
static int system_units(lua_State *L)
{
    system_box *b = system_check(L, 1);
    lua_pushstring(L, b->si ? "si" : "in-lbf");
    return 1;
}

static int system_params(lua_State *L)
{
    system_check(L, 1);
    lua_getiuservalue(L, 1, 1);
    return 1;
}

/* sys:derived(): what the INITIAL section derives (the schema's table of derived
 * quantities, src/model/schema.c), and the time constant tau, in inch-lbf. */
static void push_derived(lua_State *L, const hyd_model *m)
{
    hydL_derived_push(L, &m->d);
    lua_pushnumber(L, m->p.tau);
    lua_setfield(L, -2, "tau");
}

/* The axis of a system with axes that method `what` names at idx: its index, or
 * -1 for none given (nil). Raises for a name the system has not. */
static int axis_arg(lua_State *L, const system_box *b, int idx, const char *what)
{
    int k;
    if (lua_isnoneornil(L, idx)) return -1;
    if (!b->m.axes) return luaL_error(L, "sys:%s: the system has no axes (call it without one)", what);
    k = hyd_sys_axis_find(&b->m, luaL_checkstring(L, idx));
    if (k < 0) {
        const char *names[HYD_AXES_MAX];
        char w[32];
        int j, n = hyd_sys_naxes(&b->m);
        for (j = 0; j < n; j++) names[j] = hyd_sys_axis_name(&b->m, j);
        snprintf(w, sizeof w, "sys:%s", what);
        hydL_opts_push_unknown(L, idx, w, "axis", names, (size_t)n);
        return lua_error(L);
    }
    return k;
}

/* A system with axes: sys:derived("aileron") is that axis's, sys:derived() a
 * table of them by axis name (likewise core_params). */
static int system_derived(lua_State *L)
{
    system_box *b = system_check(L, 1);
    int k = axis_arg(L, b, 2, "derived"), n = hyd_sys_naxes(&b->m);
    if (!b->m.axes) push_derived(L, &b->m);
    else if (k >= 0) push_derived(L, hyd_sys_axis(&b->m, k));
    else {
        lua_createtable(L, 0, n);
        for (k = 0; k < n; k++) {
            push_derived(L, hyd_sys_axis(&b->m, k));
            lua_setfield(L, -2, hyd_sys_axis_name(&b->m, k));
        }
    }
    return 1;
}

/* sys:core_params(): the parameters as the core holds them (inch-lbf), read back
 * through the schema's offsets: both valve.tau and valve.bandwidth_hz. */
static int system_core_params(lua_State *L)
{
    system_box *b = system_check(L, 1);
    int k = axis_arg(L, b, 2, "core_params"), n = hyd_sys_naxes(&b->m);
    if (!b->m.axes) hydL_params_push(L, &b->m.p);
    else if (k >= 0) hydL_params_push(L, &hyd_sys_axis(&b->m, k)->p);
    else {
        lua_createtable(L, 0, n);
        for (k = 0; k < n; k++) {
            hydL_params_push(L, &hyd_sys_axis(&b->m, k)->p);
            lua_setfield(L, -2, hyd_sys_axis_name(&b->m, k));
        }
    }
    return 1;
}

static int system_axes(lua_State *L)
{
    return hydL_axes_names(L, &system_check(L, 1)->m);
}

/* The SI factor of the state vector's entry i for system b (1 for an inch-lbf system): trim and
 * linearize convert at this edge, with the factors of the state table. */
static double state_factor(const system_box *b, int i)
{
    return b->si ? hyd_states[hyd_model_state_of(&b->m, i)].si_factor : 1.0;
}

/* Reads { x =, ycmd = 0, direction = 1 } (x in the system's units) and trims in
 * the core's; raises naming the problem. */
static void trim_args(lua_State *L, int t, const char *what, system_box *b, double *s,
                      hyd_mode *mode, double *u)
{
    static const char *const keys[] = { "x", "ycmd", "direction", NULL };
    double x, dir = 1;
    char err[512];
    luaL_checktype(L, t, LUA_TTABLE);
    hydL_opts_check_keys(L, t, what, keys);
    if (lua_getfield(L, t, "x") != LUA_TNUMBER)
        luaL_error(L, "%s: x (the operating position, %s) must be a number, got %s", what,
                   b->si ? hyd_states[HYD_X].si_unit : hyd_states[HYD_X].unit,
                   luaL_typename(L, -1));
    x = (double)lua_tonumber(L, -1);
    if (b->si) x /= hyd_states[HYD_X].si_factor;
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

/* The state s (core units) as a table in the system's units, with ycmd. */
static void push_state(lua_State *L, const system_box *b, const double *s, double u)
{
    int i, n = hyd_model_nstate(&b->m);   /* the system's states */
    lua_createtable(L, 0, n + 1);
    for (i = 0; i < n; i++) {
        lua_pushnumber(L, s[i] * state_factor(b, i));
        lua_setfield(L, -2, hyd_states[hyd_model_state_of(&b->m, i)].name);
    }
    lua_pushnumber(L, u);
    lua_setfield(L, -2, "ycmd");
}

/* sys:trim{ x = 8.5, ycmd = 0 }: the state at rest there (see trim.h). */
static int system_trim(lua_State *L)
{
    system_box *b = system_check(L, 1);
    double s[HYD_NSTATE] = { 0 }, u;
    hyd_mode mode;
    if (b->m.axes) return hydL_axes_trim(L, &b->m, b->si);
    trim_args(L, 2, "trim", b, s, &mode, &u);
    push_state(L, b, s, u);
    return 1;
}

/* sys:_jacobian{ x =, ycmd =, direction = }: operating point, A (rows), B and the
 * state names, for lua/hyd/linear.lua to assemble the linear model from. For an
 * SI system x is in metres and all of it in SI through the diagonal state
 * scaling K (A_si = K A K^-1, B_si = K B: the poles do not move). */
static int system_jacobian(lua_State *L)
{
    system_box *b = system_check(L, 1);
    double s[HYD_NSTATE] = { 0 }, u, A[HYD_NSTATE * HYD_NSTATE], B[HYD_NSTATE];
    hyd_mode mode;
    int i, j, n = hyd_model_nstate(&b->m);   /* A's first n rows and columns */
    if (b->m.axes) return hydL_axes_jacobian(L, &b->m, b->si);
    trim_args(L, 2, "linearize", b, s, &mode, &u);
    hyd_jacobian(&b->m, &mode, s, u, A, B);
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++)
            A[i * HYD_NSTATE + j] = A[i * HYD_NSTATE + j] * state_factor(b, i) / state_factor(b, j);
        B[i] *= state_factor(b, i);
    }
    lua_createtable(L, 0, 5);
    push_state(L, b, s, u);
    lua_setfield(L, -2, "op");
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_createtable(L, n, 0);
        for (j = 0; j < n; j++) {
            lua_pushnumber(L, A[i * HYD_NSTATE + j]);
            lua_rawseti(L, -2, j + 1);
        }
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "A");
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_pushnumber(L, B[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "B");
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_pushstring(L, hyd_states[hyd_model_state_of(&b->m, i)].name);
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
    { "units", system_units },
    { "derived", system_derived },
    { "core_params", system_core_params },
    { "axes", system_axes },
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


int hydL_system_open(lua_State *L)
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
    /* the limits of a system with axes (axes.h), for lua/hyd/axes.lua's checks */
    lua_pushinteger(L, HYD_AXES_MAX);
    lua_setfield(L, -2, "max_axes");
    lua_pushinteger(L, HYD_AXIS_NAME_MAX - 1);
    lua_setfield(L, -2, "axis_name_max");
    return 0;
}
