/* orifice.h: the metering edge's flow law, eqs. (11)-(12), shared by the
 * right-hand side (model.c) and the trim (trim.c). Plain C99 + libm. */
#ifndef HYD_ORIFICE_H
#define HYD_ORIFICE_H

#include <math.h>

/* Signed square-root orifice law, eqs. (11)-(12): sqrt(|dp|) with dp's sign. With
 * a laminar transition dp_t > 0 it becomes dp / (dp^2 + dp_t^2)^(1/4): linear in dp
 * for |dp| << dp_t, the square root law for |dp| >> dp_t, smooth everywhere. */
static inline double hyd_orifice(double dp, double dpt)
{
    if (dpt > 0) return dp / sqrt(sqrt(dp * dp + dpt * dpt));
    return dp >= 0 ? sqrt(dp) : -sqrt(-dp);
}

#endif
