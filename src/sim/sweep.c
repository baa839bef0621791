/* sweep.c: the thread pool behind core.sweep and the reductions of one run.
 * Workers take the next job index under a mutex (so a slow run does not hold
 * up the others), run it with hyd_simulate into a private hyd_result, reduce it
 * into the job's values and free it. The calling thread only waits, waking
 * about every interval seconds to report progress. */
#include "sweep.h"
#include "interrupt.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const char *const hyd_stat_names[HYD_NSTAT] = {
    "steps", "rhs_evals", "jac_evals", "root_evals", "err_test_fails", "conv_fails",
    "events", "restarts", "rows"
};

double hyd_sweep_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Stored value col of row: data (r->stride values a row: a system with axes has a
 * block per axis), or (HYD_SWEEP_XCOL + offset) a closed loop's xdata. */
static double cell(const hyd_result *r, size_t row, int col)
{
    if (col >= HYD_SWEEP_XCOL)
        return r->xdata ? r->xdata[row * (size_t)r->xstride + (size_t)(col - HYD_SWEEP_XCOL)] : NAN;
    return r->data[row * (size_t)r->stride + (size_t)col];
}

/* Reduction d's sample at row: the value as the run shows it (l_run.c's cell). */
static double sample(const hyd_result *r, size_t row, const hyd_reduction *d)
{
    return cell(r, row, d->col) * d->scale;
}

static double stat_value(const hyd_result *r, int which)
{
    const hyd_stats *s = &r->stats;
    switch (which) {
    case HYD_STAT_STEPS: return (double)s->steps;
    case HYD_STAT_RHS_EVALS: return (double)s->rhs_evals;
    case HYD_STAT_JAC_EVALS: return (double)s->jac_evals;
    case HYD_STAT_ROOT_EVALS: return (double)s->root_evals;
    case HYD_STAT_ERR_TEST_FAILS: return (double)s->err_test_fails;
    case HYD_STAT_CONV_FAILS: return (double)s->conv_fails;
    case HYD_STAT_EVENTS: return (double)s->events;
    case HYD_STAT_RESTARTS: return (double)s->restarts;
    case HYD_STAT_ROWS: return (double)r->nrows;
    default: return NAN;
    }
}

/* run:at's interpolation, step for step, so a sweep's value equals the run's. */
static double value_at(const hyd_result *r, const hyd_reduction *d, double t)
{
    size_t lo = 0, hi;
    double t0, t1, w;
    if (r->nrows == 0) return NAN;
    hi = r->nrows - 1;
    if (!(t >= cell(r, 0, HYD_COL_T) && t <= cell(r, hi, HYD_COL_T))) return NAN;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (cell(r, mid, HYD_COL_T) <= t) lo = mid; else hi = mid;
    }
    t0 = cell(r, lo, HYD_COL_T);
    t1 = cell(r, hi, HYD_COL_T);
    if (t1 <= t0) return sample(r, lo, d);
    w = (t - t0) / (t1 - t0);
    return (1 - w) * sample(r, lo, d) + w * sample(r, hi, d);
}

/* The extremes keep the first sample that is strictly best, as run:max does. */
static double reduce_one(const hyd_result *r, const hyd_reduction *d)
{
    size_t i, n = 0, imax = 0, imin = 0;
    double sum = 0, sumsq = 0, amax = 0;
    if (d->op == HYD_RED_STAT) return stat_value(r, d->col);
    if (d->op == HYD_RED_AT) return value_at(r, d, d->t0);
    if (d->op == HYD_RED_FINAL) return r->nrows ? sample(r, r->nrows - 1, d) : NAN;
    for (i = 0; i < r->nrows; i++) {
        double v, t = cell(r, i, HYD_COL_T);
        if (d->window && !(t >= d->t0 && t <= d->t1)) continue;
        v = sample(r, i, d);
        if (n == 0) {
            imax = imin = i;
            amax = fabs(v);
        } else {
            if (v > sample(r, imax, d)) imax = i;
            if (v < sample(r, imin, d)) imin = i;
            if (fabs(v) > amax) amax = fabs(v);
        }
        sum += v;
        sumsq += v * v;
        n++;
    }
    if (n == 0) return NAN;
    switch (d->op) {
    case HYD_RED_MAX: return sample(r, imax, d);
    case HYD_RED_MIN: return sample(r, imin, d);
    case HYD_RED_ABSMAX: return amax;
    case HYD_RED_PTP: return sample(r, imax, d) - sample(r, imin, d);
    case HYD_RED_MEAN: return sum / (double)n;
    case HYD_RED_RMS: return sqrt(sumsq / (double)n);
    case HYD_RED_TMAX: return cell(r, imax, HYD_COL_T);
    case HYD_RED_TMIN: return cell(r, imin, HYD_COL_T);
    default: return NAN;
    }
}

void hyd_reduce(const hyd_result *r, const hyd_reduction *red, size_t nred, double *out)
{
    size_t k;
    for (k = 0; k < nred; k++) out[k] = reduce_one(r, &red[k]);
}

/* A job the interruption kept from running. */
static void job_interrupted(hyd_sweep_job *j)
{
    j->status = HYD_STATUS_INTERRUPTED;
    snprintf(j->msg, sizeof j->msg, "interrupted before it ran");
}

/* The kept columns of a finished run into j->series; -1 when out of memory. */
static int keep_series(const hyd_sweep *s, const hyd_result *r, hyd_sweep_job *j)
{
    size_t i, k;
    j->series = malloc((r->nrows ? r->nrows : 1) * s->nkeep * sizeof *j->series);
    if (!j->series) return -1;
    for (i = 0; i < r->nrows; i++)
        for (k = 0; k < s->nkeep; k++)
            j->series[i * s->nkeep + k] = sample(r, i, &s->keep[k]);
    return 0;
}

void hyd_sweep_job_run(const hyd_sweep *s, hyd_sweep_job *j)
{
    hyd_result r;
    hyd_sim_opts own;
    const hyd_sim_opts *o = s->opts;
    if (hyd_interrupted()) { job_interrupted(j); return; }
    if (j->ctl || j->atol_at) {   /* this run's own controller, tolerances */
        own = *s->opts;
        if (j->ctl) own.ctl = j->ctl;
        if (j->atol_at) own.atol_at = j->atol_at;
        o = &own;
    }
    hyd_simulate(&j->m, s->cmd, o, &r);
    j->status = r.status;
    j->flag = r.flag;
    j->cvode_said = r.cvode_said;
    j->t_fail = r.t_fail;
    j->stats = r.stats;
    j->nrows = r.nrows;
    memcpy(j->msg, r.msg, sizeof j->msg < sizeof r.msg ? sizeof j->msg : sizeof r.msg);
    j->msg[sizeof j->msg - 1] = '\0';
    if (r.status == 0) hyd_reduce(&r, s->red, s->nred, j->values);
    if (r.status == 0 && s->nkeep > 0 && keep_series(s, &r, j) != 0) {
        j->status = -1;
        j->skip = 1;    /* a final message: the run itself went well */
        snprintf(j->msg, sizeof j->msg, "out of memory (keeping %zu columns of %zu rows)",
                 s->nkeep, r.nrows);
    }
    hyd_result_free(&r);
}

typedef struct pool {
    hyd_sweep *s;
    pthread_mutex_t mu;
    pthread_cond_t cv;     /* a worker ran out of jobs */
    size_t next;           /* the next job index to hand out */
    size_t done;           /* jobs finished */
    int active;            /* workers not yet out of jobs */
} pool;

#define HYD_WORKER_STACK ((size_t)1 << 20)

static void *worker(void *arg)
{
    pool *p = arg;
    hyd_sweep *s = p->s;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        size_t i;
        while (p->next < s->njobs && s->jobs[p->next].skip) p->next++;
        if (p->next >= s->njobs || hyd_interrupted()) break;   /* the rest: see finish */
        i = p->next++;
        pthread_mutex_unlock(&p->mu);
        hyd_sweep_job_run(s, &s->jobs[i]);
        pthread_mutex_lock(&p->mu);
        p->done++;      /* read by the progress report; no wake-up needed for it */
    }
    p->active--;
    pthread_cond_signal(&p->cv);
    pthread_mutex_unlock(&p->mu);
    return NULL;
}

static size_t count_jobs(const hyd_sweep *s)
{
    size_t i, n = 0;
    for (i = 0; i < s->njobs; i++) n += !s->jobs[i].skip;
    return n;
}

static void run_here(hyd_sweep *s, size_t total, double t0)
{
    size_t i, done = 0;
    double last = t0;
    for (i = 0; i < s->njobs && !hyd_interrupted(); i++) {
        if (s->jobs[i].skip) continue;
        hyd_sweep_job_run(s, &s->jobs[i]);
        done++;
        if (s->progress && hyd_sweep_clock() - last >= s->interval) {
            last = hyd_sweep_clock();
            s->progress(s->progress_ctx, done, total, last - t0);
        }
    }
}

static void add_seconds(struct timespec *ts, double dt)
{
    double whole = floor(dt);
    ts->tv_sec += (time_t)whole;
    ts->tv_nsec += (long)((dt - whole) * 1e9);
    if (ts->tv_nsec >= 1000000000L) { ts->tv_sec++; ts->tv_nsec -= 1000000000L; }
}

void hyd_sweep_run(hyd_sweep *s)
{
    size_t total = count_jobs(s);
    double t0 = hyd_sweep_clock();
    int want = s->workers < 1 ? 1 : s->workers, started = 0, i;
    pthread_t *tid = NULL;
    pthread_condattr_t ca;
    sigset_t block, old;
    pthread_attr_t ta;
    size_t j;
    pool p;

    if ((size_t)want > total) want = total > 0 ? (int)total : 1;
    s->workers_used = 1;
    if (want > 1) tid = malloc((size_t)want * sizeof *tid);
    if (!tid) {
        run_here(s, total, t0);
        goto finish;
    }
    memset(&p, 0, sizeof p);
    p.s = s;
    pthread_mutex_init(&p.mu, NULL);
    /* A monotonic clock for the timed waits: a clock step must not stall progress. */
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&p.cv, &ca);
    pthread_condattr_destroy(&ca);
    /* Workers start with SIGINT and SIGTERM blocked, so the calling thread takes
     * them: the handler (which may touch the Lua state) runs there, and workers
     * only see the flag. */
    /* A worker runs CVODE and RK4 on a few kB of stack: 1 MiB, not the default 8,
     * so 32 workers ask for 32 MiB of address space, not 256 (ulimit -v). */
    pthread_attr_init(&ta);
    pthread_attr_setstacksize(&ta, HYD_WORKER_STACK);
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    pthread_mutex_lock(&p.mu);
    for (i = 0; i < want; i++) {
        if (pthread_create(&tid[started], &ta, worker, &p) != 0) break;
        started++;
        p.active++;
    }
    pthread_mutex_unlock(&p.mu);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    pthread_attr_destroy(&ta);
    if (started == 0) {
        run_here(s, total, t0);
    } else {
        s->workers_used = started;
        double last = t0;
        pthread_mutex_lock(&p.mu);
        while (p.active > 0) {
            struct timespec dl;
            double now;
            clock_gettime(CLOCK_MONOTONIC, &dl);
            add_seconds(&dl, s->progress ? s->interval : 3600.0);
            pthread_cond_timedwait(&p.cv, &p.mu, &dl);
            now = hyd_sweep_clock();
            if (s->progress && p.active > 0 && now - last >= s->interval) {
                size_t done = p.done;
                last = now;
                pthread_mutex_unlock(&p.mu);
                s->progress(s->progress_ctx, done, total, now - t0);
                pthread_mutex_lock(&p.mu);
            }
        }
        pthread_mutex_unlock(&p.mu);
        for (i = 0; i < started; i++) pthread_join(tid[i], NULL);
    }
    pthread_cond_destroy(&p.cv);
    pthread_mutex_destroy(&p.mu);
    free(tid);
finish:
    /* Interrupted: the jobs no worker took (still status 0, no rows) say so. */
    for (j = 0; j < s->njobs; j++)
        if (!s->jobs[j].skip && s->jobs[j].status == 0 && s->jobs[j].nrows == 0
            && hyd_interrupted())
            job_interrupted(&s->jobs[j]);
    s->interrupted = hyd_interrupted() != 0;
    s->elapsed = hyd_sweep_clock() - t0;
    if (s->progress) s->progress(s->progress_ctx, total, total, s->elapsed);
}
