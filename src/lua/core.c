/* core.c: luaopen_hyd_core, the one exported symbol of the C module. Each binding
 * file adds its part to the module table. */
#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "revision.h"

#ifndef HYD_VERSION
#define HYD_VERSION "0.1.0"
#endif

HYD_EXPORT int luaopen_hyd_core(lua_State *L)
{
    lua_newtable(L);
    hydL_signal_open(L);
    hydL_fn_open(L);
    hydL_schema_open(L);
    hydL_system_open(L);
    hydL_sens_open(L);
    hydL_controller_open(L);
    hydL_run_open(L);
    hydL_columns_open(L);
    hydL_fs_open(L);
    hydL_linear_open(L);
    hydL_sweep_open(L);
    hydL_optim_open(L);
    hydL_lsq_open(L);
    hydL_options_open(L);
    hydL_numtext_open(L);
    hydL_fmu_open(L);
    lua_pushstring(L, HYD_VERSION);
    lua_setfield(L, -2, "version");
    lua_pushstring(L, hyd_source_revision);
    lua_setfield(L, -2, "revision");
    return 1;
}
