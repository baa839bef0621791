/* axes.c: several axes on one supply (axes.h). Each axis is evaluated by the
 * single-axis model on its own view of the vector (its block, with the shared
 * supply states gathered from axis 0's); the shared states' derivatives are
 * then replaced by the supply's continuity with the SUM of the axes' supply
 * flows: one node, parallel branches, no algebraic loop (docs/MODEL.md). */
#include "axes.h"
#include "numtext.h"
#include "pump.h"
#include "schema.h"
#include "supply.h"
#include "trim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The supply's sections: one set of values for every axis. */
static const char *const shared_sections[] = {
    "supply", "accumulator", "pump", "relief", "fluid", "constants", NULL
};

int hyd_axes_shared_section(const char *section)
{
    int i;
    for (i = 0; shared_sections[i]; i++)
        if (strcmp(section, shared_sections[i]) == 0) return 1;
    return 0;
}

const hyd_param_field *hyd_axes_shared_field(const hyd_params *a, const hyd_params *b)
{
    size_t i;
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        if (hyd_axes_shared_section(f->section) && hyd_param_load(a, f) != hyd_param_load(b, f))
            return f;
    }
    return NULL;
}

/* Table state k is the supply's, one entry for every axis: the pump's node and
 * displacement, and DELVOL when it is the gas of an accumulator on that node
 * (its derivative is the node's, pump.c). Otherwise DELVOL is each axis's own:
 * the oil it drew through its supply line, the accumulator's gas volume
 * VLN20 + the sum of them. */
static int shared_state(const hyd_params *p, int k)
{
    return k == HYD_PNODE || k == HYD_PDISP
        || (k == HYD_DELVOL && p->supply_kind == HYD_SUPPLY_PUMP && p->pump_acc);
}

#define SHARED(a, k) shared_state(&(a)->ax[0].p, (k))

static int check_name(const char *const names[], int k, char *err, int nerr)
{
    const char *s = names[k];
    int j;
    if (!s || !s[0]) {
        snprintf(err, (size_t)nerr, "axes: axis %d has an empty name (expected a name of 1 to %d "
                 "characters without '.')", k + 1, HYD_AXIS_NAME_MAX - 1);
        return -1;
    }
    if (strlen(s) >= HYD_AXIS_NAME_MAX || strchr(s, '.')) {
        snprintf(err, (size_t)nerr, "axes: axis name \"%.40s%s\": expected 1 to %d characters "
                 "without '.' (columns are named <axis>.<column>)", s,
                 strlen(s) > 40 ? "..." : "", HYD_AXIS_NAME_MAX - 1);
        return -1;
    }
    for (j = 0; j < k; j++)
        if (strcmp(names[j], s) == 0) {
            snprintf(err, (size_t)nerr, "axes: two axes are named \"%s\" (axes %d and %d): "
                     "expected distinct names", s, j + 1, k + 1);
            return -1;
        }
    return 0;
}

int hyd_model_init_axes(hyd_model *m, hyd_axes *ax, int n, const hyd_params p[],
                        const char *const names[], char *err, int nerr)
{
    int k, i, at = 0;
    if (n < 1 || n > HYD_AXES_MAX) {
        snprintf(err, (size_t)nerr, "axes: %d axes, expected 1 to %d", n, HYD_AXES_MAX);
        return -1;
    }
    ax->n = n;
    for (k = 0; k < n; k++) {
        char e[400];
        const hyd_param_field *f;
        if (check_name(names, k, err, nerr)) return -1;
        memcpy(ax->name[k], names[k], strlen(names[k]) + 1);
        if (hyd_model_init(&ax->ax[k], &p[k], e, sizeof e) != 0) {
            snprintf(err, (size_t)nerr, "axes.%s: %s", names[k], e);
            return -1;
        }
        if (k > 0 && (f = hyd_axes_shared_field(&p[0], &p[k])) != NULL) {
            char a[HYD_NUMTEXT_SIZE], b[HYD_NUMTEXT_SIZE];
            hyd_numtext(a, hyd_param_load(&p[k], f));
            hyd_numtext(b, hyd_param_load(&p[0], f));
            snprintf(err, (size_t)nerr, "axes.%s: %s.%s = %s differs from axis %s's %s: the "
                     "supply's sections (supply, accumulator, pump, relief, fluid, constants) "
                     "are shared by all axes", names[k], f->section, f->key, a, names[0], b);
            return -1;
        }
    }
    /* axis 0's block is its single-axis layout; the others' leave out the
     * shared states, which they read from axis 0's entries */
    ax->nshared = 0;
    for (i = 0; i < ax->ax[0].nstate; i++)
        if (SHARED(ax, hyd_model_state_of(&ax->ax[0], i)))
            ax->shared[ax->nshared++] = hyd_model_state_of(&ax->ax[0], i);
    ax->delvol_own = !SHARED(ax, HYD_DELVOL);
    for (k = 0; k < n; k++) {
        const hyd_model *mk = &ax->ax[k];
        ax->at[k] = at;
        for (i = 0; i < mk->nstate; i++) {
            const int t = hyd_model_state_of(mk, i);
            ax->map[k][i] = k > 0 && SHARED(ax, t) ? hyd_model_state_at(&ax->ax[0], t) : at++;
        }
        if (at > HYD_SYS_NSTATE) {
            snprintf(err, (size_t)nerr, "axes: the axes up to %s have %d states, more than "
                     "the %d a system may have", names[k], at, HYD_SYS_NSTATE);
            return -1;
        }
    }
    ax->at[n] = at;
    ax->nsupcol = ax->ntotcol = 0;
    for (i = 0; i < HYD_NCOL; i++) {   /* hyd_sys_outputs' shared block: each src once */
        int c, scope = HYD_SCOPE_AXIS;
        for (c = 0; c < HYD_NCOLUMN; c++)
            if (hyd_columns[c].src == i && hyd_columns[c].scope != HYD_SCOPE_AXIS)
                scope = hyd_columns[c].scope;
        if (scope == HYD_SCOPE_SHARED) ax->supcol[ax->nsupcol++] = i;
        else if (scope != HYD_SCOPE_AXIS) ax->totcol[ax->ntotcol++] = i;
    }
    *m = ax->ax[0];
    m->axes = ax;
    return 0;
}

void hyd_axes_rederive(hyd_model *m, hyd_axes *ax, int k)
{
    hyd_model_rederive(&ax->ax[k]);
    if (k == 0) {
        *m = ax->ax[0];
        m->axes = ax;
    }
}

/* --- introspection ------------------------------------------------------------ */

int hyd_sys_naxes(const hyd_model *m) { return m->axes ? m->axes->n : 1; }

int hyd_sys_nstate(const hyd_model *m)
{
    return m->axes ? m->axes->at[m->axes->n] : hyd_model_nstate(m);
}

int hyd_sys_nroot(const hyd_model *m) { return HYD_NROOT * hyd_sys_naxes(m); }

int hyd_sys_live_roots(const hyd_model *m, int *idx)
{
    int k, r, n = 0;
    for (k = 0; k < hyd_sys_naxes(m); k++)
        for (r = 0; r < HYD_NROOT; r++) {
            /* the supply's roots are axis 0's (1 in the other blocks: hyd_sys_roots) */
            const int supply = r == HYD_ROOT_RELIEF || r == HYD_ROOT_COMP_LO
                || r == HYD_ROOT_COMP_HI;
            if ((k == 0 || !supply) && hyd_model_root_live(hyd_sys_axis(m, k), r))
                idx[n++] = k * HYD_NROOT + r;
        }
    return n;
}

int hyd_sys_stride(const hyd_model *m)
{
    return m->axes ? (1 + m->axes->n) * HYD_NCOL : HYD_NCOL;
}

const hyd_model *hyd_sys_axis(const hyd_model *m, int k)
{
    return m->axes ? &m->axes->ax[k] : m;
}

const char *hyd_sys_axis_name(const hyd_model *m, int k)
{
    return m->axes ? m->axes->name[k] : "";
}

int hyd_sys_axis_find(const hyd_model *m, const char *name)
{
    int k;
    for (k = 0; m->axes && k < m->axes->n; k++)
        if (strcmp(m->axes->name[k], name) == 0) return k;
    return -1;
}

/* The axis whose block holds vector entry i, and its local index there. */
static int entry_axis(const hyd_axes *ax, int i, int *local)
{
    int k, j;
    for (k = ax->n - 1; k > 0 && i < ax->at[k]; k--) {}
    for (j = 0; j < ax->ax[k].nstate; j++)
        if (ax->map[k][j] == i) { *local = j; return k; }
    *local = -1;
    return -1;
}

int hyd_sys_state_of(const hyd_model *m, int i, int *axis)
{
    int k, j, t;
    if (!m->axes) {
        *axis = 0;
        return hyd_model_state_of(m, i);
    }
    k = entry_axis(m->axes, i, &j);
    if (k < 0) { *axis = -1; return -1; }
    t = hyd_model_state_of(&m->axes->ax[k], j);
    *axis = SHARED(m->axes, t) ? -1 : k;
    return t;
}

int hyd_sys_state_at(const hyd_model *m, int axis, int k)
{
    int j;
    if (!m->axes) return hyd_model_state_at(m, k);
    if (axis < 0 || SHARED(m->axes, k)) axis = 0;
    if (axis >= m->axes->n) return -1;
    j = hyd_model_state_at(&m->axes->ax[axis], k);
    return j < 0 ? -1 : m->axes->map[axis][j];
}

int hyd_sys_state_name(const hyd_model *m, int i, char *buf, int n)
{
    int axis, t = hyd_sys_state_of(m, i, &axis);
    if (t < 0) return snprintf(buf, (size_t)n, "?");
    if (!m->axes || axis < 0) return snprintf(buf, (size_t)n, "%s", hyd_states[t].name);
    return snprintf(buf, (size_t)n, "%s.%s", m->axes->name[axis], hyd_states[t].name);
}

int hyd_sys_state_find(const hyd_model *m, const char *name)
{
    const char *dot = strchr(name, '.');
    char an[HYD_AXIS_NAME_MAX];
    int k, t;
    if (!m->axes) return dot ? -1 : hyd_state_find(name) < 0 ? -1
                                   : hyd_model_state_at(m, hyd_state_find(name));
    if (!dot) {   /* unprefixed: the supply's states only */
        t = hyd_state_find(name);
        return t >= 0 && SHARED(m->axes, t) ? hyd_sys_state_at(m, -1, t) : -1;
    }
    if ((size_t)(dot - name) >= sizeof an) return -1;
    memcpy(an, name, (size_t)(dot - name));
    an[dot - name] = 0;
    k = hyd_sys_axis_find(m, an);
    t = hyd_state_find(dot + 1);
    if (k < 0 || t < 0 || SHARED(m->axes, t)) return -1;
    return hyd_sys_state_at(m, k, t);
}

int hyd_sys_col(const hyd_model *m, int axis, int src)
{
    if (!m->axes || axis < 0) return src;
    return (1 + axis) * HYD_NCOL + src;
}

/* --- the system's equations ------------------------------------------------- */

/* The oil all axes drew, the accumulator's DELVOL (each axis's own): their sum. */
static double delvol_total(const hyd_axes *ax, const double *y)
{
    double v = 0.0;
    int k;
    if (!ax->delvol_own) return y[HYD_DELVOL];
    for (k = 0; k < ax->n; k++) v += y[ax->map[k][HYD_DELVOL]];
    return v;
}

/* Axis k's view of y: its block, the shared states from axis 0's, and in its
 * DELVOL entry the supply's (what sets PACC, eq. 18): tot, all axes' oil. */
static void gather(const hyd_axes *ax, int k, const double *y, double tot, double *s)
{
    int i;
    for (i = 0; i < ax->ax[k].nstate; i++) s[i] = y[ax->map[k][i]];
    s[HYD_DELVOL] = tot;
}

/* Writes axis k's own entries of s back into y (the shared ones are axis 0's),
 * its DELVOL excepted: the view holds the total there. */
static void scatter(const hyd_axes *ax, int k, const double *s, double *y)
{
    int i;
    for (i = 0; i < ax->ax[k].nstate; i++)
        if ((k == 0 || ax->map[k][i] >= ax->at[k]) && !(i == HYD_DELVOL && ax->delvol_own))
            y[ax->map[k][i]] = s[i];
}

void hyd_sys_axis_state(const hyd_model *m, int k, const double *y, double *s)
{
    if (!m->axes) memcpy(s, y, sizeof(double) * (size_t)hyd_model_nstate(m));
    else gather(m->axes, k, y, delvol_total(m->axes, y), s);
}

/* The supply's modes (relief, compensator) are axis 0's: the others follow. */
static void sync_modes(const hyd_axes *ax, hyd_mode *mode)
{
    int k;
    for (k = 1; k < ax->n; k++) {
        mode[k].relief = mode[0].relief;
        mode[k].comp = mode[0].comp;
    }
}

/* The pump node's continuity (pump.c) with the axes' total supply flow qsup,
 * evaluated once with the sum, axis 0's variables v0 giving the supply's: dPNODE,
 * or with the accumulator on the node its (shared) DELVOL. The accumulator's
 * own DELVOL entries are each axis's oil (eq. 16 per axis). */
static void supply_rhs(const hyd_axes *ax, double tot, const hyd_sys_node *v0, double qsup,
                       double *dydt)
{
    const hyd_model *m0 = &ax->ax[0];
    const hyd_params *p = &m0->p;
    double qacc;
    int at;
    if (p->supply_kind != HYD_SUPPLY_PUMP) return;
    at = hyd_model_state_at(m0, HYD_PNODE);
    {
        const double pd = hyd_node_dpdt(p, v0->qpump, v0->qrelief, qsup, v0->pacc,
                                        m0->d.vln20 + tot, &qacc);
        if (at >= 0) dydt[at] = pd;
    }
    if (!ax->delvol_own) dydt[HYD_DELVOL] = qacc;
}

/* What the node's continuity takes from axis 0's evaluation. */
static void node_of(const hyd_vars *v, hyd_sys_node *n)
{
    n->qpump = v->qpump;
    n->qrelief = v->qrelief;
    n->pacc = v->pacc;
}

/* Derivatives (dydt) and/or switching functions (g) of all axes. */
static int axes_eval(const hyd_axes *ax, const hyd_mode *mode, const double *y,
                     const double *u, double *dydt, double *g)
{
    const hyd_model *m0 = &ax->ax[0];
    const double tot = delvol_total(ax, y);
    double s[HYD_NSTATE], f[HYD_NSTATE], qsup = 0.0;
    hyd_vars v;
    hyd_sys_node v0 = { 0.0, 0.0, 0.0 };   /* axis 0's, below */
    int k, i, st;
    for (k = 0; k < ax->n; k++) {
        const hyd_model *mk = &ax->ax[k];
        /* axis 0's block is its view when its DELVOL is the supply's (one axis,
         * or the node's gas): evaluated in place, as a one-axis system */
        const int in_place = k == 0 && (ax->n == 1 || !ax->delvol_own);
        const double *sk = in_place ? y : s;
        if (!in_place) gather(ax, k, y, tot, s);
        hyd_model_eval(mk, &mode[k], sk, u[k], &v);
        qsup += v.qsup;
        if (k == 0) node_of(&v, &v0);
        if (in_place && dydt) {
            hyd_model_rhs_from(mk, &mode[k], sk, &v, dydt);
        } else if (dydt) {   /* axis k's own entries (axis 0's block holds the shared ones) */
            hyd_model_rhs_from(mk, &mode[k], sk, &v, f);
            for (i = 0; i < mk->nstate; i++)
                if (k == 0 || ax->map[k][i] >= ax->at[k]) dydt[ax->map[k][i]] = f[i];
        }
        if (g) {
            double *gk = g + k * HYD_NROOT;
            hyd_model_roots_from(mk, &mode[k], sk, &v, gk);
            /* the supply's roots are axis 0's */
            if (k > 0) gk[HYD_ROOT_RELIEF] = gk[HYD_ROOT_COMP_LO] = gk[HYD_ROOT_COMP_HI] = 1.0;
        }
    }
    st = hyd_supply_defined(&m0->p, &m0->d, tot) ? HYD_RHS_OK : HYD_RHS_NO_GAS;
    if (dydt) {
        supply_rhs(ax, tot, &v0, qsup, dydt);
        if (st != HYD_RHS_OK)   /* as hyd_model_rhs: the NaN for callers that read dydt */
            for (k = 0; k < ax->n; k++) dydt[ax->map[k][HYD_DELVOL]] = NAN;
    }
    return st;
}

void hyd_sys_base_eval(const hyd_model *m, const hyd_mode *mode, const double *y,
                       const double *u, hyd_sys_base *b)
{
    const hyd_axes *ax = m->axes;
    double s[HYD_NSTATE];
    hyd_vars v;
    int k;
    b->tot = delvol_total(ax, y);
    for (k = 0; k < ax->n; k++) {
        gather(ax, k, y, b->tot, s);
        hyd_model_eval(&ax->ax[k], &mode[k], s, u[k], &v);
        b->qsup[k] = v.qsup;
        if (k == 0) node_of(&v, &b->v0);
    }
}

int hyd_sys_rhs_axis(const hyd_model *m, const hyd_mode *mode, const double *y,
                     const double *u, int k, const hyd_sys_base *b, const double *f0,
                     double *dydt)
{
    const hyd_axes *ax = m->axes;
    const hyd_model *mk = &ax->ax[k];
    double s[HYD_NSTATE], f[HYD_NSTATE], qsup = 0.0;
    hyd_vars v;
    int i, j;
    memcpy(dydt, f0, sizeof(double) * (size_t)ax->at[ax->n]);
    gather(ax, k, y, b->tot, s);
    hyd_model_eval(mk, &mode[k], s, u[k], &v);
    hyd_model_rhs_from(mk, &mode[k], s, &v, f);
    for (i = 0; i < mk->nstate; i++)   /* as axes_eval writes them */
        if (k == 0 || ax->map[k][i] >= ax->at[k]) dydt[ax->map[k][i]] = f[i];
    for (j = 0; j < ax->n; j++) qsup += j == k ? v.qsup : b->qsup[j];   /* axes_eval's order */
    supply_rhs(ax, b->tot, &b->v0, qsup, dydt);
    return hyd_supply_defined(&ax->ax[0].p, &ax->ax[0].d, b->tot) ? HYD_RHS_OK : HYD_RHS_NO_GAS;
}

void hyd_sys_initial(const hyd_model *m, const double *u, double *y, hyd_mode *mode)
{
    const hyd_axes *ax = m->axes;
    double s[HYD_NSTATE];
    int k;
    if (!ax) {
        hyd_model_initial(m, u[0], y, mode);
        return;
    }
    /* each axis's INITIAL balances its own load; the supply starts as axis 0
     * has it (no oil drawn yet: every DELVOL 0) */
    for (k = 0; k < ax->n; k++) {
        memset(s, 0, sizeof s);
        hyd_model_initial(&ax->ax[k], u[k], s, &mode[k]);
        scatter(ax, k, s, y);
        y[ax->map[k][HYD_DELVOL]] = 0.0;
    }
    sync_modes(ax, mode);
}

int hyd_axes_eval(const hyd_model *m, const hyd_mode *mode, const double *y,
                  const double *u, double *dydt, double *g)
{
    const hyd_model *m0 = hyd_sys_one_axis(m);
    if (m0) {   /* the same bits, without the bookkeeping */
        if (dydt && g) return hyd_model_rhs_roots(m0, mode, y, u[0], dydt, g);
        if (dydt) return hyd_model_rhs(m0, mode, y, u[0], dydt);
        return hyd_model_roots(m0, mode, y, u[0], g);
    }
    return axes_eval(m->axes, mode, y, u, dydt, g);
}

const hyd_model *hyd_sys_one_axis(const hyd_model *m)
{
    const hyd_model *m0 = m->axes ? &m->axes->ax[0] : NULL;
    return m0 && m->axes->n == 1 && m0->p.supply_kind != HYD_SUPPLY_PUMP ? m0 : NULL;
}

void hyd_sys_root_dirs(const hyd_model *m, const hyd_mode *mode, int *dir)
{
    int k;
    if (!m->axes) {
        hyd_model_root_dirs(m, mode, dir);
        return;
    }
    for (k = 0; k < m->axes->n; k++)
        hyd_model_root_dirs(&m->axes->ax[k], &mode[k], dir + k * HYD_NROOT);
}

/* Event (dir != NULL) or refresh of every axis, axis 0 first (it decides the
 * supply's modes, which the others then take). */
static int axes_update(const hyd_axes *ax, hyd_mode *mode, double *y, const double *u,
                       const int *dir)
{
    double s[HYD_NSTATE];
    const double tot = delvol_total(ax, y);
    int k, changes = 0;
    for (k = 0; k < ax->n; k++) {
        if (k == 1) sync_modes(ax, mode);
        gather(ax, k, y, tot, s);
        changes += dir ? hyd_model_event(&ax->ax[k], &mode[k], s, u[k], dir + k * HYD_NROOT)
                       : hyd_model_refresh(&ax->ax[k], &mode[k], s, u[k]);
        scatter(ax, k, s, y);
    }
    sync_modes(ax, mode);
    return changes;
}

int hyd_sys_event(const hyd_model *m, hyd_mode *mode, double *y, const double *u,
                  const int *dir)
{
    if (!m->axes) return hyd_model_event(m, mode, y, u[0], dir);
    return axes_update(m->axes, mode, y, u, dir);
}

int hyd_sys_refresh(const hyd_model *m, hyd_mode *mode, double *y, const double *u)
{
    if (!m->axes) return hyd_model_refresh(m, mode, y, u[0]);
    return axes_update(m->axes, mode, y, u, NULL);
}

int hyd_sys_event_axis(const hyd_model *m, hyd_mode *mode, double *y, const double *u, int k,
                       const int *dir)
{
    const hyd_axes *ax = m->axes;
    double s[HYD_NSTATE];
    int changes;
    if (!ax) return hyd_model_event(m, mode, y, u[0], dir);
    sync_modes(ax, mode);   /* axis k sees the supply's modes as axis 0 has them */
    gather(ax, k, y, delvol_total(ax, y), s);
    changes = hyd_model_event(&ax->ax[k], &mode[k], s, u[k], dir + k * HYD_NROOT);
    scatter(ax, k, s, y);
    sync_modes(ax, mode);
    return changes;
}

void hyd_sys_outputs(const hyd_model *m, const hyd_mode *mode, double t, const double *y,
                     const double *u, double *row)
{
    const hyd_axes *ax = m->axes;
    double s[HYD_NSTATE];
    int k, c;
    if (!ax) {
        hyd_model_outputs(m, mode, t, y, u[0], row);
        return;
    }
    const double tot = delvol_total(ax, y);
    for (k = 0; k < ax->n; k++) {
        double *blk = row + (1 + k) * HYD_NCOL;
        gather(ax, k, y, tot, s);
        hyd_model_outputs(&ax->ax[k], &mode[k], t, s, u[k], blk);
        blk[HYD_COL_DELVOL] = y[ax->map[k][HYD_DELVOL]];   /* its own oil (or the shared) */
    }
    /* the shared block: the supply's columns (axis 0 computed them from the
     * shared states) and the totals of the axes' flows; the rest 0 */
    memset(row, 0, sizeof(double) * HYD_NCOL);
    /* the table says which (hyd_model_init_axes listed them: walking the table
     * cost each row of a one-axis set as much as its axis's outputs) */
    for (c = 0; c < ax->nsupcol; c++) row[ax->supcol[c]] = row[HYD_NCOL + ax->supcol[c]];
    for (c = 0; c < ax->ntotcol; c++) {
        double sum = 0.0;
        for (k = 0; k < ax->n; k++) sum += row[(1 + k) * HYD_NCOL + ax->totcol[c]];
        row[ax->totcol[c]] = sum;
    }
    row[HYD_COL_DELVOL] = tot;   /* the gas's oil: the axes' sum, or the node's state */
}

int hyd_sys_trim(const hyd_model *m, const double *x, const double *u, const int *dir,
                 double *y, hyd_mode *mode, char *err, int nerr)
{
    const hyd_axes *ax = m->axes;
    double s[HYD_NSTATE];
    char e[400];
    int k;
    if (!ax) return hyd_model_trim(m, x[0], u[0], dir[0], y, mode, err, nerr);
    /* each axis at rest on its own; the supply as axis 0's trim has it (the
     * shared sections are equal, so every axis finds the same) */
    for (k = 0; k < ax->n; k++) {
        memset(s, 0, sizeof s);
        if (hyd_model_trim(&ax->ax[k], x[k], u[k], dir[k], s, &mode[k], e, sizeof e) != 0) {
            snprintf(err, (size_t)nerr, "axes.%s: %s", ax->name[k], e);
            return -1;
        }
        scatter(ax, k, s, y);
        if (ax->delvol_own) y[ax->map[k][HYD_DELVOL]] = 0.0;
    }
    sync_modes(ax, mode);
    return 0;
}
