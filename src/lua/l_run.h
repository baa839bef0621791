/* l_run.h: the hyd.Run userdata shared by the simulate binding and l_run.c. */
#ifndef HYD_L_RUN_H
#define HYD_L_RUN_H

#include <lua.h>
#include "../sim/simulate.h"

/* One column as the run shows it: a column of the result (src < HYD_NCOL: the
 * model's; HYD_NCOL + HYD_XCOL_*: a closed loop's) times scale, in unit. */
typedef struct run_col {
    const char *name, *unit;
    int src;
    double scale;
} run_col;

/* Everything a run can show: the model's, the loop's, and an SI run's *_lpm. */
#define RUN_MAXCOL (HYD_NCOL + HYD_NXCOL + 4)

typedef struct run_box {
    hyd_result r;
    hyd_signal *sig;     /* the command the run was made with (kept alive) */
    double t_end;
    int open;
    int si;              /* set before run_finish: columns in SI (l_run.c) */
    int ncol;            /* the columns shown, set by run_finish */
    run_col col[RUN_MAXCOL];
} run_box;

/* Exact factors, SI per inch-pound unit: the international inch, and the pound-
 * force (0.45359237 kg x 9.80665 m/s^2). lua/hyd/units.lua uses the same values
 * with the same operations, so both sides convert bit for bit alike. */
#define HYD_M_PER_IN 0.0254
#define HYD_N_PER_LBF 4.4482216152605
#define HYD_PA_PER_PSI (HYD_N_PER_LBF / (HYD_M_PER_IN * HYD_M_PER_IN))
#define HYD_M3_PER_IN3 (HYD_M_PER_IN * HYD_M_PER_IN * HYD_M_PER_IN)

/* Pushes a new, closed run that owns sig (may be NULL). May raise (memory). */
run_box *run_push(lua_State *L, hyd_signal *sig);

/* Opens the run on top of the stack once its result is filled. May raise. */
void run_finish(lua_State *L, run_box *run, double t_end);

/* Message handler for lua_pcall: appends a traceback. */
int run_traceback(lua_State *L);

#endif
