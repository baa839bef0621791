/* trim.c: static equilibrium at a given position and command. */
#include "trim.h"
#include "pump.h"
#include "supply.h"

#include <math.h>
#include <stdio.h>

static int fail(char *err, int n, const char *msg)
{
    if (err && n > 0) snprintf(err, (size_t)n, "%s", msg);
    return -1;
}

int hyd_model_trim(const hyd_model *m, double x, double ycmd, int direction,
                   double *s, hyd_mode *mode, char *err, int n)
{
    const hyd_params *p = &m->p;
    const hyd_derived *d = &m->d;
    double pcap, prod;
    char buf[256];
    int k;

    if (!(x > d->xmin && x < d->xmax)) {
        const char *u = p->kind == HYD_ACT_ROTARY ? "rad" : "in";   /* a motor's angle */
        snprintf(buf, sizeof buf, "x = %.9g %s is outside the stroke (%.9g, %.9g) %s", x, u,
                 d->xmin, d->xmax, u);
        return fail(err, n, buf);
    }
    if (!(fabs(ycmd) <= 1)) {
        snprintf(buf, sizeof buf, "ycmd = %.9g is outside the spool travel [-1, 1]", ycmd);
        return fail(err, n, buf);
    }
    /* At rest the spool sits at the command (eq. 10 with dy/dt = 0). An open valve
     * keeps driving flow into a cylinder that cannot move: no equilibrium. */
    if (fabs(ycmd) > p->dband) {
        snprintf(buf, sizeof buf, "ycmd = %.9g opens the valve (|ycmd| > deadband %.9g): the "
                 "piston cannot be at rest there, so there is no equilibrium", ycmd, p->dband);
        return fail(err, n, buf);
    }
    if (p->kqact > 0 && d->acap != d->arod) {
        /* Seal leakage equalises the chambers: the rod section carries the static
         * load (gravity along the rod and the spring at x, load.c). */
        pcap = prod = hyd_load_static(p, d, x, 0.0) / (d->acap - d->arod);
    } else if (p->kqact > 0 && hyd_load_static(p, d, x, 0.0) != 0) {
        /* equal areas (a double-rod cylinder): equal pressures give no force */
        snprintf(buf, sizeof buf, "with leakage and equal piston areas (actuator.rod_cap = "
                 "actuator.rod) the chambers cannot hold the static load of %.6g lbf at "
                 "x = %.9g in: there is no equilibrium", hyd_load_static(p, d, x, 0.0), x);
        return fail(err, n, buf);
    } else {
        /* Any split with PCAP*ACAP - PROD*AROD = the static load at x is at rest;
         * take INITIAL's split (IPROD, IPCAP at x0 without a spring). */
        hyd_load_balance(p, d, hyd_load_static(p, d, x, 0.0), &pcap, &prod);
    }
    if (pcap < p->ll || pcap > p->ul || prod < p->ll || prod > p->ul) {
        snprintf(buf, sizeof buf, "the static chamber pressures (cap %.6g, rod %.6g psig) lie "
                 "outside the pressure limits [%.6g, %.6g]", pcap, prod, p->ll, p->ul);
        return fail(err, n, buf);
    }
    s[HYD_YV] = ycmd;
    s[HYD_X] = x;
    s[HYD_XDOT] = 0.0;
    s[HYD_PCAP] = pcap;
    s[HYD_PROD] = prod;
    s[HYD_DELVOL] = 0.0;
    if (p->vorder == 2) s[HYD_YVDOT] = 0.0;   /* the spool at rest */
    mode->rate = 0;
    /* a pump at rest with the valve shut: all its flow through the open relief,
     * at relief.full_flow_pressure (pump.c) */
    mode->relief = p->supply_kind == HYD_SUPPLY_PUMP;
    mode->comp = 0;
    if (hyd_model_state_at(m, HYD_PDISP) >= 0 && p->comp_p < p->relief_crack) {
        /* a compensator below crack holds the shut valve at PC, displacement 0 */
        mode->relief = 0;
        s[hyd_model_state_at(m, HYD_PDISP)] = 0.0;
        if (p->pump_acc)
            s[HYD_DELVOL] = pow(d->kaccm / (p->comp_p + p->atm), 1.0 / p->gamm) - d->vln20;
        else
            s[hyd_model_state_at(m, HYD_PNODE)] = p->comp_p;
    } else if (hyd_model_state_at(m, HYD_PDISP) >= 0) {
        /* the relief holds it at full flow: an equilibrium only at full displacement */
        if (hyd_comp_region(p, d->relief_pf) >= 0)
            return fail(err, n, "the pump's compensator regulates at relief.full_flow_pressure: "
                        "trim solves no relief/compensator balance (compensator_pressure - "
                        "compensator_band must lie above full_flow_pressure, or "
                        "compensator_pressure below crack_pressure)");
        mode->comp = -1;
        s[hyd_model_state_at(m, HYD_PDISP)] = 1.0;
    }
    if (mode->relief && p->pump_acc)   /* the gas at that pressure, eq. (14) */
        s[HYD_DELVOL] = pow(d->kaccm / (d->relief_pf + p->atm), 1.0 / p->gamm) - d->vln20;
    else if (mode->relief)
        s[hyd_model_state_at(m, HYD_PNODE)] = d->relief_pf;
    hyd_model_lines_rest(m, s);   /* the valve shut: the lines at their ends' pressures */
    mode->stuck = 0;
    mode->stop = 0;
    mode->contact = 0;
    mode->fasf = 0.0;
    for (k = 0; k < HYD_NLIM; k++) mode->hold[k] = 0;
    mode->region = ycmd > p->dband ? 1 : ycmd < -p->dband ? -1
                 : (p->dband == 0 ? (direction < 0 ? -1 : 1) : 0);
    return 0;
}
