/* l_signal.c: the Lua face of command signals (src/sim/signal.c): the
 * hyd.signal constructors (const, step, ramp; pulse, sine, square, chirp from
 * option tables; table from knots), the hyd.Signal userdata (arithmetic, call,
 * tostring, breakpoints, clamp, delay, rate_limit) and hydL_signal_take, which lets
 * other bindings accept a signal or a number wherever a command is expected. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../model/numtext.h"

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

/* Raises unless a node over a (and b) stays within HYD_SIGNAL_MAX_DEPTH. */
static void signal_checkdepth(lua_State *L, const hyd_signal *a, const hyd_signal *b)
{
    size_t d = a ? hyd_signal_depth(a) : 0;
    if (b && hyd_signal_depth(b) > d)
        d = hyd_signal_depth(b);
    if (d >= HYD_SIGNAL_MAX_DEPTH)
        luaL_error(L, "hyd.Signal: expression too deep (more than %d nested operations); "
                   "build long sequences with hyd.signal.table", HYD_SIGNAL_MAX_DEPTH);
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

hyd_signal *hydL_signal_take(lua_State *L, int idx, const char *what)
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

/* --- option tables: pulse{...}, sine{...}, square{...}, chirp{...} ----------- */

enum { R_ANY, R_NONNEG, R_POS, R_OPEN01, R_MODE };

static const char *const rule_text[] = {
    "a finite number", "a finite number >= 0", "a finite number > 0",
    "a number in (0, 1)", "\"linear\" or \"log\""
};

typedef struct {
    const char *name;
    int rule;
    int required;
    double def;
} sig_opt;

/* A double for messages: the shortest decimal that reads back (0.5, 2,
 * 0.30000000000000004), or nan/inf/-inf (numtext.h). */
static const char *signal_pushreal(lua_State *L, double v)
{
    char tmp[HYD_NUMTEXT_SIZE];
    hyd_numtext(tmp, v);
    return lua_pushstring(L, tmp);
}

/* The value at idx for a message: numbers and strings as written, else the type. */
static const char *signal_pushshow(lua_State *L, int idx)
{
    if (lua_type(L, idx) == LUA_TNUMBER) {
        double v = (double)lua_tonumber(L, idx);
        return signal_pushreal(L, v);
    }
    if (lua_type(L, idx) == LUA_TSTRING)
        return lua_pushfstring(L, "\"%s\"", lua_tostring(L, idx));
    return signal_pushtype(L, idx);
}

static const char *signal_pushnames(lua_State *L, const sig_opt *o, int n)
{
    luaL_Buffer b;
    int i;
    luaL_buffinit(L, &b);
    for (i = 0; i < n; i++) {
        if (i) luaL_addstring(&b, ", ");
        luaL_addstring(&b, o[i].name);
    }
    luaL_pushresult(&b);
    return lua_tostring(L, -1);
}

/* Reads the options of table 1 into out[] (numbers) and *mode (R_MODE: 0
 * linear, 1 log). Each option may be given by name or by position, in the
 * order of o[]. Raises naming fn, the option, its value and the rule. */
static void signal_opts(lua_State *L, const char *fn, const sig_opt *o, int n, double *out,
                        int *mode)
{
    int i;
    lua_Integer len;
    if (lua_type(L, 1) != LUA_TTABLE) {
        const char *names = signal_pushnames(L, o, n), *got = signal_pushtype(L, 1);
        luaL_error(L, "%s: expected a table of options {%s}, got %s", fn, names, got);
    }
    len = (lua_Integer)lua_rawlen(L, 1);
    lua_pushnil(L);
    while (lua_next(L, 1)) {
        int known = 0;
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) {
            for (i = 0; i < n; i++)
                if (strcmp(lua_tostring(L, -1), o[i].name) == 0) known = 1;
        } else if (lua_isinteger(L, -1)) {
            lua_Integer k = lua_tointeger(L, -1);
            known = k >= 1 && k <= len && k <= n;
            if (k >= 1 && k <= len && k > n)
                luaL_error(L, "%s: %d positional values, expected at most %d (%s)", fn,
                           (int)len, n, signal_pushnames(L, o, n));
        }
        if (!known) {
            const char *names[16];
            for (i = 0; i < n && i < 16; i++) names[i] = o[i].name;
            hydL_opts_push_unknown(L, -1, fn, "option", names, (size_t)i);
            lua_error(L);
        }
    }
    for (i = 0; i < n; i++) {
        int named = lua_getfield(L, 1, o[i].name) != LUA_TNIL, ok;
        double v = 0;
        if (i < len) {
            if (named)
                luaL_error(L, "%s: %s given both by name and as positional value %d", fn,
                           o[i].name, i + 1);
            lua_pop(L, 1);
            lua_rawgeti(L, 1, i + 1);
        }
        if (lua_isnil(L, -1)) {
            if (o[i].required)
                luaL_error(L, "%s: %s is required (%s)", fn, o[i].name, rule_text[o[i].rule]);
            if (o[i].rule == R_MODE) *mode = 0;
            else out[i] = o[i].def;
            lua_pop(L, 1);
            continue;
        }
        if (o[i].rule == R_MODE) {
            const char *m = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
            if (strcmp(m, "linear") != 0 && strcmp(m, "log") != 0)
                luaL_error(L, "%s: %s must be %s, got %s", fn, o[i].name, rule_text[R_MODE],
                           signal_pushshow(L, -1));
            *mode = strcmp(m, "log") == 0;
            lua_pop(L, 1);
            continue;
        }
        ok = lua_type(L, -1) == LUA_TNUMBER;
        if (ok) {
            v = (double)lua_tonumber(L, -1);
            ok = isfinite(v) && (o[i].rule == R_ANY || (o[i].rule == R_NONNEG && v >= 0)
                                 || (o[i].rule == R_POS && v > 0)
                                 || (o[i].rule == R_OPEN01 && v > 0 && v < 1));
        }
        if (!ok)
            luaL_error(L, "%s: %s must be %s, got %s", fn, o[i].name, rule_text[o[i].rule],
                       signal_pushshow(L, -1));
        out[i] = v;
        lua_pop(L, 1);
    }
}

static int signal_finish(lua_State *L, signal_box *box)
{
    if (!box->s)
        return luaL_error(L, "not enough memory");
    return 1;
}

/* pulse{t0, width, amp = 1}: amp on [t0, t0 + width). */
static int signal_pulse(lua_State *L)
{
    static const sig_opt o[] = {
        { "t0", R_ANY, 1, 0 }, { "width", R_POS, 1, 0 }, { "amp", R_ANY, 0, 1 }
    };
    double v[3];
    signal_box *box;
    signal_opts(L, "hyd.signal.pulse", o, 3, v, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_pulse(v[0], v[1], v[2]);
    return signal_finish(L, box);
}

/* sine{amp = 1, freq_hz, phase = 0, t0 = 0} */
static int signal_sine(lua_State *L)
{
    static const sig_opt o[] = {
        { "amp", R_ANY, 0, 1 }, { "freq_hz", R_NONNEG, 1, 0 }, { "phase", R_ANY, 0, 0 },
        { "t0", R_ANY, 0, 0 }
    };
    double v[4];
    signal_box *box;
    signal_opts(L, "hyd.signal.sine", o, 4, v, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_sine(v[0], v[1], v[2], v[3]);
    return signal_finish(L, box);
}

/* square{amp = 1, freq_hz, duty = 0.5, t0 = 0} */
static int signal_square(lua_State *L)
{
    static const sig_opt o[] = {
        { "amp", R_ANY, 0, 1 }, { "freq_hz", R_POS, 1, 0 }, { "duty", R_OPEN01, 0, 0.5 },
        { "t0", R_ANY, 0, 0 }
    };
    double v[4];
    signal_box *box;
    signal_opts(L, "hyd.signal.square", o, 4, v, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_square(v[0], v[1], v[2], v[3]);
    return signal_finish(L, box);
}

/* chirp{amp = 1, f0_hz, f1_hz, t0 = 0, t1, mode = "linear"} */
static int signal_chirp(lua_State *L)
{
    static const sig_opt o[] = {
        { "amp", R_ANY, 0, 1 }, { "f0_hz", R_NONNEG, 1, 0 }, { "f1_hz", R_NONNEG, 1, 0 },
        { "t0", R_ANY, 0, 0 }, { "t1", R_ANY, 1, 0 }, { "mode", R_MODE, 0, 0 }
    };
    const char *fn = "hyd.signal.chirp";
    double v[6];
    int mode = 0;
    signal_box *box;
    signal_opts(L, fn, o, 6, v, &mode);
    if (!(v[4] > v[3])) {
        const char *a = signal_pushreal(L, v[3]), *b = signal_pushreal(L, v[4]);
        luaL_error(L, "%s: t1 must be > t0 (%s), got %s", fn, a, b);
    }
    if (mode && !(v[1] > 0))
        luaL_error(L, "%s: f0_hz must be > 0 with mode = \"log\", got %s", fn,
                   signal_pushreal(L, v[1]));
    if (mode && !(v[2] > 0))
        luaL_error(L, "%s: f1_hz must be > 0 with mode = \"log\", got %s", fn,
                   signal_pushreal(L, v[2]));
    box = signal_newbox(L);
    box->s = hyd_signal_chirp(v[0], v[1], v[2], v[3], v[4], mode);
    return signal_finish(L, box);
}

/* table{{t, v}, ...}: piecewise linear through the knots, held at the ends;
 * times non-decreasing (a repeated time is a jump). */
static int signal_table(lua_State *L)
{
    const char *fn = "hyd.signal.table";
    lua_Integer n, i;
    double *t, *v;
    signal_box *box;
    if (lua_type(L, 1) != LUA_TTABLE)
        return luaL_error(L, "%s: expected a table of knots {{t, v}, ...}, got %s", fn,
                          signal_pushtype(L, 1));
    n = (lua_Integer)lua_rawlen(L, 1);
    lua_pushnil(L);
    while (lua_next(L, 1)) {
        lua_pop(L, 1);
        if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n)
            return luaL_error(L, "%s: unexpected key %s (expected a list of knots {t, v})", fn,
                              signal_pushshow(L, -1));
    }
    if (n < 1)
        return luaL_error(L, "%s: expected at least one knot {t, v}, got none", fn);
    if ((size_t)n > ((size_t)-1) / (2 * sizeof(double)))
        return luaL_error(L, "%s: too many knots", fn);
    /* Scratch owned by the GC: an error below leaks nothing. */
    t = lua_newuserdatauv(L, 2 * (size_t)n * sizeof *t, 0);
    v = t + n;
    for (i = 1; i <= n; i++) {
        int k, ok = lua_rawgeti(L, 1, i) == LUA_TTABLE && lua_rawlen(L, -1) == 2;
        for (k = 0; ok && k < 2; k++) {
            ok = lua_rawgeti(L, -1, k + 1) == LUA_TNUMBER && isfinite(lua_tonumber(L, -1));
            (k ? v : t)[i - 1] = (double)lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
        if (!ok) {
            if (lua_type(L, -1) == LUA_TTABLE && lua_rawlen(L, -1) != 2)
                return luaL_error(L, "%s: knot %d must be a pair {t, v} of finite numbers, "
                                  "got a table of %d values", fn, (int)i, (int)lua_rawlen(L, -1));
            if (lua_type(L, -1) == LUA_TTABLE) {
                int knot = lua_gettop(L);
                const char *a, *b;
                lua_rawgeti(L, knot, 1);
                a = signal_pushshow(L, -1);
                lua_rawgeti(L, knot, 2);
                b = signal_pushshow(L, -1);
                return luaL_error(L, "%s: knot %d must be a pair {t, v} of finite numbers, "
                                  "got {%s, %s}", fn, (int)i, a, b);
            }
            return luaL_error(L, "%s: knot %d must be a pair {t, v} of finite numbers, got %s",
                              fn, (int)i, signal_pushshow(L, -1));
        }
        lua_pop(L, 1);
        if (i > 1 && t[i - 1] < t[i - 2])
            {
            const char *a = signal_pushreal(L, t[i - 1]), *b = signal_pushreal(L, t[i - 2]);
            return luaL_error(L, "%s: knot %d has t = %s before knot %d's t = %s "
                              "(times must be non-decreasing)", fn, (int)i, a, (int)i - 1, b);
        }
    }
    box = signal_newbox(L);
    box->s = hyd_signal_table(t, v, (size_t)n);
    return signal_finish(L, box);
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
    signal_checkdepth(L, lua_type(L, 1) == LUA_TNUMBER ? NULL : signal_check(L, 1),
                      lua_type(L, 2) == LUA_TNUMBER ? NULL : signal_check(L, 2));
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
    signal_box *box;
    signal_checkdepth(L, a, NULL);
    box = signal_newbox(L);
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

/* sig:breakpoints([t_end [, limit]]) -> sorted array of the times where the
 * signal may jump or change slope (those <= t_end when given). A periodic
 * signal has infinitely many: it needs t_end. More than limit (default
 * HYD_SIGNAL_BP_LIMIT) is an error, raised after counting at most limit + 1 of
 * them and before building anything: a square wave at 1e300 Hz has 2e300. */
static int signal_breakpoints(lua_State *L)
{
    hyd_signal *s = signal_check(L, 1);
    double t = -HUGE_VAL, bp, t_end = HUGE_VAL, limit = HYD_SIGNAL_BP_LIMIT;
    lua_Integer i = 0, n = 0;
    if (!lua_isnoneornil(L, 2))
        t_end = signal_checkfinite(L, 2, "hyd.Signal:breakpoints", "t_end");
    else if (hyd_signal_periodic(s))
        return luaL_error(L, "hyd.Signal:breakpoints: the signal is periodic (infinitely many "
                          "breakpoints); pass t_end");
    if (!lua_isnoneornil(L, 3)) {
        limit = signal_checkfinite(L, 3, "hyd.Signal:breakpoints", "limit");
        if (limit < 1 || limit != floor(limit) || limit > 1e9)
            return luaL_error(L, "hyd.Signal:breakpoints: limit must be an integer in [1, 1e9], "
                              "got %s", signal_pushnum(L, limit));
    }
    while (hyd_signal_next_breakpoint(s, t, &bp) && bp <= t_end) {
        if (++n > (lua_Integer)limit)
            return luaL_error(L, "hyd.Signal:breakpoints: more than %d breakpoints up to "
                              "t_end = %s; pass a larger limit (sig:breakpoints(t_end, "
                              "limit)) or a smaller t_end", (int)limit,
                              signal_pushnum(L, t_end));
        t = bp;
    }
    lua_createtable(L, (int)n, 0);
    for (t = -HUGE_VAL; i < n && hyd_signal_next_breakpoint(s, t, &bp); t = bp) {
        lua_pushnumber(L, (lua_Number)bp);
        lua_rawseti(L, -2, ++i);
    }
    return 1;
}

/* A bound of clamp: a number (infinite allowed) or nil for none. */
static double signal_bound(lua_State *L, int idx, const char *arg, double none)
{
    double v;
    if (lua_isnoneornil(L, idx))
        return none;
    if (lua_type(L, idx) != LUA_TNUMBER || isnan((double)lua_tonumber(L, idx)))
        luaL_error(L, "hyd.Signal:clamp: %s must be a number or nil (no bound), got %s", arg,
                   signal_pushshow(L, idx));
    v = (double)lua_tonumber(L, idx);
    return v;
}

/* sig:clamp(lo, hi): min(max(sig, lo), hi); nil is no bound. */
static int signal_clamp(lua_State *L)
{
    hyd_signal *a = signal_check(L, 1);
    double lo = signal_bound(L, 2, "lo", -HUGE_VAL), hi = signal_bound(L, 3, "hi", HUGE_VAL);
    signal_box *box;
    if (!(lo <= hi)) {
        const char *x = signal_pushreal(L, lo), *y = signal_pushreal(L, hi);
        return luaL_error(L, "hyd.Signal:clamp: lo = %s must be <= hi = %s", x, y);
    }
    signal_checkdepth(L, a, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_clamp(a, lo, hi);
    return signal_finish(L, box);
}

/* sig:delay(dt): sig(t - dt), dt >= 0. */
static int signal_delay(lua_State *L)
{
    hyd_signal *a = signal_check(L, 1);
    double dt = signal_checkfinite(L, 2, "hyd.Signal:delay", "dt");
    signal_box *box;
    if (dt < 0)
        return luaL_error(L, "hyd.Signal:delay: dt must be a finite number >= 0, got %s",
                          signal_pushreal(L, dt));
    signal_checkdepth(L, a, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_delay(a, dt);
    return signal_finish(L, box);
}

/* sig:rate_limit(r): sig with its slope limited to +-r per second. */
static int signal_rate_limit(lua_State *L)
{
    hyd_signal *a = signal_check(L, 1);
    double r = signal_checkfinite(L, 2, "hyd.Signal:rate_limit", "r");
    signal_box *box;
    if (r <= 0)
        return luaL_error(L, "hyd.Signal:rate_limit: r must be a finite number > 0, got %s",
                          signal_pushreal(L, r));
    if (!hyd_signal_piecewise_linear(a)) {
        char text[64];
        size_t n = hyd_signal_format(a, text, sizeof text);
        return luaL_error(L, "hyd.Signal:rate_limit: the signal must be piecewise linear "
                          "(no sine, chirp or product of two varying signals), got %s%s",
                          text, n >= sizeof text ? "..." : "");
    }
    signal_checkdepth(L, a, NULL);
    box = signal_newbox(L);
    box->s = hyd_signal_rate_limit(a, r);
    return signal_finish(L, box);
}

static int signal_periodic(lua_State *L)
{
    lua_pushboolean(L, hyd_signal_periodic(signal_check(L, 1)));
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
    { "pulse", signal_pulse },
    { "sine", signal_sine },
    { "square", signal_square },
    { "chirp", signal_chirp },
    { "table", signal_table },
    { "is_signal", signal_is_signal },
    { NULL, NULL }
};

static const luaL_Reg signal_methods[] = {
    { "breakpoints", signal_breakpoints },
    { "clamp", signal_clamp },
    { "delay", signal_delay },
    { "rate_limit", signal_rate_limit },
    { "periodic", signal_periodic },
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

int hydL_signal_open(lua_State *L)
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
