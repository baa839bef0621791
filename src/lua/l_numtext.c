/* l_numtext.c: core.fmt, the one number formatter (src/model/numtext.c) for the
 * Lua half: study CSVs, slices, Bode tables and plot data print numbers as
 * run:write_csv does. */
#include <lauxlib.h>
#include <lua.h>

#include "../model/numtext.h"
#include "binding.h"

/* core.fmt(v): v as the shortest decimal that reads back exactly ("nan", "inf",
 * "-inf" for the non-finite); a Lua integer as an integer. Raises on a non-number. */
static int numtext_fmt(lua_State *L)
{
    char buf[HYD_NUMTEXT_SIZE];
    if (lua_isinteger(L, 1)) {
        lua_pushfstring(L, "%I", (LUAI_UACINT)lua_tointeger(L, 1));
        return 1;
    }
    hyd_numtext(buf, (double)luaL_checknumber(L, 1));
    lua_pushstring(L, buf);
    return 1;
}

int hydL_numtext_open(lua_State *L)
{
    lua_pushcfunction(L, numtext_fmt);
    lua_setfield(L, -2, "fmt");
    return 0;
}
