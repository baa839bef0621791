/* pattern.c: the Jacobian's structure (pattern.h), from the state layout. It is
 * the union of cliques, sets of states that all may depend on each other:
 * - an axis's hub: every state of the axis that is not a segmented line's (the
 *   valve, piston, chambers, accumulator, pump: a few, coupled through the
 *   valve's flows and the force balance whatever the mode) with each of its
 *   lines' two ends, the first flow q1 (it leaves the far end: accumulator,
 *   tank, chamber, whose pressure it sees) and the port pressure pN (the valve's
 *   flows see every port);
 * - along a line (line.c), segment j's flow with the pressures either side of it,
 *   {p(j-1), qj, pj}: dqj/dt sees the pressure drop across it, dpj/dt the flows in
 *   and out of its node.
 * Several axes (axes.h): each axis's cliques in the system's vector (its shared
 * states, the pump's node, are every hub's), and where each axis has its own
 * DELVOL every hub's rows depend on all the DELVOLs (the accumulator's pressure
 * is that of their sum), and each DELVOL on its own axis's hub: not the other
 * hubs, so the axes' columns share colours. The Jacobian is block-arrowhead:
 * the axes meet only in the supply's few states.
 * A mode only removes dependencies (a held state's derivative is 0, a valve in
 * its deadband passes nothing), so the union over modes is this one. */
#include "pattern.h"
#include "axes.h"

#include <string.h>

static void clique(unsigned char *dep, int n, const int *s, int k)
{
    int a, b;
    for (a = 0; a < k; a++)
        for (b = 0; b < k; b++) dep[(size_t)s[b] * n + s[a]] = 1;
}

/* Axis ma's cliques, its entry i at the system's entry map[i] (n of them); its
 * hub's rows also depend on the columns extra[0..nextra). */
static void axis_pattern(const hyd_model *ma, const int *map, const int *extra, int nextra,
                         unsigned char *dep, int n)
{
    int hub[HYD_LINE0 + 2 * HYD_NLINE], nh = 0, i, l, j, e;
    for (i = 0; i < hyd_model_nstate(ma); i++) {
        const int k = hyd_model_state_of(ma, i);
        if (k >= 0 && k < HYD_LINE0) hub[nh++] = map[i];
    }
    for (l = 0; l < HYD_NLINE; l++) {
        const int at = ma->line_at[l], nseg = ma->line[l].n;
        if (at < 0) continue;
        hub[nh++] = map[at + 1];                    /* q1 */
        hub[nh++] = map[at + 2 * nseg - 2];         /* pN (N = 1: p1) */
        for (j = 0; j < nseg; j++) {   /* {p(j-1), qj, pj}; segment 1's p0 is the hub's */
            const int s[3] = { map[at + 2 * j + 1], map[at + 2 * j], j > 0 ? map[at + 2 * j - 2] : 0 };
            clique(dep, n, s, j > 0 ? 3 : 2);
        }
    }
    clique(dep, n, hub, nh);
    for (e = 0; e < nextra; e++)
        for (i = 0; i < nh; i++) dep[(size_t)extra[e] * n + hub[i]] = 1;
}

void hyd_model_pattern(const hyd_model *m, unsigned char *dep)
{
    const int n = hyd_sys_nstate(m), na = hyd_sys_naxes(m);
    int ident[HYD_NSTATE], delvol[HYD_AXES_MAX], nd = 0, i, a;
    memset(dep, 0, (size_t)n * n);
    if (!m->axes) {
        for (i = 0; i < n; i++) ident[i] = i;
        axis_pattern(m, ident, NULL, 0, dep, n);
        return;
    }
    if (m->axes->delvol_own)
        for (a = 0; a < na; a++) delvol[nd++] = hyd_sys_state_at(m, a, HYD_DELVOL);
    clique(dep, n, delvol, nd);
    for (a = 0; a < na; a++)
        axis_pattern(hyd_sys_axis(m, a), m->axes->map[a], delvol, nd, dep, n);
}
