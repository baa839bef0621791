/* l_sens.c: sys:sensitivity{...} (issue 16): a run of sys:simulate's options
 * plus the columns d(col)/d(section.key), forward sensitivities from CVODES
 * (src/sim/sens.c). Reads and checks the options (unknown keys, parameter
 * paths, columns, the method) before anything is allocated, then hands the
 * sensitivities to the run (l_run.c shows them after the model's columns).
 * A system with several axes names a per-axis parameter by its axis,
 * "axes.aileron.valve.rated_flow", a shared one (the supply's sections) plainly,
 * and its columns as its runs do ("aileron.x", "pacc"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_axes.h"
#include "l_controller.h"
#include "l_run.h"
#include "../model/schema.h"
#include "../model/units.h"
#include "../sim/sens.h"

static const char *const sens_keys[] = { "command", "params", "columns", "t_end",
    "output_dt", "solver", "load_force", "load_torque", "reference", "controller", NULL };

/* The parameter paths of system m a "did you mean" chooses from: "section.key",
 * or for a system with axes each per-axis field as axis `axis`'s
 * ("axes.aileron.valve.deadband") beside the shared ones; into buf/paths. */
typedef char path_buf[HYD_AXIS_NAME_MAX + 80];
static size_t param_paths(const hyd_model *m, int axis, path_buf *buf, const char **paths,
                          size_t max)
{
    size_t i, np = 0;
    for (i = 0; i < hyd_param_nfields && np < max; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        if (m->axes && !hyd_axes_shared_section(f->section))
            snprintf(buf[np], sizeof buf[np], "axes.%s.%s.%s", hyd_sys_axis_name(m, axis),
                     f->section, f->key);
        else
            snprintf(buf[np], sizeof buf[np], "%s.%s", f->section, f->key);
        paths[np] = buf[np];
        np++;
    }
    return np;
}

/* Raises "sensitivity: unknown parameter '<path at idx>'; did you mean ...?"
 * with axis `axis`'s per-axis paths among the names. */
static int unknown_param(lua_State *L, int idx, const hyd_model *m, int axis)
{
    path_buf buf[128];   /* the schema's fields (86 today); param_paths stops at 128 */
    const char *paths[128];
    size_t np = param_paths(m, axis, buf, paths, 128);
    hydL_opts_push_unknown_see(L, idx, "sensitivity", "parameter", paths, np, "hyd.params.schema");
    return lua_error(L);
}

/* The axes' names joined by ", " (at most HYD_AXES_MAX of them). */
static const char *axis_list(lua_State *L, const hyd_model *m)
{
    luaL_Buffer b;
    int a;
    luaL_buffinit(L, &b);
    for (a = 0; a < hyd_sys_naxes(m); a++) {
        if (a) luaL_addstring(&b, ", ");
        luaL_addstring(&b, hyd_sys_axis_name(m, a));
    }
    luaL_pushresult(&b);
    return lua_tostring(L, -1);
}

/* The axis named by name's first len bytes: its index; raises "sensitivity:
 * <what>[k]: unknown axis '<name>'; did you mean ...?" when m has none. */
static int axis_named(lua_State *L, const hyd_model *m, const char *name, size_t len,
                      const char *what, int k)
{
    const char *names[HYD_AXES_MAX];
    char an[HYD_AXIS_NAME_MAX], w[64];
    int a;
    if (len < sizeof an) {
        memcpy(an, name, len);
        an[len] = '\0';
        if ((a = hyd_sys_axis_find(m, an)) >= 0) return a;
    }
    for (a = 0; a < hyd_sys_naxes(m); a++) names[a] = hyd_sys_axis_name(m, a);
    snprintf(w, sizeof w, "sensitivity: %s[%d]", what, k);
    lua_pushlstring(L, name, len);
    hydL_opts_push_unknown(L, -1, w, "axis", names, (size_t)hyd_sys_naxes(m));
    return lua_error(L);
}

/* params[k] (the string at idx) of a system with axes: "axes.<axis>.<section>.<key>"
 * for a per-axis section, "<section>.<key>" for a shared one; its field, its axis
 * into *axis (-1: shared). Raises naming it, with the nearest axis or path. */
static const hyd_param_field *axes_param(lua_State *L, int idx, int k, const hyd_model *m,
                                         int *axis)
{
    const char *path = lua_tostring(L, idx), *rest, *dot;
    const hyd_param_field *f;
    if (strncmp(path, "axes.", 5) != 0) {
        if (!(f = hyd_param_find_path(path))) unknown_param(L, idx, m, 0);
        if (!hyd_axes_shared_section(f->section))
            luaL_error(L, "sensitivity: params[%d] = \"%s\": %s is per axis in a system with axes: "
                       "name its axis, axes.<axis>.%s.%s (axes: %s)", k, path, f->section,
                       f->section, f->key, axis_list(L, m));
        *axis = -1;
        return f;
    }
    rest = path + 5;
    dot = strchr(rest, '.');
    *axis = axis_named(L, m, rest, dot ? (size_t)(dot - rest) : strlen(rest), "params", k);
    if (!dot || !(f = hyd_param_find_path(dot + 1))) unknown_param(L, idx, m, *axis);
    if (hyd_axes_shared_section(f->section))
        luaL_error(L, "sensitivity: params[%d] = \"%s\": %s is shared by every axis (one "
                   "supply): its path is %s.%s", k, path, f->section, f->section, f->key);
    return f;
}

/* The PID's gains a sensitivity takes, HYD_PID_KP + i, and their units in
 * in-lbf and SI (l_controller.c's pid_units, with the length). */
static const char *const gain_keys[] = { "kp", "ki", "kd" };
static const char *const gain_units[2][3] = { { "1/in", "1/(in s)", "s/in" },
                                              { "1/m", "1/(m s)", "s/m" } };

/* params[k] = path: "controller.kp" (ki, kd; a set with axes: "axes.<axis>.
 * controller.kp") is a gain of the closed loop's PID (that axis's, into *axis),
 * HYD_PID_KP ..; 0 for a path that is not a controller's. Raises for another
 * controller key, or without a PID. */
static int gain_param(lua_State *L, const char *path, int k, const hyd_model *m,
                      const hyd_sens_opts *so, int *axis)
{
    const char *key;
    int g;
    if (m->axes && strncmp(path, "axes.", 5) == 0) {
        const char *rest = path + 5, *dot = strchr(rest, '.');
        if (!dot || strncmp(dot + 1, "controller.", 11) != 0) return 0;
        *axis = axis_named(L, m, rest, (size_t)(dot - rest), "params", k);
        key = dot + 12;
    } else if (strncmp(path, "controller.", 11) == 0) {
        if (m->axes)
            luaL_error(L, "sensitivity: params[%d] = \"%s\": a set with axes has a controller per "
                       "axis: its gains are axes.<axis>.%s (axes: %s)", k, path, path,
                       axis_list(L, m));
        *axis = 0;
        key = path + 11;
    } else {
        return 0;
    }
    if (!so->pid[*axis])
        luaL_error(L, "sensitivity: params[%d] = \"%s\" is a controller gain: it needs a closed "
                   "loop (reference and controller = hyd.controller.pid{...}%s)", k, path,
                   m->axes ? " for its axis" : "");
    for (g = 0; g < 3; g++)
        if (strcmp(key, gain_keys[g]) == 0) return HYD_PID_KP + g;
    return luaL_error(L, "sensitivity: params[%d] = \"%s\": expected controller.kp, "
                      "controller.ki or controller.kd (rate_hz moves the samples; the limits "
                      "and the filter are not sensitivity parameters)", k, path);
}

/* params = { "section.key", ... }: each a continuous parameter of the system.
 * Pushes the list of their paths as the run names them. */
static void read_params(lua_State *L, int t, const hyd_model *m, hyd_sens_opts *so)
{
    char err[512];
    lua_Integer k, n;
    int names;
    if (lua_getfield(L, t, "params") != LUA_TTABLE)
        luaL_error(L, "sensitivity: params must be a list of parameter paths "
                   "(\"fluid.bulk_modulus\", ...), got %s", luaL_typename(L, -1));
    n = luaL_len(L, -1);
    if (n < 1 || n > HYD_SENS_MAXP)
        luaL_error(L, "sensitivity: params must list 1 to %d parameter paths, got %d",
                   HYD_SENS_MAXP, (int)n);
    lua_createtable(L, (int)n, 0);
    names = lua_gettop(L);
    so->np = (int)n;
    for (k = 1; k <= n; k++) {
        const hyd_param_field *f;
        int j, axis = 0, a, g;
        if (lua_rawgeti(L, names - 1, k) != LUA_TSTRING)
            luaL_error(L, "sensitivity: params[%d] must be a parameter path (a string), got %s",
                       (int)k, luaL_typename(L, -1));
        if ((g = gain_param(L, lua_tostring(L, -1), (int)k, m, so, &axis)) != 0) {
            for (j = 0; j < (int)k - 1; j++)
                if (so->gain[j] == g && so->axis[j] == axis)
                    luaL_error(L, "sensitivity: params[%d] = \"%s\" is params[%d] again",
                               (int)k, lua_tostring(L, -1), j + 1);
            so->par[k - 1] = NULL;
            so->gain[k - 1] = g;
            so->axis[k - 1] = axis;
            lua_rawseti(L, names, k);
            continue;
        }
        if (m->axes) {
            f = axes_param(L, -1, (int)k, m, &axis);
        } else if (!(f = hyd_param_find_path(lua_tostring(L, -1)))) {
            unknown_param(L, -1, m, 0);   /* "unknown parameter 'x'; did you mean ...?" */
        }
        if (axis >= 0 && m->axes)
            lua_pushfstring(L, "axes.%s.%s.%s", hyd_sys_axis_name(m, axis), f->section, f->key);
        else
            lua_pushfstring(L, "%s.%s", f->section, f->key);
        for (j = 0; j < (int)k - 1; j++)
            if (so->par[j] && so->par[j]->off == f->off && so->axis[j] == axis)
                luaL_error(L, "sensitivity: params[%d] = \"%s\" is params[%d] again "
                           "(valve.tau and valve.bandwidth_hz are one parameter)", (int)k,
                           lua_tostring(L, -1), j + 1);
        /* a shared field moves every axis: each must allow it */
        for (a = axis < 0 ? 0 : axis; a < (axis < 0 ? hyd_sys_naxes(m) : axis + 1); a++)
            if (hyd_sens_param_check(hyd_sys_axis(m, a), f, err, sizeof err))
                luaL_error(L, "sensitivity: params[%d] = \"%s\" %s", (int)k, lua_tostring(L, -1),
                           err);
        so->par[k - 1] = f;
        so->axis[k - 1] = axis;
        lua_rawseti(L, names, k);
        lua_pop(L, 1);
    }
    lua_remove(L, names - 1);
}

/* The column kinds axis k of m shows (hyd_column_shown): a motor's, lines. */
static int axis_kind(const hyd_model *m, int k)
{
    const hyd_model *a = hyd_sys_axis(m, k);
    return (a->p.kind == HYD_ACT_ROTARY ? HYD_KIND_ROTARY : 0) | (a->nline ? HYD_KIND_LINES : 0);
}

/* columns[k] = name (at idx) of a system with axes: "aileron.x" (a column of one
 * axis) or "pacc" (the shared block's: shared columns and the axes' totals). Its
 * row of hyd_columns; its axis into *axis (-1: shared). */
static int axes_column(lua_State *L, int idx, int k, const hyd_model *m, int si, int *axis)
{
    const char *name = lua_tostring(L, idx), *dot = strchr(name, '.');
    int c;
    if (!dot) {
        c = hydL_columns_find(L, name, si, 0, 0, "sensitivity");
        if (hyd_columns[c].scope == HYD_SCOPE_AXIS)
            luaL_error(L, "sensitivity: columns[%d] = '%s' is per axis in a system with axes: "
                       "name its axis, '<axis>.%s' (axes: %s)", k, name, name, axis_list(L, m));
        *axis = -1;
        return c;
    }
    *axis = axis_named(L, m, name, (size_t)(dot - name), "columns", k);
    c = hydL_columns_find(L, dot + 1, si, 0, axis_kind(m, *axis), "sensitivity");
    if (hyd_columns[c].scope == HYD_SCOPE_SHARED)
        luaL_error(L, "sensitivity: columns[%d] = '%s': %s is shared by every axis (one supply): "
                   "its column is '%s'", k, name, dot + 1, dot + 1);
    return c;
}

/* columns = { "x", ... } (default: the system's states with a column): stored, state-derived
 * columns that the run shows; rows of hyd_columns into rows. Pushes the list of
 * their names as the run shows them. */
static int read_columns(lua_State *L, int t, const hyd_model *m, int si, hyd_sens_opts *so,
                        int *rows)
{
    const int maxcol = HYD_NCOL * (m->axes ? 1 + hyd_sys_naxes(m) : 1);
    lua_Integer k, n;
    int names;
    if (lua_getfield(L, t, "columns") == LUA_TNIL) {
        int i, ns = hyd_sys_nstate(m), nc = 0, axis;
        char name[HYD_AXIS_NAME_MAX + 32];
        lua_createtable(L, ns, 0);
        for (i = 0; i < ns; i++) {   /* a segmented line's states have no column */
            const int c = hyd_column_find(hyd_states[hyd_sys_state_of(m, i, &axis)].name);
            if (c < 0) continue;
            rows[nc] = c;
            so->col[nc] = hyd_columns[c].src;
            so->col_axis[nc] = axis;
            hyd_sys_state_name(m, i, name, (int)sizeof name);   /* "aileron.x", "pnode" */
            lua_pushstring(L, m->axes ? name : hyd_columns[c].name);
            lua_rawseti(L, -2, ++nc);
        }
        lua_remove(L, -2);
        return so->ncol = nc;
    }
    if (!lua_istable(L, -1))
        luaL_error(L, "sensitivity: columns must be a list of column names, got %s",
                   luaL_typename(L, -1));
    n = luaL_len(L, -1);
    if (n < 1 || n > maxcol)
        luaL_error(L, "sensitivity: columns must list 1 to %d columns, got %d", maxcol, (int)n);
    lua_createtable(L, (int)n, 0);
    names = lua_gettop(L);
    for (k = 1; k <= n; k++) {
        int c, axis = 0;
        if (lua_rawgeti(L, names - 1, k) != LUA_TSTRING)
            luaL_error(L, "sensitivity: columns[%d] must be a column name, got %s", (int)k,
                       luaL_typename(L, -1));
        if (m->axes)
            c = axes_column(L, -1, (int)k, m, si, &axis);
        else
            c = hydL_columns_find(L, lua_tostring(L, -1), si, 0, (m->p.kind == HYD_ACT_ROTARY)
                                  | (m->nline ? HYD_KIND_LINES : 0), "sensitivity");
        /* a closed loop's ycmd is the PID's held output, which moves with p */
        if (hyd_columns[c].src == HYD_COL_T
            || (hyd_columns[c].src == HYD_COL_YCMD && !so->pid[axis < 0 ? 0 : axis])
            || hyd_columns[c].src == HYD_COL_STUCK)
            luaL_error(L, "sensitivity: columns[%d] = '%s' is %s, not a state-derived value",
                       (int)k, lua_tostring(L, -1), hyd_columns[c].src == HYD_COL_T ? "the time"
                       : hyd_columns[c].src == HYD_COL_YCMD ? "the command (an input)"
                       : "a discrete flag");
        rows[k - 1] = c;
        so->col[k - 1] = hyd_columns[c].src;
        so->col_axis[k - 1] = axis;
        if (!m->axes) {               /* its name as the table spells it */
            lua_pop(L, 1);
            lua_pushstring(L, hyd_columns[c].name);
        }
        lua_rawseti(L, names, k);
    }
    lua_remove(L, names - 1);
    return so->ncol = (int)n;
}

/* u as a factor in a unit ratio: parenthesised when it holds a space or a slash. */
static void unit_part(luaL_Buffer *b, const char *u)
{
    int paren = strchr(u, ' ') || strchr(u, '/');
    if (paren) luaL_addchar(b, '(');
    luaL_addstring(b, u);
    if (paren) luaL_addchar(b, ')');
}

/* The SI factor of parameter f in system m (its schema factor, times the set's
 * own gallon for the gal/gpm fields). */
static double param_si_factor(const hyd_model *m, const hyd_param_field *f)
{
    const hyd_param_field *per = f->si_per ? hyd_param_find_path(f->si_per) : NULL;
    return f->si_factor * (per ? hyd_param_load(&m->p, per) : 1.0);
}

/* The run's sensitivity columns d(col)/d(path), in the run's units: names and
 * units into one block (run->snames), descriptors into run->scol. The columns'
 * and parameters' names are the lists at ic and ip (read_columns, read_params). */
static void sens_columns(lua_State *L, run_box *run, const hyd_model *m, const hyd_sens_opts *so,
                         const int *rows, int ic, int ip)
{
    size_t total = 0, at = 0;
    int q, j, idx = 0, nsc = so->ncol * so->np;
    char *names;
    const int top = lua_gettop(L);
    luaL_checkstack(L, 2 * nsc + 8, "sensitivity: too many columns");
    /* the names and units as Lua strings first (may raise: nothing owned yet) */
    for (q = 0; q < so->ncol; q++)
        for (j = 0; j < so->np; j++) {
            const hyd_column *h = &hyd_columns[rows[q]];
            const hyd_param_field *f = so->par[j];
            const char *cu = run->si ? h->si_unit : h->unit;
            const char *pu = !f ? gain_units[run->si != 0][so->gain[j] - HYD_PID_KP]
                           : run->si ? f->si_unit : f->unit;
            luaL_Buffer b;
            lua_rawgeti(L, ic, q + 1);
            lua_rawgeti(L, ip, j + 1);
            lua_pushfstring(L, "d(%s)/d(%s)", lua_tostring(L, -2), lua_tostring(L, -1));
            lua_replace(L, -3);
            lua_pop(L, 1);
            luaL_buffinit(L, &b);
            if (strcmp(pu, "-") == 0) luaL_addstring(&b, cu);
            else {
                if (strcmp(cu, "-") == 0) luaL_addchar(&b, '1');
                else unit_part(&b, cu);
                luaL_addchar(&b, '/');
                unit_part(&b, pu);
            }
            luaL_pushresult(&b);
            total += lua_rawlen(L, -1) + lua_rawlen(L, -2) + 2;
        }
    run->scol = calloc((size_t)nsc, sizeof *run->scol);
    names = run->snames = malloc(total);
    if (!run->scol || !names) luaL_error(L, "sensitivity: out of memory (column names)");
    for (q = 0; q < so->ncol; q++)
        for (j = 0; j < so->np; j++, idx++) {
            const hyd_column *h = &hyd_columns[rows[q]];
            run_col *rc = &run->scol[idx];
            size_t ln = lua_rawlen(L, top + 2 * idx + 1), lu = lua_rawlen(L, top + 2 * idx + 2);
            memcpy(names + at, lua_tostring(L, top + 2 * idx + 1), ln + 1);
            rc->name = names + at;
            at += ln + 1;
            memcpy(names + at, lua_tostring(L, top + 2 * idx + 2), lu + 1);
            rc->unit = names + at;
            at += lu + 1;
            rc->src = RUN_SENS_SRC + q * so->np + j;
            /* a gain is in the system's own units already */
            rc->scale = !run->si ? 1.0 : !so->par[j] ? h->si_factor
                      : h->si_factor / param_si_factor(hyd_sys_axis(m, m->axes
                        && so->axis[j] >= 0 ? so->axis[j] : 0), so->par[j]);
        }
    run->nscol = nsc;
    lua_settop(L, top);
}

/* The run on top (its sensitivities computed): run.sensitivity = { params,
 * columns (the lists at ip and ic), sens_rhs_evals, jumps, nondiff }. */
static void sens_table(lua_State *L, run_box *run, int ip, int ic)
{
    lua_getiuservalue(L, -1, 1);
    lua_createtable(L, 0, 5);
    lua_pushvalue(L, ip);
    lua_setfield(L, -2, "params");
    lua_pushvalue(L, ic);
    lua_setfield(L, -2, "columns");
    hydL_setint(L, "sens_rhs_evals", run->sens.sens_rhs_evals);
    hydL_setint(L, "jumps", run->sens.jumps);
    hydL_setint(L, "nondiff", run->sens.nondiff);
    lua_setfield(L, -2, "sensitivity");
    lua_pop(L, 1);
}

/* sys:sensitivity of a system with axes, its options read up to the inputs
 * (ip, ic: the parameters' and columns' names): each axis's command and load
 * by axis name, as sys:simulate takes them (l_axes.c). */
static int axes_sensitivity(lua_State *L, const hyd_model *m, int si, hyd_sim_opts *o,
                            const hyd_sens_opts *so, const int *rows, int ip, int ic)
{
    run_box *run;
    int irun;
    hydL_axes_inputs *ai = hydL_axes_run_begin(L, "sensitivity", m, si, o, &run, &irun);
    hyd_sensitivity(m, ai->in, o, so, &run->r, &run->sens);
    if (run->sens.nrows < run->r.nrows) run->r.nrows = run->sens.nrows;  /* rows of both */
    hydL_axes_run_end(L, "sensitivity", ai, run, irun, o->t_end);
    sens_columns(L, run, m, so, rows, ic, ip);
    sens_table(L, run, ip, ic);
    return 1;
}

/* The closed loop's controller at ictl (not nil), for a one-axis system: a
 * hyd.controller.pid, read into cc and ctl as sys:simulate reads it; o->ctl set.
 * Raises for a Lua controller, a command beside it. */
static ctl_ctx *read_pid(lua_State *L, int si, int ictl, hyd_sim_opts *o, hyd_controller *ctl)
{
    ctl_ctx *cc;
    if (lua_getfield(L, 2, "command") != LUA_TNIL)
        luaL_error(L, "sensitivity: give either command (open loop) or reference and "
                   "controller (closed loop), not both");
    if (lua_getfield(L, 2, "reference") == LUA_TNIL)
        luaL_error(L, "sensitivity: a controller needs a reference (the position to follow: "
                   "a signal, number or function)");
    lua_pop(L, 2);
    cc = lua_newuserdatauv(L, sizeof *cc, 0);   /* the GC's, whatever raises later */
    memset(cc, 0, sizeof *cc);
    cc->L = L;
    hyd_columns_scale(si, cc->scale);
    hydL_ctl_read(L, ictl, cc, ctl);
    if (!cc->is_pid)
        luaL_error(L, "sensitivity: controller: a Lua controller's law is a Lua function, "
                   "which has no derivative to carry through its samples: use "
                   "hyd.controller.pid{...}");
    if (o->t_end * ctl->rate_hz > 1e7)
        luaL_error(L, "sensitivity: t_end * controller rate_hz = %f samples is more than 1e7",
                   (lua_Number)(o->t_end * ctl->rate_hz));
    o->ctl = ctl;
    return cc;
}

/* A set with axes in closed loop: controller = { <axis> = hyd.controller.pid{...} }
 * at ictl, each axis's PID into so->pid (NULL: that axis open). Raises for a Lua
 * controller, by axis; the rest hydL_axes_read checks, as sys:simulate's. */
static void axes_pids(lua_State *L, const hyd_model *m, int ictl, hyd_sens_opts *so)
{
    int k;
    if (!lua_istable(L, ictl)) return;
    for (k = 0; k < hyd_sys_naxes(m); k++) {
        lua_getfield(L, ictl, hyd_sys_axis_name(m, k));
        so->pid[k] = hydL_pid_cfg(L, -1);
        if (!so->pid[k] && lua_istable(L, -1))
            luaL_error(L, "sensitivity: controller.%s: a Lua controller's law is a Lua function, "
                       "which has no derivative to carry through its samples: use "
                       "hyd.controller.pid{...}", hyd_sys_axis_name(m, k));
        lua_pop(L, 1);
    }
}

/* sys:sensitivity{ command | reference + controller, params = { paths }, columns
 * = { names }, t_end, output_dt, solver, load_force | load_torque } -> a hyd.Run
 * with the columns d(col)/d(path) and run.sensitivity = { params, columns,
 * sens_rhs_evals, jumps, nondiff }. Open loop, or closed by a hyd.controller.pid
 * (its gains "controller.kp" among the params); BDF or Adams; a system with axes
 * takes its inputs by axis name, a closed loop its PIDs by axis. */
static int system_sensitivity(lua_State *L)
{
    int si, rotary, src, iload, ip, ic, ictl = 0;
    double xs[HYD_NCOL];
    const hyd_model *m = hydL_system_model(L, 1, &si);
    hyd_sim_opts o;
    cmd_ctx c, lc;
    ctl_ctx *cc = NULL;
    hyd_controller ctl;
    hyd_input in, lin;
    run_box *run;
    /* (hyd_sens_opts and the rows: some 9 KB with HYD_AXES_MAX axes' columns) */
    struct { hyd_sens_opts so; int rows[HYD_SENS_MAXCOL]; } *w;
    rotary = m->p.kind == HYD_ACT_ROTARY;

    luaL_checktype(L, 2, LUA_TTABLE);
    hydL_opts_check_keys(L, 2, "sensitivity", sens_keys);
    if (m->axes) hydL_axes_read_run(L, "sensitivity", m, &o);   /* solver.atol["aileron.x"] */
    else hydL_opts_read_run(L, 2, "sensitivity", &o);
    if (o.method == HYD_METHOD_RK4 || o.method == HYD_METHOD_ERK)
        luaL_error(L, "sensitivity: solver.method = \"%s\": expected \"bdf\" or \"adams\" "
                   "(CVODES integrates the sensitivities with the states)",
                   hyd_method_names[o.method]);
    if (lua_getfield(L, 2, "controller") != LUA_TNIL) {
        ictl = lua_gettop(L);
        if (!m->axes) cc = read_pid(L, si, ictl, &o, &ctl);
    } else if (lua_getfield(L, 2, "reference") != LUA_TNIL) {
        luaL_error(L, "sensitivity: reference needs a controller (closed loop); an open loop "
                   "takes command");
    }
    w = lua_newuserdatauv(L, sizeof *w, 0);
    memset(w, 0, sizeof *w);
    if (cc) w->so.pid[0] = &cc->pid;
    else if (ictl) axes_pids(L, m, ictl, &w->so);
    hyd_columns_scale(si, xs);   /* the controllers' measurements: the system's units */
    w->so.pid_xscale = xs[HYD_COL_X];
    read_params(L, 2, m, &w->so);
    ip = lua_gettop(L);
    read_columns(L, 2, m, si, &w->so, w->rows);
    ic = lua_gettop(L);
    if (m->axes) return axes_sensitivity(L, m, si, &o, &w->so, w->rows, ip, ic);
    if (lua_getfield(L, 2, cc ? "reference" : "command") == LUA_TNIL)
        luaL_error(L, "sensitivity: command is required (a signal, number or function), or "
                   "reference and controller");
    src = lua_gettop(L);
    if (lua_getfield(L, 2, rotary ? "load_force" : "load_torque") != LUA_TNIL)
        luaL_error(L, rotary ? "sensitivity: load_force (%s) is for a linear actuator; "
                   "actuator.kind = \"rotary\" takes load_torque"
                   : "sensitivity: load_torque (%s) is for a rotary actuator; a linear one "
                   "takes load_force", luaL_typename(L, -1));
    lua_pop(L, 1);
    hydL_cmd_read(L, src, cc ? "reference" : "command", &c, &in);
    /* a reference is a position: into the core's inches, as sys:simulate */
    if (cc) hydL_cmd_scale(L, &c, &in, 1.0 / cc->scale[HYD_COL_X]);
    lua_getfield(L, 2, rotary ? "load_torque" : "load_force");
    iload = lua_gettop(L);

    run = hydL_run_push(L, c.sig);      /* owns the signal from here on */
    run->si = si;
    run->rotary = rotary | (m->nline ? HYD_KIND_LINES : 0);   /* column kinds */
    memset(&lc, 0, sizeof lc);
    if (hydL_load_read_as(L, iload, rotary ? "load_torque" : "load_force",
                          si ? (rotary ? HYD_N_PER_LBF * HYD_M_PER_IN : HYD_N_PER_LBF) : 0,
                          &lc, &lin)) {
        run->load = lc.sig;
        o.load = &lin;
    }
    sens_columns(L, run, m, &w->so, w->rows, ic, ip);
    hydL_cmd_ref(L, &c);
    if (o.load) hydL_cmd_ref(L, &lc);
    hydL_interrupt_begin(L);
    hyd_sensitivity(m, &in, &o, &w->so, &run->r, &run->sens);
    hydL_cmd_unref(L, &c);
    if (o.load) hydL_cmd_unref(L, &lc);
    if (hydL_interrupt_end(L)) {
        run->r.status = HYD_STATUS_INTERRUPTED;
        c.err[0] = lc.err[0] = '\0';
    }
    if (run->sens.nrows < run->r.nrows) run->r.nrows = run->sens.nrows;  /* rows of both */
    if (c.err[0] || lc.err[0]) {
        hyd_result_free(&run->r);
        return luaL_error(L, "sensitivity: %s", c.err[0] ? c.err : lc.err);
    }
    hydL_run_finish(L, run, o.t_end);
    sens_table(L, run, ip, ic);
    return 1;
}

int hydL_sens_open(lua_State *L)
{
    lua_getfield(L, -1, "System");      /* the method table l_system.c made */
    lua_pushcfunction(L, system_sensitivity);
    lua_setfield(L, -2, "sensitivity");
    lua_pop(L, 1);
    return 0;
}
