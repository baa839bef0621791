/* lapack.c: the loader behind lapack.h (dlopen on first use). */
#include "lapack.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Debian's reference BLAS and LAPACK (libblas3, liblapack3), where their
 * update-alternatives entries live; CMakeLists.txt sets the multiarch paths. */
#ifndef HYD_REF_BLAS
#define HYD_REF_BLAS "/usr/lib/x86_64-linux-gnu/blas/libblas.so.3"
#endif
#ifndef HYD_REF_LAPACK
#define HYD_REF_LAPACK "/usr/lib/x86_64-linux-gnu/lapack/liblapack.so.3"
#endif

static pthread_once_t once = PTHREAD_ONCE_INIT;
static hyd_lapack lib;
static int ok = 0;
static char err[512];

/* The routines from an open LAPACK handle; 0 when one is missing. */
static int take(void *h, const char *path)
{
    /* POSIX's dlsym returns an object pointer; the cast is the documented idiom */
    *(void **)&lib.dgeev = dlsym(h, "dgeev_");
    *(void **)&lib.zgesv = dlsym(h, "zgesv_");
    lib.path = path;
    return lib.dgeev && lib.zgesv;
}

static void load(void)
{
    void *blas, *h;
    /* 1. the reference pair: the BLAS first, so that the LAPACK's libblas.so.3
     * dependency is satisfied by it and not by the alternative's choice */
    blas = dlopen(HYD_REF_BLAS, RTLD_NOW | RTLD_LOCAL);
    if (blas) {
        h = dlopen(HYD_REF_LAPACK, RTLD_NOW | RTLD_LOCAL);
        if (h && take(h, HYD_REF_LAPACK)) { ok = 1; return; }
        if (h) dlclose(h);
        dlclose(blas);
    }
    /* 2. whatever the system provides, one thread if it is OpenBLAS */
    setenv("OPENBLAS_NUM_THREADS", "1", 0);
    h = dlopen("liblapack.so.3", RTLD_NOW | RTLD_LOCAL);
    if (h && take(h, "liblapack.so.3")) { ok = 1; return; }
    snprintf(err, sizeof err, "LAPACK could not be loaded (tried %s and liblapack.so.3: %s); "
             "install liblapack3", HYD_REF_LAPACK, h ? "no dgeev_/zgesv_" : dlerror());
    if (h) dlclose(h);
}

const hyd_lapack *hyd_lapack_get(void)
{
    pthread_once(&once, load);
    return ok ? &lib : NULL;
}

const char *hyd_lapack_error(void)
{
    return err;
}

int hyd_lapack_loaded(void)
{
    return ok;
}
