/* trim.c: static equilibrium at a given position and command. */
#include "trim.h"
#include "pump.h"
#include "supply.h"
#include "valve.h"
#include "orifice.h"

#include <math.h>
#include <stdio.h>

static int fail(char *err, int n, const char *msg)
{
    if (err && n > 0) snprintf(err, (size_t)n, "%s", msg);
    return -1;
}

/* The flow weight of edge e at opening o (0 when covered): the opening, or
 * valve.flow_curve's fraction of it. */
static double edge_gain(const hyd_model *m, double o)
{
    if (!(o > 0)) return 0.0;
    return m->curved ? hyd_valve_curve(&m->p.curve, m->curve_m, o) : o;
}

/* A chamber of the four-edge valve at rest: with its edges to supply (weight gp)
 * and to return (gt) both open, where their flows are equal,
 * gp orifice(ps - P) = gt orifice(P - pt) (decreasing in P: bisection); with one
 * open, that line's pressure (no flow at dp = 0); with none, *free = 1. */
static double chamber_at_rest(const hyd_model *m, double gp, double gt, double ps, double pt,
                              int *free)
{
    double lo = pt, hi = ps;
    int i;
    *free = gp == 0 && gt == 0;
    if (gt == 0) return ps;
    if (gp == 0) return pt;
    for (i = 0; i < 200 && hi - lo > 1e-13 * ps; i++) {
        const double mid = 0.5 * (lo + hi);
        const double f = gp * hyd_orifice(ps - mid, m->p.laminar_dp)
                       - gt * hyd_orifice(mid - pt, m->p.laminar_dp);
        if (f > 0) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* valve.lap's four-edge valve with the spool at rest at ycmd: the chamber
 * pressures the open edges hold (chamber_at_rest; a free chamber balances the
 * static load; 0), 1 when every edge is covered (the chambers as for the
 * listing's shut valve), or -1 with the reason in buf when the piston cannot be
 * at rest. */
static int trim_edges(const hyd_model *m, double x, double ycmd, double *pcap, double *prod,
                      char *buf, size_t n)
{
    const hyd_params *p = &m->p;
    const hyd_derived *d = &m->d;
    const double fs = hyd_load_static(p, d, x, 0.0), ps = p->poilcg, pt = p->pret;
    double o[HYD_NEDGE];
    int cfree, rfree;
    hyd_valve_openings(p, ycmd, o);
    *pcap = chamber_at_rest(m, edge_gain(m, o[HYD_EDGE_PA]), edge_gain(m, o[HYD_EDGE_AT]), ps, pt, &cfree);
    *prod = chamber_at_rest(m, edge_gain(m, o[HYD_EDGE_PB]), edge_gain(m, o[HYD_EDGE_BT]), ps, pt, &rfree);
    if (cfree && rfree) return 1;    /* every edge covered: as the listing's valve */
    if ((!cfree || !rfree) && (p->supply_kind == HYD_SUPPLY_PUMP || p->kqact > 0)) {
        snprintf(buf, n, "ycmd = %.9g leaves edges of valve.lap open: trim solves no such rest "
                 "with a pump's node or seal leakage (actuator.leakage)", ycmd);
        return -1;
    }
    if (cfree) *pcap = (fs + *prod * d->arod) / d->acap;
    else if (rfree) *prod = (*pcap * d->acap - fs) / d->arod;
    else if (fabs(*pcap * d->acap - *prod * d->arod - fs) > 1e-9 * (fabs(fs) + ps * d->acap)) {
        snprintf(buf, n, "ycmd = %.9g: the open edges of valve.lap hold the chambers at %.6g "
                 "(cap) and %.6g (rod) psig, a force of %.6g lbf against the static load of "
                 "%.6g lbf: the piston cannot be at rest there, so there is no equilibrium",
                 ycmd, *pcap, *prod, *pcap * d->acap - *prod * d->arod, fs);
        return -1;
    }
    return 0;
}

int hyd_model_trim(const hyd_model *m, double x, double ycmd, int direction,
                   double *s, hyd_mode *mode, char *err, int n)
{
    const hyd_params *p = &m->p;
    const hyd_derived *d = &m->d;
    double pcap, prod;
    char buf[384];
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
    k = m->lapped ? trim_edges(m, x, ycmd, &pcap, &prod, buf, sizeof buf) : 1;
    if (k < 0) return fail(err, n, buf);
    if (!m->lapped && fabs(ycmd) > p->dband) {
        snprintf(buf, sizeof buf, "ycmd = %.9g opens the valve (|ycmd| > deadband %.9g): the "
                 "piston cannot be at rest there, so there is no equilibrium", ycmd, p->dband);
        return fail(err, n, buf);
    }
    if (k == 0) {
        /* the open edges of valve.lap hold them (trim_edges) */
    } else if (p->kqact > 0 && d->acap != d->arod) {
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
    /* four edges: an edge exactly at its lap opens in the direction given */
    mode->edges = m->lapped ? hyd_valve_edges(p, ycmd, direction < 0 ? -1.0 : 1.0) : 0;
    return 0;
}
