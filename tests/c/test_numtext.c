/* test_numtext.c: the one number formatter (src/model/numtext.c, digits from
 * Dragonbox): the shortest decimal that reads back exactly, laid out as %g, for
 * known values and for random doubles of every magnitude (each reads back, one
 * digit fewer would not, and its digits are the correctly rounded ones of that
 * length, %.*e's: the nearest of the shortest, ties to even, as
 * libdouble-conversion's were, so CSVs kept their bytes when the library
 * changed); against the formatter before both (the first of %.15g..%.17g that
 * reads back): never longer, the same text whenever that one was already
 * shortest. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "model/numtext.h"

/* The significant digits of a %g or %e string, leading zeros and the exponent
 * left out, into out (at most 17 + NUL); returns how many. */
static int digit_string(const char *s, char *out)
{
  int n = 0, lead = 1;
  for (; *s && *s != 'e'; s++) {
    if (*s < '0' || *s > '9') continue;
    if (lead && *s == '0') continue;
    lead = 0;
    if (n < 17) out[n] = *s;
    n++;
  }
  out[n < 17 ? n : 17] = '\0';
  return n;
}

/* The formatter before the shortest digits, for comparison. */
static int old_text(char *buf, size_t size, double v)
{
  int prec;
  for (prec = 15; prec < 17; prec++) {
    int n = snprintf(buf, size, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) return n;
  }
  return snprintf(buf, size, "%.17g", v);
}

/* Random doubles near v's magnitude: the new text against the old one. */
static void compare_old(void)
{
  unsigned long long x = 0x853c49e6748fea9bULL;
  int i, longer = 0, changed_shortest = 0, shorter = 0;
  for (i = 0; i < 300000; i++) {
    char a[HYD_NUMTEXT_SIZE], b[400];
    double v;
    x ^= x << 13; x ^= x >> 7; x ^= x << 17;
    /* a mantissa of full precision, exponents -30..30 (where runs live), some
     * with short decimal forms (k / 1000) */
    v = (double)(x >> 11) / 9007199254740992.0 * pow(10.0, (double)((int)(x % 61) - 30));
    if (i % 4 == 0) v = (double)((long long)(x % 2000001) - 1000000) / 1000.0;
    if (i % 2) v = -v;
    hyd_numtext(a, v);
    old_text(b, sizeof b, v);
    if (strlen(a) > strlen(b)) longer++;
    else if (strlen(a) < strlen(b)) shorter++;
    else if (strcmp(a, b) != 0) changed_shortest++;
  }
  CHECK_INT(0, longer);
  CHECK_INT(0, changed_shortest);
  /* 16 digits where %.16g's correctly rounded ones did not read back, but others
   * do: a few in ten thousand */
  CHECK(shorter < 300000 / 100);
  fprintf(stderr, "  against %%.15g..%%.17g: %d of 300000 shorter, none longer or changed\n",
          shorter);
}

int main(void)
{
  char buf[HYD_NUMTEXT_SIZE];
  int i, bad_trip = 0, not_shortest = 0, not_nearest = 0;
  unsigned long long x = 0x9e3779b97f4a7c15ULL;

  CHECK_INT(3, hyd_numtext(buf, 0.3));
  CHECK_STR("0.3", buf);
  hyd_numtext(buf, 0.1 + 0.2);
  CHECK_STR("0.30000000000000004", buf);
  hyd_numtext(buf, 2.0);
  CHECK_STR("2", buf);
  hyd_numtext(buf, -0.0);
  CHECK_STR("-0", buf);
  hyd_numtext(buf, 1.0 / 3.0);
  CHECK_STR("0.3333333333333333", buf);   /* 16 digits suffice */
  hyd_numtext(buf, 1e300);
  CHECK_STR("1e+300", buf);
  hyd_numtext(buf, NAN);
  CHECK_STR("nan", buf);
  hyd_numtext(buf, -NAN);
  CHECK_STR("nan", buf);                  /* glibc's %g would say -nan */
  hyd_numtext(buf, INFINITY);
  CHECK_STR("inf", buf);
  hyd_numtext(buf, -INFINITY);
  CHECK_STR("-inf", buf);
  hyd_numtext(buf, 5e-324);
  CHECK(strtod(buf, NULL) == 5e-324);
  hyd_numtext(buf, -1.7976931348623157e308);
  CHECK_STR("-1.7976931348623157e+308", buf);

  /* Random bit patterns (finite ones), and k / 1000 and k * 2^-20 (short
   * decimals, exact binary fractions with ties): every text reads back; when it
   * has more than 15 digits, the %g one digit shorter does not; its digits are
   * %.*e's correctly rounded ones. */
  for (i = 0; i < 400000; i++) {
    double v;
    char shorter[400], mine[18], nearest[18];   /* 400: what gcc assumes %.*g may take */
    int d;
    x ^= x << 13; x ^= x >> 7; x ^= x << 17;
    memcpy(&v, &x, sizeof v);
    if (i % 4 == 1) v = (double)(long long)(x % 20000001) / 1000.0;
    if (i % 4 == 2) v = ldexp((double)(long long)(x % 2000000001), -20);
    if (!isfinite(v) || v == 0) continue;
    hyd_numtext(buf, v);
    if (strtod(buf, NULL) != v) bad_trip++;
    d = digit_string(buf, mine);
    if (d > 15) {
      snprintf(shorter, sizeof shorter, "%.*g", d - 1, v);
      if (strtod(shorter, NULL) == v) not_shortest++;
    }
    snprintf(shorter, sizeof shorter, "%.*e", d - 1, v);
    digit_string(shorter, nearest);
    if (strcmp(mine, nearest) != 0) not_nearest++;
  }
  CHECK_INT(0, bad_trip);
  CHECK_INT(0, not_shortest);
  CHECK_INT(0, not_nearest);
  compare_old();
  /* the layouts of %g: exponent below 1e-4 and from 1e15 (1e16, 1e17 for 16, 17
   * digits), two exponent digits at least */
  hyd_numtext(buf, 1.5e-5);
  CHECK_STR("1.5e-05", buf);
  hyd_numtext(buf, 0.00015);
  CHECK_STR("0.00015", buf);
  hyd_numtext(buf, -2.5e15);
  CHECK_STR("-2.5e+15", buf);
  hyd_numtext(buf, 1234567890123456.8);   /* 17 digits: fixed up to 1e17 */
  CHECK_STR("1234567890123456.8", buf);
  hyd_numtext(buf, 4503599627370497.0);
  CHECK_STR("4503599627370497", buf);
  hyd_numtext(buf, 123.456);
  CHECK_STR("123.456", buf);
  hyd_numtext(buf, 2.2250738585072014e-308);
  CHECK_STR("2.2250738585072014e-308", buf);
  hyd_numtext(buf, 5e-324);
  CHECK_STR("5e-324", buf);   /* %.15g said 4.94065645841247e-324 */

  /* The integral fast path prints what %.15g prints, up to the edge at 1e15. */
  {
    static const double ints[] = { 0, 1, -1, 7, 10, -10, 123456789, 999999999999999.0,
      -999999999999999.0, 1e15, -1e15, 1e15 + 2, 4503599627370496.0, 1e14, 0.5, -2.5 };
    char ref[HYD_NUMTEXT_SIZE];
    int mismatches = 0;
    for (i = 0; i < (int)(sizeof ints / sizeof ints[0]); i++) {
      hyd_numtext(buf, ints[i]);
      snprintf(ref, sizeof ref, "%.15g", ints[i]);
      if (strtod(ref, NULL) == ints[i] && strcmp(ref, buf) != 0) mismatches++;
    }
    for (i = -100000; i <= 100000; i++) {
      double v = (double)i * 7919.0;
      hyd_numtext(buf, v);
      snprintf(ref, sizeof ref, "%.15g", v);
      if (strcmp(ref, buf) != 0) mismatches++;
    }
    CHECK_INT(0, mismatches);
  }
  return check_summary();
}
