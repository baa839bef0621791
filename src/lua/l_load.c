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

int load_read(lua_State *L, int idx, int si, cmd_ctx *c, hyd_input *in)
{
    idx = lua_absindex(L, idx);
    if (lua_isnil(L, idx)) return 0;
    cmd_read(L, idx, "load_force", c, in);
    if (!si) return 1;
    c->scale = 1.0 / HYD_N_PER_LBF;      /* a function's newtons */
    if (c->sig) {                        /* a signal's: times the same factor */
        hyd_signal *k = hyd_signal_const(1.0 / HYD_N_PER_LBF);
        hyd_signal *s = k ? hyd_signal_mul(k, c->sig) : NULL;
        hyd_signal_release(k);
        hyd_signal_release(c->sig);
        in->sig = c->sig = s;
        if (!s) luaL_error(L, "not enough memory");
    }
    return 1;
}
