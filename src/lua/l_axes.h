/* l_axes.h: the methods of a hyd.System with several axes on one supply
 * (l_axes.c), which l_system.c's methods hand over to when m->axes is set. Each
 * takes the method's arguments at 1 (the system) and 2 (the options), pushes its
 * result and returns 1; all may raise, naming the option or axis. */
#ifndef HYD_L_AXES_H
#define HYD_L_AXES_H

#include <lua.h>
#include "../model/axes.h"

int hydL_axes_simulate(lua_State *L, const hyd_model *m, int si);
int hydL_axes_trim(lua_State *L, const hyd_model *m, int si);
int hydL_axes_jacobian(lua_State *L, const hyd_model *m, int si);
/* The axis names in order ({} for a system built without axes). */
int hydL_axes_names(lua_State *L, const hyd_model *m);

#endif
