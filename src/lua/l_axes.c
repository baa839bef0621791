/* l_axes.c: sys:simulate, sys:trim and sys:_jacobian of a system with several axes
 * on one supply (src/model/axes.h), built by core.system(sets, units, names). Every
 * per-axis input is a table by axis name, { aileron = sig, elevator = 0.2 } (a
 * single value for a system of one axis); an axis without a command holds its
 * valve at neutral, one without a load has none. Unknown axis names are refused
 * with a "did you mean"; hydL_axes_read reads them for sys:simulate and for the
 * studies (l_sweep.c). Columns and state names carry the axis name as a prefix
 * ("aileron.x"); the shared ones (pacc, delvol, the total qsup) none. */
#include <math.h>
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
#include "../sim/linear.h"

static const char *const sim_keys[] = { "command", "reference", "controller", "t_end",
    "output_dt", "solver", "load_force", "load_torque", NULL };

/* Pushes the per-axis input `what` of option table t as a table by axis name, a
 * single value given to every axis when spread (an operating point's x), else
 * only for a one-axis system; nil when absent. Raises for a value that is neither,
 * and for a key naming no axis (with the nearest name). */
static void push_by_axis(lua_State *L, int t, const char *who, const char *what, const hyd_model *m,
                         int spread)
{
    const int n = hyd_sys_naxes(m);
    const char *names[HYD_AXES_MAX];
    int k, v;
    for (k = 0; k < n; k++) names[k] = hyd_sys_axis_name(m, k);
    lua_getfield(L, t, what);
    v = lua_gettop(L);
    if (lua_isnil(L, v)) return;
    if (lua_type(L, v) != LUA_TTABLE) {    /* a signal, number or function */
        if (n > 1 && !spread)
            luaL_error(L, "%s: %s = %s: a system of %d axes takes a table by axis name "
                       "({ %s = ..., %s = ... }); an axis left out %s", who, what, luaL_typename(L, v),
                       n, names[0], names[1], strcmp(what, "command") == 0
                       ? "holds its valve at neutral" : "has none");
        lua_createtable(L, 0, n);
        for (k = 0; k < n; k++) {
            lua_pushvalue(L, v);
            lua_setfield(L, -2, names[k]);
        }
        lua_replace(L, v);
        return;
    }
    lua_pushnil(L);
    while (lua_next(L, v)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING || hyd_sys_axis_find(m, lua_tostring(L, -1)) < 0) {
            char w[64];
            snprintf(w, sizeof w, "%s: %s", who, what);
            hydL_opts_push_unknown(L, lua_gettop(L), w, "axis", names, (size_t)n);
            lua_error(L);
        }
    }
}

/* 1 when the value at idx is one controller (a hyd.PID, or a Lua controller table
 * with its update function), not a table of them by axis name. */
static int is_controller(lua_State *L, int idx)
{
    int yes;
    if (lua_type(L, idx) == LUA_TUSERDATA) return 1;
    if (lua_type(L, idx) != LUA_TTABLE) return 0;
    yes = lua_getfield(L, idx, "update") == LUA_TFUNCTION;
    lua_pop(L, 1);
    return yes;
}

/* Reads axis k's entry of the table at t (nil: none) into c/in under the name
 * "<what>.<axis>" (kept on the stack for the run's messages), and parks a signal
 * in sigs[slot] so that the caller (a run, a study's guard) owns it from there on. */
static int read_input(lua_State *L, int t, const char *what, const hyd_model *m, int k,
                      double si_factor, cmd_ctx *c, hyd_input *in, hyd_signal **sigs, int slot)
{
    const char *name;
    int got;
    memset(c, 0, sizeof *c);
    memset(in, 0, sizeof *in);
    c->fn = LUA_NOREF;
    if (lua_isnil(L, t)) return 0;
    if (lua_getfield(L, t, hyd_sys_axis_name(m, k)) == LUA_TNIL) {
        lua_pop(L, 1);
        return 0;
    }
    name = lua_pushfstring(L, "%s.%s", what, hyd_sys_axis_name(m, k));
    lua_insert(L, -2);   /* the name stays below the value, alive for the run */
    got = hydL_load_read_as(L, -1, name, si_factor, c, in);
    sigs[slot] = c->sig;   /* may be NULL (a function) */
    return got;
}

/* Pushes a shallow copy of the table at idx. */
static void push_copy(lua_State *L, int idx)
{
    int dst;
    idx = lua_absindex(L, idx);
    lua_newtable(L);
    dst = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pushvalue(L, -2);
        lua_insert(L, -2);
        lua_settable(L, dst);
    }
}

/* solver.atol's per-entry keys ("aileron.x", "aileron.delvol"): the option table at
 * 2 is replaced by a copy whose solver.atol keeps the state table's keys (x: every
 * axis's) only, for hydL_opts_read_run, and the per-entry ones are pushed as a
 * table at 3 (nil when there are none). */
void hydL_axes_atol_split(lua_State *L)
{
    int sol = 3, at = 4, named = 5, copy = 6, any;
    if (lua_getfield(L, 2, "solver") != LUA_TTABLE || lua_getfield(L, sol, "atol") != LUA_TTABLE) {
        lua_settop(L, 2);
        lua_pushnil(L);
        return;
    }
    lua_newtable(L);                      /* named */
    lua_newtable(L);                      /* copy: the table's keys */
    lua_pushnil(L);
    while (lua_next(L, at)) {
        const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
        lua_pushvalue(L, -2);
        lua_insert(L, -2);
        lua_settable(L, k && strchr(k, '.') ? named : copy);
    }
    lua_pushnil(L);
    any = lua_next(L, named);
    lua_settop(L, copy);
    if (!any) {
        lua_settop(L, 2);
        lua_pushnil(L);
        return;
    }
    push_copy(L, sol);                    /* 7: solver with the filtered atol */
    lua_pushvalue(L, copy);
    lua_setfield(L, 7, "atol");
    push_copy(L, 2);                      /* 8: the options with that solver */
    lua_pushvalue(L, 7);
    lua_setfield(L, 8, "solver");
    lua_replace(L, 2);
    lua_pushvalue(L, named);
    lua_replace(L, 3);
    lua_settop(L, 3);
}

/* Fills atol_at (hyd_sys_nstate entries) from o's by-table tolerances and the
 * per-entry table at idx ("aileron.x" = 1e-9); raises for a name the system has not. */
void hydL_axes_atol_at(lua_State *L, int idx, const char *who, const hyd_model *m,
                       const hyd_sim_opts *o, double *atol_at)
{
    const int ny = hyd_sys_nstate(m);
    int i, axis;
    for (i = 0; i < ny; i++) atol_at[i] = o->atol[hyd_sys_state_of(m, i, &axis)];
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        const char *k = lua_tostring(L, -2);
        double v = lua_tonumber(L, -1);
        i = hyd_sys_state_find(m, k);
        if (i < 0) {
            char names[HYD_SYS_NSTATE][HYD_AXIS_NAME_MAX + 16];
            const char *list[HYD_SYS_NSTATE];
            for (int j = 0; j < ny; j++) {
                hyd_sys_state_name(m, j, names[j], (int)sizeof names[j]);
                list[j] = names[j];
            }
            char w[64];
            snprintf(w, sizeof w, "%s: solver.atol", who);
            hydL_opts_push_unknown_see(L, lua_gettop(L) - 1, w, "state", list, (size_t)ny,
                                       "hyd.states, by axis <axis>.<state>");
            lua_error(L);
        }
        if (lua_type(L, -1) != LUA_TNUMBER || !(v > 0) || !isfinite(v))
            luaL_error(L, "%s: solver.atol[\"%s\"] must be a finite number > 0", who, k);
        atol_at[i] = v;
        lua_pop(L, 1);
    }
}

hydL_axes_inputs *hydL_axes_read(lua_State *L, int t, const char *who, const hyd_model *m, int si,
                                 hyd_sim_opts *o, hyd_signal **sigs)
{
    const int n = hyd_sys_naxes(m);
    hydL_axes_inputs *ai;
    int icmd, ictl, iref, iforce, itorque, k, closed = 0;

    push_by_axis(L, t, who, "command", m, 0);
    icmd = lua_gettop(L);
    /* closed loop: controller = { aileron = pid, ... } (one controller itself for a
     * system of one axis), reference likewise; the other axes run on their command */
    lua_getfield(L, t, "controller");
    ictl = lua_gettop(L);
    if (!lua_isnil(L, ictl) && is_controller(L, ictl)) {
        if (n > 1)
            luaL_error(L, "%s: controller: a system of %d axes takes a table of controllers "
                       "by axis name ({ %s = pid, ... })", who, n, hyd_sys_axis_name(m, 0));
        lua_createtable(L, 0, 1);          /* one axis: its controller */
        lua_pushvalue(L, ictl);
        lua_setfield(L, -2, hyd_sys_axis_name(m, 0));
        lua_replace(L, ictl);
    } else if (!lua_isnil(L, ictl) && !lua_istable(L, ictl))
        luaL_error(L, "%s: controller must be a table of controllers by axis name, got %s",
                   who, luaL_typename(L, ictl));
    if (!lua_isnil(L, ictl)) {            /* its keys must be axes */
        lua_pushnil(L);
        while (lua_next(L, ictl)) {
            lua_pop(L, 1);
            if (lua_type(L, -1) != LUA_TSTRING || hyd_sys_axis_find(m, lua_tostring(L, -1)) < 0) {
                const char *names[HYD_AXES_MAX];
                char w[64];
                for (k = 0; k < n; k++) names[k] = hyd_sys_axis_name(m, k);
                snprintf(w, sizeof w, "%s: controller", who);
                hydL_opts_push_unknown(L, lua_gettop(L), w, "axis", names, (size_t)n);
                lua_error(L);
            }
        }
    }
    push_by_axis(L, t, who, "reference", m, 0);
    iref = lua_gettop(L);
    for (k = 0; k < n; k++) {
        const char *a = hyd_sys_axis_name(m, k);
        int has_ctl = 0, has_ref = 0, has_cmd = 0;
        if (!lua_isnil(L, ictl)) { has_ctl = lua_getfield(L, ictl, a) != LUA_TNIL; lua_pop(L, 1); }
        if (!lua_isnil(L, iref)) { has_ref = lua_getfield(L, iref, a) != LUA_TNIL; lua_pop(L, 1); }
        if (!lua_isnil(L, icmd)) { has_cmd = lua_getfield(L, icmd, a) != LUA_TNIL; lua_pop(L, 1); }
        if (has_ctl && has_cmd)
            luaL_error(L, "%s: axis %s: give either command.%s (open loop) or reference.%s and "
                       "controller.%s (closed loop), not both", who, a, a, a, a);
        if (has_ctl && !has_ref)
            luaL_error(L, "%s: controller.%s needs reference.%s (the position to follow)", who, a, a);
        if (has_ref && !has_ctl)
            luaL_error(L, "%s: reference.%s needs controller.%s (closed loop); an open loop "
                       "takes command.%s", who, a, a, a);
        closed |= has_ctl;
    }
    if (lua_isnil(L, icmd) && !closed)
        luaL_error(L, "%s: command is required (a table by axis name: { %s = sig, ... }; an "
                   "axis left out holds its valve at neutral)", who, hyd_sys_axis_name(m, 0));
    push_by_axis(L, t, who, "load_force", m, 0);
    iforce = lua_gettop(L);
    push_by_axis(L, t, who, "load_torque", m, 0);
    itorque = lua_gettop(L);
    /* a motor's load is a torque, a cylinder's a force */
    for (k = 0; k < n; k++) {
        const int rotary = hyd_sys_axis(m, k)->p.kind == HYD_ACT_ROTARY;
        const int wrong = rotary ? iforce : itorque;
        if (!lua_isnil(L, wrong) && lua_getfield(L, wrong, hyd_sys_axis_name(m, k)) != LUA_TNIL)
            luaL_error(L, rotary ? "%s: load_force.%s: axis %s is rotary (actuator.kind = "
                       "\"rotary\"): it takes load_torque" : "%s: load_torque.%s: axis %s is "
                       "a linear actuator: it takes load_force", who, hyd_sys_axis_name(m, k),
                       hyd_sys_axis_name(m, k));
        lua_settop(L, itorque);
    }

    luaL_checkstack(L, 5 * n + 8, "too many axes");   /* each input's name and value */
    ai = lua_newuserdatauv(L, sizeof *ai, 0);
    memset(ai, 0, sizeof *ai);
    ai->n = n;
    ai->m = m;
    ai->ictl = ictl;
    for (k = 0; k < n; k++) {
        const int rotary = hyd_sys_axis(m, k)->p.kind == HYD_ACT_ROTARY;
        const double lf = si ? (rotary ? HYD_N_PER_LBF * HYD_M_PER_IN : HYD_N_PER_LBF) : 0;
        int has_ctl = 0;
        if (!lua_isnil(L, ictl)) {
            has_ctl = lua_getfield(L, ictl, hyd_sys_axis_name(m, k)) != LUA_TNIL;
            if (!has_ctl) lua_pop(L, 1);
        }
        if (has_ctl) {               /* its controller on top */
            ctl_ctx *cc = &ai->cc[k];
            cc->L = L;
            hyd_columns_scale(si, cc->scale);
            hydL_ctl_read(L, lua_gettop(L), cc, &ai->ctl[k]);
            if (o->t_end * ai->ctl[k].rate_hz > 1e7)
                luaL_error(L, "%s: t_end * controller.%s's rate_hz = %f samples is more than 1e7",
                           who, hyd_sys_axis_name(m, k), (lua_Number)(o->t_end * ai->ctl[k].rate_hz));
            ai->closed[k] = 1;       /* its input: the reference, a position in the core's in */
            read_input(L, iref, "reference", m, k, si ? cc->scale[HYD_COL_X] : 0, &ai->c[k],
                       &ai->in[k], sigs, k);
        } else {
            read_input(L, icmd, "command", m, k, 0, &ai->c[k], &ai->in[k], sigs, k);
        }
        ai->has_load |= read_input(L, rotary ? itorque : iforce, rotary ? "load_torque"
                                   : "load_force", m, k, lf, &ai->lc[k], &ai->lin[k], sigs, n + k);
    }
    if (ai->has_load) o->load = ai->lin;
    if (closed) o->ctl = ai->ctl;
    return ai;
}

int hydL_axes_lua(const hydL_axes_inputs *ai)
{
    int k;
    for (k = 0; k < ai->n; k++)
        if (ai->in[k].fn || ai->lin[k].fn || (ai->closed[k] && !ai->cc[k].is_pid)) return 1;
    return 0;
}

void hydL_axes_ref(lua_State *L, hydL_axes_inputs *ai)
{
    int k;
    for (k = 0; k < ai->n; k++) {    /* the Lua functions (an axis left out has none) */
        ai->c[k].err[0] = ai->lc[k].err[0] = ai->cc[k].err[0] = '\0';
        if (ai->in[k].fn) hydL_cmd_ref(L, &ai->c[k]);
        if (ai->lin[k].fn) hydL_cmd_ref(L, &ai->lc[k]);
        if (ai->closed[k]) {
            lua_getfield(L, ai->ictl, hyd_sys_axis_name(ai->m, k));
            hydL_ctl_ref(L, lua_gettop(L), &ai->cc[k]);
            lua_pop(L, 1);
        }
    }
}

void hydL_axes_unref(lua_State *L, hydL_axes_inputs *ai)
{
    int k;
    for (k = 0; k < ai->n; k++) {
        hydL_cmd_unref(L, &ai->c[k]);
        hydL_cmd_unref(L, &ai->lc[k]);
        if (ai->closed[k]) hydL_ctl_unref(L, &ai->cc[k]);
    }
}

const char *hydL_axes_error(const hydL_axes_inputs *ai)
{
    int k;
    for (k = 0; k < ai->n; k++) {
        if (ai->c[k].err[0]) return ai->c[k].err;
        if (ai->lc[k].err[0]) return ai->lc[k].err;
        if (ai->cc[k].err[0]) return ai->cc[k].err;
    }
    return NULL;
}

void hydL_axes_read_run(lua_State *L, const char *who, const hyd_model *m, hyd_sim_opts *o)
{
    lua_settop(L, 2);
    hydL_axes_atol_split(L);             /* 3: solver.atol's per-entry keys, or nil */
    hydL_opts_read_run(L, 2, who, o);
    if (!lua_isnil(L, 3)) {
        double *atol_at = lua_newuserdatauv(L, sizeof(double) * (size_t)hyd_sys_nstate(m), 0);
        hydL_axes_atol_at(L, 3, who, m, o, atol_at);
        lua_replace(L, 3);               /* stays at 3, alive for the run */
        o->atol_at = atol_at;
    }
}

hydL_axes_inputs *hydL_axes_run_begin(lua_State *L, const char *who, const hyd_model *m, int si,
                                      hyd_sim_opts *o, run_box **run, int *irun)
{
    const int n = hyd_sys_naxes(m);
    hydL_axes_inputs *ai;
    /* The run exists (closed) before any signal is taken: from here on its __gc
     * releases what it owns, whatever raises. */
    *run = hydL_run_push(L, NULL);
    *irun = lua_gettop(L);
    (*run)->si = si;
    (*run)->sigs = calloc((size_t)(2 * n), sizeof *(*run)->sigs);
    if (!(*run)->sigs) luaL_error(L, "not enough memory");
    (*run)->nsigs = 2 * n;
    ai = hydL_axes_read(L, 2, who, m, si, o, (*run)->sigs);
    hydL_axes_ref(L, ai);
    hydL_interrupt_begin(L);
    return ai;
}

int hydL_axes_run_end(lua_State *L, const char *who, hydL_axes_inputs *ai, run_box *run, int irun,
                      double t_end)
{
    const char *err;
    int k;
    hydL_axes_unref(L, ai);
    if (hydL_interrupt_end(L)) {
        run->r.status = HYD_STATUS_INTERRUPTED;
        for (k = 0; k < ai->n; k++) ai->c[k].err[0] = ai->lc[k].err[0] = ai->cc[k].err[0] = '\0';
    }
    err = hydL_axes_error(ai);
    if (err) {
        hyd_result_free(&run->r);
        return luaL_error(L, "%s: %s", who, err);
    }
    lua_settop(L, irun);     /* the inputs' names and values above it: done with */
    hydL_run_axes_columns(L, run, ai->m);
    hydL_run_finish(L, run, t_end);
    return 1;
}

int hydL_axes_simulate(lua_State *L, const hyd_model *m, int si)
{
    hyd_sim_opts o;
    hydL_axes_inputs *ai;
    run_box *run;
    int irun;

    luaL_checktype(L, 2, LUA_TTABLE);
    hydL_opts_check_keys(L, 2, "simulate", sim_keys);
    hydL_axes_read_run(L, "simulate", m, &o);
    ai = hydL_axes_run_begin(L, "simulate", m, si, &o, &run, &irun);
    hyd_simulate(m, ai->in, &o, &run->r);
    return hydL_axes_run_end(L, "simulate", ai, run, irun, o.t_end);
}

/* --- trim and linearisation ------------------------------------------------ */

/* The SI factor of the state vector's entry i (1 for an inch-lbf system). */
static double entry_factor(const hyd_model *m, int si, int i)
{
    int axis;
    return si ? hyd_states[hyd_sys_state_of(m, i, &axis)].si_factor : 1.0;
}

/* Reads per-axis number `key` of option table t into v[n]: a number for every
 * axis, or a table by axis name (absent axes: dflt; dflt NaN: required). */
static void read_per_axis(lua_State *L, int t, const char *what, const char *key,
                          const hyd_model *m, double dflt, double *v)
{
    const int n = hyd_sys_naxes(m);
    int k, ty;
    char w[80];
    snprintf(w, sizeof w, "%s: %s", what, key);
    lua_settop(L, t);
    push_by_axis(L, t, what, key, m, 1);
    ty = lua_type(L, -1);
    for (k = 0; k < n; k++) {
        v[k] = dflt;
        if (ty == LUA_TTABLE && lua_getfield(L, -1, hyd_sys_axis_name(m, k)) != LUA_TNIL) {
            if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
                luaL_error(L, "%s.%s must be a finite number, got %s", w, hyd_sys_axis_name(m, k),
                           luaL_typename(L, -1));
            v[k] = (double)lua_tonumber(L, -1);
        }
        if (ty == LUA_TTABLE) lua_pop(L, 1);
        if (isnan(v[k]))
            luaL_error(L, "%s.%s (axis %s's operating %s) is required: a number, or a table by axis "
                       "name", w, hyd_sys_axis_name(m, k), hyd_sys_axis_name(m, k), key);
    }
    lua_settop(L, t);
}

/* { x = { aileron = 8.5, ... } or 8.5 for all, ycmd = 0, direction = 1 } (x in
 * the system's units): each axis at rest at its position (hyd_sys_trim, axes.h). */
static void axes_trim(lua_State *L, int t, const char *what, const hyd_model *m, int si,
                      double *y, hyd_mode *mode, double *u)
{
    static const char *const keys[] = { "x", "ycmd", "direction", NULL };
    const int n = hyd_sys_naxes(m);
    double x[HYD_AXES_MAX], dir = 1;
    int idir[HYD_AXES_MAX], k;
    char err[512];
    luaL_checktype(L, t, LUA_TTABLE);
    hydL_opts_check_keys(L, t, what, keys);
    read_per_axis(L, t, what, "x", m, NAN, x);
    read_per_axis(L, t, what, "ycmd", m, 0.0, u);
    if (lua_getfield(L, t, "direction") == LUA_TNUMBER) dir = (double)lua_tonumber(L, -1);
    else if (!lua_isnil(L, -1))
        luaL_error(L, "%s: direction must be 1 or -1, got %s", what, luaL_typename(L, -1));
    lua_pop(L, 1);
    if (dir != 1 && dir != -1) luaL_error(L, "%s: direction must be 1 or -1, got %f", what, (lua_Number)dir);
    for (k = 0; k < n; k++) {
        if (si) x[k] /= hyd_states[HYD_X].si_factor;
        idir[k] = (int)dir;
    }
    if (hyd_sys_trim(m, x, u, idir, y, mode, err, sizeof err) != 0)
        luaL_error(L, "%s: %s", what, err);
}

/* The state y (core units) as a table by state name in the system's units, with
 * ycmd by axis name. */
static void push_state(lua_State *L, const hyd_model *m, int si, const double *y, const double *u)
{
    const int n = hyd_sys_naxes(m), ny = hyd_sys_nstate(m);
    char name[HYD_AXIS_NAME_MAX + 32];
    int i, k;
    lua_createtable(L, 0, ny + 1);
    for (i = 0; i < ny; i++) {
        hyd_sys_state_name(m, i, name, (int)sizeof name);
        lua_pushnumber(L, y[i] * entry_factor(m, si, i));
        lua_setfield(L, -2, name);
    }
    lua_createtable(L, 0, n);
    for (k = 0; k < n; k++) {
        lua_pushnumber(L, u[k]);
        lua_setfield(L, -2, hyd_sys_axis_name(m, k));
    }
    lua_setfield(L, -2, "ycmd");
}

int hydL_axes_trim(lua_State *L, const hyd_model *m, int si)
{
    double y[HYD_SYS_NSTATE] = { 0 }, u[HYD_AXES_MAX];
    hyd_mode mode[HYD_AXES_MAX];
    axes_trim(L, 2, "trim", m, si, y, mode, u);
    push_state(L, m, si, y, u);
    return 1;
}

/* sys:_jacobian{ x =, ycmd =, direction = }: op, A (rows), B (rows of naxes: one
 * input per axis, in axes' order), the state names and each entry's axis (0 for a
 * shared state, else its index from 1), for lua/hyd/linear.lua. SI as l_system.c
 * converts: A_si = K A K^-1, B_si = K B. */
int hydL_axes_jacobian(lua_State *L, const hyd_model *m, int si)
{
    const int n = hyd_sys_naxes(m), ny = hyd_sys_nstate(m);
    double *y, *A, *B, u[HYD_AXES_MAX];
    hyd_mode mode[HYD_AXES_MAX];
    char name[HYD_AXIS_NAME_MAX + 32];
    int i, j, axis;
    /* one userdata for the three arrays (A alone is ny^2): collected whatever raises */
    y = lua_newuserdatauv(L, sizeof(double) * (size_t)(ny + ny * ny + ny * n), 0);
    A = y + ny;
    B = A + ny * ny;
    lua_insert(L, 2);
    memset(y, 0, sizeof(double) * (size_t)ny);
    axes_trim(L, 3, "linearize", m, si, y, mode, u);
    hyd_sys_jacobian(m, mode, y, u, A, B);
    for (i = 0; i < ny; i++) {
        for (j = 0; j < ny; j++) A[i * ny + j] *= entry_factor(m, si, i) / entry_factor(m, si, j);
        for (j = 0; j < n; j++) B[i * n + j] *= entry_factor(m, si, i);
    }
    lua_createtable(L, 0, 6);
    push_state(L, m, si, y, u);
    lua_setfield(L, -2, "op");
    lua_createtable(L, ny, 0);
    for (i = 0; i < ny; i++) {
        hydL_push_vec(L, A + i * ny, ny);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "A");
    lua_createtable(L, ny, 0);
    for (i = 0; i < ny; i++) {
        hydL_push_vec(L, B + i * n, n);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "B");
    lua_createtable(L, ny, 0);
    for (i = 0; i < ny; i++) {
        hyd_sys_state_name(m, i, name, (int)sizeof name);
        lua_pushstring(L, name);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "states");
    lua_createtable(L, ny, 0);
    for (i = 0; i < ny; i++) {
        hyd_sys_state_of(m, i, &axis);
        lua_pushinteger(L, axis + 1);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "state_axis");
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_pushstring(L, hyd_sys_axis_name(m, i));
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "axes");
    return 1;
}

/* sys:axes(): the axis names in order; {} for a system built without axes. */
int hydL_axes_names(lua_State *L, const hyd_model *m)
{
    const int n = m->axes ? hyd_sys_naxes(m) : 0;
    int k;
    lua_createtable(L, n, 0);
    for (k = 0; k < n; k++) {
        lua_pushstring(L, hyd_sys_axis_name(m, k));
        lua_rawseti(L, -2, k + 1);
    }
    return 1;
}
