/* l_signal.c: the Lua face of command signals (src/sim/signal.c): the
 * hyd.signal constructors, the hyd.Signal userdata (arithmetic, call, tostring,
 * breakpoints) and signal_take, which lets other bindings accept a signal or a
 * number wherever a command is expected. */
#include <math.h>
#include <stdio.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"

typedef struct {
    hyd_signal *s;   /* NULL once closed */
} signal_box;

/* A closed box on top of the stack: allocated and given its metatable before
 * any C object exists, so an error at any later point leaks nothing. */
static signal_box *signal_newbox(lua_State *L)
{
    signal_box *box = lua_newuserdatauv(L, sizeof *box, 0);
    box->s = NULL;
    luaL_setmetatable(L, HYD_SIGNAL_MT);
    return box;
}

static signal_box *signal_checkbox(lua_State *L, int idx)
{
    return luaL_checkudata(L, idx, HYD_SIGNAL_MT);
}

static hyd_signal *signal_check(lua_State *L, int idx)
{
    signal_box *box = signal_checkbox(L, idx);
    if (!box->s)
        luaL_error(L, "hyd.Signal: attempt to use a closed signal");
    return box->s;
}

/* "nan", "inf", "-inf" or the number as Lua prints it (glibc says "-nan"). */
static const char *signal_pushnum(lua_State *L, double v)
{
    if (isnan(v))
        return lua_pushliteral(L, "nan");
    if (isinf(v))
        return lua_pushstring(L, v > 0 ? "inf" : "-inf");
    return lua_pushfstring(L, "%f", (lua_Number)v);
}

/* The type of a value for messages, honouring __name like luaL_typeerror. */
static const char *signal_pushtype(lua_State *L, int idx)
{
    if (luaL_getmetafield(L, idx, "__name") == LUA_TSTRING)
        return lua_tostring(L, -1);
    if (lua_type(L, idx) == LUA_TLIGHTUSERDATA)
        return lua_pushliteral(L, "light userdata");
    return lua_pushstring(L, luaL_typename(L, idx));
}

/* A finite number argument (strings are not coerced); raises naming fn and arg. */
static double signal_checkfinite(lua_State *L, int idx, const char *fn, const char *arg)
{
    double v;
    if (lua_type(L, idx) != LUA_TNUMBER)
        luaL_error(L, "%s: %s must be a finite number, got %s", fn, arg,
                   signal_pushtype(L, idx));
    v = (double)lua_tonumber(L, idx);
    if (!isfinite(v))
        luaL_error(L, "%s: %s must be a finite number, got %s", fn, arg,
                   signal_pushnum(L, v));
    return v;
}

/* Raises unless the value at idx is an open signal or a finite number. */
static void signal_checkoperand(lua_State *L, int idx, const char *what)
{
    if (lua_type(L, idx) == LUA_TNUMBER) {
        double v = (double)lua_tonumber(L, idx);
        if (!isfinite(v))
            luaL_error(L, "bad %s: expected a finite number, got %s", what,
                       signal_pushnum(L, v));
        return;
    }
    {
        signal_box *box = luaL_testudata(L, idx, HYD_SIGNAL_MT);
        if (!box)
            luaL_error(L, "bad %s: expected a signal or number, got %s", what,
                       signal_pushtype(L, idx));
        if (!box->s)
            luaL_error(L, "bad %s: signal is closed", what);
    }
}

/* A new reference to an operand already checked; NULL only when out of memory. */
static hyd_signal *signal_ref(lua_State *L, int idx)
{
    if (lua_type(L, idx) == LUA_TNUMBER)
        return hyd_signal_const((double)lua_tonumber(L, idx));
    return hyd_signal_retain(((signal_box *)lua_touserdata(L, idx))->s);
}

hyd_signal *signal_take(lua_State *L, int idx, const char *what)
{
    hyd_signal *s;
    signal_checkoperand(L, idx, what);
    s = signal_ref(L, idx);
    if (!s)
        luaL_error(L, "not enough memory");
    return s;
}

/* hyd.signal.const(v), step(t0), ramp(t0) */
static int signal_leaf(lua_State *L, const char *fn, const char *arg,
                       hyd_signal *(*make)(double))
{
    double v = signal_checkfinite(L, 1, fn, arg);
    signal_box *box = signal_newbox(L);
    box->s = make(v);
    if (!box->s)
        return luaL_error(L, "not enough memory");
    return 1;
}

static int signal_const(lua_State *L)
{
    return signal_leaf(L, "hyd.signal.const", "v", hyd_signal_const);
}

static int signal_step(lua_State *L)
{
    return signal_leaf(L, "hyd.signal.step", "t0", hyd_signal_step);
}

static int signal_ramp(lua_State *L)
{
    return signal_leaf(L, "hyd.signal.ramp", "t0", hyd_signal_ramp);
}

static int signal_is_signal(lua_State *L)
{
    lua_pushboolean(L, luaL_testudata(L, 1, HYD_SIGNAL_MT) != NULL);
    return 1;
}

/* __add, __sub, __mul: either operand may be a number (taken as a constant). */
static int signal_binary(lua_State *L, const char *op,
                         hyd_signal *(*make)(hyd_signal *, hyd_signal *))
{
    char left[32], right[32];
    signal_box *box;
    hyd_signal *a, *b;
    snprintf(left, sizeof left, "left operand of '%s'", op);
    snprintf(right, sizeof right, "right operand of '%s'", op);
    signal_checkoperand(L, 1, left);
    signal_checkoperand(L, 2, right);
    box = signal_newbox(L);
    a = signal_ref(L, 1);
    b = signal_ref(L, 2);
    box->s = a && b ? make(a, b) : NULL;
    hyd_signal_release(a);
    hyd_signal_release(b);
    if (!box->s)
        return luaL_error(L, "not enough memory");
    return 1;
}

static int signal_add(lua_State *L) { return signal_binary(L, "+", hyd_signal_add); }
static int signal_sub(lua_State *L) { return signal_binary(L, "-", hyd_signal_sub); }
static int signal_mul(lua_State *L) { return signal_binary(L, "*", hyd_signal_mul); }

static int signal_unm(lua_State *L)
{
    hyd_signal *a = signal_check(L, 1);
    signal_box *box = signal_newbox(L);
    box->s = hyd_signal_neg(a);
    if (!box->s)
        return luaL_error(L, "not enough memory");
    return 1;
}

/* sig(t): the value at t (ACSL semantics: step(t0) is 1 at t0). */
static int signal_call(lua_State *L)
{
    hyd_signal *s = signal_check(L, 1);
    double t = signal_checkfinite(L, 2, "hyd.Signal(t)", "t");
    lua_pushnumber(L, (lua_Number)hyd_signal_eval(s, t));
    return 1;
}

static int signal_tostring(lua_State *L)
{
    signal_box *box = signal_checkbox(L, 1);
    luaL_Buffer b;
    size_t n;
    if (!box->s) {
        lua_pushliteral(L, "hyd.Signal (closed)");
        return 1;
    }
    n = hyd_signal_format(box->s, NULL, 0);
    hyd_signal_format(box->s, luaL_buffinitsize(L, &b, n + 1), n + 1);
    luaL_pushresultsize(&b, n);
    return 1;
}

/* sig:breakpoints() -> sorted array of the times where the signal may jump or
 * change slope. */
static int signal_breakpoints(lua_State *L)
{
    hyd_signal *s = signal_check(L, 1);
    double t = -HUGE_VAL, bp;
    lua_Integer i = 0;
    lua_newtable(L);
    while (hyd_signal_next_breakpoint(s, t, &bp)) {
        lua_pushnumber(L, (lua_Number)bp);
        lua_rawseti(L, -2, ++i);
        t = bp;
    }
    return 1;
}

/* __gc and __close: release this userdata's reference; idempotent. */
static int signal_gc(lua_State *L)
{
    signal_box *box = signal_checkbox(L, 1);
    hyd_signal_release(box->s);
    box->s = NULL;
    return 0;
}

static const luaL_Reg signal_funcs[] = {
    { "const", signal_const },
    { "step", signal_step },
    { "ramp", signal_ramp },
    { "is_signal", signal_is_signal },
    { NULL, NULL }
};

static const luaL_Reg signal_methods[] = {
    { "breakpoints", signal_breakpoints },
    { NULL, NULL }
};

static const luaL_Reg signal_metamethods[] = {
    { "__add", signal_add },
    { "__sub", signal_sub },
    { "__mul", signal_mul },
    { "__unm", signal_unm },
    { "__call", signal_call },
    { "__tostring", signal_tostring },
    { "__gc", signal_gc },
    { "__close", signal_gc },
    { "__index", NULL },   /* placeholder, set below */
    { NULL, NULL }
};

int signal_open(lua_State *L)
{
    luaL_newmetatable(L, HYD_SIGNAL_MT);
    luaL_setfuncs(L, signal_metamethods, 0);
    luaL_newlib(L, signal_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);

    luaL_newlib(L, signal_funcs);
    lua_setfield(L, -2, "signal");
    return 0;
}
