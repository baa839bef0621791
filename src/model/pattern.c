/* pattern.c: the Jacobian's structure (pattern.h), from the state layout. It is
 * the union of cliques, sets of states that all may depend on each other:
 * - the hub: every state that is not a segmented line's (the valve, piston,
 *   chambers, accumulator, pump: a few, coupled through the valve's flows and
 *   the force balance whatever the mode) with each line's two ends, its first
 *   flow q1 (it leaves the far end: accumulator, tank, chamber, whose pressure
 *   it sees) and its port pressure pN (the valve's flows see every port);
 * - along a line (line.c), segment j's flow with the pressures either side of it,
 *   {p(j-1), qj, pj}: dqj/dt sees the pressure drop across it, dpj/dt the flows in
 *   and out of its node.
 * A mode only removes dependencies (a held state's derivative is 0, a valve in
 * its deadband passes nothing), so the union over modes is this one. */
#include "pattern.h"

#include <string.h>

static void clique(unsigned char *dep, int n, const int *s, int k)
{
    int a, b;
    for (a = 0; a < k; a++)
        for (b = 0; b < k; b++) dep[(size_t)s[b] * n + s[a]] = 1;
}

void hyd_model_pattern(const hyd_model *m, unsigned char *dep)
{
    const int n = hyd_model_nstate(m);
    int hub[HYD_LINE0 + 2 * HYD_NLINE], nh = 0, i, l, j;
    memset(dep, 0, (size_t)n * n);
    for (i = 0; i < n; i++) {
        const int k = hyd_model_state_of(m, i);
        if (k >= 0 && k < HYD_LINE0) hub[nh++] = i;
    }
    for (l = 0; l < HYD_NLINE; l++) {
        const int at = m->line_at[l], nseg = m->line[l].n;
        if (at < 0) continue;
        hub[nh++] = at + 1;                      /* q1 */
        if (nseg > 1) hub[nh++] = at + 2 * nseg - 2;   /* pN (N = 1: p1, with q1) */
        else hub[nh++] = at;
        for (j = 0; j < nseg; j++) {   /* {p(j-1), qj, pj}; segment 1's p0 is the hub's */
            const int s[3] = { at + 2 * j + 1, at + 2 * j, at + 2 * j - 2 };
            clique(dep, n, s, j > 0 ? 3 : 2);
        }
    }
    clique(dep, n, hub, nh);
}
