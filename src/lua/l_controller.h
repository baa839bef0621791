/* l_controller.h: what sys:simulate needs of l_controller.c. */
#ifndef HYD_L_CONTROLLER_H
#define HYD_L_CONTROLLER_H

#include <lua.h>
#include "../model/columns.h"
#include "../sim/controller.h"

/* The controller of one simulate call or study. Measurements come from the driver
 * in the core's inch-lbf units and are handed on in the system's: each times the
 * factor of its column (scale, from hyd_columns_scale), as a run shows it. */
typedef struct {
    lua_State *L;
    int is_pid;
    hyd_pid_cfg pid;             /* the C PID (a copy of the hyd.PID) */
    int init, update, state;     /* a Lua controller: registry refs */
    double scale[HYD_NCOL];      /* core -> the system's units, per stored column */
    char err[4096];
} ctl_ctx;

/* Checks the controller at idx (a hyd.PID or a Lua controller table) and fills ctl
 * to run it through c. Raises on a bad controller, before anything is acquired. */
void hydL_ctl_read(lua_State *L, int idx, ctl_ctx *c, hyd_controller *ctl);

/* The configuration of the hyd.PID at idx, or NULL for anything else (a Lua
 * controller, nil). Lives as long as the PID. Does not raise. */
const hyd_pid_cfg *hydL_pid_cfg(lua_State *L, int idx);

/* A Lua controller's functions and a fresh state table, referenced for one run;
 * hydL_ctl_unref lets them go. Neither raises but for memory. */
void hydL_ctl_ref(lua_State *L, int idx, ctl_ctx *c);
void hydL_ctl_unref(lua_State *L, ctl_ctx *c);

#endif
