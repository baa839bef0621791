/* l_columns.c: the tables of output columns and states (src/model/columns.c,
 * states.c) handed to Lua, and the look-up the bindings share:
 *   core.columns        every column a run can have, in the order runs show them
 *   core.units          column name -> unit in the core's inch-lbf units
 *   core.column_table   { name, unit, si_unit, si_factor, when, scope, meaning } per
 *                       column (when: "always", "si", "closed_loop", "rotary" or "lines";
 *                       scope in a run with axes: "axis", "shared" or "total")
 *   core.states         { name, unit, si_unit, si_factor, scale, meaning } per state
 *   core.si_factors     the exact factors of src/model/units.h (m_per_in, n_per_lbf,
 *                       pa_per_psi, m3_per_in3), which lua/hyd/units.lua builds on
 * (all but si_factors built on first use: core_index). */
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../model/units.h"

static const char *const when_names[] = { "always", "si", "closed_loop", "rotary", "lines" };
static const char *const scope_names[] = { "axis", "shared", "total" };   /* enum hyd_col_scope */



int hydL_columns_find(lua_State *L, const char *name, int si, int closed, int rotary,
                 const char *what)
{
    int c = hyd_column_find(name);
    if (c < 0)
        return luaL_error(L, "%s: unknown column '%s' (see hyd.columns)", what, name);
    if (!hyd_column_shown(&hyd_columns[c], si, closed, rotary))
        return luaL_error(L, "%s: column '%s' appears only in %s runs", what, name,
                          hyd_column_when_name(&hyd_columns[c]));
    return c;
}

/* core.columns, core.units and core.column_table into the table at t. */
static void push_columns(lua_State *L, int t)
{
    int c;
    lua_createtable(L, HYD_NCOLUMN, 0);     /* columns */
    lua_createtable(L, 0, HYD_NCOLUMN);     /* units */
    lua_createtable(L, HYD_NCOLUMN, 0);     /* column_table */
    for (c = 0; c < HYD_NCOLUMN; c++) {
        const hyd_column *h = &hyd_columns[c];
        lua_pushstring(L, h->name);
        lua_rawseti(L, -4, c + 1);
        lua_pushstring(L, h->unit);
        lua_setfield(L, -3, h->name);
        lua_createtable(L, 0, 6);
        hydL_setstr(L, "name", h->name);
        hydL_setstr(L, "unit", h->unit);
        hydL_setstr(L, "si_unit", h->si_unit);
        hydL_setnum(L, "si_factor", h->si_factor);
        hydL_setstr(L, "when", when_names[h->when]);
        /* a run with axes: "axis" columns per axis (aileron.x), "shared" ones once
         * (pacc), "total" ones both: the sum plain (qsup), each axis's own prefixed */
        hydL_setstr(L, "scope", scope_names[h->scope]);
        hydL_setstr(L, "meaning", h->meaning);
        lua_rawseti(L, -2, c + 1);
    }
    lua_setfield(L, t, "column_table");
    lua_setfield(L, t, "units");
    lua_setfield(L, t, "columns");
}

/* core.states into the table at t. */
static void push_states(lua_State *L, int t)
{
    int c;
    lua_createtable(L, HYD_NSTATE, 0);
    for (c = 0; c < HYD_NSTATE; c++) {
        const hyd_state_info *s = &hyd_states[c];
        lua_createtable(L, 0, 6);
        hydL_setstr(L, "name", s->name);
        hydL_setstr(L, "unit", s->unit);
        hydL_setstr(L, "si_unit", s->si_unit);
        hydL_setnum(L, "si_factor", s->si_factor);
        hydL_setnum(L, "scale", s->scale);
        hydL_setstr(L, "meaning", s->meaning);
        lua_rawseti(L, -2, c + 1);
    }
    lua_setfield(L, t, "states");
}

/* The module's __index: the tables above are built (and kept, rawset) when a
 * script first reads one, not by every require: with the line segments' states
 * they are most of what loading hyd.core would allocate. */
static int core_index(lua_State *L)
{
    const char *k;
    if (lua_type(L, 2) != LUA_TSTRING) return 0;
    k = lua_tostring(L, 2);
    if (strcmp(k, "columns") == 0 || strcmp(k, "units") == 0 || strcmp(k, "column_table") == 0)
        push_columns(L, 1);
    else if (strcmp(k, "states") == 0)
        push_states(L, 1);
    else
        return 0;
    lua_rawget(L, 1);
    return 1;
}

int hydL_columns_open(lua_State *L)
{
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, core_index);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    lua_createtable(L, 0, 4);
    hydL_setnum(L, "m_per_in", HYD_M_PER_IN);
    hydL_setnum(L, "n_per_lbf", HYD_N_PER_LBF);
    hydL_setnum(L, "pa_per_psi", HYD_PA_PER_PSI);
    hydL_setnum(L, "m3_per_in3", HYD_M3_PER_IN3);
    lua_setfield(L, -2, "si_factors");
    return 0;
}
