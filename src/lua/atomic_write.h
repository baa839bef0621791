/* atomic_write.h: the one writer of every file hydlua writes (run and study CSVs,
 * Bode tables, figures, reports, shards). Plain C and POSIX, no Lua (as
 * lua-cjson's strbuf.c): the binding wraps it (l_fs.c, l_run.c).
 *
 * What it does with what is at the path (issue 12 item 3):
 *  - a regular file, or nothing: the data go to a temporary file in the same
 *    directory, `<name>.hydlua-tmp-XXXXXX`, which is flushed, fsync'd and renamed
 *    over the path, so a reader sees the old file or the whole new one, never half;
 *    an existing file keeps its permission bits, a new one gets 0666 & ~umask;
 *  - a symlink (or a chain of them, dangling or not): resolved, and its target
 *    replaced as above; the link stays a link;
 *  - a device, FIFO, socket, or any path reached through /dev/ (but /dev/shm/)
 *    or /proc/ (/dev/stdout, /dev/fd/N): written directly, never replaced;
 *  - a directory: refused (EISDIR).
 * The temporary file is removed on every failure. Only a kill that no handler
 * sees (SIGKILL, a power cut) can leave one behind; the next write to the same
 * path removes it. A temporary file is locked (flock) while its writer lives, so
 * that cleaning never removes one another process is still writing.
 *
 * Failures return an errno value (> 0) and put "<path>: <reason>" into msg. */
#ifndef HYD_ATOMIC_WRITE_H
#define HYD_ATOMIC_WRITE_H

#include <stddef.h>
#include <stdio.h>

/* The suffix that marks hydlua's temporary files, before mkstemp's XXXXXX. */
#define HYD_TMP_SUFFIX ".hydlua-tmp-"

typedef struct hyd_wfile {
    FILE *f;        /* write here between hyd_wfile_open and hyd_wfile_commit */
    char *tmp;      /* the temporary file, or NULL when writing directly */
    char *target;   /* the regular file tmp is renamed over */
} hyd_wfile;

/* Opens path for writing as described above. 0, or an errno value with w
 * cleared and msg filled. Never raises; allocates (freed by commit or abort). */
int hyd_wfile_open(hyd_wfile *w, const char *path, char *msg, size_t msglen);

/* Flushes, fsyncs and renames the temporary file over its target; frees w.
 * 0, or an errno value with msg filled ("<path>: <reason>") and the temporary
 * file removed, the target untouched. */
int hyd_wfile_commit(hyd_wfile *w, const char *path, char *msg, size_t msglen);

/* Gives up: closes and removes the temporary file, frees w. Idempotent. */
void hyd_wfile_abort(hyd_wfile *w);

/* The whole of data[0..n) written to path through the above. */
int hyd_write_file(const char *path, const void *data, size_t n, char *msg, size_t msglen);

#endif
