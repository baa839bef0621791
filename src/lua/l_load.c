/* l_load.c: sys:simulate{ load_force = ... } (and a study's): the external force
 * on the rod, lbf in an inch-lbf system and N in an SI one, positive along +x
 * (extension). It is read as a command is (l_command.c): a signal or number,
 * evaluated in C, whose breakpoints become stop times; or a Lua function. The
 * driver (src/sim/drive.c) sets it into the model's force balance
 * (src/model/load.c) before each evaluation. */
#include <lauxlib.h>
#include <lua.h>

#include "binding.h"

/* A rotary actuator's load_torque enters the same slot: the motor is the linear
 * model with force -> torque (docs/MODEL.md section 10), lbf in, N m in SI. */
int hydL_load_read_as(lua_State *L, int idx, const char *name, double si_factor, cmd_ctx *c,
                 hyd_input *in)
{
    idx = lua_absindex(L, idx);
    if (lua_isnil(L, idx)) return 0;
    hydL_cmd_read(L, idx, name, c, in);
    if (si_factor > 0) hydL_cmd_scale(L, c, in, 1.0 / si_factor);   /* SI to lbf (in) */
    return 1;
}
