/* numtext.h: the one number formatter: a double as the shortest decimal that
 * reads back exactly, for every CSV (runs, studies, Bode tables), plot data,
 * signal printing and messages. A C99 interface: the bottom layer, callable by
 * all (the digits come from a small C++ unit, numtext_digits.cc). */
#ifndef HYD_NUMTEXT_H
#define HYD_NUMTEXT_H

#define HYD_NUMTEXT_SIZE 32   /* enough for any %.17g, NUL included (at most 24) */

/* Writes v into buf as the shortest decimal that strtod reads back as v, laid
 * out as %.15g would lay it out (%.16g, %.17g when 16 or 17 digits are needed):
 * 0.3 -> "0.3", 0.1 + 0.2 -> "0.30000000000000004", 2 -> "2", 1e300 -> "1e+300";
 * NaN as "nan", infinities as "inf" and "-inf" (what strtod and Lua's tonumber
 * read). Returns the length. */
int hyd_numtext(char buf[HYD_NUMTEXT_SIZE], double v);

#endif
