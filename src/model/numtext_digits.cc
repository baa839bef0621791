// numtext_digits.cc: hyd_numtext_digits (numtext_digits.h) on Dragonbox
// (jkj::dragonbox::to_decimal, Debian's header-only libdragonbox-dev): the
// shortest significand and exponent that read back as v, and of those the
// nearest to v, as libdouble-conversion's SHORTEST mode gave them before (the
// same digits: tests/c/test_numtext.c), in about half its time. Built without
// exceptions or RTTI: no C++ runtime is linked, so no process maps libstdc++.
#include "numtext_digits.h"

#include <cstring>

#include <dragonbox/dragonbox.h>

extern "C" int hyd_numtext_digits(double v, char digits[HYD_DIGITS_SIZE], int *point)
{
    // "00" .. "99": two digits per division
    static const char pairs[] =
        "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
        "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
        "8081828384858687888990919293949596979899";
    auto d = jkj::dragonbox::to_decimal(v, jkj::dragonbox::policy::sign::ignore);
    std::uint64_t s = d.significand;   // no trailing zeros (the default policy removes them)
    int n = 1;
    for (std::uint64_t t = s; t >= 10; t /= 10) n++;
    char *e = digits + n;
    *e = '\0';
    while (s >= 100) {
        unsigned q = static_cast<unsigned>(s % 100);
        s /= 100;
        e -= 2;
        std::memcpy(e, pairs + 2 * q, 2);
    }
    if (s >= 10) {
        e -= 2;
        std::memcpy(e, pairs + 2 * s, 2);
    } else {
        *--e = static_cast<char>('0' + s);
    }
    *point = d.exponent + n;
    return n;
}
