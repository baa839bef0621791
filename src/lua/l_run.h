/* l_run.h: the hyd.Run userdata shared by the simulate binding and l_run.c. */
#ifndef HYD_L_RUN_H
#define HYD_L_RUN_H

#include <lua.h>
#include "../sim/sens.h"
#include "../sim/simulate.h"
#include "../model/axes.h"

/* One column as the run shows it: a value of the result's rows (src < RUN_XSRC:
 * the offset in a row of data, r.stride values; RUN_XSRC + offset: a closed
 * loop's xdata) times scale, in unit. */
typedef struct run_col {
    const char *name, *unit;
    int src;
    double scale;
} run_col;

/* Everything a run of one axis can show: the rows of the column table (columns.h);
 * a run with axes has its own, allocated (run_box.xcol). */
#define RUN_MAXCOL HYD_NCOLUMN
/* Where xdata's values and a sensitivity column's (RUN_SENS_SRC + its index in
 * sens.data's rows) start among the srcs: past any row of data. */
#define RUN_XSRC (HYD_NCOL * (1 + HYD_AXES_MAX))
#define RUN_SENS_SRC (RUN_XSRC + HYD_NXCOL * HYD_AXES_MAX)

typedef struct run_box {
    hyd_result r;
    hyd_signal *sig;     /* the command the run was made with (kept alive) */
    hyd_signal *load;    /* its load_force signal, or NULL (kept alive too) */
    double t_end;
    int open;
    int si;              /* set before hydL_run_finish: columns in SI (l_run.c) */
    int rotary;          /* set before hydL_run_finish: a motor's run (its columns too) */
    int ncol;            /* the columns shown, set by hydL_run_finish */
    run_col *col;        /* col_own, or for a run with axes xcol */
    run_col col_own[RUN_MAXCOL];
    /* A run of a system with axes (hydL_run_axes_columns): its columns and their
     * names ("aileron.x"), malloc'd; each axis's command and load signals, kept
     * alive as sig and load are (nsigs entries, NULL where none); all freed by close. */
    run_col *xcol;
    char *xnames;
    hyd_signal **sigs;
    int nsigs;
    /* sys:sensitivity (l_sens.c): nscol columns d(column)/d(parameter) shown
     * after the col ones, their values in sens (owned), their names and units
     * in snames (malloc'd); all freed by close */
    hyd_sens_result sens;
    run_col *scol;
    int nscol;
    char *snames;
} run_box;

/* Pushes a new, closed run that owns sig (may be NULL). May raise (memory). */
run_box *hydL_run_push(lua_State *L, hyd_signal *sig);

/* Pushes a failed run's message: "solver failed at t = ... s", CVODE's flag when
 * the words are CVODE's (cvode_said), and msg. Shared with l_sweep.c's rows.
 * May raise (memory). */
void hydL_run_push_failure(lua_State *L, double t_fail, int flag, int cvode_said, const char *msg);

/* Opens the run on top of the stack once its result is filled. May raise. */
void hydL_run_finish(lua_State *L, run_box *run, double t_end);

/* For a run of a system with axes (m->axes), before hydL_run_finish: its columns,
 * the shared ones with their plain names (t, pacc, qsup = the total, ...), then
 * each axis's as "<axis>.<column>" (the columns of its kind: a motor's, lines).
 * Raises on memory only. */
void hydL_run_axes_columns(lua_State *L, run_box *run, const struct hyd_model *m);

/* Message handler for lua_pcall: appends a traceback. */
int hydL_run_traceback(lua_State *L);

#endif
