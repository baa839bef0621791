/* l_sens.c: sys:sensitivity{...} (issue 16): a run of sys:simulate's options
 * plus the columns d(col)/d(section.key), forward sensitivities from CVODES
 * (src/sim/sens.c). Reads and checks the options (unknown keys, parameter
 * paths, columns, the method) before anything is allocated, then hands the
 * sensitivities to the run (l_run.c shows them after the model's columns). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"
#include "../model/schema.h"
#include "../model/units.h"
#include "../sim/sens.h"

static const char *const sens_keys[] = { "command", "params", "columns", "t_end",
    "output_dt", "solver", "load_force", "load_torque", "reference", "controller", NULL };

/* params = { "section.key", ... }: each a continuous parameter of the system. */
static void read_params(lua_State *L, int t, const hyd_model *m, hyd_sens_opts *so)
{
    const char *paths[256];
    char buf[256][64], err[512];
    size_t i, np = 0;
    lua_Integer k, n;
    for (i = 0; i < hyd_param_nfields && np < 256; i++) {
        snprintf(buf[np], sizeof buf[np], "%s.%s", hyd_param_fields[i].section,
                 hyd_param_fields[i].key);
        paths[np] = buf[np];
        np++;
    }
    if (lua_getfield(L, t, "params") != LUA_TTABLE)
        luaL_error(L, "sensitivity: params must be a list of parameter paths "
                   "(\"fluid.bulk_modulus\", ...), got %s", luaL_typename(L, -1));
    n = luaL_len(L, -1);
    if (n < 1 || n > HYD_SENS_MAXP)
        luaL_error(L, "sensitivity: params must list 1 to %d parameter paths, got %d",
                   HYD_SENS_MAXP, (int)n);
    so->np = (int)n;
    for (k = 1; k <= n; k++) {
        const hyd_param_field *f;
        int j;
        if (lua_rawgeti(L, -1, k) != LUA_TSTRING)
            luaL_error(L, "sensitivity: params[%d] must be a parameter path (a string), got %s",
                       (int)k, luaL_typename(L, -1));
        f = hyd_param_find_path(lua_tostring(L, -1));
        if (!f) {   /* "unknown parameter 'x'; did you mean ...?" */
            hydL_opts_push_unknown(L, -1, "sensitivity", "parameter", paths, np);
            lua_error(L);
        }
        for (j = 0; j < (int)k - 1; j++)
            if (so->par[j]->off == f->off)
                luaL_error(L, "sensitivity: params[%d] = \"%s.%s\" is params[%d] again "
                           "(valve.tau and valve.bandwidth_hz are one parameter)", (int)k,
                           f->section, f->key, j + 1);
        if (hyd_sens_param_check(m, f, err, sizeof err))
            luaL_error(L, "sensitivity: params[%d] = \"%s.%s\" %s", (int)k, f->section, f->key, err);
        so->par[k - 1] = f;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
}

/* columns = { "x", ... } (default: the system's states with a column): stored, state-derived
 * columns that the run shows; rows of hyd_columns into cols. */
static int read_columns(lua_State *L, int t, const hyd_model *m, int si, hyd_sens_opts *so,
                        int *rows)
{
    lua_Integer k, n;
    if (lua_getfield(L, t, "columns") == LUA_TNIL) {
        int i, ns = hyd_model_nstate(m), nc = 0;
        for (i = 0; i < ns; i++) {   /* a segmented line's states have no column */
            const int c = hyd_column_find(hyd_states[hyd_model_state_of(m, i)].name);
            if (c < 0) continue;
            rows[nc] = c;
            so->col[nc++] = hyd_columns[c].src;
        }
        lua_pop(L, 1);
        return so->ncol = nc;
    }
    if (!lua_istable(L, -1))
        luaL_error(L, "sensitivity: columns must be a list of column names, got %s",
                   luaL_typename(L, -1));
    n = luaL_len(L, -1);
    if (n < 1 || n > HYD_NCOL)
        luaL_error(L, "sensitivity: columns must list 1 to %d columns, got %d", HYD_NCOL, (int)n);
    for (k = 1; k <= n; k++) {
        int c;
        if (lua_rawgeti(L, -1, k) != LUA_TSTRING)
            luaL_error(L, "sensitivity: columns[%d] must be a column name, got %s", (int)k,
                       luaL_typename(L, -1));
        c = hydL_columns_find(L, lua_tostring(L, -1), si, 0, (m->p.kind == HYD_ACT_ROTARY)
                              | (m->nline ? HYD_KIND_LINES : 0),
                              "sensitivity");
        if (hyd_columns[c].src == HYD_COL_T || hyd_columns[c].src == HYD_COL_YCMD
            || hyd_columns[c].src == HYD_COL_STUCK)
            luaL_error(L, "sensitivity: columns[%d] = '%s' is %s, not a state-derived value",
                       (int)k, hyd_columns[c].name, hyd_columns[c].src == HYD_COL_T ? "the time"
                       : hyd_columns[c].src == HYD_COL_YCMD ? "the command (an input)"
                       : "a discrete flag");
        rows[k - 1] = c;
        so->col[k - 1] = hyd_columns[c].src;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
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
 * units into one block (run->snames), descriptors into run->scol. */
static void sens_columns(lua_State *L, run_box *run, const hyd_model *m, const hyd_sens_opts *so,
                         const int *rows)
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
            const char *cu = run->si ? h->si_unit : h->unit, *pu = run->si ? f->si_unit : f->unit;
            luaL_Buffer b;
            lua_pushfstring(L, "d(%s)/d(%s.%s)", h->name, f->section, f->key);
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
            rc->scale = run->si ? h->si_factor / param_si_factor(m, so->par[j]) : 1.0;
        }
    run->nscol = nsc;
    lua_settop(L, top);
}

/* sys:sensitivity{ command, params = { paths }, columns = { names }, t_end,
 * output_dt, solver, load_force | load_torque } -> a hyd.Run with the columns
 * d(col)/d(path) and run.sensitivity = { params, columns, sens_rhs_evals,
 * jumps, nondiff }. Open loop; BDF or Adams. */
static int system_sensitivity(lua_State *L)
{
    int si, rotary, src, iload, rows[HYD_NCOL], q, j;
    const hyd_model *m = hydL_system_model(L, 1, &si);
    hyd_sim_opts o;
    hyd_sens_opts so;
    cmd_ctx c, lc;
    hyd_input in, lin;
    run_box *run;
    rotary = m->p.kind == HYD_ACT_ROTARY;

    if (m->axes)
        return luaL_error(L, "sensitivity: a system with axes (several axes on one supply) is not "
                          "supported yet: CVODES' sensitivities run a system of one axis");
    luaL_checktype(L, 2, LUA_TTABLE);
    hydL_opts_check_keys(L, 2, "sensitivity", sens_keys);
    hydL_opts_read_run(L, 2, "sensitivity", &o);
    if (o.method == HYD_METHOD_RK4 || o.method == HYD_METHOD_ERK)
        luaL_error(L, "sensitivity: solver.method = \"%s\": expected \"bdf\" or \"adams\" "
                   "(CVODES integrates the sensitivities with the states)",
                   hyd_method_names[o.method]);
    if (o.linsol != HYD_LINSOL_AUTO && o.linsol != HYD_LINSOL_DENSE)
        luaL_error(L, "sensitivity: solver.linear_solver = \"%s\": expected \"auto\" or \"dense\" "
                   "(CVODES solves the states and sensitivities with the dense LU)",
                   hyd_linsol_names[o.linsol]);
    if (lua_getfield(L, 2, "controller") != LUA_TNIL || lua_getfield(L, 2, "reference") != LUA_TNIL)
        luaL_error(L, "sensitivity: a closed loop (reference, controller) has no sensitivities "
                   "yet: the controller's samples would need their own jump conditions");
    lua_pop(L, 2);
    memset(&so, 0, sizeof so);
    read_params(L, 2, m, &so);
    read_columns(L, 2, m, si, &so, rows);
    if (lua_getfield(L, 2, "command") == LUA_TNIL)
        luaL_error(L, "sensitivity: command is required (a signal, number or function; "
                   "a closed loop has no sensitivities yet)");
    src = lua_gettop(L);
    if (lua_getfield(L, 2, rotary ? "load_force" : "load_torque") != LUA_TNIL)
        luaL_error(L, rotary ? "sensitivity: load_force (%s) is for a linear actuator; "
                   "actuator.kind = \"rotary\" takes load_torque"
                   : "sensitivity: load_torque (%s) is for a rotary actuator; a linear one "
                   "takes load_force", luaL_typename(L, -1));
    lua_pop(L, 1);
    hydL_cmd_read(L, src, "command", &c, &in);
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
    sens_columns(L, run, m, &so, rows);
    hydL_cmd_ref(L, &c);
    if (o.load) hydL_cmd_ref(L, &lc);
    hydL_interrupt_begin(L);
    hyd_sensitivity(m, &in, &o, &so, &run->r, &run->sens);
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
    /* run.sensitivity: what was differentiated, and the work it took */
    lua_getiuservalue(L, -1, 1);
    lua_createtable(L, 0, 5);
    lua_createtable(L, so.np, 0);
    for (j = 0; j < so.np; j++) {
        lua_pushfstring(L, "%s.%s", so.par[j]->section, so.par[j]->key);
        lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "params");
    lua_createtable(L, so.ncol, 0);
    for (q = 0; q < so.ncol; q++) {
        lua_pushstring(L, hyd_columns[rows[q]].name);
        lua_rawseti(L, -2, q + 1);
    }
    lua_setfield(L, -2, "columns");
    hydL_setint(L, "sens_rhs_evals", run->sens.sens_rhs_evals);
    hydL_setint(L, "jumps", run->sens.jumps);
    hydL_setint(L, "nondiff", run->sens.nondiff);
    lua_setfield(L, -2, "sensitivity");
    lua_pop(L, 1);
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
