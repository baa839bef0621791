/* numtext.c: shortest round-trip formatting of doubles (see numtext.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"

/* An integral |v| < 1e15 as %.15g prints it (plain digits, "-0" for -0.0), without
 * snprintf and strtod: such values (zeros, flags, counts) are about 40 % of a
 * run's CSV, and this is the formatter's hot path. */
static int integral_text(char *buf, double v)
{
    char tmp[24];
    int n = 0, len = 0;
    long long k = (long long)v;
    unsigned long long u = k < 0 ? (unsigned long long)-k : (unsigned long long)k;
    if (signbit(v)) buf[len++] = '-';
    do {
        tmp[n++] = (char)('0' + (int)(u % 10));
        u /= 10;
    } while (u);
    while (n) buf[len++] = tmp[--n];
    buf[len] = '\0';
    return len;
}

int hyd_numtext(char buf[HYD_NUMTEXT_SIZE], double v)
{
    int prec;
    if (isnan(v)) return (int)strlen(strcpy(buf, "nan"));
    if (isinf(v)) return (int)strlen(strcpy(buf, v > 0 ? "inf" : "-inf"));
    if (fabs(v) < 1e15 && v == (double)(long long)v) return integral_text(buf, v);
    /* 17 significant digits always read back (DBL_DECIMAL_DIG); fewer often do. */
    for (prec = 15; prec < 17; prec++) {
        int n = snprintf(buf, HYD_NUMTEXT_SIZE, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return n;
    }
    return snprintf(buf, HYD_NUMTEXT_SIZE, "%.17g", v);
}
