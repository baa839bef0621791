/* l_run.c: the hyd.Run userdata: the sampled output columns of one simulation,
 * their units, look-ups (get, at, max, min), statistics and CSV output. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <lauxlib.h>
#include <lua.h>

#include "../model/numtext.h"
#include "atomic_write.h"
#include "binding.h"
#include "l_run.h"

run_box *hydL_run_push(lua_State *L, hyd_signal *sig)
{
    run_box *run = lua_newuserdatauv(L, sizeof *run, 1);
    memset(run, 0, sizeof *run);
    run->col = run->col_own;
    run->sig = sig;
    luaL_setmetatable(L, HYD_RUN_MT);
    return run;
}

int hydL_run_traceback(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    luaL_traceback(L, L, msg, 1);
    return 1;
}



/* The columns the run shows: the rows of the column table (src/model/columns.c)
 * that a run of its kind has, in SI with run->si. This is the one place a run's
 * values are converted: cell() multiplies by the scale set here. */
/* Column h of the table as a run shows it, the value at offset src of a row of
 * data (or of xdata: a closed loop's ref and u). */
static void col_set(const run_box *run, run_col *rc, const hyd_column *h, const char *name, int src)
{
    rc->name = name;
    rc->unit = run->si ? h->si_unit : h->unit;
    rc->src = h->src < HYD_NCOL ? src : RUN_XSRC + src;
    rc->scale = run->si ? h->si_factor : 1.0;
}

static void run_columns_init(run_box *run)
{
    int c;
    if (run->xcol) return;     /* a run with axes: hydL_run_axes_columns made them */
    run->col = run->col_own;
    run->ncol = 0;
    for (c = 0; c < HYD_NCOLUMN; c++) {
        const hyd_column *h = &hyd_columns[c];
        if (!hyd_column_shown(h, run->si, run->r.closed, run->rotary)) continue;
        col_set(run, &run->col[run->ncol++], h, h->name,
                h->src < HYD_NCOL ? h->src : h->src - HYD_NCOL);
    }
}

void hydL_run_axes_columns(lua_State *L, run_box *run, const hyd_model *m)
{
    const int n = hyd_sys_naxes(m), max = HYD_NCOLUMN * (1 + n);
    const size_t width = HYD_AXIS_NAME_MAX + 16;   /* "<axis>.<column>" */
    int c, k, nc = 0;
    run->xcol = malloc(sizeof *run->xcol * (size_t)max);
    run->xnames = malloc(width * (size_t)max);
    if (!run->xcol || !run->xnames) luaL_error(L, "not enough memory");   /* close frees */
    /* the shared and total columns first, plain: one supply for every axis */
    for (c = 0; c < HYD_NCOLUMN; c++) {
        const hyd_column *h = &hyd_columns[c];
        if (h->scope == HYD_SCOPE_AXIS || h->src >= HYD_NCOL) continue;
        if (!hyd_column_shown(h, run->si, run->r.closed, 0)) continue;
        col_set(run, &run->xcol[nc++], h, h->name, hyd_sys_col(m, -1, h->src));
    }
    for (k = 0; k < n; k++) {
        const hyd_model *a = hyd_sys_axis(m, k);
        const int kind = (a->p.kind == HYD_ACT_ROTARY ? HYD_KIND_ROTARY : 0)
                       | (a->nline ? HYD_KIND_LINES : 0);
        for (c = 0; c < HYD_NCOLUMN; c++) {
            const hyd_column *h = &hyd_columns[c];
            char *name = run->xnames + width * (size_t)nc;
            if (h->scope == HYD_SCOPE_SHARED) continue;
            if (!hyd_column_shown(h, run->si, run->r.closed, kind)) continue;
            snprintf(name, width, "%s.%s", hyd_sys_axis_name(m, k), h->name);
            col_set(run, &run->xcol[nc++], h, name, h->src < HYD_NCOL
                    ? hyd_sys_col(m, k, h->src) : k * HYD_NXCOL + (h->src - HYD_NCOL));
        }
    }
    run->col = run->xcol;
    run->ncol = nc;
}

/* The user value holds the fields of the run: stats, status, message. */
/* The rows live in C memory the collector cannot see (344 kB for a 1000-sample
 * run, against a userdata of 1 kB): without this, a loop of runs dropped
 * without run:close() let tens of MB pile up before a cycle (issue 12 item 9).
 * Counted as if Lua had allocated them, as large-buffer bindings do, so the
 * collector paces itself by what runs really hold. That step only paces minor
 * collections in generational mode (lua.c's and hydlua's), and a run still
 * referenced when the next one finishes (`run = sys:simulate(...)` in a loop:
 * the variable keeps the last run until the call returns) is old by the next:
 * only a major collection frees it, which Lua starts when its own heap has
 * doubled, rows not counted (100 runs, 34 MB, piled up in bench/cases.lua, each
 * the next run's fresh pages). So the rows accounted since the last full
 * collection start one when they pass the Lua heap's size and 1 MB, as the
 * heap's own growth would (genmajormul 100 %). Not when the script stopped
 * the collector. */
static char run_pending_key;   /* registry: KB accounted since the last full collection */

static void run_account(lua_State *L, const run_box *run)
{
    size_t per_row = ((size_t)run->r.stride + (run->r.closed ? (size_t)run->r.xstride : 0))
                   * sizeof(double);
    size_t kb = run->r.cap * per_row / 1024;
    lua_Integer pending;
    if (kb == 0 || !lua_gc(L, LUA_GCISRUNNING)) return;
    if (kb > (size_t)1 << 30) kb = (size_t)1 << 30;
    lua_gc(L, LUA_GCSTEP, (int)kb);
    lua_rawgetp(L, LUA_REGISTRYINDEX, &run_pending_key);
    pending = lua_tointeger(L, -1) + (lua_Integer)kb;
    lua_pop(L, 1);
    if (pending > 1024 && pending > lua_gc(L, LUA_GCCOUNT)) {
        lua_gc(L, LUA_GCCOLLECT);
        pending = 0;
    }
    lua_pushinteger(L, pending);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &run_pending_key);
}

void hydL_run_push_failure(lua_State *L, double t_fail, int flag, int cvode_said, const char *msg)
{
    if (cvode_said)
        lua_pushfstring(L, "solver failed at t = %f s (CVODE flag %d): %s", (lua_Number)t_fail,
                        flag, msg);
    else
        lua_pushfstring(L, "solver failed at t = %f s: %s", (lua_Number)t_fail, msg);
}

void hydL_run_finish(lua_State *L, run_box *run, double t_end)
{
    run_account(L, run);
    const hyd_stats *s = &run->r.stats;
    run->t_end = t_end;
    run_columns_init(run);
    lua_createtable(L, 0, 6);
    lua_createtable(L, 0, 10);
    hydL_setint(L, "steps", s->steps);
    hydL_setint(L, "rhs_evals", s->rhs_evals);
    hydL_setint(L, "jac_evals", s->jac_evals);
    hydL_setint(L, "lin_rhs_evals", s->lin_rhs_evals);
    hydL_setint(L, "root_evals", s->root_evals);
    hydL_setint(L, "err_test_fails", s->err_test_fails);
    hydL_setint(L, "conv_fails", s->conv_fails);
    hydL_setint(L, "events", s->events);
    hydL_setint(L, "restarts", s->restarts);
    hydL_setint(L, "samples", s->samples);
    hydL_setint(L, "rows", (long)run->r.nrows);
    lua_setfield(L, -2, "stats");
    lua_pushstring(L, run->r.status == 0 ? "ok"
                      : run->r.status == HYD_STATUS_INTERRUPTED ? "interrupted" : "failed");
    lua_setfield(L, -2, "status");
    lua_pushstring(L, run->si ? "si" : "in-lbf");
    lua_setfield(L, -2, "units");
    lua_pushboolean(L, run->r.closed);
    lua_setfield(L, -2, "closed_loop");
    if (run->r.status == HYD_STATUS_INTERRUPTED) {
        size_t n = run->r.nrows;
        lua_pushfstring(L, "interrupted at t = %f s (%d rows kept)",
                        (lua_Number)(n ? run->r.data[(n - 1) * (size_t)run->r.stride + HYD_COL_T]
                                     : 0.0),
                        (int)n);
        lua_setfield(L, -2, "message");
    } else if (run->r.status != 0) {
        hydL_run_push_failure(L, run->r.t_fail, run->r.flag, run->r.cvode_said, run->r.msg);
        lua_setfield(L, -2, "message");
        hydL_setnum(L, "t_fail", run->r.t_fail);
        hydL_setint(L, "flag", run->r.flag);
    }
    hydL_setnum(L, "t_end", t_end);
    lua_setiuservalue(L, -2, 1);
    run->open = 1;
}

static run_box *run_check(lua_State *L, int idx)
{
    run_box *run = luaL_checkudata(L, idx, HYD_RUN_MT);
    if (!run->open) luaL_error(L, "hyd.Run: attempt to use a closed run");
    return run;
}

/* Column c of the run: the model's (col), then a sensitivity run's (scol). */
static const run_col *col_at(const run_box *run, int c)
{
    return c < run->ncol ? &run->col[c] : &run->scol[c - run->ncol];
}

static int col_count(const run_box *run)
{
    return run->ncol + run->nscol;
}

static int col_index(lua_State *L, const run_box *run, int idx, const char *fn)
{
    const char *name = luaL_checkstring(L, idx);
    int c;
    for (c = 0; c < col_count(run); c++)
        if (strcmp(name, col_at(run, c)->name) == 0) return c;
    c = hyd_column_find(name);
    if (c >= 0 && run->xcol && hyd_columns[c].scope != HYD_SCOPE_SHARED) {
        const char *eg = NULL;   /* the first axis's column of that name */
        size_t n = strlen(name);
        for (int k = 0; k < run->ncol && !eg; k++) {
            const char *cn = run->col[k].name, *dot = strchr(cn, '.');
            if (dot && strlen(dot + 1) == n && strcmp(dot + 1, name) == 0) eg = cn;
        }
        if (eg)
            return luaL_error(L, "run:%s: unknown column '%s' (a run with axes names each "
                              "axis's own, '%s', ...; see run:columns())", fn, name, eg);
    }
    if (c >= 0)      /* a column of the table that this kind of run does not have */
        return luaL_error(L, "run:%s: unknown column '%s' (it appears only in %s runs; "
                          "see run:columns())", fn, name, hyd_column_when_name(&hyd_columns[c]));
    return luaL_error(L, "run:%s: unknown column '%s' (see run:columns())", fn, name);
}

/* Where column col (an index into run->col) is stored: row r's value is
 * first[r * *stride] (times the column's scale). */
static const double *col_store(const run_box *run, int col, size_t *stride)
{
    const run_col *c = col_at(run, col);
    if (c->src < RUN_XSRC) {
        *stride = (size_t)run->r.stride;
        return run->r.data + c->src;
    }
    if (c->src < RUN_SENS_SRC) {
        *stride = (size_t)run->r.xstride;
        return run->r.xdata + (c->src - RUN_XSRC);
    }
    *stride = (size_t)run->sens.width;
    return run->sens.data + (c->src - RUN_SENS_SRC);
}

/* Column col of row: the stored value times its scale. */
static double cell(const run_box *run, size_t row, int col)
{
    size_t stride;
    const double *first = col_store(run, col, &stride);
    return first[row * stride] * col_at(run, col)->scale;
}

static int run_columns(lua_State *L)
{
    int c;
    run_box *run = run_check(L, 1);
    lua_createtable(L, col_count(run), 0);
    for (c = 0; c < col_count(run); c++) {
        lua_pushstring(L, col_at(run, c)->name);
        lua_rawseti(L, -2, c + 1);
    }
    return 1;
}

static int run_unit(lua_State *L)
{
    run_box *run = run_check(L, 1);
    lua_pushstring(L, col_at(run, col_index(L, run, 2, "unit"))->unit);
    return 1;
}

static int run_get(lua_State *L)
{
    run_box *run = run_check(L, 1);
    int c = col_index(L, run, 2, "get");
    size_t i;
    lua_createtable(L, (int)run->r.nrows, 0);
    for (i = 0; i < run->r.nrows; i++) {
        lua_pushnumber(L, cell(run, i, c));
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    return 1;
}

/* Linear interpolation between the samples around t. */
static int run_at(lua_State *L)
{
    run_box *run = run_check(L, 1);
    double t = luaL_checknumber(L, 2);
    int c = col_index(L, run, 3, "at");
    if (t != t) return luaL_error(L, "run:at: t is NaN, expected a time in the run's [0, t_end]");
    size_t lo = 0, hi = run->r.nrows ? run->r.nrows - 1 : 0;
    double t0, t1;
    if (run->r.nrows == 0) return luaL_error(L, "run:at: the run has no samples");
    t0 = cell(run, 0, HYD_COL_T);
    t1 = cell(run, hi, HYD_COL_T);
    if (!(t >= t0 && t <= t1))
        return luaL_error(L, "run:at: t = %f is outside the run's [%f, %f] s",
                          (lua_Number)t, (lua_Number)t0, (lua_Number)t1);
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (cell(run, mid, HYD_COL_T) <= t) lo = mid; else hi = mid;
    }
    t0 = cell(run, lo, HYD_COL_T);
    t1 = cell(run, hi, HYD_COL_T);
    if (t1 <= t0) lua_pushnumber(L, cell(run, lo, c));
    else {
        double w = (t - t0) / (t1 - t0);
        lua_pushnumber(L, (1 - w) * cell(run, lo, c) + w * cell(run, hi, c));
    }
    return 1;
}

/* Extreme value of a column and the time it occurs at. */
static int run_extreme(lua_State *L, const char *fn, int sign)
{
    run_box *run = run_check(L, 1);
    int c = col_index(L, run, 2, fn);
    size_t i, best = 0;
    if (run->r.nrows == 0) return luaL_error(L, "run:%s: the run has no samples", fn);
    for (i = 1; i < run->r.nrows; i++)
        if (sign * cell(run, i, c) > sign * cell(run, best, c)) best = i;
    lua_pushnumber(L, cell(run, best, c));
    lua_pushnumber(L, cell(run, best, HYD_COL_T));
    return 2;
}

static int run_max(lua_State *L) { return run_extreme(L, "max", 1); }
static int run_min(lua_State *L) { return run_extreme(L, "min", -1); }

static int run_len(lua_State *L)
{
    lua_pushinteger(L, (lua_Integer)run_check(L, 1)->r.nrows);
    return 1;
}

/* write_csv's column: where it is stored, and its last value and that value's
 * text (len 0: none yet). */
typedef struct {
    const double *first;
    size_t stride;
    double scale, v;
    unsigned char len;
    char text[HYD_NUMTEXT_SIZE];
} csv_cell;

/* run:write_csv(path [, names]): a header of `name [unit]` fields, then one row
 * per sample, each number the shortest that reads back (numtext.h), through the
 * one writer (atomic for a
 * regular file: a failure never leaves a half-written file). true, or nil,
 * "path: reason", errno on an I/O failure; raises on a bad path or column. */
static int run_write_csv(lua_State *L)
{
    run_box *run = run_check(L, 1);
    const char *path = hydL_fs_check_path(L, 2, "run:write_csv");
    const int maxcols = 4 * col_count(run);
    /* a userdata, not a C array: a sensitivity run has as many columns as it asked for */
    int *cols = lua_newuserdatauv(L, sizeof(int) * (size_t)maxcols, 0), ncols = 0, err;
    csv_cell *last = lua_newuserdatauv(L, sizeof *last * (size_t)maxcols, 0);
    size_t i;
    hyd_wfile w;
    char msg[512];
    memset(last, 0, sizeof *last * (size_t)maxcols);
    if (lua_isnoneornil(L, 3)) {
        for (ncols = 0; ncols < col_count(run); ncols++) cols[ncols] = ncols;
    } else {
        lua_Integer k, n;
        luaL_checktype(L, 3, LUA_TTABLE);
        n = luaL_len(L, 3);
        if (n < 1 || n > (lua_Integer)maxcols)
            return luaL_error(L, "run:write_csv: names must list 1 to %d columns", maxcols);
        for (k = 1; k <= n; k++) {
            lua_rawgeti(L, 3, k);
            cols[ncols++] = col_index(L, run, -1, "write_csv");
            lua_pop(L, 1);
        }
    }
    /* Nothing below raises: w is committed or aborted on every path. */
    err = hyd_wfile_open(&w, path, msg, sizeof msg);
    if (err) return hydL_fs_push_written(L, err, msg);
    for (i = 0; i < (size_t)ncols; i++)
        fprintf(w.f, "%s%s [%s]", i ? "," : "", col_at(run, cols[i])->name, col_at(run, cols[i])->unit);
    fputc('\n', w.f);
    {   /* numbers formatted straight into a block, written by the block: one
         * stdio call per 4 KB instead of two per number */
        char block[4096];
        size_t used = 0;
        int k;
        for (k = 0; k < ncols; k++) {   /* cell() without its look-ups per cell */
            last[k].first = col_store(run, cols[k], &last[k].stride);
            last[k].scale = col_at(run, cols[k])->scale;
        }
        for (i = 0; i < run->r.nrows; i++) {
            for (k = 0; k < ncols; k++) {
                csv_cell *c = &last[k];
                double v = c->first[i * c->stride] * c->scale;
                if (used > sizeof block - HYD_NUMTEXT_SIZE - 2) {
                    fwrite(block, 1, used, w.f);
                    used = 0;
                }
                /* the same bits as the row above (half the cells of a paper run:
                 * held pressures, a piston at rest): the same text, not formatted again */
                if (c->len == 0 || memcmp(&c->v, &v, sizeof v) != 0) {
                    c->v = v;
                    c->len = (unsigned char)hyd_numtext(c->text, v);
                }
                memcpy(block + used, c->text, c->len);
                used += c->len;
                block[used++] = k + 1 < ncols ? ',' : '\n';
            }
        }
        fwrite(block, 1, used, w.f);
    }
    err = hyd_wfile_commit(&w, path, msg, sizeof msg);
    return hydL_fs_push_written(L, err, msg);
}

/* One idempotent close for close, __gc and __close. */
static int run_close(lua_State *L)
{
    run_box *run = luaL_checkudata(L, 1, HYD_RUN_MT);
    hyd_result_free(&run->r);
    hyd_signal_release(run->sig);
    run->sig = NULL;
    hyd_signal_release(run->load);
    run->load = NULL;
    if (run->sigs)
        for (int k = 0; k < run->nsigs; k++) hyd_signal_release(run->sigs[k]);
    free(run->sigs);
    run->sigs = NULL;
    run->nsigs = 0;
    free(run->xcol);
    free(run->xnames);
    run->xcol = NULL;
    run->xnames = NULL;
    run->col = run->col_own;
    run->ncol = 0;
    hyd_sens_result_free(&run->sens);
    free(run->scol);
    free(run->snames);
    run->scol = NULL;
    run->snames = NULL;
    run->nscol = 0;
    run->open = 0;
    return 0;
}

static const luaL_Reg run_methods[] = {
    { "columns", run_columns },
    { "unit", run_unit },
    { "get", run_get },
    { "at", run_at },
    { "max", run_max },
    { "min", run_min },
    { "nrows", run_len },
    { "write_csv", run_write_csv },
    { "close", run_close },
    { NULL, NULL }
};

/* Methods first, then the fields kept in the user value (stats, status, ...). */
static int run_index(lua_State *L)
{
    run_box *run = luaL_checkudata(L, 1, HYD_RUN_MT);
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
    if (!run->open) return luaL_error(L, "hyd.Run: attempt to use a closed run");
    lua_getiuservalue(L, 1, 1);
    lua_pushvalue(L, 2);
    lua_rawget(L, -2);
    return 1;
}

static int run_tostring(lua_State *L)
{
    run_box *run = luaL_checkudata(L, 1, HYD_RUN_MT);
    if (!run->open) lua_pushstring(L, "hyd.Run (closed)");
    else lua_pushfstring(L, "hyd.Run (%d rows to t = %f s, %s)", (int)run->r.nrows,
                         (lua_Number)run->t_end, run->r.status == 0 ? "ok"
                         : run->r.status == HYD_STATUS_INTERRUPTED ? "interrupted" : "failed");
    return 1;
}

static const luaL_Reg run_meta[] = {
    { "__gc", run_close },
    { "__close", run_close },
    { "__len", run_len },
    { "__tostring", run_tostring },
    { NULL, NULL }
};

int hydL_run_open(lua_State *L)
{
    luaL_newmetatable(L, HYD_RUN_MT);
    luaL_setfuncs(L, run_meta, 0);
    luaL_newlib(L, run_methods);
    lua_pushvalue(L, -1), lua_setfield(L, -4, "Run");   /* core.Run: methods added in Lua */
    lua_pushcclosure(L, run_index, 1);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
    return 0;
}
