/* suggest.h: "did you mean" for misspelt names (option keys, parameter paths):
 * one edit distance for the C option checker (l_options.c) and, through
 * core.suggest, for Lua's (lua/hyd/options.lua, params.suggest). Plain C. */
#ifndef HYD_SUGGEST_H
#define HYD_SUGGEST_H

#include <stddef.h>

/* Names longer than this get no suggestion (a key that long is no typo). */
#define HYD_SUGGEST_MAXLEN 64

/* Damerau-Levenshtein distance in its optimal-string-alignment form: insertions,
 * deletions, substitutions and transpositions of adjacent bytes each cost 1.
 * For strings up to HYD_SUGGEST_MAXLEN bytes; longer ones give (size_t)-1. */
size_t hyd_edit_distance(const char *a, const char *b);

/* The candidate nearest to name (the first of equals), if it is near enough:
 * distance <= max(1, len/4) and < len, len = strlen(name); else NULL. */
const char *hyd_suggest(const char *name, const char *const *cands, size_t n);

#endif
