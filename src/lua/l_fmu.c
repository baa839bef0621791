/* l_fmu.c: core.fmu_export, the C half of hyd.fmu.export (lua/hyd/fmu.lua): the
 * FMU's description from the names (src/fmu/describe.c), modelDescription.xml,
 * the resource file and the FMU's binary zipped (src/fmu/export.h), written by
 * the one atomic writer; and core.fmu_binary, where that binary is. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <lauxlib.h>
#include <lua.h>

#include "atomic_write.h"
#include "binding.h"
#include "../fmu/describe.h"
#include "../fmu/export.h"

#ifndef HYD_FMU_BINARY_BUILD
#define HYD_FMU_BINARY_BUILD ""
#endif
#ifndef HYD_FMU_BINARY_INSTALL
#define HYD_FMU_BINARY_INSTALL ""
#endif
#ifndef HYD_VERSION
#define HYD_VERSION "0.1.0"
#endif

/* The build tree's binary while it exists (a build being tested), else the
 * installed one (cmake --install: lib/hydlua/hydfmu.so). */
static const char *default_binary(void)
{
    struct stat st;
    if (HYD_FMU_BINARY_BUILD[0] && stat(HYD_FMU_BINARY_BUILD, &st) == 0) return HYD_FMU_BINARY_BUILD;
    return HYD_FMU_BINARY_INSTALL;
}

static int fmu_binary(lua_State *L)
{
    lua_pushstring(L, default_binary());
    return 1;
}

/* The strings of the array at idx as a NULL-terminated list (in a userdata on
 * the stack). Raises naming what when an entry is not a string. */
static const char **names_of(lua_State *L, int idx, const char *what)
{
    lua_Integer n, i;
    const char **v;
    luaL_checktype(L, idx, LUA_TTABLE);
    n = luaL_len(L, idx);
    if (n < 0 || n >= HYD_FMU_MAXVAR) luaL_error(L, "hyd.fmu.export: %s: too many names", what);
    v = lua_newuserdatauv(L, sizeof *v * (size_t)(n + 1), 0);
    for (i = 1; i <= n; i++) {
        if (lua_geti(L, idx, i) != LUA_TSTRING)
            luaL_error(L, "hyd.fmu.export: %s[%d] is a %s: expected a name", what, (int)i,
                       luaL_typename(L, -1));
        v[i - 1] = lua_tostring(L, -1);
        lua_pop(L, 1);   /* the table keeps the string */
    }
    v[n] = NULL;
    return v;
}

/* The whole of the file at path, malloc'd (*n bytes); NULL with errno kept. */
static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    unsigned char *data = NULL;
    long len;
    int e;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (len = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0
        && (data = malloc((size_t)len + 1)) != NULL) {
        if (fread(data, 1, (size_t)len, f) == (size_t)len) *n = (size_t)len;
        else { free(data); data = NULL; errno = EIO; }
    }
    e = errno;
    fclose(f);
    errno = e;
    return data;
}

/* core.fmu_export(params, path, name, inputs, outputs, parameters, rtol [, binary
 * [, axes]]) params: an in-lbf set hyd.system has validated (sys:params()), or
 * with axes (the list of axis names) the list of each axis's complete set
 * (hyd.axes.check's). Returns true, or nil, "path: reason", errno on an I/O
 * failure; raises on a bad name. */
static int fmu_export(lua_State *L)
{
    hyd_params *p;
    hyd_fmu_desc *d;
    const char **axes = lua_isnoneornil(L, 9) ? NULL : names_of(L, 9, "axes");
    int naxes = 0, k;
    char err[512], msg[600], where[HYD_FMU_NAME_MAX + 32];
    const char *path = hydL_fs_check_path(L, 2, "hyd.fmu.export");
    const char *name = luaL_checkstring(L, 3);
    const char **in = names_of(L, 4, "inputs");
    const char **out = names_of(L, 5, "outputs");
    const char **par = names_of(L, 6, "parameters");
    double rtol = luaL_checknumber(L, 7);
    const char *binary = luaL_optstring(L, 8, default_binary());
    char *xml = NULL, *res = NULL;
    unsigned char *so = NULL, *zip = NULL;
    size_t nso = 0, nzip = 0;
    int e;
    hyd_zip_entry ent[3];
    luaL_checktype(L, 1, LUA_TTABLE);
    while (axes && axes[naxes]) naxes++;
    if (naxes > HYD_AXES_MAX || (int)luaL_len(L, 1) != naxes)
        return luaL_error(L, "hyd.fmu.export: %d axis names for %d sets (at most %d axes)", naxes,
                          (int)luaL_len(L, 1), HYD_AXES_MAX);
    p = lua_newuserdatauv(L, sizeof *p * HYD_AXES_MAX, 0);
    for (k = 0; k < (naxes ? naxes : 1); k++) {
        if (naxes) lua_geti(L, 1, k + 1);
        else lua_pushvalue(L, 1);
        if (hydL_params_check(L, lua_gettop(L), &p[k]) != 0)
            return luaL_error(L, "hyd.fmu.export: %s", lua_tostring(L, -1));
        lua_pop(L, 1);
    }
    d = lua_newuserdatauv(L, sizeof *d, 0);
    if (hyd_fmu_desc_make(d, name, naxes, p, axes, rtol, in, out, par, err, sizeof err) != 0)
        return luaL_error(L, "hyd.fmu.export: %s", err);
    so = slurp(binary, &nso);
    if (!so) {
        e = errno;
        snprintf(msg, sizeof msg, "%s: %s (the FMU's binary, built as build/fmu/hydfmu.so)",
                 binary, strerror(e));
        return hydL_fs_push_written(L, e, msg);
    }
    snprintf(where, sizeof where, "binaries/linux64/%s.so", d->name);
    xml = hyd_fmu_model_description(d, "hydlua " HYD_VERSION);
    res = hyd_fmu_resource_text(d);
    ent[0].name = "modelDescription.xml";
    ent[1].name = where;
    ent[2].name = "resources/" HYD_FMU_RESOURCE;
    ent[0].data = (const unsigned char *)xml;
    ent[1].data = so;
    ent[2].data = (const unsigned char *)res;
    ent[0].size = xml ? strlen(xml) : 0;
    ent[1].size = nso;
    ent[2].size = res ? strlen(res) : 0;
    ent[0].executable = ent[2].executable = 0;
    ent[1].executable = 1;
    if (!xml || !res || hyd_zip_build(ent, 3, &zip, &nzip) != 0) {
        free(xml); free(res); free(so);
        return luaL_error(L, "hyd.fmu.export: out of memory");
    }
    free(xml); free(res); free(so);
    e = hyd_write_file(path, zip, nzip, msg, sizeof msg);
    free(zip);
    if (!e) {   /* true, the GUID, the variables' count */
        lua_pushboolean(L, 1);
        lua_pushstring(L, d->guid);
        lua_pushinteger(L, (lua_Integer)d->nvar);
        return 3;
    }
    return hydL_fs_push_written(L, e, msg);
}

int hydL_fmu_open(lua_State *L)
{
    lua_pushcfunction(L, fmu_export);
    lua_setfield(L, -2, "fmu_export");
    lua_pushcfunction(L, fmu_binary);
    lua_setfield(L, -2, "fmu_binary");
    return 0;
}
