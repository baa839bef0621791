/* test_check.c: exercises check.h itself, so a broken kit shows up as a failing
 * test rather than as silently passing ones. */
#include <math.h>
#include "check.h"

int main(void)
{
  int before, nfail;

  CHECK(1 + 1 == 2);
  CHECK_NEAR(1.0, 1.0 + 1e-12, 1e-9);
  CHECK_REL(1000.0, 1000.5, 1e-3);
  CHECK_INT(42, 6 * 7);
  CHECK_STR("hyd", "hyd");

  /* Failing checks must be counted as failures and return 0; run them, then
   * take them back out of the tally so this test still passes. */
  before = check_failed_;
  fprintf(stderr, "(the next 5 failure lines are expected)\n");
  CHECK(!CHECK(0));
  CHECK(!CHECK_NEAR(1.0, 1.1, 1e-3));
  CHECK(!CHECK_NEAR(0.0, NAN, 1.0));
  CHECK(!CHECK_INT(1, 2));
  CHECK(!CHECK_STR("a", NULL));
  nfail = check_failed_ - before;
  check_failed_ = before;
  CHECK_INT(5, nfail);

  return check_summary();
}
