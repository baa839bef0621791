/* rowbuf.h: the memory of a run's output rows (hyd_result.data), kept for the
 * next run when the run is freed. A 1 ms-output run's rows are 344 kB (1001 x
 * HYD_NCOL doubles), above glibc's mmap threshold or trimmed back to the
 * system when freed, so every run wrote into fresh pages: on a VM a page fault
 * costs ~8 us (84 of them: 0.67 ms, against 15 us to write the same rows into
 * memory touched before), and perf gave filling the rows ~35 % of a 1 ms-output
 * BDF run. A new buffer's pages are mapped in one call (prefault.h: about half
 * the faults' cost), and freed buffers of HYD_ROWBUF_MIN bytes or more are kept
 * (a few, up to HYD_ROWBUF_KEEP bytes in all) and handed to the next runs of
 * the process: a loop of runs, a sweep's workers, a fit. Thread-safe; what is
 * kept is freed at exit (or when the module is unloaded). Internal to src/sim:
 * drive.c allocates, simulate.c's hyd_result_free hands back. */
#ifndef HYD_ROWBUF_H
#define HYD_ROWBUF_H

#include <stddef.h>

#define HYD_ROWBUF_MIN ((size_t)64 << 10)    /* smaller ones: malloc's free lists do */
#define HYD_ROWBUF_KEEP ((size_t)16 << 20)   /* the most kept, in bytes */
#define HYD_ROWBUF_SLOTS 16

/* A buffer of at least `bytes` (a kept one of at most twice that, else a new
 * one), or NULL when out of memory. */
void *hyd_rowbuf_get(size_t bytes);

/* p (NULL: a new buffer) resized to `bytes`, as realloc: NULL when out of
 * memory, p then unchanged. */
void *hyd_rowbuf_resize(void *p, size_t bytes);

/* Hands p (from the two above, or NULL) back: kept for a later run, or freed. */
void hyd_rowbuf_put(void *p);

/* Frees what is kept (also at exit); for tests. */
void hyd_rowbuf_drop(void);

/* How many buffers are kept and their bytes in all; for tests. */
size_t hyd_rowbuf_kept(size_t *bytes);

#endif
