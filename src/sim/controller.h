/* controller.h: sampled (digital) controllers closing the position loop around
 * the model. A controller runs at rate_hz: at each sample instant t_k = k/rate_hz
 * the driver stops the integrator, hands the controller the reference and the
 * measurements, and holds the output it returns as the servovalve command until
 * the next sample (zero-order hold), so the right-hand side stays smooth between
 * samples. Plain C99 + libm: no Lua, no SUNDIALS. */
#ifndef HYD_CONTROLLER_H
#define HYD_CONTROLLER_H

#include <stddef.h>

/* What the controller sees at a sample instant, in the units of the parameter
 * set the user works in (the binding scales them; the driver gives core units). */
typedef struct hyd_meas {
    double ref;      /* reference position */
    double x;        /* piston position */
    double xdot;     /* piston velocity */
    double pcap, prod, pacc;
    double ftotl;    /* net force without Coulomb friction (FTOTL) */
} hyd_meas;

/* A controller: immutable description (ctx) + per-run state of state_size bytes,
 * which the driver allocates, zeroes and passes to start at t = 0 and to update at
 * every sample, so one controller may serve several runs (and threads) at once.
 * start and update return 0, or nonzero when they failed (the message is theirs). */
typedef struct hyd_controller {
    double rate_hz;                       /* sample rate, > 0 */
    size_t state_size;                    /* bytes of per-run state (may be 0) */
    int (*start)(const void *ctx, void *state);              /* may be NULL */
    int (*update)(const void *ctx, void *state, double t, const hyd_meas *m, double *u);
    const void *ctx;
} hyd_controller;

/* The k-th sample instant of a controller running at rate_hz: k / rate_hz, which is
 * exact for the decimal times a script writes (100 / 1000.0 == 0.1). */
double hyd_ctl_sample_time(double rate_hz, long k);

/* --- PID ------------------------------------------------------------------
 * Discrete PID on the error e = ref - x, sampled at T = 1/rate_hz:
 *   P_k = kp e_k
 *   I_k = I_{k-1} + ki T e_k                     (backward rectangle)
 *   D_k = a D_{k-1} - kd (1 - a) (x_k - x_{k-1}) / T,  a = Tf / (Tf + T),
 *         Tf = 1/(2 pi d_filter_hz), or 0 (a = 0: a plain difference) without one
 *   u_k = clamp(P_k + I_k + D_k, out_min, out_max)
 * The derivative acts on the measurement, not the error, so a step of the
 * reference gives no derivative kick; D_0 = 0. Anti-windup by conditional
 * integration: a sample whose unclamped output is beyond a limit and whose error
 * pushes further out does not integrate (I_k = I_{k-1}). */
typedef struct hyd_pid_cfg {
    double kp, ki, kd;          /* >= 0: 1/length, 1/(length s), s/length */
    double rate_hz;             /* > 0 */
    double out_min, out_max;    /* out_min < out_max; default -1, 1 (full opening) */
    double d_filter_hz;         /* > 0, or 0 for no filter */
    int anti_windup;            /* default 1 */
} hyd_pid_cfg;

typedef struct hyd_pid_state {
    double integ;       /* I_{k-1} */
    double deriv;       /* D_{k-1} */
    double xprev;       /* x_{k-1} */
    int started;        /* 0 before the first sample */
} hyd_pid_state;

/* Defaults: kp = ki = kd = 0, 1000 Hz, output [-1, 1], no filter, anti-windup on. */
void hyd_pid_defaults(hyd_pid_cfg *c);

/* Checks a configuration; 0, or -1 with a message naming the field in err (size n). */
int hyd_pid_check(const hyd_pid_cfg *c, char *err, int n);

/* One sample: updates s and returns u_k for error e and measurement x. */
double hyd_pid_step(const hyd_pid_cfg *c, hyd_pid_state *s, double e, double x);

/* Forward sensitivities of the PID (sens.c, closed loop): the derivatives of its
 * state along one parameter, and the parameters that are its own gains. */
typedef struct hyd_pid_dstate {
    double integ, deriv, xprev;   /* dI_{k-1}, dD_{k-1}, dx_{k-1} */
} hyd_pid_dstate;

enum { HYD_PID_KP = 1, HYD_PID_KI = 2, HYD_PID_KD = 3 };

/* The derivative of u_k = hyd_pid_step(c, s, e, x) along one parameter: de, dx
 * those of the error and the measurement, gain the parameter when it is one of
 * the gains (HYD_PID_KP ..), else 0. s is the state before the step (left as
 * it is), ds its derivatives, updated to the step's. The branches (anti-windup,
 * clamp) are the step's own: a clamped output has du = 0. Returns du_k. */
double hyd_pid_step_sens(const hyd_pid_cfg *c, const hyd_pid_state *s, hyd_pid_dstate *ds,
                         double e, double x, double de, double dx, int gain);

/* A hyd_controller running the PID c (which must outlive the controller): the
 * error is m->ref - m->x. */
void hyd_pid_controller(const hyd_pid_cfg *c, hyd_controller *ctl);

#endif
