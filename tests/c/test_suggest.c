/* test_suggest.c: the edit distance behind every "did you mean" (src/lua/suggest.c):
 * Damerau-Levenshtein distances of known pairs, and which names are suggested. */
#include <string.h>

#include "check.h"
#include "lua/suggest.h"

int main(void)
{
  static const char *const run_opts[] = { "command", "t_end", "output_dt", "solver",
    "controller", "reference" };
  size_t n = sizeof run_opts / sizeof run_opts[0];
  char longer[HYD_SUGGEST_MAXLEN + 2];

  CHECK_INT(0, (long)hyd_edit_distance("", ""));
  CHECK_INT(3, (long)hyd_edit_distance("", "abc"));
  CHECK_INT(3, (long)hyd_edit_distance("kitten", "sitting"));
  CHECK_INT(1, (long)hyd_edit_distance("outputdt", "output_dt"));   /* insertion */
  CHECK_INT(1, (long)hyd_edit_distance("rtlo", "rtol"));            /* transposition */
  CHECK_INT(3, (long)hyd_edit_distance("ca", "abc"));               /* OSA: 2 in unrestricted DL */
  CHECK_INT(1, (long)hyd_edit_distance("bore", "bor"));             /* deletion */
  CHECK_INT(1, (long)hyd_edit_distance("tau", "tav"));              /* substitution */
  memset(longer, 'a', sizeof longer - 1);
  longer[sizeof longer - 1] = '\0';
  CHECK(hyd_edit_distance(longer, "a") == (size_t)-1);

  CHECK_STR("output_dt", hyd_suggest("outputdt", run_opts, n));
  CHECK_STR("output_dt", hyd_suggest("outptu_dt", run_opts, n));
  CHECK_STR("t_end", hyd_suggest("tend", run_opts, n));
  CHECK_STR("command", hyd_suggest("commands", run_opts, n));
  CHECK_STR("controller", hyd_suggest("controler", run_opts, n));
  CHECK(hyd_suggest("zzz", run_opts, n) == NULL);        /* nothing near: no guess */
  {
    static const char *const actuator[] = { "bore", "rod", "stroke", "mass" };
    CHECK(hyd_suggest("force", actuator, 4) == NULL);     /* 2 edits of 5: not close */
    CHECK_STR("bore", hyd_suggest("broe", actuator, 4));  /* one transposition */
  }
  CHECK(hyd_suggest("", run_opts, n) == NULL);
  CHECK(hyd_suggest("x", run_opts, 0) == NULL);
  {
    static const char *const two[] = { "dt", "h0" };
    CHECK(hyd_suggest("zq", two, 2) == NULL);            /* two of two letters changed */
    CHECK_STR("dt", hyd_suggest("td", two, 2));          /* one transposition */
  }
  return check_summary();
}
