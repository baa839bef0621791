/* check.h: the C unit tests' tiny assertion kit, header-only. Each check prints
 * a line on failure and counts; main ends with `return check_summary();`, which
 * prints "N passed, M failed" and returns non-zero if anything failed.
 * Argument order follows busted's assert.is.near: expected first. */
#ifndef HYD_CHECK_H
#define HYD_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed_, check_failed_;

static inline int check_report_(int ok, const char *file, int line, const char *what)
{
  if (ok) check_passed_++;
  else {
    check_failed_++;
    fprintf(stderr, "%s:%d: FAILED: %s\n", file, line, what);
  }
  return ok;
}

static inline int check_near_(double expected, double actual, double tol,
                              const char *file, int line, const char *what)
{
  double d = fabs(actual - expected);
  int ok = d <= tol;   /* false for NaN */
  if (!ok)
    fprintf(stderr, "%s:%d: expected %.17g, got %.17g (|diff| %.3g > tol %.3g)\n",
            file, line, expected, actual, d, tol);
  return check_report_(ok, file, line, what);
}

static inline int check_int_(long expected, long actual,
                             const char *file, int line, const char *what)
{
  if (expected != actual)
    fprintf(stderr, "%s:%d: expected %ld, got %ld\n", file, line, expected, actual);
  return check_report_(expected == actual, file, line, what);
}

static inline int check_str_(const char *expected, const char *actual,
                             const char *file, int line, const char *what)
{
  int ok = expected && actual && strcmp(expected, actual) == 0;
  if (!ok)
    fprintf(stderr, "%s:%d: expected \"%s\", got \"%s\"\n", file, line,
            expected ? expected : "(null)", actual ? actual : "(null)");
  return check_report_(ok, file, line, what);
}

/* Each evaluates to 1 on pass, 0 on failure, so a test may stop early:
 * if (!CHECK(p != NULL)) return check_summary(); */
#define CHECK(cond) check_report_(!!(cond), __FILE__, __LINE__, #cond)
#define CHECK_NEAR(expected, actual, tol) \
  check_near_((expected), (actual), (tol), __FILE__, __LINE__, \
              "CHECK_NEAR(" #expected ", " #actual ", " #tol ")")
/* Relative tolerance: |actual - expected| <= rtol * |expected|. */
#define CHECK_REL(expected, actual, rtol) \
  check_near_((expected), (actual), (rtol) * fabs(expected), __FILE__, __LINE__, \
              "CHECK_REL(" #expected ", " #actual ", " #rtol ")")
#define CHECK_INT(expected, actual) \
  check_int_((long)(expected), (long)(actual), __FILE__, __LINE__, \
             "CHECK_INT(" #expected ", " #actual ")")
#define CHECK_STR(expected, actual) \
  check_str_((expected), (actual), __FILE__, __LINE__, \
             "CHECK_STR(" #expected ", " #actual ")")

static inline int check_summary(void)
{
  printf("%d passed, %d failed\n", check_passed_, check_failed_);
  return check_failed_ ? 1 : 0;
}

#endif
