/* jacobian.c: the Jacobian's structure, colouring and ordering (jacobian.h).
 * All of it is computed once per run from the model's pattern: n^2 bytes and a
 * few passes over the nonzeros, small beside one Jacobian of a system that
 * wants it (tens of states and more). */
#include "jacobian.h"
#include "drive.h"   /* hyd_sim_fault */
#include "../model/axes.h"
#include "../model/pattern.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void hyd_jac_free(hyd_jac *jc)
{
    free(jc->vals);   /* one allocation: every array of jc points into it */
    memset(jc, 0, sizeof *jc);
}

static int count(const hyd_jac *jc, int j) { return jc->colptr[j + 1] - jc->colptr[j]; }

/* Greedy colouring, columns by decreasing count: column j takes the first
 * colour that no column sharing a row with it has (a row's columns: the
 * compressed rows rowptr/colind). */
static void colour(hyd_jac *jc, int *color, int *order, int *mark)
{
    const int n = jc->n;
    int a, b, c, j, k;
    for (a = 0; a < n; a++) order[a] = a;
    for (a = 1; a < n; a++) {   /* insertion sort, stable */
        j = order[a];
        for (b = a; b > 0 && count(jc, order[b - 1]) < count(jc, j); b--) order[b] = order[b - 1];
        order[b] = j;
    }
    for (a = 0; a < n; a++) color[a] = mark[a] = -1;
    jc->ncolor = 0;
    for (a = 0; a < n; a++) {
        j = order[a];
        for (k = jc->colptr[j]; k < jc->colptr[j + 1]; k++) {
            const int i = jc->rowind[k];
            for (b = jc->rowptr[i]; b < jc->rowptr[i + 1]; b++)
                if (color[jc->colind[b]] >= 0) mark[color[jc->colind[b]]] = j;
        }
        for (c = 0; mark[c] == j; c++) {}
        color[j] = c;
        if (c + 1 > jc->ncolor) jc->ncolor = c + 1;
    }
    memset(jc->cstart, 0, (size_t)(n + 1) * sizeof *jc->cstart);
    for (j = 0; j < n; j++) jc->cstart[color[j] + 1]++;
    for (c = 0; c < jc->ncolor; c++) jc->cstart[c + 1] += jc->cstart[c];
    for (c = 0; c < jc->ncolor; c++) mark[c] = jc->cstart[c];
    for (j = 0; j < n; j++) jc->cols[mark[color[j]]++] = j;
}

/* Breadth-first from s over the states not yet placed (placed[i] == 0),
 * appending them to q from q[at]; neighbours in increasing count (Cuthill-
 * McKee). Returns the new end of q; *last: where its last level starts, *nlev:
 * how many levels. */
static int bfs(const hyd_jac *jc, int s, unsigned char *placed, int *q, int at, int *last,
               int *nlev)
{
    int head = at, end = at, lvl_end;
    q[end++] = s;
    placed[s] = 1;
    *last = at;
    *nlev = 0;
    while (head < end) {
        lvl_end = end;
        *last = head;
        ++*nlev;
        while (head < lvl_end) {
            const int v = q[head++], from = end;
            int k, a, b;
            for (k = jc->colptr[v]; k < jc->colptr[v + 1]; k++) {   /* v's rows and */
                const int w = jc->rowind[k];
                if (!placed[w]) { placed[w] = 1; q[end++] = w; }
            }
            for (k = jc->rowptr[v]; k < jc->rowptr[v + 1]; k++) {   /* v's columns */
                const int w = jc->colind[k];
                if (!placed[w]) { placed[w] = 1; q[end++] = w; }
            }
            for (a = from + 1; a < end; a++) {   /* this vertex's new ones by count */
                const int w = q[a];
                for (b = a; b > from && count(jc, q[b - 1]) > count(jc, w); b--) q[b] = q[b - 1];
                q[b] = w;
            }
        }
    }
    return end;
}

/* Reverse Cuthill-McKee into perm, each connected part from a pseudo-peripheral
 * state (George and Liu: the last level's fewest-count state, while the depth
 * grows) or, first, from `first`. */
static void rcm(const hyd_jac *jc, int first, int *perm, unsigned char *placed)
{
    const int n = jc->n;
    int at = 0, i;
    memset(placed, 0, (size_t)n);
    while (at < n) {
        int s = first, end, last, nlev, depth = -1, it, k;
        if (s < 0 || placed[s])
            for (s = -1, i = 0; i < n; i++)
                if (!placed[i] && (s < 0 || count(jc, i) < count(jc, s))) s = i;
        for (it = 0; first < 0 && it < 8; it++) {   /* a pseudo-peripheral start */
            int best = -1;
            end = bfs(jc, s, placed, perm, at, &last, &nlev);
            for (k = at; k < end; k++) placed[perm[k]] = 0;
            for (k = last; k < end; k++)
                if (best < 0 || count(jc, perm[k]) < count(jc, best)) best = perm[k];
            if (nlev <= depth) break;
            depth = nlev;
            s = best;
        }
        end = bfs(jc, s, placed, perm, at, &last, &nlev);
        at = end;
        first = -1;
    }
    for (i = 0; i < n / 2; i++) {
        const int t = perm[i];
        perm[i] = perm[n - 1 - i];
        perm[n - 1 - i] = t;
    }
}

/* The bandwidths of the pattern with state i at position pos[i]. */
static void bandwidths(const hyd_jac *jc, const int *pos, int *ml, int *mu)
{
    int j, k;
    *ml = *mu = 0;
    for (j = 0; j < jc->n; j++)
        for (k = jc->colptr[j]; k < jc->colptr[j + 1]; k++) {
            const int d = pos[jc->rowind[k]] - pos[j];
            if (d > *ml) *ml = d;
            if (-d > *mu) *mu = -d;
        }
}

static void inverse(const int *perm, int *pos, int n)
{
    int k;
    for (k = 0; k < n; k++) pos[perm[k]] = k;
}

/* The band's order: the narrowest of the model's layout and RCM from a
 * pseudo-peripheral state or from state 0 (the spool: the hub's). */
static void order(hyd_jac *jc, int *tmp, unsigned char *placed)
{
    const int n = jc->n;
    int k, s, ml, mu;
    for (k = 0; k < n; k++) jc->perm[k] = jc->iperm[k] = k;
    bandwidths(jc, jc->iperm, &jc->ml0, &jc->mu0);
    jc->ml = jc->ml0;
    jc->mu = jc->mu0;
    for (s = -1; s <= 0; s++) {
        rcm(jc, s, tmp, placed);
        inverse(tmp, tmp + n, n);
        bandwidths(jc, tmp + n, &ml, &mu);
        if (ml + mu < jc->ml + jc->mu) {
            jc->ml = ml;
            jc->mu = mu;
            memcpy(jc->perm, tmp, (size_t)n * sizeof *tmp);
            memcpy(jc->iperm, tmp + n, (size_t)n * sizeof *tmp);
        }
    }
}

int hyd_jac_init(hyd_jac *jc, const hyd_model *m)
{
    const int n = hyd_sys_nstate(m);
    unsigned char *dep;
    int *tmp, i, j, k, nnz = 0;
    char *block;
    memset(jc, 0, sizeof *jc);
    dep = hyd_sim_fault() ? NULL : malloc((size_t)n * n + (size_t)3 * n * sizeof *tmp);
    if (!dep) return -1;
    tmp = (int *)(void *)(dep + (((size_t)n * n + sizeof *tmp - 1) / sizeof *tmp) * sizeof *tmp);
    hyd_model_pattern(m, dep);
    for (k = 0; k < n * n; k++) nnz += dep[k] != 0;
    block = hyd_sim_fault() ? NULL
          : malloc((size_t)nnz * sizeof(double) + (size_t)(2 * nnz + 6 * n + 3) * sizeof(int));
    if (!block) { free(dep); return -1; }
    jc->n = n;
    jc->nnz = nnz;
    jc->vals = (double *)(void *)block;
    jc->colptr = (int *)(void *)(block + (size_t)nnz * sizeof(double));
    jc->rowind = jc->colptr + n + 1;
    jc->cstart = jc->rowind + nnz;
    jc->cols = jc->cstart + n + 1;
    jc->perm = jc->cols + n;
    jc->iperm = jc->perm + n;
    jc->rowptr = jc->iperm + n;
    jc->colind = jc->rowptr + n + 1;
    for (k = 0, j = 0; j < n; j++) {
        jc->colptr[j] = k;
        for (i = 0; i < n; i++)
            if (dep[(size_t)j * n + i]) jc->rowind[k++] = i;
    }
    jc->colptr[n] = k;
    for (k = 0, i = 0; i < n; i++) {
        jc->rowptr[i] = k;
        for (j = 0; j < n; j++)
            if (dep[(size_t)j * n + i]) jc->colind[k++] = j;
    }
    jc->rowptr[n] = k;
    memset(jc->vals, 0, (size_t)nnz * sizeof(double));
    colour(jc, tmp, tmp + n, tmp + 2 * n);
    order(jc, tmp, dep);
    free(dep);
    return 0;
}

int hyd_jac_fd(hyd_jac *jc, hyd_jac_rhs f, void *ctx, const double *y, const double *fy,
               const double *ewt, double mininc, double *ytmp, double *ftmp)
{
    const double srur = sqrt(DBL_EPSILON);
    int c, a, k;
    for (c = 0; c < jc->ncolor; c++) {
        int st;
        for (a = jc->cstart[c]; a < jc->cstart[c + 1]; a++) {
            const int j = jc->cols[a];
            const double inc = fmax(srur * fabs(y[j]), mininc / ewt[j]);
            ytmp[j] = y[j] + inc;
        }
        st = f(ctx, ytmp, ftmp);
        for (a = jc->cstart[c]; a < jc->cstart[c + 1]; a++) {
            const int j = jc->cols[a];
            const double inv = 1.0 / (ytmp[j] - y[j]);   /* the increment as represented */
            ytmp[j] = y[j];
            for (k = jc->colptr[j]; k < jc->colptr[j + 1]; k++)
                jc->vals[k] = (ftmp[jc->rowind[k]] - fy[jc->rowind[k]]) * inv;
        }
        if (st != 0) return st;
    }
    return 0;
}
