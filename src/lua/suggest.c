/* suggest.c: the edit distance behind every "did you mean" (see suggest.h). */
#include <string.h>

#include "suggest.h"

size_t hyd_edit_distance(const char *a, const char *b)
{
    /* Three rows of the dynamic-programming table: i-2, i-1, i. */
    size_t row[3][HYD_SUGGEST_MAXLEN + 1];
    size_t na = strlen(a), nb = strlen(b), i, j;
    if (na > HYD_SUGGEST_MAXLEN || nb > HYD_SUGGEST_MAXLEN) return (size_t)-1;
    for (j = 0; j <= nb; j++) row[0][j] = j;
    for (i = 1; i <= na; i++) {
        size_t *cur = row[i % 3], *prev = row[(i - 1) % 3], *prev2 = row[(i + 1) % 3];
        cur[0] = i;
        for (j = 1; j <= nb; j++) {
            size_t cost = a[i - 1] != b[j - 1], d = prev[j - 1] + cost;
            if (prev[j] + 1 < d) d = prev[j] + 1;
            if (cur[j - 1] + 1 < d) d = cur[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]
                && prev2[j - 2] + 1 < d)
                d = prev2[j - 2] + 1;   /* "outptu" -> "output": one transposition */
            cur[j] = d;
        }
    }
    return row[na % 3][nb];
}

const char *hyd_suggest(const char *name, const char *const *cands, size_t n)
{
    /* A guess only within a small distance: one edit up to 7 letters, then one per
     * 4 letters, so "force" does not become "bore" (2 edits of 5 letters). */
    size_t len = strlen(name), limit = len / 4 > 1 ? len / 4 : 1, best_d = (size_t)-1, i;
    const char *best = NULL;
    if (limit >= len) limit = len ? len - 1 : 0;   /* something of the name must stay */
    for (i = 0; i < n; i++) {
        size_t d = hyd_edit_distance(name, cands[i]);
        if (d < best_d) {
            best_d = d;
            best = cands[i];
        }
    }
    return best && best_d <= limit && len > 0 ? best : NULL;
}
