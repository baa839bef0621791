/* hydlua.c: the hydlua host, a stand-alone interpreter modelled on Lua 5.4's
 * lua.c (same options, `arg` table, error reports with a traceback, exit
 * status). It adds --version and --help, preloads hyd.core, and puts the
 * pure-Lua half of hyd on package.path, so `require "hyd"` works with no
 * environment variables set. Error messages are prefixed "hydlua: ". */
#define _XOPEN_SOURCE 700 /* realpath(3), which plain POSIX 2008 mode hides in glibc */
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <lua.h>
#include <lauxlib.h>
#include <lualib.h>

#include "lua/binding.h"
#include "sim/interrupt.h"

#ifndef HYD_VERSION
#define HYD_VERSION "0.0.0"
#endif
#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

#define PROGNAME "hydlua"
#define MAXINPUT 512 /* longest line read by -i (lua.c's LUA_MAXINPUT) */
#define LUA_INIT_VAR "LUA_INIT" /* as lua.c: LUA_INIT_5_4, else LUA_INIT */

static lua_State *globalL = NULL;
static const char *progname = PROGNAME;
/* The signal that interrupted the script, for the exit status 128 + signal. */
static volatile sig_atomic_t got_signal = 0;

/* --- where the pure-Lua half lives ------------------------------------------
 * Candidates are tried in order; the first holding hyd/init.lua is prepended to
 * package.path (as dir/?.lua;dir/?/init.lua), and if none does nothing is.
 *  - The executable sits in the build tree it was compiled in (HYD_BUILD_DIR):
 *    the source tree's lua/ only, so a developer's edits take effect at once.
 *  - Otherwise (installed): <prefix>/share/lua/5.4, with <prefix> taken from the
 *    executable's own path (<prefix>/bin/hydlua), so `cmake --install --prefix`
 *    anywhere works; then the configured install dir; then the source tree.
 * The executable's path comes from /proc/self/exe, else from argv[0]. */

static int has_hyd(const char *dir)
{
  char f[PATH_MAX];
  int n = snprintf(f, sizeof f, "%s/hyd/init.lua", dir);
  return n > 0 && (size_t)n < sizeof f && access(f, R_OK) == 0;
}

/* Directory of the running executable into buf (realpath'd); 0 if unknown. */
static int exe_dir(const char *argv0, char *buf)
{
  char *slash;
  if (realpath("/proc/self/exe", buf) == NULL
      && (argv0 == NULL || strchr(argv0, '/') == NULL || realpath(argv0, buf) == NULL))
    return 0;
  slash = strrchr(buf, '/');
  if (slash == NULL) return 0;
  *slash = '\0';
  return 1;
}

/* Pushes the chosen lua dir, or nil. May raise (memory). */
static void push_lua_dir(lua_State *L, const char *argv0)
{
  char exe[PATH_MAX], build[PATH_MAX], prefix[PATH_MAX];
  const char *bin = "/" HYD_INSTALL_BIN_REL;
  int known = exe_dir(argv0, exe);
  if (known && realpath(HYD_BUILD_DIR, build) != NULL && strcmp(exe, build) == 0) {
    if (has_hyd(HYD_SOURCE_LUA_DIR)) lua_pushstring(L, HYD_SOURCE_LUA_DIR);
    else lua_pushnil(L);
    return;
  }
  if (known) {
    size_t n = strlen(exe), nb = strlen(bin);
    if (n > nb && strcmp(exe + n - nb, bin) == 0
        && (size_t)snprintf(prefix, sizeof prefix, "%.*s/%s", (int)(n - nb), exe,
                            HYD_INSTALL_LUA_REL) < sizeof prefix
        && has_hyd(prefix)) {
      lua_pushstring(L, prefix);
      return;
    }
  }
  if (has_hyd(HYD_INSTALL_LUA_DIR)) lua_pushstring(L, HYD_INSTALL_LUA_DIR);
  else if (has_hyd(HYD_SOURCE_LUA_DIR)) lua_pushstring(L, HYD_SOURCE_LUA_DIR);
  else lua_pushnil(L);
}

/* --- the build's bytecode of the source tree's modules ----------------------
 * The build compiles the modules of lua/hyd with luac (HYD_LUAC_DIR, CMakeLists.txt) under
 * the file's own path as chunk name, so messages and tracebacks read as from the
 * source, and stamped with the source's modification time. A module that
 * package.path finds in the source tree loads from that bytecode while the
 * source still has that time: parsing is most of what requiring the pure-Lua
 * half costs a short script. An edit takes effect at once (any change of the
 * source's time, forward or back, until the next build), and anything else (no
 * bytecode, another path, a chunk this liblua refuses) falls through to Lua's own
 * searcher. */
#ifdef HYD_LUAC_DIR
static int same_mtime(const struct stat *a, const struct stat *b)
{
  return a->st_mtim.tv_sec == b->st_mtim.tv_sec && a->st_mtim.tv_nsec == b->st_mtim.tv_nsec;
}

/* package.searchers entry, before Lua's: the loader and the source's path, or nothing. */
static int search_bytecode(lua_State *L)
{
  const char *name = luaL_checkstring(L, 1), *src;
  const size_t nd = strlen(HYD_SOURCE_LUA_DIR);
  char bc[PATH_MAX];
  struct stat ss, sb;
  size_t ns;
  int n;
  if (strcmp(name, "hyd") != 0 && strncmp(name, "hyd.", 4) != 0) return 0;
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "searchpath");
  lua_pushvalue(L, 1);
  lua_getfield(L, -3, "path");
  lua_call(L, 2, 1);
  src = lua_tostring(L, -1);
  if (src == NULL || strncmp(src, HYD_SOURCE_LUA_DIR "/", nd + 1) != 0) return 0;
  ns = strlen(src);
  if (ns < 4 || strcmp(src + ns - 4, ".lua") != 0) return 0;
  n = snprintf(bc, sizeof bc, "%s/%.*sc", HYD_LUAC_DIR, (int)(ns - nd - 1), src + nd + 1);
  if (n < 0 || (size_t)n >= sizeof bc || stat(src, &ss) != 0 || stat(bc, &sb) != 0
      || !same_mtime(&sb, &ss))
    return 0;
  if (luaL_loadfilex(L, bc, "b") != LUA_OK) return 0;
  lua_pushvalue(L, -2);   /* the source's path: the loader's second argument, as Lua's */
  return 2;
}

/* Puts search_bytecode before Lua's searcher (package.searchers[2]). May raise. */
static void add_bytecode_searcher(lua_State *L)
{
  lua_Integer i, n;
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "searchers");
  n = (lua_Integer)lua_rawlen(L, -1);
  for (i = n; i >= 2; i--) {
    lua_rawgeti(L, -1, i);
    lua_rawseti(L, -2, i + 1);
  }
  lua_pushcfunction(L, search_bytecode);
  lua_rawseti(L, -2, 2);
  lua_pop(L, 2);
}
#endif

/* package.preload["hyd.core"] and the package.path prefix. May raise. */
static void open_hyd(lua_State *L, const char *argv0)
{
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_hyd_core);
  lua_setfield(L, -2, "hyd.core");
  lua_pop(L, 1);
  push_lua_dir(L, argv0);
  if (lua_isstring(L, -1)) {
    const char *dir = lua_tostring(L, -1);
    lua_getglobal(L, "package");
    lua_getfield(L, -1, "path");
    lua_pushfstring(L, "%s/?.lua;%s/?/init.lua;%s", dir, dir, lua_tostring(L, -1));
    lua_setfield(L, -3, "path");
    lua_pop(L, 2);
#ifdef HYD_LUAC_DIR
    if (strcmp(dir, HYD_SOURCE_LUA_DIR) == 0) add_bytecode_searcher(L);
#endif
  }
  lua_pop(L, 1);
}

/* --- lua.c, trimmed ------------------------------------------------------- */

/* Hook set by the signal handler: stops the running chunk with an error. The C
 * core's flag is left set while a long C call is under way (it stops that call
 * and, in a sweep of Lua functions, the sweep); otherwise the hook has reported
 * the signal and the flag is spent, as lua.c's hook fires once. */
static void lstop(lua_State *L, lua_Debug *ar)
{
  (void)ar;
  lua_sethook(L, NULL, 0, 0);
  if (!hydL_interrupt_busy()) hyd_interrupt_take();
  luaL_error(L, "interrupted!");
}

/* lua.c's setsignal: sigaction with an empty mask. */
static void setsignal(int sig, void (*handler)(int))
{
  struct sigaction sa;
  sa.sa_handler = handler;
  sa.sa_flags = 0;
  sigemptyset(&sa.sa_mask);
  sigaction(sig, &sa, NULL);
}

/* SIGINT and SIGTERM: the C core's flag (the solver loops and sweep workers
 * poll it) and lua.c's hook (Lua code stops at its next instruction). */
static void laction(int i)
{
  int flag = LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT;
  setsignal(i, SIG_DFL); /* a second ^C kills the process */
  got_signal = i;
  hyd_interrupt_raise(i);
  lua_sethook(globalL, lstop, flag, 1);
}

static void print_help(FILE *f)
{
  fprintf(f,
    "usage: %s [options] [script [args]]\n"
    "Available options are:\n"
    "  -e stat   execute string 'stat'\n"
    "  -i        enter interactive mode after executing 'script'\n"
    "  -l mod    require library 'mod' into global 'mod'\n"
    "  -l g=mod  require library 'mod' into global 'g'\n"
    "  -v        show version information\n"
    "  -E        ignore environment variables\n"
    "  -W        turn warnings on\n"
    "  --version show version information and exit\n"
    "  --help    show this help and exit\n"
    "  --fmu out write an FMI 2.0 FMU of the system to 'out' (hydlua --fmu --help)\n"
    "  --        stop handling options\n"
    "  -         stop handling options and execute stdin\n",
    PROGNAME);
}

static void print_usage(const char *badoption)
{
  fprintf(stderr, "%s: ", progname);
  if (badoption[1] == 'e' || badoption[1] == 'l')
    fprintf(stderr, "'%s' needs argument\n", badoption);
  else
    fprintf(stderr, "unrecognized option '%s'\n", badoption);
  print_help(stderr);
}

static void print_version(void)
{
  printf("hydlua %s (%s)\n", HYD_VERSION, LUA_COPYRIGHT);
  fflush(stdout);
}

static void l_message(const char *pname, const char *msg)
{
  if (pname) fprintf(stderr, "%s: ", pname);
  fprintf(stderr, "%s\n", msg);
  fflush(stderr);
}

/* Prints the error message on the stack top, if any, and pops it. */
static int report(lua_State *L, int status)
{
  if (status != LUA_OK) {
    const char *msg = lua_tostring(L, -1);
    l_message(progname, msg ? msg : "(error object is not a string)");
    lua_pop(L, 1);
  }
  return status;
}

/* A usage error of hyd: error() called by one of hyd's own Lua modules (a file
 * .../hyd/NAME.lua), whose message already names the caller's line and what was
 * expected ("linearize: x ... must be a number, got nil"). Its traceback would
 * only show hyd's insides, so it is left out (HYD_TRACEBACK=1 keeps it). */
static int hyd_usage_error(lua_State *L)
{
  lua_Debug ar;
  const char *src, *env = getenv("HYD_TRACEBACK");
  size_t n;
  if (env != NULL && *env != '\0' && strcmp(env, "0") != 0) return 0;
  if (!lua_getstack(L, 1, &ar) || !lua_getinfo(L, "Sn", &ar)) return 0;
  if (strcmp(ar.what, "C") != 0 || ar.name == NULL || strcmp(ar.name, "error") != 0) return 0;
  if (!lua_getstack(L, 2, &ar) || !lua_getinfo(L, "S", &ar)) return 0;
  src = ar.source;
  n = strlen(src);
  return src[0] == '@' && strstr(src, "/hyd/") != NULL && n > 4 && strcmp(src + n - 4, ".lua") == 0;
}

static int msghandler(lua_State *L)
{
  const char *msg = lua_tostring(L, 1);
  if (msg == NULL) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
      return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  if (hyd_usage_error(L)) return 1;   /* the message as it is */
  luaL_traceback(L, L, msg, 1);
  return 1;
}

/* Calls the function below narg args under msghandler, with ^C armed. */
static int docall(lua_State *L, int narg, int nres)
{
  int status;
  int base = lua_gettop(L) - narg;
  lua_pushcfunction(L, msghandler);
  lua_insert(L, base);
  globalL = L;
  setsignal(SIGINT, laction);
  setsignal(SIGTERM, laction);
  status = lua_pcall(L, narg, nres, base);
  setsignal(SIGINT, SIG_DFL);
  setsignal(SIGTERM, SIG_DFL);
  lua_remove(L, base);
  return status;
}

/* arg[0] is the script, arg[1..] its args, negatives the interpreter's. */
static void createargtable(lua_State *L, char **argv, int argc, int script)
{
  int i, narg;
  if (script == argc) script = 0;
  narg = argc - (script + 1);
  lua_createtable(L, narg, script + 1);
  for (i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i - script);
  }
  lua_setglobal(L, "arg");
}

static int dochunk(lua_State *L, int status)
{
  if (status == LUA_OK) status = docall(L, 0, 0);
  return report(L, status);
}

static int dofile(lua_State *L, const char *name)
{
  return dochunk(L, luaL_loadfile(L, name));
}

static int dostring(lua_State *L, const char *s, const char *name)
{
  return dochunk(L, luaL_loadbuffer(L, s, strlen(s), name));
}

/* -l mod or -l g=mod: global g (or mod) = require(mod). */
static int dolibrary(lua_State *L, char *globname)
{
  int status;
  char *modname = strchr(globname, '=');
  if (modname == NULL) modname = globname;
  else *modname++ = '\0';
  lua_getglobal(L, "require");
  lua_pushstring(L, modname);
  status = docall(L, 1, 1);
  if (status == LUA_OK) lua_setglobal(L, globname);
  return report(L, status);
}

static int pushargs(lua_State *L)
{
  int i, n;
  if (lua_getglobal(L, "arg") != LUA_TTABLE)
    luaL_error(L, "'arg' is not a table");
  n = (int)luaL_len(L, -1);
  luaL_checkstack(L, n + 3, "too many arguments to script");
  for (i = 1; i <= n; i++) lua_rawgeti(L, -i, i);
  lua_remove(L, -i);
  return n;
}

static int handle_script(lua_State *L, char **argv)
{
  int status;
  const char *fname = argv[0];
  if (strcmp(fname, "-") == 0 && strcmp(argv[-1], "--") != 0)
    fname = NULL; /* stdin */
  status = luaL_loadfile(L, fname);
  if (status == LUA_OK) {
    int n = pushargs(L);
    status = docall(L, n, LUA_MULTRET);
  }
  return report(L, status);
}

#define has_error 1
#define has_i 2
#define has_v 4
#define has_e 8
#define has_E 16
#define has_help 32
#define has_version 64
#define has_fmu 128

/* Scans the options; *first is the script's index (argc if none), or the bad
 * option's index when has_error is returned. */
static int collectargs(char **argv, int *first)
{
  int args = 0;
  int i;
  if (argv[0] == NULL) { /* no program name, hence no arguments at all */
    *first = 0;
    return 0;
  }
  for (i = 1; argv[i] != NULL; i++) {
    *first = i;
    if (argv[i][0] != '-') return args; /* the script */
    switch (argv[i][1]) {
    case '-':
      if (strcmp(argv[i], "--help") == 0) return args | has_help;
      if (strcmp(argv[i], "--version") == 0) return args | has_version;
      if (strcmp(argv[i], "--fmu") == 0) return args | has_fmu;   /* the rest is hyd.fmu's */
      if (argv[i][2] != '\0') return has_error;
      *first = i + 1;
      return args;
    case '\0': /* '-': stdin is the script */
      return args;
    case 'E':
      if (argv[i][2] != '\0') return has_error;
      args |= has_E;
      break;
    case 'W':
      if (argv[i][2] != '\0') return has_error;
      break;
    case 'i':
      args |= has_i; /* -i implies -v */
      /* FALLTHROUGH */
    case 'v':
      if (argv[i][2] != '\0') return has_error;
      args |= has_v;
      break;
    case 'e':
      args |= has_e;
      /* FALLTHROUGH */
    case 'l':
      if (argv[i][2] == '\0') {
        i++;
        if (argv[i] == NULL || argv[i][0] == '-') return has_error;
      }
      break;
    default:
      return has_error;
    }
  }
  *first = i;
  return args;
}

/* Runs -e and -l (and -W) in order; 0 on the first failure. */
static int runargs(lua_State *L, char **argv, int n)
{
  int i;
  for (i = 1; i < n; i++) {
    int option = argv[i][1];
    switch (option) {
    case 'e':
    case 'l': {
      int status;
      char *extra = argv[i] + 2;
      if (*extra == '\0') extra = argv[++i];
      status = (option == 'e') ? dostring(L, extra, "=(command line)")
                               : dolibrary(L, extra);
      if (status != LUA_OK) return 0;
      break;
    }
    case 'W':
      lua_warning(L, "@on", 0);
      break;
    default:
      break;
    }
  }
  return 1;
}

static int handle_luainit(lua_State *L)
{
  const char *name = "=" LUA_INIT_VAR LUA_VERSUFFIX;
  const char *init = getenv(name + 1);
  if (init == NULL) {
    name = "=" LUA_INIT_VAR;
    init = getenv(name + 1);
  }
  if (init == NULL) return LUA_OK;
  if (init[0] == '@') return dofile(L, init + 1);
  return dostring(L, init, name);
}

/* --- the REPL (-i): plain fgets, no readline -------------------------------- */

#define EOFMARK "<eof>"
#define MARKLEN (sizeof(EOFMARK) - 1)

static int incomplete(lua_State *L, int status)
{
  if (status == LUA_ERRSYNTAX) {
    size_t lmsg;
    const char *msg = lua_tolstring(L, -1, &lmsg);
    return lmsg >= MARKLEN && strcmp(msg + lmsg - MARKLEN, EOFMARK) == 0;
  }
  return 0;
}

/* Prompts, reads a line of any length and pushes it (without its newline); 0 at
 * end of input. fgets in MAXINPUT pieces until the newline: readline is not
 * linked, and one fgets split a longer line into two statements. */
static int pushline(lua_State *L, int firstline)
{
  char b[MAXINPUT];
  luaL_Buffer lb;
  int got = 0;
  int top = lua_gettop(L);
  const char *prmt = firstline ? "> " : ">> ";
  const char *line;
  if (lua_getglobal(L, firstline ? "_PROMPT" : "_PROMPT2") != LUA_TNIL)
    prmt = luaL_tolstring(L, -1, NULL);
  fputs(prmt, stdout);
  fflush(stdout);
  lua_settop(L, top);
  luaL_buffinit(L, &lb);
  while (fgets(b, sizeof b, stdin) != NULL) {
    size_t l = strlen(b);
    got = 1;
    if (l > 0 && b[l - 1] == '\n') {
      luaL_addlstring(&lb, b, l - 1);
      break;
    }
    luaL_addlstring(&lb, b, l);
  }
  if (!got) {
    lua_settop(L, top); /* the buffer's placeholder */
    return 0;
  }
  luaL_pushresult(&lb);
  line = lua_tostring(L, -1);
  if (firstline && line[0] == '=') { /* Lua 5.1 habit: '=expr' prints expr */
    lua_pushfstring(L, "return %s", line + 1);
    lua_remove(L, -2);
  }
  return 1;
}

static int addreturn(lua_State *L)
{
  const char *line = lua_tostring(L, -1);
  const char *retline = lua_pushfstring(L, "return %s;", line);
  int status = luaL_loadbuffer(L, retline, strlen(retline), "=stdin");
  if (status == LUA_OK) lua_remove(L, -2);
  else lua_pop(L, 2);
  return status;
}

static int multiline(lua_State *L)
{
  for (;;) {
    size_t len;
    const char *line = lua_tolstring(L, 1, &len);
    int status = luaL_loadbuffer(L, line, len, "=stdin");
    /* at end of input the "<eof>" syntax error stays on top to be reported */
    if (!incomplete(L, status) || !pushline(L, 0)) return status;
    lua_remove(L, -2); /* the error message */
    lua_pushliteral(L, "\n");
    lua_insert(L, -2);
    lua_concat(L, 3);
  }
}

/* Leaves one compiled chunk (or an error) on the stack; -1 at end of input. */
static int loadline(lua_State *L)
{
  int status;
  lua_settop(L, 0);
  if (!pushline(L, 1)) return -1;
  if ((status = addreturn(L)) != LUA_OK) status = multiline(L);
  lua_remove(L, 1);
  return status;
}

static void l_print(lua_State *L)
{
  int n = lua_gettop(L);
  if (n > 0) {
    luaL_checkstack(L, LUA_MINSTACK, "too many results to print");
    lua_getglobal(L, "print");
    lua_insert(L, 1);
    if (lua_pcall(L, n, 0, 0) != LUA_OK)
      l_message(progname, lua_pushfstring(L, "error calling 'print' (%s)",
                                          lua_tostring(L, -1)));
  }
}

static void doREPL(lua_State *L)
{
  int status;
  const char *oldprogname = progname;
  progname = NULL; /* errors in the REPL are not prefixed, as in lua.c */
  while ((status = loadline(L)) != -1) {
    if (status == LUA_OK) status = docall(L, 0, LUA_MULTRET);
    if (status == LUA_OK) l_print(L);
    else report(L, status);
  }
  lua_settop(L, 0);
  fputs("\n", stdout);
  fflush(stdout);
  progname = oldprogname;
}

/* --- main ------------------------------------------------------------------ */

static int pmain(lua_State *L)
{
  int argc = (int)lua_tointeger(L, 1);
  char **argv = (char **)lua_touserdata(L, 2);
  int script = argc;
  int args = collectargs(argv, &script);
  int optlim = (script > 0) ? script : argc;
  luaL_checkversion(L);
  if (args == has_error) {
    print_usage(argv[script]);
    return 0;
  }
  if (args & has_help) {
    print_help(stdout);
    lua_pushboolean(L, 1);
    return 1;
  }
  if (args & (has_v | has_version)) print_version();
  if (args & has_version) {
    lua_pushboolean(L, 1);
    return 1;
  }
  if (args & has_E) { /* tell the package library to ignore LUA_PATH etc. */
    lua_pushboolean(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, "LUA_NOENV");
  }
  luaL_openlibs(L);
  hydL_interrupt_hosted(L); /* laction sets the C core's flag: no handler of hyd.core's */
  open_hyd(L, argv[0]);
  createargtable(L, argv, argc, script);
  lua_gc(L, LUA_GCRESTART);
  lua_gc(L, LUA_GCGEN, 0, 0);
  if (!(args & has_E) && handle_luainit(L) != LUA_OK) return 0;
  if (!runargs(L, argv, optlim)) return 0;
  if (args & has_fmu) {   /* hydlua --fmu out.fmu [...]: arg[1..] go to hyd.fmu.main */
    if (dostring(L, "require('hyd.fmu').main(arg)", "=(--fmu)") != LUA_OK) return 0;
    lua_pushboolean(L, 1);
    return 1;
  }
  if (script < argc && handle_script(L, argv + script) != LUA_OK) return 0;
  if (args & has_i) {
    doREPL(L);
  } else if (script == argc && !(args & (has_e | has_v))) {
    if (isatty(0)) {
      print_version();
      doREPL(L);
    } else {
      if (dofile(L, NULL) != LUA_OK) return 0; /* stdin as a file */
    }
  }
  lua_pushboolean(L, 1);
  return 1;
}

int main(int argc, char **argv)
{
  int status, result;
  lua_State *L = luaL_newstate();
  if (L == NULL) {
    l_message(PROGNAME, "cannot create state: not enough memory");
    return EXIT_FAILURE;
  }
  lua_gc(L, LUA_GCSTOP); /* until the libraries are open */
  lua_pushcfunction(L, pmain);
  lua_pushinteger(L, argc);
  lua_pushlightuserdata(L, argv);
  status = lua_pcall(L, 2, 1, 0);
  result = lua_toboolean(L, -1);
  report(L, status);
  lua_close(L);
  if (result && status == LUA_OK) return EXIT_SUCCESS;
  /* stopped by a signal: 128 + its number (130 for ^C), as a shell reports lua
   * killed by its second ^C */
  return got_signal ? 128 + got_signal : EXIT_FAILURE;
}
