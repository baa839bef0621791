/* l_command.c: a command (or reference) as the solver's hyd_input: a C signal,
 * or a Lua function called through a protected call. */
#include <math.h>
#include <stdio.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"

/* Reads only the tree, which is immutable (signal.h): safe from every worker at once. */
int cmd_eval_signal(void *ctx, double t, double ts, double *v)
{
    *v = hyd_signal_eval_seg(((const cmd_ctx *)ctx)->sig, t, ts);
    return 0;
}

/* An error is kept and reported after the solver has returned, never thrown
 * through CVODE. Only the thread that owns c->L may call it. */
int cmd_eval_function(void *ctx, double t, double ts, double *v)
{
    cmd_ctx *c = ctx;
    lua_State *L = c->L;
    int ok;
    (void)ts;
    lua_pushcfunction(L, run_traceback);
    lua_rawgeti(L, LUA_REGISTRYINDEX, c->fn);
    lua_pushnumber(L, t);
    ok = lua_pcall(L, 1, 1, -3) == LUA_OK;
    if (ok && lua_type(L, -1) == LUA_TNUMBER && isfinite(lua_tonumber(L, -1))) {
        *v = (double)lua_tonumber(L, -1);
        lua_pop(L, 2);
        return 0;
    }
    if (ok)
        snprintf(c->err, sizeof c->err, "%s function returned %s at t = %.9g s, "
                 "expected a finite number", c->what, luaL_typename(L, -1), t);
    else
        snprintf(c->err, sizeof c->err, "%s function failed at t = %.9g s: %s", c->what, t,
                 lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)");
    lua_pop(L, 2);
    return -1;
}
