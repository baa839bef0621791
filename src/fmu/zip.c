/* zip.c: a zip archive of stored entries (export.h), as PKWARE's APPNOTE.TXT
 * (version 6.3) lays it out: for each entry a local file header and its data,
 * then the central directory and its end record. CRC-32 of the zip polynomial. */
#include "export.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint32_t crc32_of(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

static unsigned char *le16(unsigned char *p, unsigned v)
{
    p[0] = (unsigned char)(v & 0xff);
    p[1] = (unsigned char)((v >> 8) & 0xff);
    return p + 2;
}

static unsigned char *le32(unsigned char *p, uint32_t v)
{
    p = le16(p, v & 0xffff);
    return le16(p, (v >> 16) & 0xffff);
}

/* The fields a local header and a central directory entry share (from the
 * version needed on): stored, a fixed DOS date (1 Jan 2000: the same export
 * gives the same bytes), crc, sizes, name length. */
static unsigned char *common(unsigned char *p, uint32_t crc, uint32_t size, size_t namelen)
{
    p = le16(p, 10);              /* version needed: 1.0 */
    p = le16(p, 0);               /* flags */
    p = le16(p, 0);               /* method: stored */
    p = le16(p, 0);               /* time 00:00 */
    p = le16(p, (20u << 9) | (1u << 5) | 1u);   /* date 2000-01-01 */
    p = le32(p, crc);
    p = le32(p, size);
    p = le32(p, size);
    return le16(p, (unsigned)namelen);
}

int hyd_zip_build(const hyd_zip_entry *e, size_t n, unsigned char **out, size_t *len)
{
    size_t total = 22, i, cdsize = 0;
    unsigned char *buf, *p;
    uint32_t *crc, *off, cdstart;
    for (i = 0; i < n; i++) {
        size_t nl = strlen(e[i].name);
        total += 30 + nl + e[i].size + 46 + nl;
        cdsize += 46 + nl;
    }
    if (total > 0xffffffffu || n > 0xffff) return -1;
    buf = malloc(total);
    crc = malloc((n ? n : 1) * sizeof *crc);
    off = malloc((n ? n : 1) * sizeof *off);
    if (!buf || !crc || !off) {
        free(buf); free(crc); free(off);
        return -1;
    }
    p = buf;
    for (i = 0; i < n; i++) {             /* local headers and data */
        size_t nl = strlen(e[i].name);
        crc[i] = crc32_of(e[i].data, e[i].size);
        off[i] = (uint32_t)(p - buf);
        p = le32(p, 0x04034b50u);
        p = common(p, crc[i], (uint32_t)e[i].size, nl);
        p = le16(p, 0);                   /* extra field length */
        memcpy(p, e[i].name, nl);
        p += nl;
        if (e[i].size) memcpy(p, e[i].data, e[i].size);
        p += e[i].size;
    }
    cdstart = (uint32_t)(p - buf);
    for (i = 0; i < n; i++) {             /* the central directory */
        size_t nl = strlen(e[i].name);
        p = le32(p, 0x02014b50u);
        p = le16(p, (3u << 8) | 20u);     /* made by: Unix, 2.0 (so the modes count) */
        p = common(p, crc[i], (uint32_t)e[i].size, nl);
        p = le16(p, 0);                   /* extra field length */
        p = le16(p, 0);                   /* comment length */
        p = le16(p, 0);                   /* disk number */
        p = le16(p, 0);                   /* internal attributes */
        p = le32(p, (uint32_t)(0100000u | (e[i].executable ? 0755u : 0644u)) << 16);
        p = le32(p, off[i]);
        memcpy(p, e[i].name, nl);
        p += nl;
    }
    p = le32(p, 0x06054b50u);             /* end of central directory */
    p = le16(p, 0);
    p = le16(p, 0);
    p = le16(p, (unsigned)n);
    p = le16(p, (unsigned)n);
    p = le32(p, (uint32_t)cdsize);
    p = le32(p, cdstart);
    p = le16(p, 0);
    free(crc);
    free(off);
    *out = buf;
    *len = (size_t)(p - buf);
    return 0;
}
