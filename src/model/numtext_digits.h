/* numtext_digits.h: the shortest decimal digits of a double (the nearest of
 * them to it), from Debian's header-only Dragonbox, behind a C function for
 * numtext.c. The one C++ unit of the core (numtext_digits.cc). */
#ifndef HYD_NUMTEXT_DIGITS_H
#define HYD_NUMTEXT_DIGITS_H

#ifdef __cplusplus
extern "C" {
#endif

#define HYD_DIGITS_SIZE 18   /* 17 digits at most, NUL included */

/* For a finite v > 0: writes the shortest digit string d1 d2 ... dn (n <= 17, no
 * trailing zeros) with v == 0.d1d2...dn x 10^point when read back, and
 * returns n. Does not throw (compiled without exceptions). */
int hyd_numtext_digits(double v, char digits[HYD_DIGITS_SIZE], int *point);

#ifdef __cplusplus
}
#endif

#endif
