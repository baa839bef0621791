/* l_axes.h: the methods of a hyd.System with several axes on one supply
 * (l_axes.c), which l_system.c's methods hand over to when m->axes is set. Each
 * takes the method's arguments at 1 (the system) and 2 (the options), pushes its
 * result and returns 1; all may raise, naming the option or axis. */
#ifndef HYD_L_AXES_H
#define HYD_L_AXES_H

#include <lua.h>
#include "binding.h"
#include "l_controller.h"
#include "../model/axes.h"

int hydL_axes_simulate(lua_State *L, const hyd_model *m, int si);
int hydL_axes_trim(lua_State *L, const hyd_model *m, int si);
int hydL_axes_jacobian(lua_State *L, const hyd_model *m, int si);
/* The per-axis inputs of a run: commands (or references) and loads, their
 * contexts and inputs for the driver; the controllers of a closed loop (an axis
 * without one: update NULL, open loop on its command). */
typedef struct hydL_axes_inputs {
    cmd_ctx c[HYD_AXES_MAX], lc[HYD_AXES_MAX];
    hyd_input in[HYD_AXES_MAX], lin[HYD_AXES_MAX];
    int has_load, n, ictl;           /* ictl: the controllers' table on the stack */
    const hyd_model *m;              /* whose axis names they are */
    ctl_ctx cc[HYD_AXES_MAX];
    hyd_controller ctl[HYD_AXES_MAX];
    int closed[HYD_AXES_MAX];
} hydL_axes_inputs;

/* Reads command, reference, controller, load_force and load_torque of the option
 * table at t (absolute) by m's axis names, as sys:simulate takes them (messages
 * start with who), into a userdata it pushes with the inputs' names and values:
 * all must stay on the stack while the runs go. Sets o->load and o->ctl; the
 * signals taken go to sigs[0 .. 2 naxes - 1], which the caller releases. */
hydL_axes_inputs *hydL_axes_read(lua_State *L, int t, const char *who, const hyd_model *m, int si,
                                 hyd_sim_opts *o, hyd_signal **sigs);
/* The run's options of the option table at 2 (hydL_opts_read_run, messages
 * starting with who) with solver.atol's per-entry keys ("aileron.x" = 1e-9) into
 * o->atol_at: the stack is cut to 2 and that array (or nil) left at 3, where it
 * must stay while the run goes. May raise. */
void hydL_axes_read_run(lua_State *L, const char *who, const hyd_model *m, hyd_sim_opts *o);
/* Its two halves, for a study whose rows are several systems: _split replaces the
 * option table at 2 (the stack cut to 2) by a copy without solver.atol's per-entry
 * keys, pushed as a table at 3 (nil: none); _at fills atol_at (hyd_sys_nstate(m)
 * entries) from o and the per-entry table at idx. Both may raise. */
void hydL_axes_atol_split(lua_State *L);
void hydL_axes_atol_at(lua_State *L, int idx, const char *who, const hyd_model *m,
                       const hyd_sim_opts *o, double *atol_at);
/* A run of a system with axes around the driver's call (sys:simulate's, and
 * sys:sensitivity's): _begin pushes the run (closed; at *irun), reads the inputs
 * of the option table at 2 into it (hydL_axes_read), references them and lets
 * SIGINT in; _end stops that, raises "<who>: <an input's failure>", else opens
 * the run with the system's columns, left on top (returns 1). Both may raise. */
struct run_box;
hydL_axes_inputs *hydL_axes_run_begin(lua_State *L, const char *who, const hyd_model *m, int si,
                                      hyd_sim_opts *o, struct run_box **run, int *irun);
int hydL_axes_run_end(lua_State *L, const char *who, hydL_axes_inputs *ai, struct run_box *run,
                      int irun, double t_end);
/* 1 when an input or controller is Lua's: only the calling thread may run them. */
int hydL_axes_lua(const hydL_axes_inputs *ai);
/* Before each run: clears the messages, references the Lua functions and gives each
 * Lua controller a fresh state; after it, unref. */
void hydL_axes_ref(lua_State *L, hydL_axes_inputs *ai);
void hydL_axes_unref(lua_State *L, hydL_axes_inputs *ai);
/* The first axis's failure message of the last run, or NULL. */
const char *hydL_axes_error(const hydL_axes_inputs *ai);
/* The axis names in order ({} for a system built without axes). */
int hydL_axes_names(lua_State *L, const hyd_model *m);

#endif
