/* dynlib.c: the loaders behind dynlib.h (dlopen on first use, as lapack.c). */
#include "dynlib.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* The libraries' sonames (CMakeLists.txt sets them from the ones found). */
#ifndef HYD_CMINPACK_LIB
#define HYD_CMINPACK_LIB "libcminpack.so.1"
#endif
#ifndef HYD_NLOPT_LIB
#define HYD_NLOPT_LIB "libnlopt.so.0"
#endif

/* POSIX's dlsym returns an object pointer; the cast is the documented idiom. */
#define TAKE(h, field, name, missing) \
    do { \
        *(void **)&(field) = dlsym((h), (name)); \
        if (!(field) && !(missing)) (missing) = (name); \
    } while (0)

/* One library's once-only state: what was loaded, or why not. */
typedef struct lib_state {
    pthread_once_t once;
    int ok;
    char err[512];
} lib_state;

/* why: dlopen's message, or the name of a routine the library lacks. */
static void failed(lib_state *s, const char *file, const char *why, const char *package)
{
    if (why && strchr(why, ' ') == NULL)
        snprintf(s->err, sizeof s->err, "%s has no %s (an unexpected build of it); install %s",
                 file, why, package);
    else
        snprintf(s->err, sizeof s->err, "%s could not be loaded (%s); install %s", file,
                 why ? why : "unknown error", package);
}

static lib_state mp_state = { PTHREAD_ONCE_INIT, 0, "" };
static hyd_cminpack mp;

static void load_cminpack(void)
{
    const char *missing = NULL;
    void *h = dlopen(HYD_CMINPACK_LIB, RTLD_NOW | RTLD_LOCAL);
    if (!h) { failed(&mp_state, HYD_CMINPACK_LIB, dlerror(), "libcminpack1"); return; }
    TAKE(h, mp.lmder, "lmder", missing);
    TAKE(h, mp.qrfac, "qrfac", missing);
    TAKE(h, mp.covar1, "covar1", missing);
    if (missing) {
        failed(&mp_state, HYD_CMINPACK_LIB, missing, "libcminpack1");
        dlclose(h);
        return;
    }
    mp_state.ok = 1;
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

static void load_nlopt(void)
{
    const char *missing = NULL;
    void *h = dlopen(HYD_NLOPT_LIB, RTLD_NOW | RTLD_LOCAL);
    if (!h) { failed(&nl_state, HYD_NLOPT_LIB, dlerror(), "libnlopt0"); return; }
    TAKE(h, nl.create, "nlopt_create", missing);
    TAKE(h, nl.destroy, "nlopt_destroy", missing);
    TAKE(h, nl.set_lower_bounds, "nlopt_set_lower_bounds", missing);
    TAKE(h, nl.set_upper_bounds, "nlopt_set_upper_bounds", missing);
    TAKE(h, nl.set_min_objective, "nlopt_set_min_objective", missing);
    TAKE(h, nl.set_maxeval, "nlopt_set_maxeval", missing);
    TAKE(h, nl.set_xtol_rel, "nlopt_set_xtol_rel", missing);
    TAKE(h, nl.set_ftol_rel, "nlopt_set_ftol_rel", missing);
    TAKE(h, nl.set_ftol_abs, "nlopt_set_ftol_abs", missing);
    TAKE(h, nl.set_initial_step, "nlopt_set_initial_step", missing);
    TAKE(h, nl.add_inequality_constraint, "nlopt_add_inequality_constraint", missing);
    TAKE(h, nl.optimize, "nlopt_optimize", missing);
    TAKE(h, nl.force_stop, "nlopt_force_stop", missing);
    if (missing) {
        failed(&nl_state, HYD_NLOPT_LIB, missing, "libnlopt0");
        dlclose(h);
        return;
    }
    nl_state.ok = 1;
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
