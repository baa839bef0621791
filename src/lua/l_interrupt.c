/* l_interrupt.c: SIGINT/SIGTERM around the binding's long C calls (a simulation,
 * a sweep). The handler only sets src/sim's flag (interrupt.h), which the solver
 * loops and sweep workers poll; the binding reports the interruption when the
 * call returns. Inside hydlua the host's own handler (hydlua.c) sets the flag,
 * so nothing is installed here. Under a stock lua5.4 the handler is installed
 * for the call only and the previous one restored after; the previous handler
 * (lua.c's, which arms its "interrupted!" hook) is called too, and a second
 * signal goes straight to it, as lua.c's own first-^C-then-kill rule has it. */
#include <signal.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "binding.h"
#include "../sim/interrupt.h"

#define HOSTED_KEY "hyd.interrupt.hosted"

static const int sigs[2] = { SIGINT, SIGTERM };
/* What was installed before the outermost guard: written before our handler is
 * installed, read by it; one set per process, as signal dispositions are. */
static struct sigaction prev[2];
static int installed[2];
static int depth = 0;

static void on_signal(int sig)
{
    const struct sigaction *p = &prev[sig == SIGTERM];
    hyd_interrupt_raise(sig);
    sigaction(sig, p, NULL);   /* async-signal-safe; the next signal is the old one's */
    if (!(p->sa_flags & SA_SIGINFO) && p->sa_handler != SIG_DFL && p->sa_handler != SIG_IGN)
        p->sa_handler(sig);
}

void hydL_interrupt_hosted(lua_State *L)
{
    lua_pushboolean(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, HOSTED_KEY);
}

static int is_hosted(lua_State *L)
{
    int h;
    lua_getfield(L, LUA_REGISTRYINDEX, HOSTED_KEY);
    h = lua_toboolean(L, -1);
    lua_pop(L, 1);
    return h;
}

void hydL_interrupt_begin(lua_State *L)
{
    int i;
    if (depth++ > 0 || is_hosted(L)) return;
    for (i = 0; i < 2; i++) {
        struct sigaction sa;
        installed[i] = 0;
        if (sigaction(sigs[i], NULL, &prev[i]) != 0) continue;
        if (!(prev[i].sa_flags & SA_SIGINFO) && prev[i].sa_handler == SIG_IGN) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        installed[i] = sigaction(sigs[i], &sa, NULL) == 0;
    }
}

int hydL_interrupt_busy(void)
{
    return depth > 0;
}

int hydL_interrupt_end(lua_State *L)
{
    int i, sig;
    (void)L;
    if (depth > 0 && --depth > 0) return hyd_interrupted();
    for (i = 0; i < 2; i++) {
        struct sigaction cur;
        if (!installed[i]) continue;
        /* still ours: put the old one back; once fired, the handler already did,
         * and what the old one set since (lua.c: SIG_DFL) stays */
        if (sigaction(sigs[i], NULL, &cur) == 0 && !(cur.sa_flags & SA_SIGINFO)
            && cur.sa_handler == on_signal)
            sigaction(sigs[i], &prev[i], NULL);
        installed[i] = 0;
    }
    sig = hyd_interrupt_take();
    if (sig) {
        /* No handler of the caller's will stop it (the signal's default action
         * was to end the process): do that now, with the C work wound down. */
        const struct sigaction *p = &prev[sig == SIGTERM];
        if (!is_hosted(L) && !(p->sa_flags & SA_SIGINFO) && p->sa_handler == SIG_DFL)
            raise(sig);
    }
    return sig;
}
