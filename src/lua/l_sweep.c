/* l_sweep.c: core.sweep(sets, opts), the C half of hyd.sweep and hyd.montecarlo:
 * reads every parameter set and option on the calling thread, runs the sets on
 * the thread pool of src/sim/sweep.c and returns one result table per set.
 * lua/hyd/sweep.lua expands the design, lua/hyd/study_run.lua validates each set
 * and builds the rows.
 * A study of a set with axes (opts.axes: the names) has each set as the list of
 * its axes' complete sets, laid out per job by hyd_model_init_axes. What a row
 * has of its own beyond its set (PIDs, tolerances, the load): l_sweep_rows.c.
 * Also core.cpu_count(), core.clock() and core.stat_names. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_controller.h"
#include "l_run.h"
#include "l_axes.h"
#include "l_sweep_rows.h"
#include "../sim/sweep.h"

#define SWEEP_GUARD_MT "hyd.SweepGuard"

/* Owns what a sweep holds that Lua's GC does not: the command's reference and
 * the load force's. An error anywhere before the end leaves the release to __gc. */
typedef struct {
    hyd_signal *sig, *load;
    hyd_signal *xsig[2 * HYD_AXES_MAX];   /* a set with axes: each axis's command, load */
    int nxsig;
    hyd_sweep_job *jobs;     /* their kept series (keep = {...}) */
    size_t njobs;
} sweep_guard;

static void free_series(sweep_guard *g)
{
    size_t k;
    for (k = 0; g->jobs && k < g->njobs; k++) {
        free(g->jobs[k].series);
        g->jobs[k].series = NULL;
    }
}

static int guard_gc(lua_State *L)
{
    sweep_guard *g = luaL_checkudata(L, 1, SWEEP_GUARD_MT);
    hyd_signal_release(g->sig);
    hyd_signal_release(g->load);
    g->sig = g->load = NULL;
    while (g->nxsig > 0) hyd_signal_release(g->xsig[--g->nxsig]);
    free_series(g);
    return 0;
}

/* --- options: what sys:simulate reads, read the same way (l_system.c) ------- */

static const char *const sweep_keys[] = { "command", "reference", "controller", "t_end",
    "output_dt", "solver",
    "outputs", "workers", "progress", "units", "load_force", "load_torque", "keep", "controllers", "axes", NULL };
/* --- reductions --------------------------------------------------------------- */

static const char *const op_names[] = { "max", "min", "absmax", "ptp", "mean", "rms",
    "tmax", "tmin", "final", "at", "stat", NULL };

static int find_name(const char *s, const char *const *names, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (names[i] && strcmp(s, names[i]) == 0) return i;
    return -1;
}

/* outputs = { { op = "max", col = "xg" [, t0 =, t1 =] }, ... } as study_options.lua
 * parses them from "max:xg:t0:t1"; checked again here. A column is one the runs
 * show (si: the sets' runs are SI; closed: a closed loop), reduced in the units
 * the run shows it in (the column table's factor). */
/* The axis of a study of a set with axes that output column col names
 * ("aileron.x": its index, *rest the column) or -1 (a shared or total column,
 * plain); raises for a name that is neither. */
static int output_axis(lua_State *L, const char *col, int naxes, const char *const *names,
                       const char **rest, const char *what)
{
    const char *dot = strchr(col, '.');
    int a, c;
    *rest = col;
    if (!dot) {
        c = hyd_column_find(col);
        if (c >= 0 && hyd_columns[c].scope == HYD_SCOPE_AXIS)
            luaL_error(L, "%s: column '%s' is each axis's: name it <axis>.%s (%s.%s)", what,
                       col, col, names[0], col);
        return -1;
    }
    for (a = 0; a < naxes; a++)
        if ((size_t)(dot - col) == strlen(names[a]) && strncmp(col, names[a], (size_t)(dot - col)) == 0)
            break;
    if (a == naxes)
        luaL_error(L, "%s: '%s': no axis named '%.*s'", what, col, (int)(dot - col), col);
    c = hyd_column_find(dot + 1);
    if (c >= 0 && hyd_columns[c].scope == HYD_SCOPE_SHARED)
        luaL_error(L, "%s: '%s': %s is the supply's, shared: name it %s", what, col, dot + 1,
                   dot + 1);
    *rest = dot + 1;
    return a;
}

/* axis (a study of a set with axes: naxes > 0, names): each output's axis, -1 for
 * a shared one; its col is the column's src until the first model lays them out. */
static hyd_reduction *read_outputs(lua_State *L, int t, const hyd_sim_opts *o, int si,
                                   int closed, size_t *n, int naxes, const char *const *names,
                                   int **axis)
{
    hyd_reduction *red;
    size_t k, nred;
    int ty = lua_getfield(L, t, "outputs");
    *axis = NULL;
    if (ty == LUA_TNIL) { lua_pop(L, 1); *n = 0; return NULL; }
    if (ty != LUA_TTABLE)
        luaL_error(L, "hyd.sweep: outputs must be an array of reductions, got %s",
                   luaL_typename(L, -1));
    nred = (size_t)luaL_len(L, -1);
    red = lua_newuserdatauv(L, (nred ? nred : 1) * sizeof *red, 0);  /* collected by GC */
    lua_insert(L, -2);
    *axis = lua_newuserdatauv(L, (nred ? nred : 1) * sizeof **axis, 0);
    lua_insert(L, -3);
    for (k = 0; k < nred; k++) {
        hyd_reduction *d = &red[k];
        const char *op, *col;
        int has0, has1;
        memset(d, 0, sizeof *d);
        (*axis)[k] = -1;
        if (lua_rawgeti(L, -1, (lua_Integer)k + 1) != LUA_TTABLE)
            luaL_error(L, "hyd.sweep: outputs[%d] must be a table", (int)k + 1);
        lua_getfield(L, -1, "op");
        lua_getfield(L, -2, "col");
        op = lua_tostring(L, -2);
        col = lua_tostring(L, -1);
        if (!op || (d->op = find_name(op, op_names, 11)) < 0)
            luaL_error(L, "hyd.sweep: outputs[%d]: unknown reduction '%s'", (int)k + 1,
                       op ? op : "?");
        if (!col) luaL_error(L, "hyd.sweep: outputs[%d]: col must be a string", (int)k + 1);
        d->scale = 1.0;
        if (d->op == HYD_RED_STAT) {
            d->col = find_name(col, hyd_stat_names, HYD_NSTAT);
            if (d->col < 0)
                luaL_error(L, "hyd.sweep: outputs[%d]: unknown statistic '%s'", (int)k + 1, col);
        } else {
            char what[48];
            const hyd_column *h;
            snprintf(what, sizeof what, "hyd.sweep: outputs[%d]", (int)k + 1);
            (*axis)[k] = naxes ? output_axis(L, col, naxes, names, &col, what) : -1;
            /* a study may run motors: their columns are allowed (0 for a cylinder's) */
            h = &hyd_columns[hydL_columns_find(L, col, si, closed, HYD_KIND_ROTARY | HYD_KIND_LINES, what)];
            d->col = h->src < HYD_NCOL ? h->src : HYD_SWEEP_XCOL + (h->src - HYD_NCOL);
            d->scale = si ? h->si_factor : 1.0;
        }
        lua_pop(L, 2);
        has0 = lua_getfield(L, -1, "t0") == LUA_TNUMBER;
        d->t0 = has0 ? (double)lua_tonumber(L, -1) : 0;
        has1 = lua_getfield(L, -2, "t1") == LUA_TNUMBER;
        d->t1 = has1 ? (double)lua_tonumber(L, -1) : o->t_end;
        lua_pop(L, 3);
        if (d->op == HYD_RED_AT) {
            if (!has0 || !(d->t0 >= 0 && d->t0 <= o->t_end))
                luaL_error(L, "hyd.sweep: outputs[%d]: at needs a time in [0, t_end = %f]",
                           (int)k + 1, (lua_Number)o->t_end);
        } else if (has0 || has1) {
            if (!(isfinite(d->t0) && isfinite(d->t1) && d->t0 <= d->t1))
                luaL_error(L, "hyd.sweep: outputs[%d]: the window must be finite with "
                           "t0 <= t1", (int)k + 1);
            d->window = 1;
        }
    }
    lua_pop(L, 1);      /* outputs; the reductions' userdata stays on the stack */
    *n = nred;
    return red;
}

/* keep = { "t", "x", ... }: columns kept whole (hyd.fit's trajectories), in the
 * units the run shows them in; for a study of a set with axes (naxes > 0) named
 * as its outputs are ("aileron.x", "pacc"), each one's axis in (*axis)[k] (-1
 * shared), its col the column's src until the first model lays them out. The
 * reductions' and the axes' userdata stay on the stack. */
static hyd_reduction *read_keep(lua_State *L, int t, int si, int closed, size_t *n, int naxes,
                                const char *const *names, int **axis)
{
    hyd_reduction *keep;
    size_t k, nk;
    int ty = lua_getfield(L, t, "keep");
    *axis = NULL;
    if (ty == LUA_TNIL) { lua_pop(L, 1); *n = 0; return NULL; }
    if (ty != LUA_TTABLE)
        luaL_error(L, "hyd.sweep: keep must be an array of column names, got %s",
                   luaL_typename(L, -1));
    nk = (size_t)luaL_len(L, -1);
    keep = lua_newuserdatauv(L, (nk ? nk : 1) * sizeof *keep, 0);
    lua_insert(L, -2);
    *axis = lua_newuserdatauv(L, (nk ? nk : 1) * sizeof **axis, 0);
    lua_insert(L, -2);
    for (k = 0; k < nk; k++) {
        const hyd_column *h;
        const char *col;
        char what[48];
        lua_rawgeti(L, -1, (lua_Integer)k + 1);
        col = lua_tostring(L, -1);
        if (!col) luaL_error(L, "hyd.sweep: keep[%d] must be a column name", (int)k + 1);
        snprintf(what, sizeof what, "hyd.sweep: keep[%d]", (int)k + 1);
        (*axis)[k] = naxes ? output_axis(L, col, naxes, names, &col, what) : -1;
        h = &hyd_columns[hydL_columns_find(L, col, si, closed, HYD_KIND_ROTARY | HYD_KIND_LINES, what)];
        memset(&keep[k], 0, sizeof keep[k]);
        keep[k].col = h->src < HYD_NCOL ? h->src : HYD_SWEEP_XCOL + (h->src - HYD_NCOL);
        keep[k].scale = si ? h->si_factor : 1.0;
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    *n = nk;
    return keep;
}

/* --- commands ------------------------------------------------------------------ */

/* --- progress -------------------------------------------------------------------- */

/* Progress covers the whole sweep, which study_run.lua runs in chunks: it passes
 * the runs done before this chunk, the grand total and the time they took. */
/* on: 1 a terminal (one line rewritten in place), 2 lines (stderr is a file or a
 * pipe and progress = true was asked for: a line each time another ~10 % is done;
 * printed, the tenths already reported, carries across chunks). */
typedef struct {
    size_t before, total;
    double elapsed;
    int on, printed;
} progress_ctx;

static void print_progress(void *ctx, size_t done, size_t total, double elapsed)
{
    progress_ctx *p = ctx;
    size_t d = p->before + done, n = p->total > d ? p->total : d;
    double t = p->elapsed + elapsed, rate = t > 0 ? (double)d / t : 0;
    double left = rate > 0 ? (double)(n - d) / rate : 0;
    (void)total;
    if (p->on == 2) {
        int tenth = n > 0 ? (int)(10 * d / n) : 10;
        if (tenth <= p->printed) return;
        p->printed = tenth;
        fprintf(stderr, "hyd.sweep: %zu/%zu runs (%d %%), %.1f runs/s, %d:%02d left\n", d, n,
                (int)(n > 0 ? 100 * d / n : 100), rate, (int)(left / 60), (int)fmod(left, 60));
        fflush(stderr);
        return;
    }
    fprintf(stderr, "\rhyd.sweep: %zu/%zu runs, %.1f runs/s, %d:%02d left   ", d, n, rate,
            (int)(left / 60), (int)fmod(left, 60));
    if (d >= n) fputc('\n', stderr);
    fflush(stderr);
}

/* --- core.sweep ---------------------------------------------------------------- */

/* Protected: hydL_read_params raises naming the field; that fails one run only. */
static int read_one(lua_State *L)
{
    hyd_params *p = lua_touserdata(L, 1);
    if (!lua_istable(L, 2))
        return luaL_error(L, "hyd.system: parameters must be a table, got %s",
                          luaL_typename(L, 2));
    hydL_read_params(L, 2, p);
    return 0;
}

static void push_job(lua_State *L, const hyd_sweep_job *j, const hyd_reduction *red,
                     size_t nred, size_t nkeep)
{
    size_t k;
    lua_createtable(L, (int)nred, 4);
    if (j->status == 0) {
        lua_pushliteral(L, "ok");
        lua_setfield(L, -2, "status");
        if (j->series) {   /* series = { column 1 = { ... }, ... } as keep names them */
            size_t c, i;
            lua_createtable(L, (int)nkeep, 0);
            for (c = 0; c < nkeep; c++) {
                lua_createtable(L, (int)j->nrows, 0);
                for (i = 0; i < j->nrows; i++) {
                    lua_pushnumber(L, j->series[i * nkeep + c]);
                    lua_rawseti(L, -2, (lua_Integer)i + 1);
                }
                lua_rawseti(L, -2, (lua_Integer)c + 1);
            }
            lua_setfield(L, -2, "series");
        }
        for (k = 0; k < nred; k++) {
            if (red[k].op == HYD_RED_STAT)   /* counts, as in run.stats */
                lua_pushinteger(L, (lua_Integer)j->values[k]);
            else
                lua_pushnumber(L, j->values[k]);
            lua_rawseti(L, -2, (lua_Integer)k + 1);
        }
        return;
    }
    lua_pushliteral(L, "failed");
    lua_setfield(L, -2, "status");
    if (j->skip) {
        /* skip marks a message that is final: parameters C could not use, or the
         * error of a Lua function command */
        lua_pushstring(L, j->msg);
    } else {
        /* The words of run.message (l_run.c hydL_run_finish). */
        hydL_run_push_failure(L, j->t_fail, j->flag, j->cvode_said, j->msg);
        lua_pushnumber(L, j->t_fail);
        lua_setfield(L, -3, "t_fail");
    }
    lua_setfield(L, -2, "message");
}

/* core.sweep(sets, { command =, t_end =, output_dt =, solver =, outputs =,
 * workers = N, progress = false | { before =, total =, elapsed = } })
 * -> results, info. sets is an array of validated parameter tables; results[k]
 * is { status = "ok", v1, v2, ... } (one value per output) or { status =
 * "failed", message =, t_fail = }; info is { workers =, elapsed =, note = }.
 * Raises on bad options (before any run); a run's failure is its result's. */
static int sweep_run(lua_State *L)
{
    hyd_sim_opts o;
    hyd_sweep s;
    hyd_sweep_job *jobs;
    hyd_reduction *red, *keep;
    double *values, w = 0;
    size_t njobs, nred, nkeep, k;
    cmd_ctx c, lc;
    hyd_input in, lin;
    sweep_guard *g;
    progress_ctx pc;
    const char *note = NULL;
    static const char *const unit_names[] = { "in-lbf", "si" };
    int workers = 1, ictl, ictls = 0, iatol = 0, si, closed, gi, naxes = 0, *red_axis, *keep_axis;
    ctl_ctx *cc = NULL;
    hyd_controller ctl;
    const char *anames[HYD_AXES_MAX];
    hydL_axes_inputs *ai = NULL;
    hyd_axes *axst = NULL;

    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_settop(L, 2);
    hydL_opts_check_keys(L, 2, "hyd.sweep", sweep_keys);
    /* sets with axes: solver.atol's per-entry keys ("aileron.x") at 3 (nil: none),
     * put in each row's own vector once its system is read */
    if (lua_getfield(L, 2, "axes") == LUA_TTABLE) {
        lua_pop(L, 1);
        hydL_axes_atol_split(L);
        iatol = 3;
    } else {
        lua_pop(L, 1);
    }
    hydL_opts_read_run(L, 2, "hyd.sweep", &o);
    /* units = "si": the sets are in inch-lbf (study_run.lua converted them), their
     * runs shown in SI, as a system built from an SI set shows them. */
    lua_getfield(L, 2, "units");
    si = lua_isnil(L, -1) ? 0 : lua_type(L, -1) == LUA_TSTRING
        ? find_name(lua_tostring(L, -1), unit_names, 2) : -1;
    if (si < 0)
        luaL_error(L, "hyd.sweep: units must be \"in-lbf\" or \"si\", got %s",
                   luaL_tolstring(L, -1, NULL));
    lua_pop(L, 1);
    closed = lua_getfield(L, 2, "controller") != LUA_TNIL;
    lua_pop(L, 1);
    /* axes = { names }: every set is a list of the axes' complete sets (a study of a
     * set with axes, lua/hyd/axes.lua), its inputs by axis name as sys:simulate's */
    if (lua_getfield(L, 2, "axes") == LUA_TTABLE) {
        naxes = (int)luaL_len(L, -1);
        if (naxes < 1 || naxes > HYD_AXES_MAX)
            luaL_error(L, "hyd.sweep: axes must list 1 to %d names", HYD_AXES_MAX);
        for (k = 0; k < (size_t)naxes; k++) {
            lua_rawgeti(L, -1, (lua_Integer)k + 1);
            anames[k] = lua_tostring(L, -1);   /* the options table keeps it */
            if (!anames[k]) luaL_error(L, "hyd.sweep: axes[%d] must be a name", (int)k + 1);
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
    red = read_outputs(L, 2, &o, si, closed, &nred, naxes, anames, &red_axis);
    keep = read_keep(L, 2, si, closed, &nkeep, naxes, anames, &keep_axis);
    if (hydL_opts_num(L, 2, "hyd.sweep", "workers", 0, &w)) {
        if (w != floor(w) || w < 1 || w > 1024)
            luaL_error(L, "hyd.sweep: workers must be an integer in [1, 1024], got %f",
                       (lua_Number)w);
        workers = (int)w;
    }
    memset(&pc, 0, sizeof pc);
    if (lua_getfield(L, 2, "progress") == LUA_TTABLE) {
        double v = 0;
        int t = lua_gettop(L);
        pc.on = isatty(fileno(stderr));
        lua_getfield(L, t, "lines");
        if (!pc.on && lua_toboolean(L, -1)) pc.on = 2;
        lua_pop(L, 1);
        if (hydL_opts_num(L, t, "hyd.sweep: progress", "printed", 1, &v)) pc.printed = (int)v;
        if (hydL_opts_num(L, t, "hyd.sweep: progress", "before", 1, &v)) pc.before = (size_t)v;
        if (hydL_opts_num(L, t, "hyd.sweep: progress", "total", 1, &v)) pc.total = (size_t)v;
        hydL_opts_num(L, t, "hyd.sweep: progress", "elapsed", 1, &pc.elapsed);
    } else if (lua_toboolean(L, -1)) {
        pc.on = isatty(fileno(stderr));
    }
    lua_pop(L, 1);

    /* Closed loop, as sys:simulate: reference and controller instead of command. A
     * hyd.PID runs on the workers (its per-run state is the driver's); a Lua
     * controller, like a Lua function, only on the calling thread. Measurements
     * are handed on in the runs' units, as sys:simulate does. */
    lua_getfield(L, 2, "controller");
    ictl = lua_gettop(L);
    if (naxes) {
        /* by axis name: read with the first row's axes (hydL_axes_read), below */
    } else if (!lua_isnil(L, ictl)) {
        if (lua_getfield(L, 2, "command") != LUA_TNIL)
            luaL_error(L, "hyd.sweep: give either command (open loop) or reference and "
                       "controller (closed loop), not both");
        lua_pop(L, 1);
        cc = lua_newuserdatauv(L, sizeof *cc, 0);   /* freed by the GC whatever raises */
        memset(cc, 0, sizeof *cc);
        cc->L = L;
        hyd_columns_scale(si, cc->scale);
        hydL_ctl_read(L, ictl, cc, &ctl);
        o.ctl = &ctl;
        if (!cc->is_pid) {
            workers = 1;
            note = "the controller is written in Lua, which only the calling thread may "
                   "call: the runs went one by one on that thread";
        }
    } else {
        if (lua_getfield(L, 2, "reference") != LUA_TNIL)
            luaL_error(L, "hyd.sweep: a reference needs a controller (or give a command)");
        lua_pop(L, 1);
    }
    /* the controller (ictl) and cc stay on the stack, anchored, until we return */
    if (lua_getfield(L, 2, "controllers") != LUA_TNIL) ictls = lua_gettop(L);
    else lua_pop(L, 1);

    g = lua_newuserdatauv(L, sizeof *g, 1);   /* its user value: jobs, kept alive for __gc */
    gi = lua_gettop(L);
    memset(g, 0, sizeof *g);
    luaL_setmetatable(L, SWEEP_GUARD_MT);
    memset(&c, 0, sizeof c);
    memset(&in, 0, sizeof in);
    c.fn = LUA_NOREF;
    if (!naxes) {
        const char *what = cc ? "reference" : "command";
        /* the value stays on the stack, anchored (a hyd.Fn's breakpoints are in it) */
        if (lua_getfield(L, 2, what) == LUA_TNIL)
            luaL_error(L, "hyd.sweep: %s is required (a signal, number or function)", what);
        hydL_cmd_read(L, -1, what, &c, &in);
        /* a reference is a position: into the core's inches, as sys:simulate does */
        if (cc) hydL_cmd_scale(L, &c, &in, 1.0 / cc->scale[HYD_COL_X]);
    }
    g->sig = c.sig;
    if (!c.sig && !naxes) {
        workers = 1;
        note = "the command is a Lua function, which only the calling thread may call: "
               "the runs went one by one on that thread";
    }
    memset(&lc, 0, sizeof lc);
    /* Every set is read here, on the calling thread, before any worker starts. */
    njobs = (size_t)luaL_len(L, 1);
    jobs = lua_newuserdatauv(L, (njobs ? njobs : 1) * sizeof *jobs, 0);
    values = lua_newuserdatauv(L, (njobs * nred > 0 ? njobs * nred : 1) * sizeof *values, 0);
    if (naxes) {   /* each job's axes' storage; on the stack (collected) while the jobs run */
        axst = lua_newuserdatauv(L, (njobs ? njobs : 1) * sizeof *axst, 0);
        lua_insert(L, -3);
    }
    for (k = 0; k < njobs; k++) {
        hyd_sweep_job *j = &jobs[k];
        hyd_params p;
        char err[256];
        memset(j, 0, sizeof *j);
        j->values = values + k * nred;
        if (naxes) {
            /* the row's axes' sets, read as one set each is; then laid out as one system */
            hyd_params *ps = lua_newuserdatauv(L, sizeof *ps * (size_t)naxes, 0);
            int a, top = lua_gettop(L);
            lua_rawgeti(L, 1, (lua_Integer)k + 1);
            for (a = 0; a < naxes && !j->skip; a++) {
                lua_pushcfunction(L, read_one);
                lua_pushlightuserdata(L, &ps[a]);
                if (lua_istable(L, top + 1)) lua_rawgeti(L, top + 1, a + 1); else lua_pushnil(L);
                if (lua_pcall(L, 2, 0, 0) != LUA_OK) {
                    const char *m = lua_tostring(L, -1);
                    snprintf(j->msg, sizeof j->msg, "axes.%s: %s", anames[a],
                             m ? m : "hyd.system: unreadable parameters");
                    j->skip = 1;
                }
            }
            if (!j->skip && hyd_model_init_axes(&j->m, &axst[k], naxes, ps, anames, err,
                                                sizeof err) != 0) {
                snprintf(j->msg, sizeof j->msg, "hyd.system: %.480s", err);
                j->skip = 1;
            }
            lua_settop(L, top - 1);
            if (j->skip) j->status = -1;
            continue;
        }
        lua_pushcfunction(L, read_one);
        lua_pushlightuserdata(L, &p);
        lua_rawgeti(L, 1, (lua_Integer)k + 1);
        if (lua_pcall(L, 2, 0, 0) != LUA_OK) {
            const char *m = lua_tostring(L, -1);
            snprintf(j->msg, sizeof j->msg, "%s", m ? m : "hyd.system: unreadable parameters");
            lua_pop(L, 1);
            j->skip = 1;
        } else if (hyd_model_init(&j->m, &p, err, sizeof err) != 0) {
            snprintf(j->msg, sizeof j->msg, "hyd.system: %s", err);
            j->skip = 1;
        }
        if (j->skip) j->status = -1;
    }
    /* from here the guard frees the kept series: jobs must outlive it (both
     * garbage in one cycle, Lua could free jobs before the guard's __gc ran:
     * a use after free, seen as a crash in guard_gc under hyd.fit's sweeps) */
    lua_pushvalue(L, -2);
    lua_setiuservalue(L, gi, 1);
    g->jobs = jobs;
    g->njobs = njobs;
    if (!naxes && hydL_sweep_load(L, jobs, njobs, si, &lc, &lin)) {   /* it stays on the stack */
        g->load = lc.sig;
        o.load = &lin;
        if (!lc.sig) {
            workers = 1;
            note = "the load is a Lua function, which only the calling thread may "
                   "call: the runs went one by one on that thread";
        }
    }
    if (ictls && !naxes) hydL_sweep_controllers(L, ictls, cc, jobs, njobs);
    if (naxes) {   /* the outputs' places in a row: the same layout in every job */
        for (k = 0; k < njobs && jobs[k].skip; k++) {}
        /* the inputs by axis name, read as sys:simulate reads them, with the first
         * row's axes (every row has the same names); their signals go to the guard */
        if (k < njobs) {
            g->nxsig = 2 * naxes;
            ai = hydL_axes_read(L, 2, "hyd.sweep", &jobs[k].m, si, &o, g->xsig);
            if (hydL_axes_lua(ai)) {
                workers = 1;
                note = "a command, load or controller is written in Lua, which only the calling "
                       "thread may call: the runs went one by one on that thread";
            }
            if (ictls) hydL_sweep_axes_controllers(L, ictls, ai, jobs, njobs);
        }
        for (size_t r = 0; k < njobs && r < nred; r++)
            if (red[r].op != HYD_RED_STAT && red[r].col < HYD_NCOL)
                red[r].col = hyd_sys_col(&jobs[k].m, red_axis[r], red[r].col);
            else if (red[r].op != HYD_RED_STAT && red_axis[r] > 0)   /* its ref, u */
                red[r].col += red_axis[r] * HYD_NXCOL;
        for (size_t r = 0; k < njobs && r < nkeep; r++)
            if (keep[r].col < HYD_NCOL) keep[r].col = hyd_sys_col(&jobs[k].m, keep_axis[r], keep[r].col);
            else if (keep_axis[r] > 0) keep[r].col += keep_axis[r] * HYD_NXCOL;
    }

    if (iatol && !lua_isnil(L, iatol)) hydL_sweep_axes_atol(L, iatol, &o, jobs, njobs);
    memset(&s, 0, sizeof s);
    s.cmd = ai ? ai->in : &in;
    s.opts = &o;
    s.red = red;
    s.nred = nred;
    s.keep = keep;
    s.nkeep = nkeep;
    s.jobs = jobs;
    s.njobs = njobs;
    s.workers = workers;
    s.progress = pc.on ? print_progress : NULL;
    s.progress_ctx = &pc;
    s.interval = 0.5;
    hydL_interrupt_begin(L);
    if (naxes ? !ai || !hydL_axes_lua(ai) : c.sig && !(o.load && !lc.sig) && !(cc && !cc->is_pid)) {
        hyd_sweep_run(&s);
    } else {
        /* A Lua function: one run after another here, each error in its own row. */
        double t0 = hyd_sweep_clock(), last = t0;
        size_t done = 0, total = 0;
        if (!naxes) hydL_cmd_ref(L, &c);
        if (o.load && !naxes) hydL_cmd_ref(L, &lc);
        for (k = 0; k < njobs; k++) total += !jobs[k].skip;
        for (k = 0; k < njobs && !hyd_interrupted(); k++) {
            if (jobs[k].skip) continue;
            const char *e;
            c.err[0] = lc.err[0] = '\0';
            if (cc) { cc->err[0] = '\0'; hydL_ctl_ref(L, ictl, cc); }   /* a fresh state */
            if (ai) hydL_axes_ref(L, ai);
            hyd_sweep_job_run(&s, &jobs[k]);
            if (cc) hydL_ctl_unref(L, cc);
            if (ai) hydL_axes_unref(L, ai);
            e = ai ? hydL_axes_error(ai) : c.err[0] ? c.err : lc.err[0] ? lc.err
                : cc && cc->err[0] ? cc->err : NULL;
            if (e) {
                jobs[k].status = -1;
                jobs[k].skip = 1;             /* report the message as it stands */
                snprintf(jobs[k].msg, sizeof jobs[k].msg, "simulate: %.480s", e);
            }
            done++;
            if (s.progress && hyd_sweep_clock() - last >= s.interval) {
                last = hyd_sweep_clock();
                s.progress(&pc, done, total, last - t0);
            }
        }
        hydL_cmd_unref(L, &c);
        if (o.load && !naxes) hydL_cmd_unref(L, &lc);
        s.workers_used = 1;
        s.elapsed = hyd_sweep_clock() - t0;
        if (s.progress) s.progress(&pc, total, total, s.elapsed);
    }
    hyd_signal_release(g->sig);
    hyd_signal_release(g->load);
    g->sig = c.sig = g->load = lc.sig = NULL;
    while (g->nxsig > 0) hyd_signal_release(g->xsig[--g->nxsig]);
    /* A signal stopped the workers (or the calling thread's loop, whose Lua
     * function may have caught it as an error in one row): the study is not
     * whole, so the script gets an error, not rows. */
    if (hydL_interrupt_end(L))
        return luaL_error(L, "hyd.sweep: interrupted");

    lua_createtable(L, (int)njobs, 0);
    for (k = 0; k < njobs; k++) {
        push_job(L, &jobs[k], red, nred, s.nkeep);
        lua_rawseti(L, -2, (lua_Integer)k + 1);
    }
    lua_createtable(L, 0, 3);
    lua_pushinteger(L, s.workers_used);
    lua_setfield(L, -2, "workers");
    lua_pushnumber(L, s.elapsed);
    lua_setfield(L, -2, "elapsed");
    lua_pushinteger(L, pc.printed);   /* the tenths of progress lines printed so far */
    lua_setfield(L, -2, "printed");
    free_series(g);
    if (note) {
        lua_pushstring(L, note);
        lua_setfield(L, -2, "note");
    }
    return 2;
}

/* core.cpu_count(): processors online (at least 1). */
static int sweep_cpu_count(lua_State *L)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    lua_pushinteger(L, n > 0 ? (lua_Integer)n : 1);
    return 1;
}

/* core.clock(): wall-clock seconds on a monotonic clock (os.clock is CPU time,
 * summed over the threads: useless for rates). */
static int sweep_clock(lua_State *L)
{
    lua_pushnumber(L, hyd_sweep_clock());
    return 1;
}

int hydL_sweep_open(lua_State *L)
{
    int i;
    luaL_newmetatable(L, SWEEP_GUARD_MT);
    lua_pushcfunction(L, guard_gc);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    lua_pushcfunction(L, sweep_run);
    lua_setfield(L, -2, "sweep");
    lua_pushcfunction(L, sweep_cpu_count);
    lua_setfield(L, -2, "cpu_count");
    lua_pushcfunction(L, sweep_clock);
    lua_setfield(L, -2, "clock");
    lua_createtable(L, HYD_NSTAT, 0);
    for (i = 0; i < HYD_NSTAT; i++) {
        lua_pushstring(L, hyd_stat_names[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "stat_names");
    return 0;
}
