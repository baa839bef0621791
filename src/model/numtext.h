/* numtext.h: the one number formatter: a double as the shortest decimal that
 * reads back exactly, for every CSV (runs, studies, Bode tables), plot data,
 * signal printing and messages. Plain C99: the bottom layer, callable by all. */
#ifndef HYD_NUMTEXT_H
#define HYD_NUMTEXT_H

#define HYD_NUMTEXT_SIZE 32   /* enough for any %.17g, NUL included */

/* Writes v into buf as the first of %.15g, %.16g, %.17g that strtod reads back
 * as v (0.3 -> "0.3", 0.1 + 0.2 -> "0.30000000000000004", 2 -> "2"); NaN as
 * "nan", infinities as "inf" and "-inf" (what strtod and Lua's tonumber read).
 * Returns the length. */
int hyd_numtext(char buf[HYD_NUMTEXT_SIZE], double v);

#endif
