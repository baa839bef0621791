// numtext_digits.cc: hyd_numtext_digits (numtext_digits.h) on Dragonbox
// (jkj::dragonbox::to_decimal, Debian's header-only libdragonbox-dev): the
// shortest significand and exponent that read back as v, and of those the
// nearest to v, as libdouble-conversion's SHORTEST mode gave them before (the
// same digits: tests/c/test_numtext.c), in about half its time. Built without
// exceptions or RTTI: no C++ runtime is linked, so no process maps libstdc++.
#include "numtext_digits.h"

#include <cstdint>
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
    char tmp[24], *e = tmp + sizeof tmp;
    int n;
    // from the last digit back: 8 at a time (two halves of 4, each two pairs: three
    // independent divisions), then two by two
    while (s >= 100000000) {
        std::uint32_t lo = static_cast<std::uint32_t>(s % 100000000);
        std::uint32_t a = lo / 10000, b = lo % 10000;
        s /= 100000000;
        e -= 8;
        std::memcpy(e, pairs + 2 * (a / 100), 2);
        std::memcpy(e + 2, pairs + 2 * (a % 100), 2);
        std::memcpy(e + 4, pairs + 2 * (b / 100), 2);
        std::memcpy(e + 6, pairs + 2 * (b % 100), 2);
    }
    std::uint32_t h = static_cast<std::uint32_t>(s);
    while (h >= 100) {
        e -= 2;
        std::memcpy(e, pairs + 2 * (h % 100), 2);
        h /= 100;
    }
    if (h >= 10) {
        e -= 2;
        std::memcpy(e, pairs + 2 * h, 2);
    } else {
        *--e = static_cast<char>('0' + h);
    }
    n = static_cast<int>(tmp + sizeof tmp - e);
    std::memcpy(digits, e, static_cast<std::size_t>(n));
    digits[n] = '\0';
    *point = d.exponent + n;
    return n;
}
