/* prefault.c: hyd_prefault (prefault.h). A run's rows are one fresh allocation
 * (mmap'd by malloc: a 1000-sample run takes 344 KB) that the solver then fills
 * page by page, and on a virtual machine each first touch of a page is a fault
 * costing several microseconds: case 2's 86 pages took ~0.65 ms by fault, ~0.33 ms
 * mapped in one madvise call (the pages are zeroed either way). */
#define _DEFAULT_SOURCE /* madvise(2): the build's _POSIX_C_SOURCE hides it */
#include <stdint.h>
#include <sys/mman.h>
#include <unistd.h>

#include "prefault.h"

void hyd_prefault(void *p, size_t n)
{
#ifdef MADV_POPULATE_WRITE
    long page = sysconf(_SC_PAGESIZE);   /* from the auxiliary vector, no system call */
    uintptr_t a, b;
    if (page <= 0 || p == NULL) return;
    if (n > HYD_PREFAULT_MAX) n = HYD_PREFAULT_MAX;
    a = ((uintptr_t)p + (uintptr_t)page - 1) & ~((uintptr_t)page - 1);
    b = ((uintptr_t)p + n) & ~((uintptr_t)page - 1);
    if (b > a) (void)madvise((void *)a, b - a, MADV_POPULATE_WRITE);
#else
    (void)p;
    (void)n;
#endif
}
