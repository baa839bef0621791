/* l_load.c: sys:simulate{ load_force = ... } (and a study's): the external force
 * on the rod, lbf in an inch-lbf system and N in an SI one, positive along +x
 * (extension). It is read as a command is (l_command.c): a signal or number,
 * evaluated in C, whose breakpoints become stop times; or a Lua function. The
 * driver (src/sim/drive.c) sets it into the model's force balance
 * (src/model/load.c) before each evaluation. */
#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../model/units.h"

int hydL_load_read(lua_State *L, int idx, int si, cmd_ctx *c, hyd_input *in)
{
    idx = lua_absindex(L, idx);
    if (lua_isnil(L, idx)) return 0;
    hydL_cmd_read(L, idx, "load_force", c, in);
    if (si) hydL_cmd_scale(L, c, in, 1.0 / HYD_N_PER_LBF);   /* newtons to lbf */
    return 1;
}
