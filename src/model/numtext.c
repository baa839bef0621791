/* numtext.c: shortest round-trip formatting of doubles (see numtext.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h"

int hyd_numtext(char buf[HYD_NUMTEXT_SIZE], double v)
{
    int prec;
    if (isnan(v)) return (int)strlen(strcpy(buf, "nan"));
    if (isinf(v)) return (int)strlen(strcpy(buf, v > 0 ? "inf" : "-inf"));
    /* 17 significant digits always read back (DBL_DECIMAL_DIG); fewer often do. */
    for (prec = 15; prec < 17; prec++) {
        int n = snprintf(buf, HYD_NUMTEXT_SIZE, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return n;
    }
    return snprintf(buf, HYD_NUMTEXT_SIZE, "%.17g", v);
}
