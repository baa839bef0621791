/* l_fs.c: the little file-system help scenario scripts need (Lua has no mkdir). */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"

/* core.mkdir_p(path): creates path and its missing parents; true, or raises
 * naming the directory that could not be made. */
static int fs_mkdir_p(lua_State *L)
{
    size_t n, i;
    const char *path = luaL_checklstring(L, 1, &n);
    char *buf = lua_newuserdatauv(L, n + 1, 0);
    struct stat st;
    if (n == 0 || strlen(path) != n)
        return luaL_error(L, "mkdir_p: path must be a non-empty string without NUL bytes");
    memcpy(buf, path, n + 1);
    for (i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0') continue;
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return luaL_error(L, "mkdir_p: cannot create '%s': %s", buf, strerror(errno));
        if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode))
            return luaL_error(L, "mkdir_p: '%s' exists and is not a directory", buf);
        if (i < n) buf[i] = '/';
    }
    lua_pushboolean(L, 1);
    return 1;
}

int fs_open(lua_State *L)
{
    lua_pushcfunction(L, fs_mkdir_p);
    lua_setfield(L, -2, "mkdir_p");
    return 0;
}
