/* interrupt.c: the flag behind interrupt.h. */
#include "interrupt.h"

#include <signal.h>

static volatile sig_atomic_t pending = 0;

void hyd_interrupt_raise(int sig)
{
    pending = sig > 0 ? sig : 1;
}

int hyd_interrupted(void)
{
    return pending;
}

int hyd_interrupt_take(void)
{
    int sig = pending;
    pending = 0;
    return sig;
}
