// numtext_digits.cc: hyd_numtext_digits (numtext_digits.h) on
// double_conversion::DoubleToStringConverter::DoubleToAscii in SHORTEST mode.
// Built without exceptions or RTTI; the library is linked statically, so no
// process maps libstdc++ for it (see CMakeLists.txt).
#include "numtext_digits.h"

#include <double-conversion/double-to-string.h>

#include <pthread.h>

// The Itanium C++ ABI's guard of a function-local static, which
// double-to-string.o calls: ours, so that libsupc++'s (which throws, and so
// brings the exception runtime and its emergency pool) is not linked. The first
// byte of the guard is 1 once the object is built; a recursive mutex, because
// one static's constructor may reach another's guard. Hidden: never seen outside.
namespace {
pthread_mutex_t guard_mutex = PTHREAD_RECURSIVE_MUTEX_INITIALIZER_NP;
}

extern "C" {
__attribute__((visibility("hidden"))) int __cxa_guard_acquire(unsigned long long *g)
{
    if (__atomic_load_n(reinterpret_cast<unsigned char *>(g), __ATOMIC_ACQUIRE)) return 0;
    pthread_mutex_lock(&guard_mutex);
    if (*reinterpret_cast<unsigned char *>(g)) {
        pthread_mutex_unlock(&guard_mutex);
        return 0;
    }
    return 1;   // the caller builds the object, then calls release (or abort)
}

__attribute__((visibility("hidden"))) void __cxa_guard_release(unsigned long long *g)
{
    __atomic_store_n(reinterpret_cast<unsigned char *>(g), 1, __ATOMIC_RELEASE);
    pthread_mutex_unlock(&guard_mutex);
}

__attribute__((visibility("hidden"))) void __cxa_guard_abort(unsigned long long *g)
{
    (void)g;
    pthread_mutex_unlock(&guard_mutex);
}
}

extern "C" int hyd_numtext_digits(double v, char digits[HYD_DIGITS_SIZE], int *point)
{
    using double_conversion::DoubleToStringConverter;
    bool negative = false;
    int n = 0;
    DoubleToStringConverter::DoubleToAscii(v, DoubleToStringConverter::SHORTEST, 0, digits,
                                           HYD_DIGITS_SIZE, &negative, &n, point);
    return n;
}
