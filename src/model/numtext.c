/* numtext.c: shortest round-trip formatting of doubles (see numtext.h): the
 * digits from Dragonbox (numtext_digits.cc), placed here as %g would
 * place them. Before, the first of %.15g, %.16g, %.17g that strtod read back:
 * two or three snprintf and strtod calls per number, most of write_csv's time. */
#include <math.h>
#include <string.h>

#include "numtext.h"
#include "numtext_digits.h"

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

/* digits[0..n-1] as %.*g prints them with prec = max(15, n), the precision the
 * old %.15g/%.16g/%.17g search settled on, so texts that were already shortest
 * stay as they were: exponent form when the exponent x < -4 or x >= prec, the
 * exponent with at least two digits. */
static int place(char *buf, int len, const char *d, int n, int point)
{
    const int x = point - 1, prec = n > 15 ? n : 15;
    int i;
    if (x < -4 || x >= prec) {
        int ax = x < 0 ? -x : x;
        buf[len++] = d[0];
        if (n > 1) {
            buf[len++] = '.';
            memcpy(buf + len, d + 1, (size_t)(n - 1));
            len += n - 1;
        }
        buf[len++] = 'e';
        buf[len++] = x < 0 ? '-' : '+';
        if (ax >= 100) buf[len++] = (char)('0' + ax / 100);
        buf[len++] = (char)('0' + ax / 10 % 10);
        buf[len++] = (char)('0' + ax % 10);
    } else if (x < 0) {                       /* 0.000ddd */
        buf[len++] = '0';
        buf[len++] = '.';
        for (i = 0; i < -point; i++) buf[len++] = '0';
        memcpy(buf + len, d, (size_t)n);
        len += n;
    } else {                                  /* ddd[000][.ddd] */
        for (i = 0; i < point; i++) buf[len++] = i < n ? d[i] : '0';
        if (n > point) {
            buf[len++] = '.';
            memcpy(buf + len, d + point, (size_t)(n - point));
            len += n - point;
        }
    }
    buf[len] = '\0';
    return len;
}

int hyd_numtext(char buf[HYD_NUMTEXT_SIZE], double v)
{
    char d[HYD_DIGITS_SIZE];
    int n, point;
    if (isnan(v)) return (int)strlen(strcpy(buf, "nan"));
    if (isinf(v)) return (int)strlen(strcpy(buf, v > 0 ? "inf" : "-inf"));
    if (fabs(v) < 1e15 && v == (double)(long long)v) return integral_text(buf, v);
    /* the shortest digits that read back as v (Dragonbox) */
    n = hyd_numtext_digits(fabs(v), d, &point);
    if (signbit(v)) {
        buf[0] = '-';
        return place(buf, 1, d, n, point);
    }
    return place(buf, 0, d, n, point);
}
