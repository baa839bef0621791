/* atomic_write.c: the one file writer (see atomic_write.h for what it does with
 * links, devices and temporary files). Plain C and POSIX, no Lua. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>   /* flock: not POSIX, but in every libc hydlua builds on */
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "atomic_write.h"

#define MAX_LINKS 40   /* as the kernel's own bound on a symlink chain (ELOOP) */
#define XS "XXXXXX"

static int fail(int err, const char *path, char *msg, size_t msglen)
{
    if (msg && msglen) snprintf(msg, msglen, "%s: %s", path, strerror(err));
    return err;
}

static char *join(const char *a, size_t na, const char *b)
{
    size_t nb = strlen(b);
    char *s = malloc(na + nb + 1);
    if (!s) return NULL;
    memcpy(s, a, na);
    memcpy(s + na, b, nb + 1);
    return s;
}

/* /dev/stdout, /dev/fd/1 and /proc/self/fd/1 are links to whatever the process
 * has open, possibly a regular file: replacing that would cut it off from the fd.
 * /dev/shm is a plain tmpfs of regular files, written like any other. */
static int under_sys(const char *p)
{
    return (strncmp(p, "/dev/", 5) == 0 && strncmp(p, "/dev/shm/", 9) != 0)
           || strncmp(p, "/proc/", 6) == 0;
}

/* The end of path's symlink chain (path itself when it is no link), a relative
 * link read against its own directory. Sets *direct when the chain passes through
 * /dev/ or /proc/. NULL with errno set on failure (ELOOP, ENOMEM, readlink's). */
static char *resolve(const char *path, int *direct)
{
    char *cur = join(path, strlen(path), "");
    int hops;
    for (hops = 0; cur && hops <= MAX_LINKS; hops++) {
        struct stat st;
        char *buf, *next, *slash;
        ssize_t n;
        if (under_sys(cur)) *direct = 1;
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) return cur;
        buf = malloc((size_t)st.st_size + 2);   /* + 1 detects a link grown since lstat */
        if (!buf) break;
        n = readlink(cur, buf, (size_t)st.st_size + 1);
        if (n < 0 || n > st.st_size) {
            if (n >= 0) errno = EAGAIN;
            free(buf);
            break;
        }
        buf[n] = '\0';
        slash = strrchr(cur, '/');
        next = buf[0] == '/' || !slash ? join(buf, (size_t)n, "")
                                        : join(cur, (size_t)(slash - cur) + 1, buf);
        free(buf);
        free(cur);
        cur = next;
    }
    if (cur) errno = ELOOP;
    free(cur);
    return NULL;
}

/* The directory part of a path ("." for none, "/" at the root), malloc'd or NULL. */
static char *dir_of(const char *p)
{
    const char *slash = strrchr(p, '/');
    if (!slash) return join(".", 1, "");
    return join(p, slash == p ? 1 : (size_t)(slash - p), "");
}

static const char *base_of(const char *p)
{
    const char *slash = strrchr(p, '/');
    return slash ? slash + 1 : p;
}

/* Removes base's stale temporary files in dir: those no live writer holds locked. */
static void clean_stale(const char *dir, const char *base)
{
    size_t nb = strlen(base), ns = strlen(HYD_TMP_SUFFIX), nx = strlen(XS);
    DIR *d = opendir(dir);
    struct dirent *e;
    if (!d) return;
    while ((e = readdir(d)) != NULL) {
        char *p;
        int fd;
        struct stat st;
        if (strlen(e->d_name) != nb + ns + nx || strncmp(e->d_name, base, nb) != 0
            || strncmp(e->d_name + nb, HYD_TMP_SUFFIX, ns) != 0)
            continue;
        p = malloc(strlen(dir) + 1 + strlen(e->d_name) + 1);
        if (!p) break;
        sprintf(p, "%s/%s", dir, e->d_name);
        fd = open(p, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
        if (fd >= 0) {
            if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && flock(fd, LOCK_EX | LOCK_NB) == 0)
                unlink(p);
            close(fd);
        }
        free(p);
    }
    closedir(d);
}

/* A new temporary file beside target, locked; its fd, or -1 with errno set. */
static int make_tmp(char *tmp)
{
    size_t n = strlen(tmp);
    int attempt;
    for (attempt = 0; attempt < 8; attempt++) {
        struct stat a, b;
        int fd;
        memcpy(tmp + n - strlen(XS), XS, strlen(XS));
        fd = mkstemp(tmp);
        if (fd < 0) return -1;
        /* Locked from here to close. A cleaner may have taken the unlocked file
         * between mkstemp and flock: then the name is gone, and we try again. */
        if (flock(fd, LOCK_EX) == 0 && fstat(fd, &a) == 0 && lstat(tmp, &b) == 0
            && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
            return fd;
        close(fd);
    }
    errno = EEXIST;
    return -1;
}

int hyd_wfile_open(hyd_wfile *w, const char *path, char *msg, size_t msglen)
{
    struct stat st;
    int direct = 0, fd, err;
    char *dir;
    mode_t mode;
    memset(w, 0, sizeof *w);
    if (path[0] == '\0') return fail(ENOENT, path, msg, msglen);
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) return fail(EISDIR, path, msg, msglen);
        if (!S_ISREG(st.st_mode)) direct = 1;
    }
    if (!direct) {
        w->target = resolve(path, &direct);
        if (!w->target) return fail(errno, path, msg, msglen);
    }
    if (direct) {
        free(w->target);
        w->target = NULL;
        w->f = fopen(path, "w");
        return w->f ? 0 : fail(errno, path, msg, msglen);
    }

    dir = dir_of(w->target);
    if (dir) clean_stale(dir, base_of(w->target));
    free(dir);

    w->tmp = join(w->target, strlen(w->target), HYD_TMP_SUFFIX XS);
    if (!w->tmp) {
        hyd_wfile_abort(w);
        return fail(ENOMEM, path, msg, msglen);
    }
    fd = make_tmp(w->tmp);
    if (fd < 0) {
        err = errno;
        free(w->tmp);
        w->tmp = NULL;   /* nothing was made: nothing to remove */
        hyd_wfile_abort(w);
        return fail(err, path, msg, msglen);
    }
    /* mkstemp makes the file 0600: an existing file keeps its bits, a new one
     * gets what fopen would give it. */
    if (lstat(w->target, &st) == 0 && S_ISREG(st.st_mode)) {
        mode = st.st_mode & 07777;
    } else {
        mode = umask(0);
        umask(mode);
        mode = 0666 & ~mode;
    }
    (void)fchmod(fd, mode);
    w->f = fdopen(fd, "w");
    if (!w->f) {
        err = errno;
        close(fd);
        hyd_wfile_abort(w);
        return fail(err, path, msg, msglen);
    }
    errno = 0;   /* so that commit reports the error of a failed write, not an old one */
    return 0;
}

/* Makes a rename durable; a file system that cannot fsync a directory is no error. */
static void sync_dir(const char *target)
{
    char *dir = dir_of(target);
    int fd;
    if (!dir) return;
    fd = open(dir, O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
    free(dir);
}

int hyd_wfile_commit(hyd_wfile *w, const char *path, char *msg, size_t msglen)
{
    int err = 0, renamed = 0;
    if (!w->f) return fail(EBADF, path, msg, msglen);
    if (ferror(w->f)) err = errno ? errno : EIO;
    if (!err && fflush(w->f) != 0) err = errno ? errno : EIO;
    if (!err && w->tmp && fsync(fileno(w->f)) != 0) err = errno;
    /* Renamed while still open, so still locked: no cleaner can take it first. */
    if (!err && w->tmp) {
        if (rename(w->tmp, w->target) == 0) renamed = 1;
        else err = errno;
    }
    if (fclose(w->f) != 0 && !err) err = errno ? errno : EIO;
    w->f = NULL;
    if (renamed) {
        sync_dir(w->target);
        free(w->tmp);
        w->tmp = NULL;
    }
    hyd_wfile_abort(w);
    return err ? fail(err, path, msg, msglen) : 0;
}

void hyd_wfile_abort(hyd_wfile *w)
{
    if (w->f) fclose(w->f);
    if (w->tmp) unlink(w->tmp);
    free(w->tmp);
    free(w->target);
    w->f = NULL;
    w->tmp = w->target = NULL;
}

int hyd_write_file(const char *path, const void *data, size_t n, char *msg, size_t msglen)
{
    hyd_wfile w;
    int err = hyd_wfile_open(&w, path, msg, msglen);
    if (err) return err;
    if (n > 0 && fwrite(data, 1, n, w.f) != n) {
        err = errno ? errno : EIO;
        hyd_wfile_abort(&w);
        return fail(err, path, msg, msglen);
    }
    return hyd_wfile_commit(&w, path, msg, msglen);
}
