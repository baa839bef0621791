/* test_prefault.c: hyd_prefault (src/sim/prefault.c) on a fresh anonymous
 * mapping: the whole pages inside the range become resident (mincore), the
 * partial pages at its ends and the pages past HYD_PREFAULT_MAX do not, and
 * the memory keeps what was written before (zeros elsewhere). On a kernel
 * that refuses MADV_POPULATE_WRITE (before Linux 5.14) only the contents are
 * checked. */
#define _DEFAULT_SOURCE /* mmap's MAP_ANONYMOUS, mincore(2) */
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "check.h"
#include "sim/prefault.h"

/* How many of the npages pages from p are resident. */
static int resident(unsigned char *p, size_t npages, size_t page)
{
  unsigned char vec[4096];
  size_t i;
  int n = 0;
  if (npages > sizeof vec || mincore(p, npages * page, vec) != 0) return -1;
  for (i = 0; i < npages; i++) n += vec[i] & 1;
  return n;
}

int main(void)
{
  size_t page = (size_t)sysconf(_SC_PAGESIZE), npages = 64, i;
  size_t big = HYD_PREFAULT_MAX / page + 16;
  unsigned char *p = mmap(NULL, npages * page, PROT_READ | PROT_WRITE,
                          MAP_PRIVATE | MAP_ANONYMOUS, -1, 0), *q;
  int populate = 0, zeros = 1;
  CHECK(p != MAP_FAILED);
  if (p == MAP_FAILED) return check_summary();
  p[5 * page + 7] = 42;                           /* a page written before */
  CHECK_INT(1, resident(p, npages, page));
  hyd_prefault(p + 100, npages * page - 200);     /* pages 1 .. npages - 2 whole */
#ifdef MADV_POPULATE_WRITE
  {   /* does this kernel take the advice? then hyd_prefault must have used it */
    void *probe = mmap(NULL, page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    populate = probe != MAP_FAILED && madvise(probe, page, MADV_POPULATE_WRITE) == 0;
    if (probe != MAP_FAILED) munmap(probe, page);
  }
#endif
  if (populate) {
    unsigned char vec[1];
    CHECK_INT((long)npages - 2, resident(p, npages, page));
    CHECK(mincore(p, page, vec) == 0 && !(vec[0] & 1));
    CHECK(mincore(p + (npages - 1) * page, page, vec) == 0 && !(vec[0] & 1));
  } else {
    fprintf(stderr, "  no MADV_POPULATE_WRITE here: contents only\n");
  }
  CHECK_INT(42, p[5 * page + 7]);
  for (i = 0; i < npages * page; i++)
    if (i != 5 * page + 7 && p[i] != 0) zeros = 0;
  CHECK(zeros);
  hyd_prefault(NULL, 1000);                       /* nothing to do: no crash */
  hyd_prefault(p + 1, 10);                        /* no whole page inside */
  munmap(p, npages * page);

  /* at most HYD_PREFAULT_MAX bytes mapped ahead */
  q = mmap(NULL, big * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  CHECK(q != MAP_FAILED);
  if (q != MAP_FAILED) {
    hyd_prefault(q, big * page);
    if (populate) {
      CHECK_INT((long)(HYD_PREFAULT_MAX / page), resident(q, big, page));
    }
    munmap(q, big * page);
  }
  return check_summary();
}
