/* test_atomic_write.c: the one file writer (src/lua/atomic_write.c) without Lua:
 * regular files replaced by rename, symlinks kept and their targets replaced,
 * devices and FIFOs written directly, temporary files named, locked, removed on
 * failure and cleaned when stale, modes kept, messages "path: reason". */
#define _XOPEN_SOURCE 700 /* mkdtemp */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <dirent.h>
#include <unistd.h>

#include "check.h"
#include "lua/atomic_write.h"

static char dir[64];

static const char *at(const char *name)
{
  static char buf[4][512];
  static int k;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
  return buf[k];
}

static void spit(const char *path, const char *s)
{
  FILE *f = fopen(path, "w");
  if (f) { fputs(s, f); fclose(f); }
}

static const char *slurp(const char *path)
{
  static char buf[256];
  FILE *f = fopen(path, "r");
  size_t n = 0;
  buf[0] = '\0';
  if (f) { n = fread(buf, 1, sizeof buf - 1, f); fclose(f); }
  buf[n] = '\0';
  return buf;
}

/* Entries of dir other than . and .., comma-separated and sorted. */
static const char *listing(void)
{
  static char out[4096];
  char names[32][256];
  int n = 0, i, j;
  DIR *d = opendir(dir);
  struct dirent *e;
  while (d && (e = readdir(d)) != NULL && n < 32)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
      snprintf(names[n++], sizeof names[0], "%s", e->d_name);
  if (d) closedir(d);
  for (i = 1; i < n; i++)
    for (j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
      char t[256];
      memcpy(t, names[j], sizeof t); memcpy(names[j], names[j - 1], sizeof t);
      memcpy(names[j - 1], t, sizeof t);
    }
  out[0] = '\0';
  for (i = 0; i < n; i++) {
    if (i) strcat(out, ",");
    strcat(out, names[i]);
  }
  return out;
}

static void clear(void)
{
  DIR *d = opendir(dir);
  struct dirent *e;
  while (d && (e = readdir(d)) != NULL)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) unlink(at(e->d_name));
  if (d) closedir(d);
}

static int write_s(const char *path, const char *s, char *msg)
{
  return hyd_write_file(path, s, strlen(s), msg, 256);
}

int main(void)
{
  char msg[256];
  struct stat st, st2;
  hyd_wfile w;
  int fd;

  strcpy(dir, "/tmp/hyd-test-aw-XXXXXX");
  if (!mkdtemp(dir)) { perror("mkdtemp"); return 1; }

  /* A new file, then a replacement by rename: a hard link keeps the old inode. */
  CHECK_INT(0, write_s(at("a.csv"), "one\n", msg));
  CHECK_STR("one\n", slurp(at("a.csv")));
  CHECK(link(at("a.csv"), at("hard")) == 0);
  CHECK_INT(0, write_s(at("a.csv"), "two\n", msg));
  CHECK_STR("two\n", slurp(at("a.csv")));
  CHECK_STR("one\n", slurp(at("hard")));
  CHECK_STR("a.csv,hard", listing());
  clear();

  /* An existing file keeps its permission bits. */
  spit(at("m.csv"), "old");
  CHECK(chmod(at("m.csv"), 0640) == 0);
  CHECK_INT(0, write_s(at("m.csv"), "new", msg));
  CHECK(stat(at("m.csv"), &st) == 0 && (st.st_mode & 07777) == 0640);
  clear();

  /* While open: the temporary file is <name>.hydlua-tmp-XXXXXX beside the target;
   * abort removes it and leaves the target alone. */
  spit(at("b.csv"), "keep");
  CHECK_INT(0, hyd_wfile_open(&w, at("b.csv"), msg, sizeof msg));
  CHECK(w.tmp != NULL && strncmp(w.tmp, at("b.csv.hydlua-tmp-"), strlen(at("b.csv.hydlua-tmp-"))) == 0
        && strlen(w.tmp) == strlen(at("b.csv.hydlua-tmp-XXXXXX")));
  CHECK(w.tmp && access(w.tmp, F_OK) == 0);
  fputs("half", w.f);
  hyd_wfile_abort(&w);
  hyd_wfile_abort(&w);   /* idempotent */
  CHECK_STR("keep", slurp(at("b.csv")));
  CHECK_STR("b.csv", listing());
  clear();

  /* A symlink (relative, to a file in a subdirectory) stays a link; its target
   * is replaced; the temporary file went beside the target. */
  CHECK(mkdir(at("sub"), 0777) == 0);
  spit(at("sub/t.csv"), "old");
  CHECK(symlink("sub/t.csv", at("l.csv")) == 0);
  CHECK(symlink("l.csv", at("ll.csv")) == 0);   /* a chain of two */
  CHECK_INT(0, write_s(at("ll.csv"), "new", msg));
  CHECK(lstat(at("l.csv"), &st) == 0 && S_ISLNK(st.st_mode));
  CHECK(lstat(at("ll.csv"), &st) == 0 && S_ISLNK(st.st_mode));
  CHECK_STR("new", slurp(at("sub/t.csv")));
  CHECK_STR("l.csv,ll.csv,sub", listing());
  unlink(at("sub/t.csv"));
  /* A dangling link: the target is created, the link kept. */
  CHECK_INT(0, write_s(at("l.csv"), "made", msg));
  CHECK(lstat(at("l.csv"), &st) == 0 && S_ISLNK(st.st_mode));
  CHECK_STR("made", slurp(at("sub/t.csv")));
  unlink(at("sub/t.csv"));
  rmdir(at("sub"));
  /* A loop of links is ELOOP, named. */
  unlink(at("l.csv")); unlink(at("ll.csv"));
  CHECK(symlink("loop2", at("loop1")) == 0 && symlink("loop1", at("loop2")) == 0);
  CHECK_INT(ELOOP, write_s(at("loop1"), "x", msg));
  clear();

  /* /dev/null is written directly and stays a character device; so is a link to it. */
  CHECK_INT(0, write_s("/dev/null", "nothing\n", msg));
  CHECK(stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode));
  CHECK(symlink("/dev/null", at("null")) == 0);
  CHECK_INT(0, write_s(at("null"), "nothing\n", msg));
  CHECK(lstat(at("null"), &st) == 0 && S_ISLNK(st.st_mode));
  CHECK(stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode));
  CHECK_STR("null", listing());
  clear();

  /* /dev/fd/N on a regular file is written through the fd's file, not replaced:
   * the open fd still sees what was written. */
  fd = open(at("fdfile"), O_RDWR | O_CREAT | O_TRUNC, 0600);
  CHECK(fd >= 0 && fstat(fd, &st) == 0);
  {
    char p[32];
    snprintf(p, sizeof p, "/dev/fd/%d", fd);
    CHECK_INT(0, write_s(p, "through", msg));
  }
  CHECK(stat(at("fdfile"), &st2) == 0 && st.st_ino == st2.st_ino);
  CHECK_STR("through", slurp(at("fdfile")));
  close(fd);
  clear();

  /* /dev/shm holds plain files: replaced by rename like any other (a hard link
   * keeps the old inode), not written through as /dev's devices are. */
  {
    char shm[64], hard[80];
    struct stat sa;
    snprintf(shm, sizeof shm, "/dev/shm/hyd-test-aw-%ld", (long)getpid());
    snprintf(hard, sizeof hard, "%s.hard", shm);
    if (stat("/dev/shm", &sa) == 0 && S_ISDIR(sa.st_mode) && access("/dev/shm", W_OK) == 0) {
      spit(shm, "old");
      CHECK(link(shm, hard) == 0);
      CHECK_INT(0, write_s(shm, "new", msg));
      CHECK_STR("new", slurp(shm));
      CHECK_STR("old", slurp(hard));
      unlink(shm);
      unlink(hard);
    }
  }

  /* A FIFO is written directly (a child reads it) and stays a FIFO. */
  CHECK(mkfifo(at("fifo"), 0600) == 0);
  {
    pid_t pid = fork();
    if (pid == 0) {
      char buf[64] = { 0 };
      int rfd = open(at("fifo"), O_RDONLY);
      ssize_t n = rfd >= 0 ? read(rfd, buf, sizeof buf - 1) : -1;
      _exit(n == 5 && memcmp(buf, "piped", 5) == 0 ? 0 : 1);
    } else {
      int status = 1;
      CHECK_INT(0, write_s(at("fifo"), "piped", msg));
      CHECK(waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0);
      CHECK(lstat(at("fifo"), &st) == 0 && S_ISFIFO(st.st_mode));
    }
  }
  CHECK_STR("fifo", listing());
  clear();

  /* A directory is refused, untouched; a missing directory is named. */
  CHECK(mkdir(at("d.csv"), 0777) == 0);
  CHECK_INT(EISDIR, write_s(at("d.csv"), "x", msg));
  CHECK(strstr(msg, "d.csv: Is a directory") != NULL);
  rmdir(at("d.csv"));
  CHECK_INT(ENOENT, write_s(at("no/such/x.csv"), "x", msg));
  {
    char want[300];
    snprintf(want, sizeof want, "%s: No such file or directory", at("no/such/x.csv"));
    CHECK_STR(want, msg);
  }
  CHECK_STR("", listing());

  /* Stale temporary files of the same path are cleaned on the next write; one a
   * live writer holds locked, and those of other paths, are kept. */
  spit(at("s.csv.hydlua-tmp-AbC123"), "stale");
  spit(at("s.csv.hydlua-tmp-LiVe99"), "live");
  spit(at("other.csv.hydlua-tmp-AbC123"), "other");
  spit(at("s.csv.hydlua-tmp-toolong1"), "not ours");
  fd = open(at("s.csv.hydlua-tmp-LiVe99"), O_RDONLY);
  CHECK(fd >= 0 && flock(fd, LOCK_EX) == 0);   /* another open file: as another writer */
  CHECK_INT(0, write_s(at("s.csv"), "fresh", msg));
  CHECK_STR("other.csv.hydlua-tmp-AbC123,s.csv,s.csv.hydlua-tmp-LiVe99,s.csv.hydlua-tmp-toolong1",
            listing());
  close(fd);
  CHECK_INT(0, write_s(at("s.csv"), "fresh", msg));   /* unlocked now: stale */
  CHECK_STR("other.csv.hydlua-tmp-AbC123,s.csv,s.csv.hydlua-tmp-toolong1", listing());
  clear();

  /* A write error (a full device) is reported and leaves nothing behind. */
  if (access("/dev/full", W_OK) == 0) {
    char big[8192];
    memset(big, 'x', sizeof big);
    CHECK_INT(ENOSPC, hyd_write_file("/dev/full", big, sizeof big, msg, sizeof msg));
    CHECK_STR("/dev/full: No space left on device", msg);
  }

  rmdir(dir);
  return check_summary();
}
