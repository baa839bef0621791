/* l_sweep_rows.h: each row's own inputs of core.sweep (l_sweep_rows.c), read on
 * the calling thread into its job. Each may raise, naming the option; what it
 * allocates is in userdata it leaves on the stack, which must stay there while
 * the runs go. */
#ifndef HYD_L_SWEEP_ROWS_H
#define HYD_L_SWEEP_ROWS_H

#include <stddef.h>
#include <lua.h>

#include "binding.h"
#include "l_axes.h"
#include "l_controller.h"
#include "../sim/sweep.h"

/* controllers = { pid, ... }: one hyd.PID per set, in place of the study's (cc). */
void hydL_sweep_controllers(lua_State *L, int idx, const ctl_ctx *cc, hyd_sweep_job *jobs,
                            size_t njobs);
/* controllers = { { aileron = pid }, ... }: each set's PIDs by axis name in place
 * of the study's controller.<axis> (ai). */
void hydL_sweep_axes_controllers(lua_State *L, int idx, const hydL_axes_inputs *ai,
                                 hyd_sweep_job *jobs, size_t njobs);
/* Each set's solver.atol per entry (the table at idx), in its own system's vector. */
void hydL_sweep_axes_atol(lua_State *L, int idx, const hyd_sim_opts *o, hyd_sweep_job *jobs,
                          size_t njobs);
/* The load of a study of one axis (options at 2): load_force, or load_torque for a
 * motor, by the rows' actuator; pushes it (nil: none); 1 when there is one. */
int hydL_sweep_load(lua_State *L, const hyd_sweep_job *jobs, size_t njobs, int si, cmd_ctx *c,
                    hyd_input *in);

#endif
