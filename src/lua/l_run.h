/* l_run.h: the hyd.Run userdata shared by the simulate binding and l_run.c. */
#ifndef HYD_L_RUN_H
#define HYD_L_RUN_H

#include <lua.h>
#include "../sim/simulate.h"

typedef struct run_box {
    hyd_result r;
    hyd_signal *sig;     /* the command the run was made with (kept alive) */
    double t_end;
    int open;
} run_box;

/* Pushes a new, closed run that owns sig (may be NULL). May raise (memory). */
run_box *run_push(lua_State *L, hyd_signal *sig);

/* Opens the run on top of the stack once its result is filled. May raise. */
void run_finish(lua_State *L, run_box *run, double t_end);

/* Message handler for lua_pcall: appends a traceback. */
int run_traceback(lua_State *L);

#endif
