/* l_linear.c: core.eig and core.freqresp over plain Lua matrices (arrays of rows),
 * the numeric half of lua/hyd/linear.lua. */
#include <math.h>
#include <stdlib.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../sim/lapack.h"
#include "../sim/linear.h"

/* the largest state vector: every optional state and line segment (states.h) */
#define MAXN HYD_NSTATE

/* Reads an r x c matrix (array of rows) into out (row-major); raises naming it. */
static void read_matrix(lua_State *L, int idx, const char *name, int r, int c, double *out)
{
    int i, j;
    luaL_checktype(L, idx, LUA_TTABLE);
    for (i = 0; i < r; i++) {
        if (lua_rawgeti(L, idx, i + 1) != LUA_TTABLE)
            luaL_error(L, "%s: row %d must be a table", name, i + 1);
        for (j = 0; j < c; j++) {
            if (lua_rawgeti(L, -1, j + 1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
                luaL_error(L, "%s[%d][%d] must be a finite number", name, i + 1, j + 1);
            out[i * c + j] = (double)lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
}

static void read_vector(lua_State *L, int idx, const char *name, int n, double *out)
{
    int i;
    luaL_checktype(L, idx, LUA_TTABLE);
    for (i = 0; i < n; i++) {
        if (lua_rawgeti(L, idx, i + 1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
            luaL_error(L, "%s[%d] must be a finite number", name, i + 1);
        out[i] = (double)lua_tonumber(L, -1);
        lua_pop(L, 1);
    }
}

static int square_size(lua_State *L, int idx, const char *name)
{
    lua_Integer n;
    luaL_checktype(L, idx, LUA_TTABLE);
    n = luaL_len(L, idx);
    if (n < 1 || n > MAXN) return luaL_error(L, "%s must have 1 to %d rows", name, MAXN);
    return (int)n;
}

/* core.eig(A) -> array of { re =, im = } */
static int linear_eig(lua_State *L)
{
    double A[MAXN * MAXN], wr[MAXN], wi[MAXN];
    int n = square_size(L, 1, "eig: A"), i, info;
    read_matrix(L, 1, "eig: A", n, n, A);
    info = hyd_eig(n, A, wr, wi);
    if (info == HYD_NO_LAPACK) return luaL_error(L, "eig: %s", hyd_lapack_error());
    if (info != 0) return luaL_error(L, "eig: LAPACK dgeev failed (info %d)", info);
    lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) {
        lua_createtable(L, 0, 2);
        lua_pushnumber(L, wr[i]);
        lua_setfield(L, -2, "re");
        lua_pushnumber(L, wi[i]);
        lua_setfield(L, -2, "im");
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

/* core.freqresp(A, B, C, w) -> array over w of arrays over outputs of {re, im} */
static int linear_freqresp(lua_State *L)
{
    double A[MAXN * MAXN], B[MAXN], C[MAXN * MAXN], G[2 * MAXN];
    int n = square_size(L, 1, "freqresp: A"), ny, i, k;
    lua_Integer nw;
    read_matrix(L, 1, "freqresp: A", n, n, A);
    read_vector(L, 2, "freqresp: B", n, B);
    luaL_checktype(L, 3, LUA_TTABLE);
    ny = (int)luaL_len(L, 3);
    if (ny < 1 || ny > MAXN) return luaL_error(L, "freqresp: C must have 1 to %d rows", MAXN);
    read_matrix(L, 3, "freqresp: C", ny, n, C);
    luaL_checktype(L, 4, LUA_TTABLE);
    nw = luaL_len(L, 4);
    lua_createtable(L, (int)nw, 0);
    for (k = 1; k <= nw; k++) {
        double w;
        int info;
        if (lua_rawgeti(L, 4, k) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
            return luaL_error(L, "freqresp: w[%d] must be a finite number", (int)k);
        w = (double)lua_tonumber(L, -1);
        lua_pop(L, 1);
        info = hyd_freqresp(n, A, B, ny, C, NULL, w, G);
        if (info == HYD_NO_LAPACK) return luaL_error(L, "freqresp: %s", hyd_lapack_error());
        if (info != 0)
            return luaL_error(L, "freqresp: singular at w = %f rad/s (a pole on the imaginary axis?)", (lua_Number)w);
        lua_createtable(L, ny, 0);
        for (i = 0; i < ny; i++) {
            lua_createtable(L, 2, 0);
            lua_pushnumber(L, G[2 * i]);
            lua_rawseti(L, -2, 1);
            lua_pushnumber(L, G[2 * i + 1]);
            lua_rawseti(L, -2, 2);
            lua_rawseti(L, -2, i + 1);
        }
        lua_rawseti(L, -2, k);
    }
    return 1;
}

int hydL_linear_open(lua_State *L)
{
    lua_pushcfunction(L, linear_eig);
    lua_setfield(L, -2, "eig");
    lua_pushcfunction(L, linear_freqresp);
    lua_setfield(L, -2, "freqresp");
    return 0;
}
