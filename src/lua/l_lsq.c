/* l_lsq.c: core.lsq(opts), the C half of hyd.fit: Levenberg-Marquardt
 * (src/sim/lsq.c, cminpack) over residuals and a Jacobian computed by a Lua
 * function, called through a protected call. A Lua error stops lmder through its
 * return value (no longjmp crosses cminpack's frames) and is raised here once
 * lmder has returned and its work arrays are freed. lua/hyd/fit.lua builds the
 * residuals (runs on the sweep's thread pool) and the statistics' words. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "l_run.h"
#include "../sim/lsq.h"

static const char *const lsq_keys[] = { "f", "x0", "lo", "hi", "m", "ftol", "xtol", "gtol",
    "max_evals", NULL };

typedef struct {
    lua_State *L;
    int f;                   /* stack slot of the Lua function */
    int m, n;
    int err;                 /* registry ref of the first failure's message */
} lsq_ctx;

/* Copies the array at the top (m finite numbers) into out; on a bad array pushes
 * a message and returns -1. */
static int take_vec(lua_State *L, double *out, int m, const char *what)
{
    int i;
    if (!lua_istable(L, -1)) {
        lua_pushfstring(L, "%s: expected an array of %d numbers, got %s", what, m,
                        luaL_typename(L, -1));
        return -1;
    }
    if ((int)lua_rawlen(L, -1) != m) {
        lua_pushfstring(L, "%s: expected %d numbers, got %d", what, m, (int)lua_rawlen(L, -1));
        return -1;
    }
    for (i = 0; i < m; i++) {
        int isnum;
        lua_rawgeti(L, -1, i + 1);
        out[i] = (double)lua_tonumberx(L, -1, &isnum);
        lua_pop(L, 1);
        if (!isnum || !isfinite(out[i])) {
            lua_pushfstring(L, "%s: entry %d is not a finite number", what, i + 1);
            return -1;
        }
    }
    return 0;
}

/* Protected: f(call, p, iter [, ssr]) and its result into fvec or fjac; f is
 * argument 7 (this frame cannot see lsq_run's stack). */
static int lsq_call(lua_State *L)
{
    lsq_ctx *c = lua_touserdata(L, 1);
    int call = (int)lua_tointeger(L, 2), iter = (int)lua_tointeger(L, 3), j;
    const double *p = lua_touserdata(L, 4);
    double *fvec = lua_touserdata(L, 5), *fjac = lua_touserdata(L, 6);
    static const char *const names[] = { "progress", "residuals", "jacobian" };
    lua_pushvalue(L, 7);
    lua_pushstring(L, names[call]);
    hydL_push_vec(L, p, c->n);
    lua_pushinteger(L, iter);
    if (call == HYD_LSQ_PROGRESS) {
        double ssr = 0;
        int i;
        for (i = 0; i < c->m; i++) ssr += fvec[i] * fvec[i];
        lua_pushnumber(L, ssr);
        lua_call(L, 4, 0);
        return 0;
    }
    lua_call(L, 3, 1);
    if (call == HYD_LSQ_RESIDUALS) {
        if (take_vec(L, fvec, c->m, "the residuals") != 0) return lua_error(L);
        return 0;
    }
    if (!lua_istable(L, -1) || (int)lua_rawlen(L, -1) != c->n)
        return luaL_error(L, "the Jacobian: expected %d columns, got %s", c->n,
                          luaL_typename(L, -1));
    for (j = 0; j < c->n; j++) {
        lua_rawgeti(L, -1, j + 1);
        if (take_vec(L, fjac + (size_t)j * c->m, c->m, "a column of the Jacobian") != 0)
            return lua_error(L);
        lua_pop(L, 1);
    }
    return 0;
}

static int lsq_cb(void *ctx, int call, int iter, const double *p, double *fvec, double *fjac)
{
    lsq_ctx *c = ctx;
    lua_State *L = c->L;
    int base;
    lua_pushcfunction(L, hydL_run_traceback);
    base = lua_gettop(L);
    lua_pushcfunction(L, lsq_call);
    lua_pushlightuserdata(L, c);
    lua_pushinteger(L, call);
    lua_pushinteger(L, iter);
    lua_pushlightuserdata(L, (void *)p);
    lua_pushlightuserdata(L, fvec);
    lua_pushlightuserdata(L, fjac);
    lua_pushvalue(L, c->f);
    if (lua_pcall(L, 7, 0, base) == LUA_OK) { lua_pop(L, 1); return 0; }
    if (!lua_isstring(L, -1)) {
        lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, -1));
        lua_remove(L, -2);
    }
    c->err = luaL_ref(L, LUA_REGISTRYINDEX);
    lua_pop(L, 1);
    return -1;
}

static int read_vec(lua_State *L, int t, const char *key, double *out, int n)
{
    int i, len;
    if (lua_getfield(L, t, key) != LUA_TTABLE)
        luaL_error(L, "hyd.fit: %s must be an array of numbers, got %s", key, luaL_typename(L, -1));
    len = (int)lua_rawlen(L, -1);
    if (n >= 0 && len != n) luaL_error(L, "hyd.fit: %s has %d entries, expected %d", key, len, n);
    for (i = 0; out && i < len; i++) {
        int isnum;
        lua_rawgeti(L, -1, i + 1);
        out[i] = (double)lua_tonumberx(L, -1, &isnum);
        if (!isnum || !isfinite(out[i]))
            luaL_error(L, "hyd.fit: %s[%d]: expected a finite number", key, i + 1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return len;
}

/* core.lsq{ f = function(call, p, iter [, ssr]), x0, lo, hi, m, ftol = 1e-10,
 * xtol = 1e-10, gtol = 0, max_evals = 200 } -> { x, residuals, jacobian (n columns),
 * cov (n rows), ssr, rank, nfev, njev, iterations, status = "ok" | "max_evals" |
 * "failed", message, info }. f("residuals", p) returns m numbers, f("jacobian", p)
 * n columns of m, f("progress", p, iter, ssr) reports. Raises on bad options and
 * with f's error after lmder has returned. */
static int lsq_run(lua_State *L)
{
    hyd_lsq_problem pr;
    hyd_lsq_result r;
    lsq_ctx c;
    double *x, *lo, *hi, *fvec, *fjac, *cov, v = 0;
    int n, m, i, j;

    luaL_checktype(L, 1, LUA_TTABLE);
    lua_settop(L, 1);
    hydL_opts_check_keys(L, 1, "hyd.fit", lsq_keys);
    memset(&pr, 0, sizeof pr);
    if (lua_getfield(L, 1, "f") != LUA_TFUNCTION)   /* slot 2 */
        luaL_error(L, "hyd.fit: f must be a function, got %s", luaL_typename(L, -1));
    n = read_vec(L, 1, "x0", NULL, -1);
    if (!hydL_opts_count(L, 1, "hyd.fit", "m", &v) || v < n || v > 1e8)
        luaL_error(L, "hyd.fit: %d unknowns need at least as many residuals, got m = %f", n,
                   (lua_Number)v);
    m = (int)v;
    if (n < 1) luaL_error(L, "hyd.fit: nothing to estimate");
    /* one block, slot 3, freed by the GC whatever raises */
    x = lua_newuserdatauv(L, (3 * (size_t)n + (size_t)m + (size_t)m * n + (size_t)n * n)
                             * sizeof *x, 0);
    lo = x + n; hi = lo + n; fvec = hi + n; fjac = fvec + m; cov = fjac + (size_t)m * n;
    read_vec(L, 1, "x0", x, n);
    read_vec(L, 1, "lo", lo, n);
    read_vec(L, 1, "hi", hi, n);
    for (j = 0; j < n; j++)
        if (!(lo[j] < x[j] && x[j] < hi[j]))
            luaL_error(L, "hyd.fit: x0[%d] = %f: expected lo < x0 < hi (%f, %f)", j + 1,
                       (lua_Number)x[j], (lua_Number)lo[j], (lua_Number)hi[j]);
    pr.ftol = pr.xtol = 1e-10;
    pr.max_evals = 200;
    hydL_opts_num(L, 1, "hyd.fit", "ftol", 0, &pr.ftol);
    hydL_opts_num(L, 1, "hyd.fit", "xtol", 0, &pr.xtol);
    hydL_opts_num(L, 1, "hyd.fit", "gtol", 1, &pr.gtol);
    if (hydL_opts_count(L, 1, "hyd.fit", "max_evals", &v)) pr.max_evals = v > 1e6 ? 1000000 : (int)v;
    c.L = L; c.f = 2; c.m = m; c.n = n; c.err = LUA_NOREF;
    pr.m = m; pr.n = n; pr.lo = lo; pr.hi = hi; pr.fn = lsq_cb; pr.ctx = &c;
    hydL_interrupt_begin(L);
    hyd_lsq(&pr, x, fvec, fjac, cov, &r);
    if (hydL_interrupt_end(L) && !r.failed) return luaL_error(L, "hyd.fit: interrupted");
    if (r.unavailable) return luaL_error(L, "hyd.fit: %s", r.msg);   /* no cminpack */
    if (r.failed) {
        lua_rawgeti(L, LUA_REGISTRYINDEX, c.err);
        luaL_unref(L, LUA_REGISTRYINDEX, c.err);
        return luaL_error(L, "%s", lua_tostring(L, -1));
    }
    lua_createtable(L, 0, 12);
    hydL_push_vec(L, x, n);
    lua_setfield(L, -2, "x");
    hydL_push_vec(L, fvec, m);
    lua_setfield(L, -2, "residuals");
    lua_createtable(L, n, 0);
    for (j = 0; j < n; j++) {
        hydL_push_vec(L, fjac + (size_t)j * m, m);
        lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "jacobian");
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_createtable(L, n, 0);
        for (j = 0; j < n; j++) {
            lua_pushnumber(L, cov[i + (size_t)j * n]);
            lua_rawseti(L, -2, j + 1);
        }
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "cov");
    hydL_setnum(L, "ssr", r.ssr);
    hydL_setint(L, "rank", r.rank);
    hydL_setint(L, "nfev", r.nfev);
    hydL_setint(L, "njev", r.njev);
    hydL_setint(L, "iterations", r.iterations);
    hydL_setint(L, "info", r.info);
    hydL_setstr(L, "status", r.ok ? "ok" : r.info == 5 ? "max_evals" : "failed");
    hydL_setstr(L, "message", r.msg);
    return 1;
}

/* core.stderr_is_tty(): whether progress lines would reach a terminal. */
static int lsq_stderr_is_tty(lua_State *L)
{
    lua_pushboolean(L, isatty(fileno(stderr)));
    return 1;
}

int hydL_lsq_open(lua_State *L)
{
    lua_pushcfunction(L, lsq_run);
    lua_setfield(L, -2, "lsq");
    lua_pushcfunction(L, lsq_stderr_is_tty);
    lua_setfield(L, -2, "stderr_is_tty");
    return 0;
}
