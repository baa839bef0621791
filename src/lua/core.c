/* core.c: luaopen_hyd_core, the one exported symbol of the C module. Each binding
 * file adds its part to the module table. */
#include <lauxlib.h>
#include <lua.h>

#include "binding.h"

#ifndef HYD_VERSION
#define HYD_VERSION "0.1.0"
#endif

HYD_EXPORT int luaopen_hyd_core(lua_State *L)
{
    lua_newtable(L);
    signal_open(L);
    fn_open(L);
    schema_open(L);
    system_open(L);
    controller_open(L);
    run_open(L);
    columns_open(L);
    fs_open(L);
    linear_open(L);
    sweep_open(L);
    options_open(L);
    numtext_open(L);
    lua_pushstring(L, HYD_VERSION);
    lua_setfield(L, -2, "version");
    return 1;
}
