/* cvode.c: the CVODE loop (BDF/Adams, SUNDIALS 6.4) behind hyd_simulate. One
 * segment runs between restarts; a segment ends at a stop time (a command
 * breakpoint or a controller sample, from drive.c), at a root of a switching
 * function (an event), or at t_end. Outputs come from CVODE's interpolant. */
#include "band.h"
#include "dense.h"
#include "drive.h"
#include "linsol.h"
#include "sparse.h"
#include "nvec.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <cvodes/cvodes.h>
#include <cvodes/cvodes_ls.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

static int f_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    return hyd_drive_eval(ud, t, HYD_NVEC_DATA(y), HYD_NVEC_DATA(ydot), NULL);
}

static int f_roots(realtype t, N_Vector y, realtype *g, void *ud)
{
    return hyd_drive_live_roots(ud, t, HYD_NVEC_DATA(y), g);
}

/* --- the vectors CVODE makes ------------------------------------------------
 * SUNDIALS 6.4's N_VClone and N_VCloneEmpty use the new vector unchecked: out
 * of memory in CVodeInit (N_VClone), CVodeSetLinearSolver or, at every step, the
 * difference-quotient Jacobian (N_VCloneEmpty), the process crashed (issue 12
 * item 5: a 32-worker sweep under ulimit -v); SUNMatClone (the saved Jacobian,
 * at the first step) the same. So the vectors a run's CVODE clones from y and
 * atol, and the matrix it clones from A, come from a pool made beforehand,
 * checked, here: the clone operations of y, atol and A (copied into every
 * clone) take from this thread's pool, and destroy gives back. Past the pool,
 * SUNDIALS' own. */
#define CTX_RESERVE 16384   /* bytes: SUNContext_Create takes about 1 KB */
#define POOL_FULL 32      /* Adams (order 12) clones 24, the most: see test_oom.c */

typedef struct vpool {
    N_Vector full[POOL_FULL], empty;
    unsigned char busy[POOL_FULL], empty_busy, mat_busy;
    SUNMatrix mat;
} vpool;

long hyd_cvode_pool_peak, hyd_cvode_pool_misses;   /* drive.h (tests) */

/* A clone past the pool: counted while testing (else nothing is written that
 * concurrent runs could share). */
static void pool_miss(void)
{
    if (hyd_sim_fault_at > 0) hyd_cvode_pool_misses++;
}

static pthread_key_t pool_key;
static int pool_key_ok;
static pthread_once_t pool_once = PTHREAD_ONCE_INIT;

static void pool_key_make(void)
{
    pool_key_ok = pthread_key_create(&pool_key, NULL) == 0;
}

static vpool *pool_here(void)
{
    return pool_key_ok ? pthread_getspecific(pool_key) : NULL;
}

static N_Vector pool_clone(N_Vector w)
{
    vpool *p = pool_here();
    int i;
    for (i = 0; p && i < POOL_FULL; i++)
        if (!p->busy[i]) {
            p->busy[i] = 1;
            /* tests only (else nothing is written that runs could share) */
            if (hyd_sim_fault_at > 0 && i + 1 > hyd_cvode_pool_peak) hyd_cvode_pool_peak = i + 1;
            return p->full[i];
        }
    pool_miss();
    return hyd_nvec_clone(w);
}

static N_Vector pool_clone_empty(N_Vector w)
{
    vpool *p = pool_here();
    if (!p || p->empty_busy) {
        pool_miss();
        return hyd_nvec_clone_empty(w);
    }
    p->empty_busy = 1;
    return p->empty;
}

static void pool_give_back(N_Vector v)
{
    vpool *p = pool_here();
    int i;
    if (p && v == p->empty) {
        HYD_NVEC_DATA(v) = NULL;
        p->empty_busy = 0;
        return;
    }
    for (i = 0; p && i < POOL_FULL; i++)
        if (v == p->full[i]) { p->busy[i] = 0; return; }
    hyd_nvec_destroy(v);
}

static void pool_ops(N_Vector v)
{
    v->ops->nvclone = pool_clone;
    v->ops->nvcloneempty = pool_clone_empty;
    v->ops->nvdestroy = pool_give_back;
}

/* A clone of the run's matrix (dense, band or sparse: linsol.c) made here, and
 * its destructor: SUNDIALS' own, with dense.c's, band.c's or sparse.c's operations. */
static SUNMatrix mat_clone(SUNMatrix A)
{
    SUNMatrix B;
    switch (SUNMatGetID(A)) {
    case SUNMATRIX_BAND:
        B = SUNMatClone_Band(A);
        if (B) hyd_band_matrix_ops(B);
        return B;
    case SUNMATRIX_SPARSE:
        B = SUNMatClone_Sparse(A);
        if (B) hyd_sparse_matrix_ops(B);
        return B;
    default:
        B = SUNMatClone_Dense(A);
        if (B) hyd_dense_matrix_ops(B);
        return B;
    }
}

static void mat_destroy(SUNMatrix A)
{
    switch (SUNMatGetID(A)) {
    case SUNMATRIX_BAND: SUNMatDestroy_Band(A); break;
    case SUNMATRIX_SPARSE: SUNMatDestroy_Sparse(A); break;
    default: SUNMatDestroy_Dense(A); break;
    }
}

static SUNMatrix pool_mat_clone(SUNMatrix A)
{
    vpool *p = pool_here();
    if (!p || !p->mat || p->mat_busy) {
        pool_miss();
        return mat_clone(A);
    }
    p->mat_busy = 1;
    return p->mat;
}

static void pool_mat_give_back(SUNMatrix A)
{
    vpool *p = pool_here();
    if (p && A == p->mat) p->mat_busy = 0;
    else mat_destroy(A);
}

/* The matrix CVODE will clone from A: -1 when out of memory. */
static int pool_matrix(vpool *p, SUNMatrix A)
{
    if (pool_here() != p) return 0;              /* no pool on this thread */
    p->mat = hyd_sim_fault() ? NULL : mat_clone(A);
    if (!p->mat) return -1;
    p->mat->ops->clone = A->ops->clone = pool_mat_clone;
    p->mat->ops->destroy = A->ops->destroy = pool_mat_give_back;
    return 0;
}

/* Fills p from y (whose ops, and atol's, then take from it) and installs it on
 * this thread (*prev: what was there, restored by pool_end). 0, or -1 when out
 * of memory. Without a thread key the run goes on without a pool. */
static int pool_begin(vpool *p, N_Vector y, N_Vector atol, void **prev)
{
    int i;
    pthread_once(&pool_once, pool_key_make);
    *prev = pool_here();
    if (!pool_key_ok) return 0;
    for (i = 0; i < POOL_FULL; i++) {
        p->full[i] = hyd_sim_fault() ? NULL : hyd_nvec_clone(y);
        if (!p->full[i]) return -1;
        pool_ops(p->full[i]);
    }
    p->empty = hyd_sim_fault() ? NULL : hyd_nvec_clone_empty(y);
    if (!p->empty) return -1;
    pool_ops(p->empty);
    if (pthread_setspecific(pool_key, p) != 0) return -1;
    pool_ops(y);
    pool_ops(atol);
    return 0;
}

static void pool_end(vpool *p, void *prev)
{
    int i;
    if (pool_key_ok && pool_here() == p) pthread_setspecific(pool_key, prev);
    for (i = 0; i < POOL_FULL; i++)
        if (p->full[i]) {
            p->full[i]->ops->nvdestroy = hyd_nvec_destroy;
            N_VDestroy(p->full[i]);
        }
    if (p->empty) {
        p->empty->ops->nvdestroy = hyd_nvec_destroy;
        N_VDestroy(p->empty);
    }
    if (p->mat) {
        p->mat->ops->destroy = mat_destroy;
        SUNMatDestroy(p->mat);
    }
}

/* Counters restart at each CVodeReInit; fold them into the run's totals. The
 * linear solver's only once it is attached (else CVODE's handler would replace
 * the run's message with "Linear solver memory is NULL"). */
static void add_stats(void *mem, int with_ls, hyd_stats *s)
{
    long v;
    if (CVodeGetNumSteps(mem, &v) == 0) s->steps += v;
    if (CVodeGetNumRhsEvals(mem, &v) == 0) s->rhs_evals += v;
    if (CVodeGetNumGEvals(mem, &v) == 0) s->root_evals += v;
    if (CVodeGetNumErrTestFails(mem, &v) == 0) s->err_test_fails += v;
    if (CVodeGetNumNonlinSolvConvFails(mem, &v) == 0) s->conv_fails += v;
    if (with_ls && CVodeGetNumJacEvals(mem, &v) == 0) s->jac_evals += v;
    if (with_ls && CVodeGetNumLinRhsEvals(mem, &v) == 0) s->lin_rhs_evals += v;
}

int hyd_cvode_run(const hyd_model *m, const hyd_input *cmd, const hyd_sim_opts *o,
                  hyd_result *r)
{
    SUNContext ctx = NULL;
    N_Vector y = NULL, tmp = NULL, atol = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    hyd_drive d;
    double t = 0.0;
    const double eps = 1e-12 * o->t_end;
    const size_t nsamp = hyd_sim_sample_count(o);
    size_t k = 0;
    int rootdir[HYD_SYS_NROOT], livedir[HYD_SYS_NROOT];
    int flag;
    const int n = hyd_sys_nstate(m);   /* the system's states (axes.h) */
    const char *oom_what = "";
    vpool pool;
    hyd_linsol_ctx lsol;
    void *pool_prev = NULL, *reserve;
    int with_ls = 0;

    memset(&d, 0, sizeof d);
    memset(&pool, 0, sizeof pool);
    memset(&lsol, 0, sizeof lsol);

#define CHECK(cond, what) do {                                   \
        if (!(cond)) {                                           \
            flag = -1;                                           \
            if (!r->msg[0]) hyd_sim_setmsg(r, "%s failed", what); \
            goto fail;                                           \
        }                                                        \
    } while (0)
#define DRIVE(call) do { if ((call) != 0) { flag = -1; goto fail; } } while (0)
/* Every constructor is checked: NULL is out of memory, and the run says so
 * whatever CVODE's handler wrote (issue 12 item 5: N_VClone in CVodeInit). */
#define NEW(var, call, what) do {                                \
        oom_what = what;                                         \
        var = hyd_sim_fault() ? NULL : (call);                   \
        if (!var) { flag = CV_MEM_FAIL; goto oom; }              \
    } while (0)
/* ... and so are the calls that allocate, whose memfail return says the same */
#define ALLOC(call, memfail, what) do {                          \
        oom_what = what;                                         \
        flag = hyd_sim_fault() ? (memfail) : (call);             \
        if (flag == (memfail)) goto oom;                         \
        if (flag != 0) {                                         \
            if (!r->msg[0]) hyd_sim_setmsg(r, "%s failed", what); \
            goto fail;                                           \
        }                                                        \
    } while (0)

    /* SUNContext_Create's logger uses some of its allocations unchecked: room
     * for them is taken here, checked, and handed back just before (a thread's
     * freed memory serves its next small allocations). */
    oom_what = "SUNContext_Create";
    reserve = hyd_sim_fault() ? NULL : malloc(CTX_RESERVE);
    if (!reserve) { flag = CV_MEM_FAIL; goto oom; }
    free(reserve);
    if (SUNContext_Create(NULL, &ctx) != 0) { flag = CV_MEM_FAIL; goto oom; }
    NEW(y, hyd_nvec_new(n, ctx), "N_VNew");
    NEW(tmp, hyd_nvec_new(n, ctx), "N_VNew");
    NEW(atol, hyd_nvec_new(n, ctx), "N_VNew");
    if (hyd_sys_naxes(m) > 1)   /* the axes' norm (nvec.h): CVODE clones y */
        ((hyd_nvec_content *)y->content)->axes = m->axes;
    oom_what = "N_VClone";
    if (pool_begin(&pool, y, atol, &pool_prev)) { flag = CV_MEM_FAIL; goto oom; }
    hyd_drive_atol(m, o, HYD_NVEC_DATA(atol));

    /* the initial state, the controller's first sample and the row at t = 0 */
    DRIVE(hyd_drive_begin(&d, m, cmd, o, r, HYD_NVEC_DATA(y)));

    NEW(mem, CVodeCreate(o->method == HYD_METHOD_ADAMS ? CV_ADAMS : CV_BDF, ctx), "CVodeCreate");
    CVodeSetErrHandlerFn(mem, hyd_sim_cvode_err, r);
    ALLOC(CVodeInit(mem, f_rhs, 0.0, y), CV_MEM_FAIL, "CVodeInit");
    CHECK(CVodeSetUserData(mem, &d) == 0, "CVodeSetUserData");
    ALLOC(CVodeSVtolerances(mem, o->rtol, atol), CV_MEM_FAIL, "CVodeSVtolerances");
    if (hyd_linsol_make(&lsol, m, o, ctx, &A, &LS, &oom_what)) { flag = CV_MEM_FAIL; goto oom; }
    oom_what = "SUNMatClone";
    if (pool_matrix(&pool, A)) { flag = CV_MEM_FAIL; goto oom; }
    ALLOC(CVodeSetLinearSolver(mem, LS, A), CVLS_MEM_FAIL, "CVodeSetLinearSolver");
    with_ls = 1;
    CHECK(hyd_linsol_attach(&lsol, mem, &d) == 0, "CVodeSetJacFn");
    /* the live switching functions only (hyd_sys_live_roots): the others are
     * constants, and CVODE's search costs in proportion to how many it has */
    ALLOC(CVodeRootInit(mem, d.nlive, f_roots), CV_MEM_FAIL, "CVodeRootInit");
    CVodeSetNoInactiveRootWarn(mem);
    /* Only the crossings that are events in the mode (hyd_model_root_dirs), as
     * rk4.c and erk.c count them: without, Adams on the listing's cases 1 and 2
     * took a dip back up through a stop just after breakaway for an event. */
    hyd_drive_live_dirs(&d, livedir);
    CHECK(CVodeSetRootDirection(mem, livedir) == 0, "CVodeSetRootDirection");
    CHECK(CVodeSetMaxNumSteps(mem, o->max_steps) == 0, "CVodeSetMaxNumSteps");
    if (hyd_drive_hmax(&d) > 0)
        CHECK(CVodeSetMaxStep(mem, hyd_drive_hmax(&d)) == 0, "CVodeSetMaxStep");
    if (o->max_order > 0) CHECK(CVodeSetMaxOrd(mem, o->max_order) == 0, "CVodeSetMaxOrd");
    k = 1;

    while (k < nsamp || t < o->t_end - eps) {
        double tstop = hyd_drive_tstop(&d);
        double tret;
        int at_stop, at_root;
        if (o->h0 > 0) CVodeSetInitStep(mem, o->h0);
        CHECK(CVodeSetStopTime(mem, tstop) == 0, "CVodeSetStopTime");
        for (;;) {
            long nst;
            flag = CVode(mem, tstop, y, &tret, CV_ONE_STEP);
            if (flag < 0) {
                r->t_fail = tret;
                /* CVODE's message (hyd_sim_cvode_err) said the RHS failed; ours says why */
                if (d.failed) hyd_sim_setmsg(r, "the %s failed at t = %.9g s",
                                             o->ctl ? "reference" : "command", tret);
                hyd_drive_failure(&d, tret);
                goto fail;
            }
            at_root = flag == CV_ROOT_RETURN;
            at_stop = !at_root && tret >= tstop - eps;
            /* Samples strictly inside the step come from the interpolant; one at
             * the step's end waits until the event has been applied. */
            while (k < nsamp) {
                double tk = hyd_sim_sample_time(o, k, nsamp);
                if (tk > tret + eps || ((at_root || at_stop) && tk > tret - eps)) break;
                if (tk > tret) tk = tret;
                CHECK(CVodeGetDky(mem, tk, 0, tmp) == 0, "CVodeGetDky");
                DRIVE(hyd_drive_push(&d, tk, HYD_NVEC_DATA(tmp)));
                k++;
            }
            CVodeGetNumSteps(mem, &nst);
            if (hyd_drive_poll(&d, tret, r->stats.steps + nst)) {
                flag = CV_TOO_MUCH_WORK;
                goto fail;
            }
            if (at_root || at_stop) break;
        }
        t = at_root ? tret : tstop;
        if (at_root) {
            CHECK(CVodeGetRootInfo(mem, livedir) == 0, "CVodeGetRootInfo");
            hyd_drive_full_dirs(&d, livedir, rootdir);
        }
        /* the event or the breakpoint's refresh, and the controller's sample */
        DRIVE(hyd_drive_restart(&d, t, HYD_NVEC_DATA(y), at_root ? rootdir : NULL));
        /* the sample at the restart time, after the event */
        while (k < nsamp && hyd_sim_sample_time(o, k, nsamp) <= t + eps) {
            DRIVE(hyd_drive_push(&d, hyd_sim_sample_time(o, k, nsamp), HYD_NVEC_DATA(y)));
            k++;
        }
        if (t >= o->t_end - eps) break;
        add_stats(mem, with_ls, &r->stats);
        r->stats.restarts++;
        CHECK(CVodeReInit(mem, t, y) == 0, "CVodeReInit");
        /* the crossings that are events in the new mode (hyd_model_root_dirs) */
        hyd_drive_live_dirs(&d, livedir);
        CHECK(CVodeSetRootDirection(mem, livedir) == 0, "CVodeSetRootDirection");
    }
    add_stats(mem, with_ls, &r->stats);
    flag = 0;
    goto done;

oom:
    hyd_sim_setmsg(r, "out of memory (%s)", oom_what);
fail:
    if (mem) add_stats(mem, with_ls, &r->stats);
    r->status = -1;
    r->flag = flag;
    if (!r->msg[0]) hyd_sim_setmsg(r, "CVode failed with flag %d", flag);
done:
#undef CHECK
#undef DRIVE
#undef NEW
#undef ALLOC
    r->stats.lin_rhs_evals += lsol.nfe;   /* band/sparse: their Jacobians' (CVODE counts none) */
    hyd_drive_end(&d);
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    hyd_linsol_free(&lsol);
    pool_end(&pool, pool_prev);
    N_VDestroy(atol);
    N_VDestroy(tmp);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    return r->status;
}
