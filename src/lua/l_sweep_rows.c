/* l_sweep_rows.c: what core.sweep (l_sweep.c) gives each row, its job, of its
 * own beyond the set: a study varying PID gains, each row's PID (one axis) or
 * PIDs by axis name; a study of sets with axes, each row's per-entry tolerances
 * in its own system's vector; and the load, load_force or a motor's load_torque
 * by the rows' actuator. All read on the calling thread before any worker starts;
 * what they allocate lives in userdata left on the stack. */
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "l_sweep_rows.h"
#include "../model/units.h"

/* controllers = { pid1, pid2, ... }: each set's own hyd.PID (a study varying
 * "controller.kp"), in place of the study's controller, which must be a hyd.PID
 * too (cc: its context, whose unit scales each run shares). The contexts live
 * in a userdata left on the stack. */
void hydL_sweep_controllers(lua_State *L, int idx, const ctl_ctx *cc, hyd_sweep_job *jobs,
                            size_t njobs)
{
    typedef struct { ctl_ctx c; hyd_controller ctl; } own_ctl;
    own_ctl *own;
    size_t k;
    if (!cc || !cc->is_pid)
        luaL_error(L, "hyd.sweep: controllers (one hyd.PID per set) need controller = "
                   "hyd.controller.pid{...}");
    if (!lua_istable(L, idx) || (size_t)luaL_len(L, idx) != njobs)
        luaL_error(L, "hyd.sweep: controllers must be an array of one hyd.PID per set (%d)",
                   (int)njobs);
    own = lua_newuserdatauv(L, (njobs ? njobs : 1) * sizeof *own, 0);
    for (k = 0; k < njobs; k++) {
        memset(&own[k], 0, sizeof own[k]);
        lua_rawgeti(L, idx, (lua_Integer)k + 1);
        hydL_ctl_read(L, lua_gettop(L), &own[k].c, &own[k].ctl);
        if (!own[k].c.is_pid)
            luaL_error(L, "hyd.sweep: controllers[%d] must be a hyd.PID", (int)k + 1);
        memcpy(own[k].c.scale, cc->scale, sizeof own[k].c.scale);
        own[k].c.L = L;
        jobs[k].ctl = &own[k].ctl;
        lua_pop(L, 1);
    }
}

/* 1 when the value on top is a row's own controller for axis a: not nil, and not
 * the study's controller.<axis> itself (paths.controller copies the study's table
 * and replaces the axes whose gains the row varies). */
static int own_axis_ctl(lua_State *L, const hydL_axes_inputs *ai, int a)
{
    int own;
    if (lua_isnil(L, -1)) return 0;
    if (!lua_istable(L, ai->ictl)) return 1;   /* no study controllers: refused by the caller */
    lua_getfield(L, ai->ictl, hyd_sys_axis_name(ai->m, a));
    own = !lua_rawequal(L, -1, -2);
    lua_pop(L, 1);
    return own;
}

/* The same for a study of a set with axes: controllers = { { aileron = pid, ... },
 * ... }, each set's controllers by axis name (a study varying
 * "axes.aileron.controller.kp"). Each job gets its own array of the axes'
 * controllers, a copy of the study's (ai) with the row's own PIDs put in; an axis
 * with one must run a hyd.PID in the study too. Contexts only for those (a
 * context holds a message buffer); all in userdata left on the stack. */
void hydL_sweep_axes_controllers(lua_State *L, int idx, const hydL_axes_inputs *ai,
                                 hyd_sweep_job *jobs, size_t njobs)
{
    const int n = ai->n;
    hyd_controller *ctl;
    ctl_ctx *ctx;
    size_t k, nown = 0, used = 0;
    int a;
    if (!lua_istable(L, idx) || (size_t)luaL_len(L, idx) != njobs)
        luaL_error(L, "hyd.sweep: controllers must be an array of one table of hyd.PIDs by axis "
                   "name per set (%d)", (int)njobs);
    for (k = 0; k < njobs; k++) {
        if (lua_rawgeti(L, idx, (lua_Integer)k + 1) != LUA_TTABLE)
            luaL_error(L, "hyd.sweep: controllers[%d] must be a table of hyd.PIDs by axis name",
                       (int)k + 1);
        for (a = 0; a < n; a++) {
            lua_getfield(L, -1, hyd_sys_axis_name(ai->m, a));
            nown += (size_t)own_axis_ctl(L, ai, a);
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    ctl = lua_newuserdatauv(L, (njobs ? njobs : 1) * (size_t)n * sizeof *ctl, 0);
    ctx = lua_newuserdatauv(L, (nown ? nown : 1) * sizeof *ctx, 0);
    for (k = 0; k < njobs; k++) {
        lua_rawgeti(L, idx, (lua_Integer)k + 1);
        for (a = 0; a < n; a++) {
            hyd_controller *c = &ctl[k * (size_t)n + (size_t)a];
            const char *name = hyd_sys_axis_name(ai->m, a);
            *c = ai->ctl[a];             /* the study's (update NULL: open loop) */
            lua_getfield(L, -1, name);
            if (own_axis_ctl(L, ai, a)) {
                ctl_ctx *cc = &ctx[used++];
                memset(cc, 0, sizeof *cc);
                hydL_ctl_read(L, lua_gettop(L), cc, c);
                if (!cc->is_pid || !ai->closed[a] || !ai->cc[a].is_pid)
                    luaL_error(L, "hyd.sweep: controllers[%d].%s: a hyd.PID in place of the "
                               "study's controller.%s, which must be a hyd.PID", (int)k + 1,
                               name, name);
                memcpy(cc->scale, ai->cc[a].scale, sizeof cc->scale);
                cc->L = L;
            }
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
        jobs[k].ctl = &ctl[k * (size_t)n];
    }
}

/* The load of a study of one axis, as sys:simulate reads it (l_load.c): load_force
 * for a cylinder, load_torque (lbf in, N m in SI) for a motor, the other refused;
 * so it is read after the sets, whose actuator says which (rows that mix the two
 * take neither). Pushes the value (nil: none); 1 when there is one. */
int hydL_sweep_load(lua_State *L, const hyd_sweep_job *jobs, size_t njobs, int si, cmd_ctx *c,
                    hyd_input *in)
{
    static const char *const name[] = { "load_force", "load_torque" };
    int rotary = -1, given[2], r;
    size_t k;
    for (k = 0; k < njobs; k++) {
        if (jobs[k].skip) continue;
        r = jobs[k].m.p.kind == HYD_ACT_ROTARY;
        rotary = rotary < 0 || rotary == r ? r : 2;
    }
    for (r = 0; r < 2; r++) {
        given[r] = lua_getfield(L, 2, name[r]) != LUA_TNIL;
        lua_pop(L, 1);
    }
    if (rotary == 2 && (given[0] || given[1]))
        luaL_error(L, "hyd.sweep: %s: the rows mix linear and rotary actuators (actuator.kind), "
                   "which take load_force and load_torque", name[given[1]]);
    if (rotary < 0 || rotary == 2) rotary = given[1];   /* no runs: check what is given */
    if (given[!rotary])
        luaL_error(L, rotary ? "hyd.sweep: load_force is for a linear actuator; actuator.kind = "
                   "\"rotary\" takes load_torque (lbf in, N m in SI)" : "hyd.sweep: load_torque is "
                   "for a rotary actuator (actuator.kind = \"rotary\"); a linear one takes load_force");
    lua_getfield(L, 2, name[rotary]);
    return hydL_load_read_as(L, -1, name[rotary], si ? (rotary ? HYD_N_PER_LBF * HYD_M_PER_IN
                             : HYD_N_PER_LBF) : 0, c, in);
}

/* Each row's solver.atol per entry (the table at idx: "aileron.x" = 1e-9) in its
 * own system's vector, from o's by-state tolerances (hydL_axes_atol_at). */
void hydL_sweep_axes_atol(lua_State *L, int idx, const hyd_sim_opts *o, hyd_sweep_job *jobs,
                          size_t njobs)
{
    size_t k, total = 0, off = 0;
    double *at;
    for (k = 0; k < njobs; k++) total += jobs[k].skip ? 0 : (size_t)hyd_sys_nstate(&jobs[k].m);
    at = lua_newuserdatauv(L, (total ? total : 1) * sizeof *at, 0);
    for (k = 0; k < njobs; k++) {
        if (jobs[k].skip) continue;
        hydL_axes_atol_at(L, idx, "hyd.sweep", &jobs[k].m, o, at + off);
        jobs[k].atol_at = at + off;
        off += (size_t)hyd_sys_nstate(&jobs[k].m);
    }
}
