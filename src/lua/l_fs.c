/* l_fs.c: the little file-system help scenario scripts need (Lua has no mkdir),
 * and core.write_file, the Lua side of the one file writer (atomic_write.c). */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include <lauxlib.h>
#include <lua.h>

#include "atomic_write.h"
#include "binding.h"

const char *hydL_fs_check_path(lua_State *L, int idx, const char *what)
{
    size_t n;
    const char *path = luaL_checklstring(L, idx, &n);
    if (n == 0 || strlen(path) != n)
        luaL_error(L, "%s: path must be a non-empty string without NUL bytes", what);
    return path;
}

int hydL_fs_push_written(lua_State *L, int err, const char *msg)
{
    if (!err) {
        lua_pushboolean(L, 1);
        return 1;
    }
    luaL_pushfail(L);
    lua_pushstring(L, msg);
    lua_pushinteger(L, err);
    return 3;
}

/* core.write_file(path, data [, what]): data written to path by the one writer
 * (atomic for regular files, see atomic_write.h). true, or nil, "path: reason",
 * errno; raises on a bad path (empty, NUL bytes) naming `what` (the Lua caller,
 * default "write_file"), or on non-string data. */
static int fs_write_file(lua_State *L)
{
    const char *path = hydL_fs_check_path(L, 1, luaL_optstring(L, 3, "write_file"));
    size_t n;
    const char *data = luaL_checklstring(L, 2, &n);
    char msg[512];
    int err = hyd_write_file(path, data, n, msg, sizeof msg);
    return hydL_fs_push_written(L, err, msg);
}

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

int hydL_fs_open(lua_State *L)
{
    lua_pushcfunction(L, fs_mkdir_p);
    lua_setfield(L, -2, "mkdir_p");
    lua_pushcfunction(L, fs_write_file);
    lua_setfield(L, -2, "write_file");
    return 0;
}
