/* l_controller.c: closed-loop controllers for sys:simulate: the hyd.PID userdata
 * (hyd.controller.pid, run by src/sim/controller.c) and Lua controllers
 * { rate_hz, init, update }, called through a protected call. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "../model/numtext.h"
#include "binding.h"
#include "l_controller.h"
#include "l_run.h"

#define HYD_PID_MT "hyd.PID"

/* hyd.controller.pid{...} is a hyd.PID userdata: a checked, immutable hyd_pid_cfg.
 * A Lua controller is a plain table { rate_hz, init, update }, checked by
 * simulate. Either runs behind a hyd_controller whose per-run state the driver
 * keeps, so one controller may serve many runs. */

static const char *const pid_keys[] = { "kp", "ki", "kd", "rate_hz", "out_min", "out_max",
    "anti_windup", "d_filter_hz", NULL };
/* Their units, L the parameter set's length (in, or m for an SI set): study
 * columns varying them show these (controller.h gives the gains' meaning). */
static const char *const pid_units[] = { "1/L", "1/(L s)", "s/L", "Hz", "-", "-", "-", "Hz" };
static const char *const luactl_keys[] = { "rate_hz", "init", "update", NULL };


/* The hyd.PID userdata: a configuration with nothing to free; closing it only
 * makes later use raise, as for every hyd.* object. */
typedef struct {
    hyd_pid_cfg c;
    int open;
} pid_box;

static pid_box *pid_check(lua_State *L, int idx)
{
    pid_box *b = luaL_checkudata(L, idx, HYD_PID_MT);
    if (!b->open) luaL_error(L, "hyd.PID: attempt to use a closed controller");
    return b;
}

const hyd_pid_cfg *hydL_pid_cfg(lua_State *L, int idx)
{
    pid_box *b = luaL_testudata(L, idx, HYD_PID_MT);
    return b && b->open ? &b->c : NULL;
}

/* hyd.controller.pid{ kp, ki = 0, kd = 0, rate_hz = 1000, out_min = -1, out_max = 1,
 * anti_windup = true, d_filter_hz } (controller.h gives the algorithm). */
static int pid_new(lua_State *L)
{
    const char *what = "hyd.controller.pid";
    hyd_pid_cfg c;
    pid_box *ud;
    char err[256];
    int ty;
    luaL_checktype(L, 1, LUA_TTABLE);
    hydL_opts_check_keys(L, 1, what, pid_keys);
    hyd_pid_defaults(&c);
    if (!hydL_opts_finite(L, 1, what, "kp", &c.kp))
        luaL_error(L, "%s: kp is required (proportional gain: valve opening per unit of "
                   "position error, 1/in or 1/m)", what);
    hydL_opts_finite(L, 1, what, "ki", &c.ki);
    hydL_opts_finite(L, 1, what, "kd", &c.kd);
    hydL_opts_finite(L, 1, what, "rate_hz", &c.rate_hz);
    hydL_opts_finite(L, 1, what, "out_min", &c.out_min);
    hydL_opts_finite(L, 1, what, "out_max", &c.out_max);
    if (hydL_opts_finite(L, 1, what, "d_filter_hz", &c.d_filter_hz) && !(c.d_filter_hz > 0))
        luaL_error(L, "%s: d_filter_hz must be > 0 (omit it for no filter), got %f", what,
                   (lua_Number)c.d_filter_hz);
    ty = lua_getfield(L, 1, "anti_windup");
    if (ty == LUA_TBOOLEAN) c.anti_windup = lua_toboolean(L, -1);
    else if (ty != LUA_TNIL)
        luaL_error(L, "%s: anti_windup must be a boolean, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    if (hyd_pid_check(&c, err, sizeof err) != 0) luaL_error(L, "%s: %s", what, err);
    ud = lua_newuserdatauv(L, sizeof *ud, 0);
    ud->c = c;
    ud->open = 1;
    luaL_setmetatable(L, HYD_PID_MT);
    return 1;
}

/* One idempotent close for close, __gc and __close. */
static int pid_close(lua_State *L)
{
    pid_box *b = luaL_checkudata(L, 1, HYD_PID_MT);
    b->open = 0;
    return 0;
}

/* pid.kp, pid.rate_hz, ...: the configuration, read-only; pid:close(). */
static int pid_index(lua_State *L)
{
    const char *k = luaL_checkstring(L, 2);
    const hyd_pid_cfg *c;
    if (strcmp(k, "close") == 0) { lua_pushcfunction(L, pid_close); return 1; }
    c = &pid_check(L, 1)->c;
    if (strcmp(k, "kp") == 0) lua_pushnumber(L, c->kp);
    else if (strcmp(k, "ki") == 0) lua_pushnumber(L, c->ki);
    else if (strcmp(k, "kd") == 0) lua_pushnumber(L, c->kd);
    else if (strcmp(k, "rate_hz") == 0) lua_pushnumber(L, c->rate_hz);
    else if (strcmp(k, "out_min") == 0) lua_pushnumber(L, c->out_min);
    else if (strcmp(k, "out_max") == 0) lua_pushnumber(L, c->out_max);
    else if (strcmp(k, "anti_windup") == 0) lua_pushboolean(L, c->anti_windup);
    else if (strcmp(k, "d_filter_hz") == 0) {
        if (c->d_filter_hz > 0) lua_pushnumber(L, c->d_filter_hz); else lua_pushnil(L);
    } else if (strcmp(k, "kind") == 0) lua_pushliteral(L, "pid");
    else lua_pushnil(L);
    return 1;
}

static int pid_newindex(lua_State *L)
{
    luaL_checkudata(L, 1, HYD_PID_MT);
    return luaL_error(L, "hyd.PID: a controller is immutable (make a new one with "
                      "hyd.controller.pid{...})");
}

static int pid_tostring(lua_State *L)
{
    const pid_box *b = luaL_checkudata(L, 1, HYD_PID_MT);
    const hyd_pid_cfg *c = &b->c;
    char v[6][HYD_NUMTEXT_SIZE], fh[HYD_NUMTEXT_SIZE];
    if (!b->open) { lua_pushliteral(L, "hyd.PID (closed)"); return 1; }
    hyd_numtext(v[0], c->kp); hyd_numtext(v[1], c->ki); hyd_numtext(v[2], c->kd);
    hyd_numtext(v[3], c->rate_hz); hyd_numtext(v[4], c->out_min); hyd_numtext(v[5], c->out_max);
    lua_pushfstring(L, "hyd.PID{ kp = %s, ki = %s, kd = %s, rate_hz = %s, out_min = %s, "
                    "out_max = %s, anti_windup = %s", v[0], v[1], v[2], v[3], v[4], v[5],
                    c->anti_windup ? "true" : "false");
    if (c->d_filter_hz > 0) {
        hyd_numtext(fh, c->d_filter_hz);
        lua_pushfstring(L, ", d_filter_hz = %s }", fh);
    } else {
        lua_pushliteral(L, " }");
    }
    lua_concat(L, 2);
    return 1;
}


static void scale_meas(const ctl_ctx *c, const hyd_meas *m, hyd_meas *s)
{
    s->ref = m->ref * c->scale[HYD_COL_X];   /* a position, as x */
    s->x = m->x * c->scale[HYD_COL_X];
    s->xdot = m->xdot * c->scale[HYD_COL_XDOT];
    s->pcap = m->pcap * c->scale[HYD_COL_PCAP];
    s->prod = m->prod * c->scale[HYD_COL_PROD];
    s->pacc = m->pacc * c->scale[HYD_COL_PACC];
    s->ftotl = m->ftotl * c->scale[HYD_COL_FTOTL];
}

static int ctl_pid_update(const void *ctx, void *state, double t, const hyd_meas *m, double *u)
{
    const ctl_ctx *c = ctx;
    hyd_meas s;
    (void)t;
    scale_meas(c, m, &s);
    *u = hyd_pid_step(&c->pid, state, s.ref - s.x, s.x);
    return 0;
}

static int ctl_pid_start(const void *ctx, void *state)
{
    (void)ctx;
    memset(state, 0, sizeof(hyd_pid_state));
    return 0;
}

/* What ctl_call (run inside lua_pcall) needs. */
typedef struct {
    ctl_ctx *c;
    double t;
    const hyd_meas *m;
} ctl_args;

#define SETNUM(L, k, v) (lua_pushnumber(L, (v)), lua_setfield(L, -2, k))

/* Protected: update(t, meas, state); meas is a fresh table each sample, so an
 * update may keep it. */
static int ctl_call(lua_State *L)
{
    ctl_args *a = lua_touserdata(L, 1);
    hyd_meas s;
    scale_meas(a->c, a->m, &s);
    lua_rawgeti(L, LUA_REGISTRYINDEX, a->c->update);
    lua_pushnumber(L, a->t);
    lua_createtable(L, 0, 8);
    SETNUM(L, "x", s.x);
    SETNUM(L, "xdot", s.xdot);
    SETNUM(L, "pcap", s.pcap);
    SETNUM(L, "prod", s.prod);
    SETNUM(L, "pacc", s.pacc);
    SETNUM(L, "ftotl", s.ftotl);
    SETNUM(L, "ref", s.ref);
    SETNUM(L, "err", s.ref - s.x);
    lua_rawgeti(L, LUA_REGISTRYINDEX, a->c->state);
    lua_call(L, 3, 1);
    return 1;
}

/* Protected: init(state). */
static int ctl_init_call(lua_State *L)
{
    ctl_ctx *c = lua_touserdata(L, 1);
    lua_rawgeti(L, LUA_REGISTRYINDEX, c->init);
    lua_rawgeti(L, LUA_REGISTRYINDEX, c->state);
    lua_call(L, 1, 0);
    return 0;
}

static const char *errtext(lua_State *L)
{
    const char *m = lua_tostring(L, -1);
    return m ? m : "(error object is not a string)";
}

/* A Lua controller, called through a protected call: an error is kept with its
 * traceback and the time, the driver stops, and simulate raises it afterwards. */
static int ctl_lua_update(const void *ctx, void *state, double t, const hyd_meas *m, double *u)
{
    ctl_ctx *c = (ctl_ctx *)ctx;   /* ours: simulate's, writable */
    lua_State *L = c->L;
    ctl_args a;
    int base;
    (void)state;
    a.c = c; a.t = t; a.m = m;
    lua_pushcfunction(L, hydL_run_traceback);
    base = lua_gettop(L);
    lua_pushcfunction(L, ctl_call);
    lua_pushlightuserdata(L, &a);
    if (lua_pcall(L, 1, 1, base) != LUA_OK) {
        snprintf(c->err, sizeof c->err, "controller update failed at t = %.9g s: %s", t, errtext(L));
        lua_pop(L, 2);
        return -1;
    }
    if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1))) {
        snprintf(c->err, sizeof c->err, "controller update returned %s at t = %.9g s, "
                 "expected a finite number (the valve command)",
                 lua_type(L, -1) == LUA_TNUMBER ? "a non-finite number" : luaL_typename(L, -1), t);
        lua_pop(L, 2);
        return -1;
    }
    *u = (double)lua_tonumber(L, -1);
    lua_pop(L, 2);
    return 0;
}

static int ctl_lua_start(const void *ctx, void *state)
{
    ctl_ctx *c = (ctl_ctx *)ctx;
    lua_State *L = c->L;
    int base;
    (void)state;
    if (c->init == LUA_NOREF) return 0;
    lua_pushcfunction(L, hydL_run_traceback);
    base = lua_gettop(L);
    lua_pushcfunction(L, ctl_init_call);
    lua_pushlightuserdata(L, c);
    if (lua_pcall(L, 1, 0, base) != LUA_OK) {
        snprintf(c->err, sizeof c->err, "controller init failed: %s", errtext(L));
        lua_pop(L, 2);
        return -1;
    }
    lua_pop(L, 1);
    return 0;
}

/* Checks the controller at idx (a hyd.PID or a table { rate_hz, init, update })
 * and fills c and ctl; takes no references yet (hydL_ctl_ref does). Raises. */
void hydL_ctl_read(lua_State *L, int idx, ctl_ctx *c, hyd_controller *ctl)
{
    const char *what = "simulate: controller";
    memset(ctl, 0, sizeof *ctl);
    ctl->ctx = c;
    c->init = c->update = c->state = LUA_NOREF;
    if (luaL_testudata(L, idx, HYD_PID_MT)) {
        c->is_pid = 1;
        c->pid = pid_check(L, idx)->c;
        ctl->rate_hz = c->pid.rate_hz;
        ctl->state_size = sizeof(hyd_pid_state);
        ctl->start = ctl_pid_start;
        ctl->update = ctl_pid_update;
        return;
    }
    if (!lua_istable(L, idx))
        luaL_error(L, "%s must be a hyd.controller.pid{...} or a table { rate_hz = , init = "
                   "function(state), update = function(t, meas, state) }, got %s", what,
                   luaL_typename(L, idx));
    hydL_opts_check_keys(L, idx, what, luactl_keys);
    ctl->rate_hz = 1000.0;
    hydL_opts_num(L, idx, what, "rate_hz", 0, &ctl->rate_hz);
    if (lua_getfield(L, idx, "update") != LUA_TFUNCTION)
        luaL_error(L, "%s: update must be a function(t, meas, state) returning the valve "
                   "command, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    if (lua_getfield(L, idx, "init") != LUA_TFUNCTION && !lua_isnil(L, -1))
        luaL_error(L, "%s: init must be a function(state) or nil, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    ctl->start = ctl_lua_start;
    ctl->update = ctl_lua_update;
}

/* A Lua controller's functions and a fresh state table, referenced for the run. */
void hydL_ctl_ref(lua_State *L, int idx, ctl_ctx *c)
{
    if (c->is_pid) return;
    lua_getfield(L, idx, "update");
    c->update = luaL_ref(L, LUA_REGISTRYINDEX);
    if (lua_getfield(L, idx, "init") == LUA_TFUNCTION) c->init = luaL_ref(L, LUA_REGISTRYINDEX);
    else lua_pop(L, 1);
    lua_newtable(L);
    c->state = luaL_ref(L, LUA_REGISTRYINDEX);
}

void hydL_ctl_unref(lua_State *L, ctl_ctx *c)
{
    luaL_unref(L, LUA_REGISTRYINDEX, c->update);
    luaL_unref(L, LUA_REGISTRYINDEX, c->init);
    luaL_unref(L, LUA_REGISTRYINDEX, c->state);
    c->update = c->init = c->state = LUA_NOREF;
}

static const luaL_Reg pid_meta[] = {
    { "__gc", pid_close },
    { "__close", pid_close },
    { "__index", pid_index },
    { "__newindex", pid_newindex },
    { "__tostring", pid_tostring },
    { NULL, NULL }
};

int hydL_controller_open(lua_State *L)
{
    int i;
    /* core.pid{...}: hyd.controller.pid */
    luaL_newmetatable(L, HYD_PID_MT);
    luaL_setfuncs(L, pid_meta, 0);
    lua_pop(L, 1);
    lua_pushcfunction(L, pid_new);
    lua_setfield(L, -2, "pid");
    /* core.pid_keys: the options of hyd.controller.pid, which studies name as
     * "controller.<key>" paths (lua/hyd/paths.lua) */
    lua_createtable(L, (int)(sizeof pid_keys / sizeof *pid_keys) - 1, 0);
    for (i = 0; pid_keys[i]; i++) {
        lua_pushstring(L, pid_keys[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "pid_keys");
    lua_createtable(L, 0, (int)(sizeof pid_units / sizeof *pid_units));
    for (i = 0; pid_keys[i]; i++) {
        lua_pushstring(L, pid_units[i]);
        lua_setfield(L, -2, pid_keys[i]);
    }
    lua_setfield(L, -2, "pid_units");
    return 0;
}
