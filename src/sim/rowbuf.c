/* rowbuf.c: run row buffers kept for the next run (rowbuf.h). Each buffer
 * carries its size in a header before the rows, so a run hands it back
 * without knowing how it was sized. */
#include "rowbuf.h"
#include "prefault.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* Under AddressSanitizer a kept buffer is poisoned: a run's rows read after
 * hyd_result_free still fail there as a use after free. */
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/asan_interface.h>
#define POISON(p, n) ASAN_POISON_MEMORY_REGION(p, n)
#define UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION(p, n)
#else
#define POISON(p, n) ((void)(p), (void)(n))
#define UNPOISON(p, n) ((void)(p), (void)(n))
#endif

#define HEAD 16   /* the header: the size, keeping malloc's 16-byte alignment */

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static char *kept[HYD_ROWBUF_SLOTS];   /* headers of kept buffers, or NULL */
static size_t kept_bytes;

static size_t size_of(const char *head)
{
    size_t n;
    memcpy(&n, head, sizeof n);
    return n;
}

void *hyd_rowbuf_resize(void *p, size_t bytes)
{
    char *h;
    size_t old = p ? size_of((char *)p - HEAD) : 0;
    if (bytes > (size_t)-1 - HEAD) return NULL;
    h = realloc(p ? (char *)p - HEAD : NULL, HEAD + bytes);
    if (!h) return NULL;
    memcpy(h, &bytes, sizeof bytes);
    /* the new rows' pages at once, not a fault per page as the solver reaches
     * them (prefault.h); a kept buffer's are there already */
    if (bytes > old) hyd_prefault(h + HEAD + old, bytes - old);
    return h + HEAD;
}

void *hyd_rowbuf_get(size_t bytes)
{
    char *h = NULL;
    int i, best = -1;
    if (bytes >= HYD_ROWBUF_MIN) {
        pthread_mutex_lock(&lock);
        for (i = 0; i < HYD_ROWBUF_SLOTS; i++) {   /* the smallest that fits */
            size_t n = kept[i] ? size_of(kept[i]) : 0;
            if (n >= bytes && n / 2 <= bytes && (best < 0 || n < size_of(kept[best])))
                best = i;
        }
        if (best >= 0) {
            h = kept[best];
            kept[best] = NULL;
            kept_bytes -= size_of(h);
        }
        pthread_mutex_unlock(&lock);
    }
    if (!h) return hyd_rowbuf_resize(NULL, bytes);
    UNPOISON(h + HEAD, size_of(h));
    return h + HEAD;
}

void hyd_rowbuf_put(void *p)
{
    char *h;
    size_t n;
    int i;
    if (!p) return;
    h = (char *)p - HEAD;
    n = size_of(h);
    if (n >= HYD_ROWBUF_MIN && n <= HYD_ROWBUF_KEEP) {
        pthread_mutex_lock(&lock);
        for (i = 0; i < HYD_ROWBUF_SLOTS && kept_bytes + n <= HYD_ROWBUF_KEEP; i++)
            if (!kept[i]) {
                POISON(p, n);
                kept[i] = h;
                kept_bytes += n;
                h = NULL;
                break;
            }
        pthread_mutex_unlock(&lock);
    }
    free(h);   /* NULL when kept */
}

void hyd_rowbuf_drop(void)
{
    int i;
    pthread_mutex_lock(&lock);
    for (i = 0; i < HYD_ROWBUF_SLOTS; i++) {
        if (kept[i]) UNPOISON(kept[i] + HEAD, size_of(kept[i]));
        free(kept[i]);
        kept[i] = NULL;
    }
    kept_bytes = 0;
    pthread_mutex_unlock(&lock);
}

size_t hyd_rowbuf_kept(size_t *bytes)
{
    size_t n = 0;
    int i;
    pthread_mutex_lock(&lock);
    for (i = 0; i < HYD_ROWBUF_SLOTS; i++) n += kept[i] != NULL;
    if (bytes) *bytes = kept_bytes;
    pthread_mutex_unlock(&lock);
    return n;
}

/* At exit, or when hyd/core.so or an FMU's binary is unloaded: nothing kept
 * outlives the process's use of it (valgrind, LeakSanitizer at dlclose). */
#if defined(__GNUC__)
__attribute__((destructor)) static void rowbuf_exit(void)
{
    hyd_rowbuf_drop();
}
#endif
