/* dynlib.c: the loaders behind dynlib.h (dlopen on first use, as lapack.c). */
#include "dynlib.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>

/* The libraries' sonames (CMakeLists.txt sets them from the ones found). */
#ifndef HYD_CMINPACK_LIB
#define HYD_CMINPACK_LIB "libcminpack.so.1"
#endif
#ifndef HYD_NLOPT_LIB
#define HYD_NLOPT_LIB "libnlopt.so.0"
#endif

/* One library's once-only state: what was loaded, or why not. */
typedef struct lib_state {
    pthread_once_t once;
    int ok;
    char err[512];
} lib_state;

/* A routine of a library and where its address goes in the library's table. */
typedef struct routine {
    const char *name;
    size_t off;
} routine;

/* Opens file and fills table with its routines; on failure says why in s->err
 * (package: the Debian package that provides the file). */
static void load(lib_state *s, const char *file, const char *package, const routine *r,
                 size_t n, void *table)
{
    size_t i;
    void *h = dlopen(file, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *why = dlerror();
        snprintf(s->err, sizeof s->err, "%s could not be loaded (%s); install %s", file,
                 why ? why : "unknown error", package);
        return;
    }
    for (i = 0; i < n; i++) {
        /* POSIX's dlsym returns an object pointer; the cast is the documented idiom */
        void **slot = (void **)((char *)table + r[i].off);
        *slot = dlsym(h, r[i].name);
        if (!*slot) {
            snprintf(s->err, sizeof s->err, "%s has no %s (an unexpected build of it); install %s",
                     file, r[i].name, package);
            dlclose(h);
            return;
        }
    }
    s->ok = 1;
}

#define ROUTINE(type, field, name) { name, offsetof(type, field) }
#define COUNT(a) (sizeof (a) / sizeof (a)[0])

static lib_state mp_state = { PTHREAD_ONCE_INIT, 0, "" };
static hyd_cminpack mp;
static const routine mp_routines[] = {
    ROUTINE(hyd_cminpack, lmder, "lmder"),
    ROUTINE(hyd_cminpack, qrfac, "qrfac"),
    ROUTINE(hyd_cminpack, covar1, "covar1"),
};

static void load_cminpack(void)
{
    load(&mp_state, HYD_CMINPACK_LIB, "libcminpack1", mp_routines, COUNT(mp_routines), &mp);
}

const hyd_cminpack *hyd_cminpack_get(void)
{
    pthread_once(&mp_state.once, load_cminpack);
    return mp_state.ok ? &mp : NULL;
}

const char *hyd_cminpack_error(void)
{
    return mp_state.err;
}

static lib_state nl_state = { PTHREAD_ONCE_INIT, 0, "" };
static hyd_nlopt nl;
static const routine nl_routines[] = {
    ROUTINE(hyd_nlopt, create, "nlopt_create"),
    ROUTINE(hyd_nlopt, destroy, "nlopt_destroy"),
    ROUTINE(hyd_nlopt, set_lower_bounds, "nlopt_set_lower_bounds"),
    ROUTINE(hyd_nlopt, set_upper_bounds, "nlopt_set_upper_bounds"),
    ROUTINE(hyd_nlopt, set_min_objective, "nlopt_set_min_objective"),
    ROUTINE(hyd_nlopt, set_maxeval, "nlopt_set_maxeval"),
    ROUTINE(hyd_nlopt, set_xtol_rel, "nlopt_set_xtol_rel"),
    ROUTINE(hyd_nlopt, set_ftol_rel, "nlopt_set_ftol_rel"),
    ROUTINE(hyd_nlopt, set_ftol_abs, "nlopt_set_ftol_abs"),
    ROUTINE(hyd_nlopt, set_initial_step, "nlopt_set_initial_step"),
    ROUTINE(hyd_nlopt, add_inequality_constraint, "nlopt_add_inequality_constraint"),
    ROUTINE(hyd_nlopt, optimize, "nlopt_optimize"),
    ROUTINE(hyd_nlopt, force_stop, "nlopt_force_stop"),
};

static void load_nlopt(void)
{
    load(&nl_state, HYD_NLOPT_LIB, "libnlopt0", nl_routines, COUNT(nl_routines), &nl);
}

const hyd_nlopt *hyd_nlopt_get(void)
{
    pthread_once(&nl_state.once, load_nlopt);
    return nl_state.ok ? &nl : NULL;
}

const char *hyd_nlopt_error(void)
{
    return nl_state.err;
}
