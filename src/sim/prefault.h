/* prefault.h: a fresh buffer's pages mapped in one call instead of one page
 * fault each (src/sim/prefault.c). Plain C, no SUNDIALS. */
#ifndef HYD_PREFAULT_H
#define HYD_PREFAULT_H

#include <stddef.h>

/* Most a call maps ahead: a run's first 8 MB of rows (8,000 rows of every
 * column), so a long run that stops early has not made all of its rows resident. */
#define HYD_PREFAULT_MAX ((size_t)8 << 20)

/* Maps the whole pages of [p, p + n) (at most HYD_PREFAULT_MAX bytes of them)
 * writable now, where the kernel can (Linux 5.14's MADV_POPULATE_WRITE); does
 * nothing elsewhere or when refused. Never fails; the memory is unchanged. */
void hyd_prefault(void *p, size_t n);

#endif
