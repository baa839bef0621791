/* binding.h: what the C files of the Lua binding share. Each file contributes one
 * hydL_*_open(L) that adds its functions to the module table on top of the stack.
 * Names: what binding files share is prefixed hydL_ (as Lua's auxiliary library is
 * luaL_), the core below is hyd_, and a binding file's statics are named for their
 * Lua side (run_write_csv is run:write_csv). */
#ifndef HYD_BINDING_H
#define HYD_BINDING_H

#include <lua.h>
#include "../sim/signal.h"
#include "../model/params.h"
#include "../sim/simulate.h"
#include "../sim/interrupt.h"

#define HYD_SIGNAL_MT "hyd.Signal"
#define HYD_SYSTEM_MT "hyd.System"
#define HYD_RUN_MT "hyd.Run"

/* t[k] = v for the table on top of the stack (a NULL string sets nothing).
 * May raise (memory). */
static inline void hydL_setstr(lua_State *L, const char *k, const char *v)
{
    lua_pushstring(L, v);
    lua_setfield(L, -2, k);
}
static inline void hydL_setnum(lua_State *L, const char *k, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
}
static inline void hydL_setint(lua_State *L, const char *k, long v)
{
    lua_pushinteger(L, (lua_Integer)v);
    lua_setfield(L, -2, k);
}

/* Pushes x[0..n) as a new array of numbers. May raise (memory). */
static inline void hydL_push_vec(lua_State *L, const double *x, int n)
{
    int i;
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_pushnumber(L, x[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

int hydL_signal_open(lua_State *L);   /* l_signal.c; may raise (memory) */
int hydL_system_open(lua_State *L);   /* l_system.c; may raise (memory) */
int hydL_run_open(lua_State *L);      /* l_run.c; may raise (memory) */
int hydL_controller_open(lua_State *L);   /* l_controller.c; may raise (memory) */
int hydL_fs_open(lua_State *L);       /* l_fs.c; may raise (memory) */
int hydL_linear_open(lua_State *L);   /* l_linear.c; may raise (memory) */
int hydL_sweep_open(lua_State *L);    /* l_sweep.c; may raise (memory) */
int hydL_optim_open(lua_State *L);    /* l_optim.c; may raise (memory) */
int hydL_lsq_open(lua_State *L);      /* l_lsq.c; may raise (memory) */
int hydL_options_open(lua_State *L);  /* l_options.c; may raise (memory) */
int hydL_numtext_open(lua_State *L);  /* l_numtext.c; may raise (memory) */
int hydL_columns_open(lua_State *L);  /* l_columns.c; may raise (memory) */
int hydL_fmu_open(lua_State *L);      /* l_fmu.c: core.fmu_export, fmu_binary; may raise (memory) */
int hydL_sens_open(lua_State *L);     /* l_sens.c (sys:sensitivity), after hydL_system_open */

/* l_system.c: the model of the open hyd.System at idx, and in *si whether its
 * runs are SI; raises otherwise. */
const struct hyd_model *hydL_system_model(lua_State *L, int idx, int *si);

/* l_columns.c: the row of the column table named name that a run of that kind
 * (si, closed) shows; raises naming what and the column otherwise. */
int hydL_columns_find(lua_State *L, const char *name, int si, int closed, int rotary,
                 const char *what);

/* A new reference to the signal at idx: a hyd.Signal userdata, or a number taken
 * as a constant signal. Raises "bad argument" naming `what` for any other value;
 * raises before the caller owns anything new. The caller releases the result. */
hyd_signal *hydL_signal_take(lua_State *L, int idx, const char *what);

/* l_schema.c: parameter tables read through the schema (src/model/schema.h).
 * hydL_read_params reads the table at index t into p (tau from valve.bandwidth_hz when
 * that is given) and raises "hyd.system: <message>" naming the first missing,
 * mistyped or out-of-range field (not the cross-field rules: hyd_model_init checks
 * those). Shared with l_sweep.c, which reads every set of a sweep the same way.
 * hydL_params_check reads and checks everything (fields, cross-field rules, INITIAL):
 * returns 0, or -1 with the message pushed (values as Lua shows them). */
int hydL_schema_open(lua_State *L);   /* may raise (memory) */
void hydL_read_params(lua_State *L, int t, hyd_params *p);
int hydL_params_check(lua_State *L, int t, hyd_params *p);   /* may raise (memory) */
/* Push p as a parameter table (inch-lbf; tau and bandwidth_hz both), and d as a
 * table of the derived quantities by name. May raise (memory). */
void hydL_params_push(lua_State *L, const hyd_params *p);
void hydL_derived_push(lua_State *L, const hyd_derived *d);

/* l_fs.c: the path argument at idx of a writer; raises "<what>: path must be ..."
 * when it is empty or holds a NUL byte. */
const char *hydL_fs_check_path(lua_State *L, int idx, const char *what);
/* The results of a write: true, or nil, msg, err (err an errno value). */
int hydL_fs_push_written(lua_State *L, int err, const char *msg);

/* l_interrupt.c: SIGINT/SIGTERM during long C calls (never raise). hydL_interrupt_begin
 * before the call and hydL_interrupt_end after it, always paired; hydL_interrupt_end
 * returns the signal that stopped the call (the flag is consumed then), or 0.
 * hydL_interrupt_hosted marks a state whose host (hydlua) handles the signals itself;
 * hydL_interrupt_busy says whether a long call is under way (the host keeps the flag
 * for it then). */
void hydL_interrupt_begin(lua_State *L);
int hydL_interrupt_end(lua_State *L);
void hydL_interrupt_hosted(lua_State *L);
int hydL_interrupt_busy(void);

/* The one symbol core.so exports: everything else is built -fvisibility=hidden
 * (CMakeLists.txt), as luasystem and LPeg do. */
#if defined(__GNUC__)
#define HYD_EXPORT __attribute__((visibility("default")))
#else
#define HYD_EXPORT
#endif

/* Opens the core module (hyd.core); the host preloads it, lua5.4 loads the .so. */
HYD_EXPORT int luaopen_hyd_core(lua_State *L);

/* l_command.c: the command (or reference) of a run as the solver's input. */
typedef struct cmd_ctx {
    lua_State *L;
    hyd_signal *sig;       /* the command, when it is a signal (the caller's reference) */
    int idx;               /* its stack index (a function or a hyd.Fn stays there) */
    int fn;                /* registry ref of a Lua function command, or LUA_NOREF */
    const char *what;      /* "command", "reference" or "load_force", for messages */
    double scale;          /* a function's value is taken times this (1, or the
                            * core's unit per SI unit: hydL_cmd_scale) */
    char err[1024];
} cmd_ctx;
/* Reads the value at idx: a signal or a number (a new reference in c->sig and
 * in->sig, which the caller releases), a Lua function or a hyd.Fn (in->fn, with
 * the declared breakpoints and max_step). Raises, naming `what`, for any other. */
void hydL_cmd_read(lua_State *L, int idx, const char *what, cmd_ctx *c, hyd_input *in);
/* Anchors the function in the registry for the run (no-op for a signal); may
 * raise (memory); hydL_cmd_unref drops it (never raises). */
void hydL_cmd_ref(lua_State *L, cmd_ctx *c);
void hydL_cmd_unref(lua_State *L, cmd_ctx *c);
/* Converts what hydL_cmd_read read to the core's units at this edge: its values times k
 * (a signal becomes k * signal, a function's values are multiplied). No-op for
 * k == 1. May raise (memory), with c->sig released. */
void hydL_cmd_scale(lua_State *L, cmd_ctx *c, hyd_input *in, double k);
/* l_load.c: the run's input called name at idx (load_force, or a motor's load_torque;
 * nil: none, *in untouched and 0 returned) as hydL_cmd_read reads a command, converted
 * to the core's units when si_factor > 0 (the SI value is si_factor times the core's).
 * Returns 1 when there is one. Raises, naming it, for anything else. */
int hydL_load_read_as(lua_State *L, int idx, const char *name, double si_factor, cmd_ctx *c,
                 hyd_input *in);
int hydL_fn_open(lua_State *L);       /* l_command.c: hyd.signal.fn and hyd.Fn, after hydL_signal_open */

/* l_options.c: option tables (all may raise, naming `what` and the field). */
void hydL_opts_check_keys(lua_State *L, int t, const char *what, const char *const *keys);
/* Pushes the one message for the unknown key at index key of an option table:
 * "<what>: unknown <noun> '<key>'; did you mean <name>?" when a name of keys[0..n)
 * is near (suggest.h), else "... (expected one of <keys>)": all of them when they
 * are few, else the nearest few, "and N more" and, given see, where the whole
 * list is ("see hyd.states"). Raises only for memory. */
const char *hydL_opts_push_unknown(lua_State *L, int key, const char *what, const char *noun,
                              const char *const *keys, size_t n);
const char *hydL_opts_push_unknown_see(lua_State *L, int key, const char *what, const char *noun,
                                       const char *const *keys, size_t n, const char *see);
int hydL_opts_finite(lua_State *L, int t, const char *what, const char *key, double *out);
int hydL_opts_num(lua_State *L, int t, const char *what, const char *key, int zero_ok, double *out);
int hydL_opts_count(lua_State *L, int t, const char *what, const char *key, double *out);
void hydL_opts_read_run(lua_State *L, int t, const char *what, hyd_sim_opts *o);

#endif
