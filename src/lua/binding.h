/* binding.h: what the C files of the Lua binding share. Each file contributes one
 * *_open(L) that adds its functions to the module table on top of the stack. */
#ifndef HYD_BINDING_H
#define HYD_BINDING_H

#include <lua.h>
#include "../sim/signal.h"
#include "../model/params.h"

#define HYD_SIGNAL_MT "hyd.Signal"
#define HYD_SYSTEM_MT "hyd.System"
#define HYD_RUN_MT "hyd.Run"

int signal_open(lua_State *L);   /* l_signal.c; may raise (memory) */
int system_open(lua_State *L);   /* l_system.c; may raise (memory) */
int run_open(lua_State *L);      /* l_run.c; may raise (memory) */
int fs_open(lua_State *L);       /* l_fs.c; may raise (memory) */
int linear_open(lua_State *L);   /* l_linear.c; may raise (memory) */
int sweep_open(lua_State *L);    /* l_sweep.c; may raise (memory) */

/* A new reference to the signal at idx: a hyd.Signal userdata, or a number taken
 * as a constant signal. Raises "bad argument" naming `what` for any other value;
 * raises before the caller owns anything new. The caller releases the result. */
hyd_signal *signal_take(lua_State *L, int idx, const char *what);

/* l_system.c: reads the parameter table at index t (validated by lua/hyd/params.lua)
 * into p, deriving tau from valve.bandwidth_hz when valve.tau is absent. Raises
 * "hyd.system: parameter ..." naming a missing or non-finite field. Shared with
 * l_sweep.c, which reads every set of a sweep the same way hyd.system does. */
void read_params(lua_State *L, int t, hyd_params *p);

/* Opens the core module (hyd.core); the host preloads it, lua5.4 loads the .so. */
int luaopen_hyd_core(lua_State *L);

#endif
