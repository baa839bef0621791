/* interrupt.h: the one "stop now" flag of the C core. A signal handler (the
 * hydlua host's, or the binding's around a long C call) sets it; the solver
 * loops (CVODE's one-step loop, RK4's step loop) and every sweep worker poll it
 * and return with status HYD_STATUS_INTERRUPTED and the rows computed so far.
 * Plain C: no Lua, no SUNDIALS. The flag is a volatile sig_atomic_t, the only
 * object a handler may write (C99 7.14.1.1); workers only read it. */
#ifndef HYD_INTERRUPT_H
#define HYD_INTERRUPT_H

/* A run's status when the flag stopped it (hyd_result.status, hyd_sweep_job.status). */
#define HYD_STATUS_INTERRUPTED (-2)

/* Sets the flag to sig (> 0). Async-signal-safe: call it from a handler. */
void hyd_interrupt_raise(int sig);

/* The signal that set the flag, or 0. What the loops poll: one load. */
int hyd_interrupted(void);

/* Reads and clears the flag: the binding consumes an interruption once it has
 * reported it, so the next call runs normally (as lua.c's one-shot hook). */
int hyd_interrupt_take(void);

#endif
