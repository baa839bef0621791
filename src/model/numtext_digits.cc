// numtext_digits.cc: hyd_numtext_digits (numtext_digits.h) on
// double_conversion::DoubleToStringConverter::DoubleToAscii in SHORTEST mode.
// Built without exceptions or RTTI; the library is linked statically, so no
// process maps libstdc++ for it (see CMakeLists.txt).
#include "numtext_digits.h"

#include <double-conversion/double-to-string.h>

extern "C" int hyd_numtext_digits(double v, char digits[HYD_DIGITS_SIZE], int *point)
{
    using double_conversion::DoubleToStringConverter;
    bool negative = false;
    int n = 0;
    DoubleToStringConverter::DoubleToAscii(v, DoubleToStringConverter::SHORTEST, 0, digits,
                                           HYD_DIGITS_SIZE, &negative, &n, point);
    return n;
}
