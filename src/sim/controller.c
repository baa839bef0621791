/* controller.c: the sample clock of a digital controller and the built-in PID
 * (controller.h gives the difference equations). Plain C99 + libm. */
#include "controller.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

double hyd_ctl_sample_time(double rate_hz, long k)
{
    return (double)k / rate_hz;
}

void hyd_pid_defaults(hyd_pid_cfg *c)
{
    memset(c, 0, sizeof *c);
    c->rate_hz = 1000.0;
    c->out_min = -1.0;
    c->out_max = 1.0;
    c->anti_windup = 1;
}

int hyd_pid_check(const hyd_pid_cfg *c, char *err, int n)
{
    const struct { const char *name; double v; } gains[] = {
        { "kp", c->kp }, { "ki", c->ki }, { "kd", c->kd }, { "d_filter_hz", c->d_filter_hz } };
    size_t i;
    for (i = 0; i < sizeof gains / sizeof gains[0]; i++)
        if (!isfinite(gains[i].v) || gains[i].v < 0) {
            snprintf(err, (size_t)n, "%s = %g: expected a finite number >= 0", gains[i].name, gains[i].v);
            return -1;
        }
    if (!isfinite(c->rate_hz) || c->rate_hz <= 0) {
        snprintf(err, (size_t)n, "rate_hz = %g: expected a finite number > 0", c->rate_hz);
        return -1;
    }
    if (!isfinite(c->out_min) || !isfinite(c->out_max) || !(c->out_min < c->out_max)) {
        snprintf(err, (size_t)n, "out_min = %g, out_max = %g: expected finite numbers with "
                 "out_min < out_max", c->out_min, c->out_max);
        return -1;
    }
    return 0;
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* One sample's terms before the clamp, with the anti-windup's decision (held):
 * shared by the step and its derivative, so both take the same branches. */
typedef struct pid_terms {
    double p, integ, d, v, a;
    int held;
} pid_terms;

static void pid_terms_of(const hyd_pid_cfg *c, const hyd_pid_state *s, double e, double x,
                         pid_terms *k)
{
    const double T = 1.0 / c->rate_hz;
    k->p = c->kp * e;
    k->integ = s->integ + c->ki * T * e;
    k->d = 0.0;
    k->a = 0.0;
    if (s->started) {
        const double tf = c->d_filter_hz > 0 ? 1.0 / (2.0 * 3.14159265358979323846 * c->d_filter_hz) : 0.0;
        k->a = tf / (tf + T);
        k->d = k->a * s->deriv - c->kd * (1.0 - k->a) * (x - s->xprev) / T;
    }
    k->v = k->p + k->integ + k->d;
    k->held = c->anti_windup && ((k->v > c->out_max && e > 0) || (k->v < c->out_min && e < 0));
    if (k->held) {
        k->integ = s->integ;            /* conditional integration */
        k->v = k->p + k->integ + k->d;
    }
}

double hyd_pid_step(const hyd_pid_cfg *c, hyd_pid_state *s, double e, double x)
{
    pid_terms k;
    pid_terms_of(c, s, e, x, &k);
    s->integ = k.integ;
    s->deriv = k.d;
    s->xprev = x;
    s->started = 1;
    return clamp(k.v, c->out_min, c->out_max);
}

double hyd_pid_step_sens(const hyd_pid_cfg *c, const hyd_pid_state *s, hyd_pid_dstate *ds,
                         double e, double x, double de, double dx, int gain)
{
    const double T = 1.0 / c->rate_hz;
    pid_terms k;
    double dp, di, dd = 0.0;
    pid_terms_of(c, s, e, x, &k);
    dp = (gain == HYD_PID_KP ? e : 0.0) + c->kp * de;
    di = k.held ? ds->integ : ds->integ + (gain == HYD_PID_KI ? T * e : 0.0) + c->ki * T * de;
    if (s->started)
        dd = k.a * ds->deriv - (1.0 - k.a) * ((gain == HYD_PID_KD ? x - s->xprev : 0.0)
                                              + c->kd * (dx - ds->xprev)) / T;
    ds->integ = di;
    ds->deriv = dd;
    ds->xprev = dx;
    /* a clamped output sits on a limit that no parameter moves */
    return k.v < c->out_min || k.v > c->out_max ? 0.0 : dp + di + dd;
}

static int pid_start(const void *ctx, void *state)
{
    (void)ctx;
    memset(state, 0, sizeof(hyd_pid_state));
    return 0;
}

static int pid_update(const void *ctx, void *state, double t, const hyd_meas *m, double *u)
{
    (void)t;
    *u = hyd_pid_step(ctx, state, m->ref - m->x, m->x);
    return 0;
}

void hyd_pid_controller(const hyd_pid_cfg *c, hyd_controller *ctl)
{
    memset(ctl, 0, sizeof *ctl);
    ctl->rate_hz = c->rate_hz;
    ctl->state_size = sizeof(hyd_pid_state);
    ctl->start = pid_start;
    ctl->update = pid_update;
    ctl->ctx = c;
}
