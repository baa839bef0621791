/* model.c: the DERIVATIVE section of TM-101644's listing as a hybrid system.
 * Between events the discrete state (hyd_mode) is frozen, so the right-hand side
 * CVODE sees is smooth; each switching surface has a root function. */
#include "model.h"
#include "supply.h"
#include "pump.h"
#include "valve.h"
#include "orifice.h"

#include <math.h>
#include <stddef.h>

/* The segmented lines' code stays out of line: inlined into the right-hand side
 * it cost the paper's systems, which have none, a few percent (callgrind). */
#if defined(__GNUC__)
#define COLD __attribute__((noinline, cold))
#else
#define COLD
#endif

static int base_nstate(const hyd_model *m);

int hyd_model_init(hyd_model *m, const hyd_params *p, char *err, int n)
{
    int l, at;
    double d;
    m->p = *p;
    m->fext = 0.0;
    m->axes = NULL;
    /* the segmented lines' states follow the others, in the table's order; laid
     * out whatever the check says, for a C caller that goes on with INITIAL alone */
    at = base_nstate(m);
    m->nline = 0;
    for (l = 0; l < HYD_NLINE; l++) {
        hyd_line_coefs(&m->p, l, &m->line[l]);
        m->line_at[l] = m->line[l].n > 0 ? at : -1;
        at += 2 * m->line[l].n;
        m->nline += m->line[l].n > 0;
    }
    m->nstate = at;
    m->curved = p->curve.n > 0;
    if (m->curved) hyd_valve_curve_slopes(&p->curve, m->curve_m);
    /* valve.lap: one overlap d >= 0 on every edge is the listing's DBAND = d */
    m->lapped = p->lap_given && !hyd_valve_lap_uniform(p, &d);
    if (p->lap_given && !m->lapped) m->p.dband = d;
    return hyd_params_derive(&m->p, &m->d, err, n);
}

void hyd_model_rederive(hyd_model *m)
{
    int l;
    hyd_params_initial(&m->p, &m->d);
    for (l = 0; l < HYD_NLINE; l++) {
        const int n = m->line[l].n;   /* the layout stays: only the coefficients move */
        hyd_line_coefs(&m->p, l, &m->line[l]);
        m->line[l].n = n;
    }
}


/* The pressure at a segmented line's valve port: its last node. */
static double line_port(const hyd_model *m, const double *s, int l)
{
    return s[m->line_at[l] + 2 * m->line[l].n - 2];
}

/* The flow a segmented line passes at its far end, + toward the valve. */
static double line_q1(const hyd_model *m, const double *s, int l)
{
    return s[m->line_at[l] + 1];
}


/* K Q|Q| line loss, eqs. (19)-(22). */
static double loss(double k, double q) { return k * q * fabs(q); }

/* The four-edge valve (valve.lap with unequal or negative laps). A is the cap
 * port (PSRVB, the listing's name for it), B the rod port (PSRVA).
 * Line losses: the listing takes the supply and return lines' flows from the
 * piston's motion (interpretation 3); so does this valve while one edge joins
 * each line to one chamber: P->A alone passes QCAP, P->B alone -QROD (B->T alone
 * QROD, A->T alone -QCAP). With both edges of a line open (inside an underlap)
 * the line carries the null leakage, a flow of the order of the underlap, and
 * its loss K Q|Q| is neglected (0), as is a shut line's. */
static void edge_line_flows(int edges, hyd_vars *v)
{
    const int pa = edges >> HYD_EDGE_PA & 1, pb = edges >> HYD_EDGE_PB & 1;
    const int at = edges >> HYD_EDGE_AT & 1, bt = edges >> HYD_EDGE_BT & 1;
    v->qsup = pa && !pb ? v->qcap : pb && !pa ? -v->qrod : 0.0;
    v->qret = bt && !at ? v->qrod : at && !bt ? -v->qcap : 0.0;
}

/* Eqs. (11)-(12) per edge: Q_e = g(o_e) KQSER orifice(dp_e) while edge e is
 * open, g the opening or valve.flow_curve's fraction; QVC = Q_PA - Q_AT,
 * QVR = Q_PB - Q_BT (into the chambers), and the source's and tank's flows
 * are the valve's own, QSUP = Q_PA + Q_PB, QRET = Q_AT + Q_BT (null leakage
 * included; the listing's piston flows know no leakage). */
static void meter_edges(const hyd_model *m, int edges, double yv, hyd_vars *v)
{
    const hyd_params *p = &m->p;
    double o[HYD_NEDGE], q[HYD_NEDGE];
    int e;
    hyd_valve_openings(p, yv, o);
    v->dpe[HYD_EDGE_PA] = v->psrvp - v->psrvb;
    v->dpe[HYD_EDGE_PB] = v->psrvp - v->psrva;
    v->dpe[HYD_EDGE_AT] = v->psrvb - v->psrvt;
    v->dpe[HYD_EDGE_BT] = v->psrva - v->psrvt;
    for (e = 0; e < HYD_NEDGE; e++) {
        const double g = m->curved ? hyd_valve_curve(&p->curve, m->curve_m, o[e]) : o[e];
        q[e] = edges >> e & 1 ? g * m->d.kqser * hyd_orifice(v->dpe[e], p->laminar_dp) : 0.0;
    }
    v->qvc = q[HYD_EDGE_PA] - q[HYD_EDGE_AT];
    v->qvr = q[HYD_EDGE_PB] - q[HYD_EDGE_BT];
    v->qsup = q[HYD_EDGE_PA] + q[HYD_EDGE_PB];
    v->qret = q[HYD_EDGE_AT] + q[HYD_EDGE_BT];
    /* Y: the supply edges' net opening (+ toward the cap) */
    v->y = (edges >> HYD_EDGE_PA & 1 ? o[HYD_EDGE_PA] : 0.0)
         - (edges >> HYD_EDGE_PB & 1 ? o[HYD_EDGE_PB] : 0.0);
    v->dp_a = v->dp_b = 0.0;
}

/* A segmented line (line.c) gives its valve-end pressure from its states in
 * place of eqs. (19)-(22), and the flow at its far end: what leaves the source
 * (QSUP) and enters the tank (QRET). Out of hyd_model_eval's way, so that the
 * paper's systems pay one test for them. */
COLD static void line_ports(const hyd_model *m, const double *s, hyd_vars *v)
{
    if (m->line_at[HYD_LINE_SUPPLY] >= 0) {
        v->qsup = line_q1(m, s, HYD_LINE_SUPPLY);
        v->psrvp = line_port(m, s, HYD_LINE_SUPPLY);
    }
    if (m->line_at[HYD_LINE_RETURN] >= 0) {
        v->qret = -line_q1(m, s, HYD_LINE_RETURN);
        v->psrvt = line_port(m, s, HYD_LINE_RETURN);
    }
    if (m->line_at[HYD_LINE_ROD] >= 0) v->psrva = line_port(m, s, HYD_LINE_ROD);
    if (m->line_at[HYD_LINE_CAP] >= 0) v->psrvb = line_port(m, s, HYD_LINE_CAP);
}

/* Eqs. (7)-(8) through a segmented cap or rod line: the chamber gets the line's
 * flow, and half a segment's oil is at its pressure (line.c). */
COLD static void line_chambers(const hyd_model *m, const double *s, hyd_vars *v)
{
    const double b = m->p.bulk;
    if (m->line_at[HYD_LINE_CAP] >= 0) {
        v->vcap += 0.5 * m->line[HYD_LINE_CAP].cap * b;
        v->pdcap = (-line_q1(m, s, HYD_LINE_CAP) - v->qcap - v->ql) * (b / v->vcap);
    }
    if (m->line_at[HYD_LINE_ROD] >= 0) {
        v->vrod += 0.5 * m->line[HYD_LINE_ROD].cap * b;
        v->pdrod = (-line_q1(m, s, HYD_LINE_ROD) + v->qrod + v->ql) * (b / v->vrod);
    }
}

void hyd_model_eval(const hyd_model *m, const hyd_mode *mode, const double *s,
                    double ycmd, hyd_vars *v)
{
    const hyd_params *p = &m->p;
    const hyd_derived *d = &m->d;
    const double x = s[HYD_X], xdot = s[HYD_XDOT];
    const double pcap = s[HYD_PCAP], prod = s[HYD_PROD];
    const double kq = d->kqser;

    v->ycmd = ycmd;
    {   /* eq. (10), or the second-order spool (valve.c) */
        hyd_spool sp;
        hyd_valve_spool(p, mode->rate, s[HYD_YV], p->vorder == 2 ? s[HYD_YVDOT] : 0.0, ycmd, &sp);
        v->ydot = sp.ydot;
        v->yfree = sp.free;
        v->yacc = sp.acc;
    }
    /* Y = DEAD(-DBAND, DBAND, YV), with the side frozen by the mode (the
     * four-edge valve sets its own, meter_edges) */
    v->y = mode->region > 0 ? s[HYD_YV] - p->dband
         : mode->region < 0 ? s[HYD_YV] + p->dband : 0.0;

    v->qcap = d->acap * xdot;                                     /* eq. (6) */
    v->qrod = d->arod * xdot;
    if (p->kind == HYD_ACT_ROTARY) {
        /* A motor's chambers keep their volume whatever the angle: VA, VB in
         * eqs. (7)-(8) are motor.volume_a, volume_b, not ACAP X, AROD (CYSTK - X). */
        v->vcap = p->mvola;
        v->vrod = p->mvolb;
    } else {
        v->vcap = d->acap * x;
        v->vrod = d->arod * (p->cystk - x);
    }
    v->ql = p->kqact * (pcap - prod);                             /* eq. (1) */

    {   /* eq. (18), or the pump's node (supply.c, pump.c) */
        const int at = hyd_model_state_at(m, HYD_PNODE);
        const double pnode = at >= 0 ? s[at] : 0.0;
        v->pacc = hyd_supply_pressure(p, d, s[HYD_DELVOL], pnode);
    }
    if (m->lapped) {
        edge_line_flows(mode->edges, v);
    } else {
        /* QSUP/QRET = FCNSW(Y, ...): the listing takes them from the piston motion. */
        v->qsup = mode->region > 0 ? v->qcap : mode->region < 0 ? -v->qrod : 0.0;
        v->qret = mode->region > 0 ? v->qrod : mode->region < 0 ? -v->qcap : 0.0;
    }
    v->psrvp = v->pacc - loss(p->kqsup, v->qsup);                 /* eq. (19) */
    v->psrvt = p->pret + loss(p->kqret, v->qret);                 /* eq. (22) */
    v->psrva = prod - loss(p->kqrod, v->qrod);                    /* eq. (21) */
    v->psrvb = pcap + loss(p->kqcap, v->qcap);                    /* eq. (20) */
    if (m->nline) line_ports(m, s, v);   /* segmented lines in place of those */

    if (m->lapped) {
        meter_edges(m, mode->edges, s[HYD_YV], v);
        /* a segmented supply or return line: its far end's flow is the source's */
        if (m->line_at[HYD_LINE_SUPPLY] >= 0) v->qsup = line_q1(m, s, HYD_LINE_SUPPLY);
        if (m->line_at[HYD_LINE_RETURN] >= 0) v->qret = -line_q1(m, s, HYD_LINE_RETURN);
    } else {
        /* valve.flow_curve: the rated-flow fraction of the opening Y (valve.c) */
        const double yq = !m->curved ? v->y
            : v->y >= 0 ? hyd_valve_curve(&p->curve, m->curve_m, v->y)
                        : -hyd_valve_curve(&p->curve, m->curve_m, -v->y);
        if (mode->region > 0) {        /* FLOW1 supply->cap, FLOW3 rod->return */
            v->dp_a = v->psrvp - v->psrvb;
            v->dp_b = v->psrva - v->psrvt;
            v->qvc = yq * kq * hyd_orifice(v->dp_a, p->laminar_dp);   /* eq. (11) */
            v->qvr = -yq * kq * hyd_orifice(v->dp_b, p->laminar_dp);  /* eq. (12) */
        } else if (mode->region < 0) { /* FLOW4 supply->rod, FLOW2 cap->return */
            v->dp_a = v->psrvp - v->psrva;
            v->dp_b = v->psrvb - v->psrvt;
            v->qvr = -yq * kq * hyd_orifice(v->dp_a, p->laminar_dp);
            v->qvc = yq * kq * hyd_orifice(v->dp_b, p->laminar_dp);
        } else {
            v->dp_a = v->dp_b = 0.0;
            v->qvc = v->qvr = 0.0;
        }
    }
    if (p->supply_kind == HYD_SUPPLY_PUMP) {   /* node continuity, pump.c */
        const int at = hyd_model_state_at(m, HYD_PDISP);
        v->qpump = hyd_pump_flow(p) * (at >= 0 ? s[at] : 1.0);
        v->pddisp = at >= 0
            ? (hyd_comp_target(p, mode->comp, v->pacc) - s[at]) / p->comp_tau : 0.0;
        v->qrelief = hyd_relief_flow(p, d, mode->relief, v->pacc);
        v->pdnode = hyd_node_dpdt(p, v->qpump, v->qrelief, v->qsup, v->pacc,
                                  d->vln20 + s[HYD_DELVOL], &v->qacc);
    } else {
        v->qpump = v->qrelief = v->pdnode = v->qacc = v->pddisp = 0.0;
    }

    v->fcyl = pcap * d->acap - prod * d->arod;                    /* eq. (9) */
    v->fvisc = d->kv * xdot;
    /* FTOTL = FCYL - FVISC - FSTAT with FSTAT along the rod, plus the external
     * force, spring and damper (load.c): the listing's line when they are 0 */
    v->ftotl = (v->fcyl - v->fvisc) + hyd_load_eval(p, d, x, xdot, m->fext, &v->load);
    /* a compliant end stop in contact pushes back (stop.c) */
    v->fstop = mode->contact ? hyd_stop_force(p, mode->contact, x, xdot) : 0.0;
    if (mode->contact) v->ftotl += v->fstop;
    /* FCF = RSW(STUCK, -FTOTL, FASF); FASF with a Stribeck curve (load.c) */
    v->fcf = mode->stuck ? -v->ftotl : hyd_friction_sliding(p, d, mode->fasf, xdot);
    v->xddot = (v->ftotl + v->fcf) / d->mtotl;

    v->pdcap = (v->qvc - v->qcap - v->ql) * (p->bulk / v->vcap);  /* eq. (7) */
    v->pdrod = (v->qvr + v->qrod + v->ql) * (p->bulk / v->vrod);  /* eq. (8) */
    if (m->nline) line_chambers(m, s, v);
}

/* The states before the segmented lines'. */
static int base_nstate(const hyd_model *m)
{
    return HYD_DELVOL + 1 + (m->p.vorder == 2) + (hyd_model_state_at(m, HYD_PNODE) >= 0)
         + (hyd_model_state_at(m, HYD_PDISP) >= 0);
}

int hyd_model_nstate(const hyd_model *m)
{
    return m->nstate;
}

int hyd_model_state_at(const hyd_model *m, int k)
{
    /* a pump's node has its own pressure state unless the accumulator holds it */
    const int spool = m->p.vorder == 2, pump = m->p.supply_kind == HYD_SUPPLY_PUMP && !m->p.pump_acc;
    if (k <= HYD_DELVOL) return k;
    if (k == HYD_YVDOT) return spool ? HYD_DELVOL + 1 : -1;
    if (k == HYD_PNODE) return pump ? HYD_DELVOL + 1 + spool : -1;
    if (k == HYD_PDISP)
        return m->p.supply_kind == HYD_SUPPLY_PUMP && m->p.comp_p > 0 ? HYD_DELVOL + 1 + spool + pump : -1;
    if (k >= HYD_LINE0 && k < HYD_NSTATE) {   /* line l, segment j, pressure or flow */
        const int r = k - HYD_LINE0, l = r / (2 * HYD_LINE_NMAX), j = r % (2 * HYD_LINE_NMAX) / 2;
        return m->line_at[l] >= 0 && j < m->line[l].n ? m->line_at[l] + 2 * j + r % 2 : -1;
    }
    return -1;
}

int hyd_model_state_of(const hyd_model *m, int i)
{
    int k, l;
    for (l = HYD_NLINE - 1; l >= 0; l--)   /* a line's entries: from its layout */
        if (m->line_at[l] >= 0 && i >= m->line_at[l])
            return i < m->line_at[l] + 2 * m->line[l].n
                 ? HYD_LINE_STATE(l, (i - m->line_at[l]) / 2, (i - m->line_at[l]) % 2) : -1;
    for (k = 0; k < HYD_LINE0; k++)
        if (hyd_model_state_at(m, k) == i) return k;
    return -1;
}

/* The spool's valve.c state as hyd_spool, from evaluated variables. */
static hyd_spool spool_of(const hyd_vars *v)
{
    hyd_spool sp;
    sp.ydot = v->ydot;
    sp.free = v->yfree;
    sp.acc = v->yacc;
    return sp;
}

/* The state index, bounds and unclamped derivative of limited integrator k. */
static int lim_state(int k)
{
    static const int idx[HYD_NLIM] = { HYD_YV, HYD_X, HYD_PCAP, HYD_PROD };
    return idx[k];
}

static void lim_bounds(const hyd_model *m, int k, double *lo, double *hi)
{
    switch (k) {
    case HYD_LIM_YV: *lo = -1.0; *hi = 1.0; break;
    case HYD_LIM_X: *lo = m->d.xmin; *hi = m->d.xmax; break;
    default: *lo = m->p.ll; *hi = m->p.ul; break;
    }
}

static double lim_deriv(int k, const double *s, const hyd_vars *v)
{
    switch (k) {
    case HYD_LIM_YV: return v->ydot;
    case HYD_LIM_X: return s[HYD_XDOT];
    case HYD_LIM_PCAP: return v->pdcap;
    default: return v->pdrod;
    }
}

static int inelastic_x(const hyd_model *m, int k)
{
    return k == HYD_LIM_X && m->p.end_stop == HYD_STOP_INELASTIC;
}

/* The compliant stop: x is no limited integrator; its limits are contact surfaces. */
static int compliant_x(const hyd_model *m, int k)
{
    return k == HYD_LIM_X && m->p.end_stop == HYD_STOP_COMPLIANT;
}

/* Eq. (18) needs gas left. QSUP comes from the piston's motion, so oil driven
 * back (motion against the valve) can exceed the gas volume, where PACC is NaN.
 * No physical state is there: the status says so (a solver retries a shorter
 * step, and fails the run when none stays in the gas). */
static int gas_status(const hyd_model *m, const double *s)
{
    return hyd_supply_defined(&m->p, &m->d, s[HYD_DELVOL]) ? HYD_RHS_OK : HYD_RHS_NO_GAS;
}

/* The segmented lines' derivatives (line.c): each between the pressure at its
 * far end and the flow the valve draws at its port (the valve's flows QVC, QVR
 * by the region's metering edges, into the cap and rod lines' ports). */
COLD static void line_rhs(const hyd_model *m, const hyd_mode *mode, const double *s,
                     const hyd_vars *v, double *dydt)
{
    int l;
    for (l = 0; l < HYD_NLINE; l++) {
        double pend, qport;
        if (m->line_at[l] < 0) continue;
        switch (l) {
        case HYD_LINE_SUPPLY:   /* P feeds the cap (region +1) or the rod (-1) */
            pend = v->pacc;
            qport = mode->region > 0 ? v->qvc : mode->region < 0 ? v->qvr : 0.0;
            break;
        case HYD_LINE_RETURN:   /* T takes the rod's (+1) or the cap's (-1) outflow */
            pend = m->p.pret;
            qport = mode->region > 0 ? v->qvr : mode->region < 0 ? v->qvc : 0.0;
            break;
        case HYD_LINE_CAP:
            pend = s[HYD_PCAP];
            qport = -v->qvc;
            break;
        default:
            pend = s[HYD_PROD];
            qport = -v->qvr;
            break;
        }
        hyd_line_rhs(&m->line[l], s + m->line_at[l], pend, qport, dydt + m->line_at[l]);
    }
}

/* dy/dt from an evaluated DERIVATIVE section, with held states frozen; its
 * status (HYD_RHS_*). */
static int rhs_of(const hyd_model *m, const hyd_mode *mode, const double *s,
                  const hyd_vars *v, double *dydt)
{
    dydt[HYD_YV] = mode->hold[HYD_LIM_YV] ? 0.0 : v->ydot;
    dydt[HYD_X] = (mode->hold[HYD_LIM_X] || mode->stop) ? 0.0 : s[HYD_XDOT];
    dydt[HYD_XDOT] = v->xddot;           /* 0 when stuck: FCF cancels FTOTL */
    dydt[HYD_PCAP] = mode->hold[HYD_LIM_PCAP] ? 0.0 : v->pdcap;
    dydt[HYD_PROD] = mode->hold[HYD_LIM_PROD] ? 0.0 : v->pdrod;
    /* eq. (16); a pump's accumulator gives its oil to the node (pump.c) */
    dydt[HYD_DELVOL] = m->p.supply_kind == HYD_SUPPLY_PUMP && m->p.pump_acc ? v->qacc : v->qsup;
    /* order 2: VV frozen against a spool stop or at the rate limit */
    if (m->p.vorder == 2)
        dydt[HYD_YVDOT] = mode->hold[HYD_LIM_YV] || mode->rate ? 0.0 : v->yacc;
    if (hyd_model_state_at(m, HYD_PNODE) >= 0)
        dydt[hyd_model_state_at(m, HYD_PNODE)] = v->pdnode;
    if (hyd_model_state_at(m, HYD_PDISP) >= 0)
        dydt[hyd_model_state_at(m, HYD_PDISP)] = v->pddisp;
    if (m->nline) line_rhs(m, mode, s, v, dydt);
    /* no gas: the NaN stays for callers that only read dydt */
    if (gas_status(m, s) != HYD_RHS_OK) {
        dydt[HYD_DELVOL] = NAN;
        return HYD_RHS_NO_GAS;
    }
    return HYD_RHS_OK;
}

/* The switching functions from an evaluated DERIVATIVE section. */
static void roots_of(const hyd_model *m, const hyd_mode *mode, const double *s,
                     const hyd_vars *v, double *g)
{
    int k;

    /* FIA = RSW(STUCK, ABS(FTOTL) - FSTK, XDOT); against an inelastic stop only a
     * pull away from it breaks the piston free. */
    if (mode->stuck)
        g[HYD_ROOT_FIA] = mode->stop ? -mode->stop * v->ftotl - m->d.fbrk
                                     : fabs(v->ftotl) - m->d.fbrk;
    else
        g[HYD_ROOT_FIA] = s[HYD_XDOT];

    for (k = 0; k < HYD_NLIM; k++) {
        double lo, hi, x = s[lim_state(k)];
        double *gl = &g[HYD_ROOT_LIM + 2 * k], *gh = gl + 1;
        lim_bounds(m, k, &lo, &hi);
        if (inelastic_x(m, k)) {
            *gl = mode->stop ? 1.0 : x - lo;
            *gh = mode->stop ? 1.0 : hi - x;
        } else if (compliant_x(m, k) || mode->hold[k] == 0) {   /* contact at a crossing */
            *gl = x - lo;
            *gh = hi - x;
        } else {           /* held: released when the derivative turns back */
            /* a second-order spool at its stop rests (VV = 0): its acceleration */
            double dv = k == HYD_LIM_YV && m->p.vorder == 2 ? v->yacc : lim_deriv(k, s, v);
            *gl = mode->hold[k] < 0 ? dv : 1.0;
            *gh = mode->hold[k] > 0 ? dv : 1.0;
        }
    }
    {
        hyd_spool sp = spool_of(v);
        hyd_valve_rate_roots(&m->p, mode->rate, &sp, &g[HYD_ROOT_RATE_LO], &g[HYD_ROOT_RATE_HI]);
    }
    /* the relief cracks (opens) as PNODE rises through PCRACK, shuts as it falls */
    g[HYD_ROOT_RELIEF] = m->p.supply_kind == HYD_SUPPLY_PUMP ? v->pacc - m->p.relief_crack : 1.0;
    /* the compensator's target has corners at PC - band and PC */
    if (hyd_model_state_at(m, HYD_PDISP) >= 0) {
        g[HYD_ROOT_COMP_LO] = v->pacc - (m->p.comp_p - m->p.comp_band);
        g[HYD_ROOT_COMP_HI] = v->pacc - m->p.comp_p;
    } else {
        g[HYD_ROOT_COMP_LO] = g[HYD_ROOT_COMP_HI] = 1.0;
    }

    if (m->lapped) {   /* each edge opening and closing, and its dp (as below) */
        double o[HYD_NEDGE];
        hyd_valve_openings(&m->p, s[HYD_YV], o);
        for (k = 0; k < HYD_NEDGE; k++) {
            g[HYD_ROOT_OPEN + k] = o[k];
            g[HYD_ROOT_EDGE_DP + k] = mode->edges >> k & 1 && m->p.laminar_dp <= 0 ? v->dpe[k] : 1.0;
        }
        g[HYD_ROOT_DB_LO] = g[HYD_ROOT_DB_HI] = g[HYD_ROOT_EDGE_A] = g[HYD_ROOT_EDGE_B] = 1.0;
        return;
    }
    for (k = 0; k < HYD_NEDGE; k++) g[HYD_ROOT_OPEN + k] = g[HYD_ROOT_EDGE_DP + k] = 1.0;
    g[HYD_ROOT_DB_LO] = s[HYD_YV] + m->p.dband;
    g[HYD_ROOT_DB_HI] = s[HYD_YV] - m->p.dband;
    /* The square root is not Lipschitz at dp = 0: restart the integrator there. */
    if (mode->region != 0 && m->p.laminar_dp <= 0) {
        g[HYD_ROOT_EDGE_A] = v->dp_a;
        g[HYD_ROOT_EDGE_B] = v->dp_b;
    } else {
        g[HYD_ROOT_EDGE_A] = g[HYD_ROOT_EDGE_B] = 1.0;
    }
}

int hyd_model_root_live(const hyd_model *m, int k)
{
    /* each test is the condition under which roots_of above sets g[k] to 1.0
     * whatever the mode and state (tests/c/test_roots.c holds them to it) */
    const int sqrt_law = m->p.laminar_dp <= 0;
    if (k < 0 || k >= HYD_NROOT) return 0;
    if (k >= HYD_ROOT_EDGE_DP) return m->lapped && sqrt_law;
    if (k >= HYD_ROOT_OPEN) return m->lapped;
    switch (k) {
    case HYD_ROOT_RATE_LO: case HYD_ROOT_RATE_HI: return m->p.rate_limit > 0;
    case HYD_ROOT_RELIEF: return m->p.supply_kind == HYD_SUPPLY_PUMP;
    case HYD_ROOT_COMP_LO: case HYD_ROOT_COMP_HI: return hyd_model_state_at(m, HYD_PDISP) >= 0;
    case HYD_ROOT_DB_LO: case HYD_ROOT_DB_HI: return !m->lapped;
    case HYD_ROOT_EDGE_A: case HYD_ROOT_EDGE_B: return !m->lapped && sqrt_law;
    default: return 1;   /* FIA and the limited states' bounds */
    }
}

void hyd_model_root_dirs(const hyd_model *m, const hyd_mode *mode, int *dir)
{
    int k;
    for (k = 0; k < HYD_NROOT; k++) dir[k] = 0;
    if (mode->stuck) dir[HYD_ROOT_FIA] = 1;            /* |FTOTL| rising past FSTK */
    for (k = 0; k < HYD_NLIM; k++) {
        int *dl = &dir[HYD_ROOT_LIM + 2 * k], *dh = dl + 1;
        if (compliant_x(m, k)) continue;               /* contact both ways */
        if (inelastic_x(m, k) || mode->hold[k] == 0) {
            /* reaching a bound: x - lo (hi - x) falling. Rising back through it
             * is a return from a dip past the bound that no event caught (a
             * restart left the state exactly at it, and the step's local error,
             * or a rounding, took it an inch-fraction beyond): no mode changes. */
            *dl = *dh = -1;
        } else {                                       /* held: the push turning inward */
            *dl = 1;
            *dh = -1;
        }
    }
}

int hyd_model_rhs(const hyd_model *m, const hyd_mode *mode, const double *s,
                  double ycmd, double *dydt)
{
    hyd_vars v;
    hyd_model_eval(m, mode, s, ycmd, &v);
    return rhs_of(m, mode, s, &v, dydt);
}

int hyd_model_rhs_from(const hyd_model *m, const hyd_mode *mode, const double *s,
                       const hyd_vars *v, double *dydt)
{
    return rhs_of(m, mode, s, v, dydt);
}

void hyd_model_roots_from(const hyd_model *m, const hyd_mode *mode, const double *s,
                          const hyd_vars *v, double *g)
{
    roots_of(m, mode, s, v, g);
}

int hyd_model_roots(const hyd_model *m, const hyd_mode *mode, const double *s,
                    double ycmd, double *g)
{
    hyd_vars v;
    hyd_model_eval(m, mode, s, ycmd, &v);
    roots_of(m, mode, s, &v, g);
    return gas_status(m, s);
}

int hyd_model_rhs_roots(const hyd_model *m, const hyd_mode *mode, const double *s,
                        double ycmd, double *dydt, double *g)
{
    hyd_vars v;
    hyd_model_eval(m, mode, s, ycmd, &v);
    roots_of(m, mode, s, &v, g);
    return rhs_of(m, mode, s, &v, dydt);
}

static int classify_region(double yv, double ydot, double dband)
{
    if (yv > dband || (yv == dband && ydot > 0)) return 1;
    if (yv < -dband || (yv == -dband && ydot < 0)) return -1;
    return 0;
}

static void rest_on_stop(hyd_mode *mode, double *s, int side, double bound)
{
    s[HYD_X] = bound;
    s[HYD_XDOT] = 0.0;
    mode->stuck = 1;
    mode->stop = side;
    mode->fasf = 0.0;
}

int hyd_model_event(const hyd_model *m, hyd_mode *mode, double *s, double ycmd,
                    const int *dir)
{
    hyd_vars v;
    int k, changes = 0;
    hyd_model_eval(m, mode, s, ycmd, &v);

    if (dir[HYD_ROOT_FIA]) {            /* DISCRETE STICK */
        if (mode->stuck) {
            mode->stuck = 0;
            mode->stop = 0;
        } else {
            mode->stuck = fabs(v.ftotl) < m->d.fbrk;
        }
        mode->fasf = mode->stuck ? 0.0 : copysign(m->d.fkin, -v.ftotl);
        s[HYD_XDOT] = 0.0;
        changes++;
    }
    for (k = 0; k < HYD_NLIM; k++) {
        int lo_hit = dir[HYD_ROOT_LIM + 2 * k], hi_hit = dir[HYD_ROOT_LIM + 2 * k + 1];
        double lo, hi;
        if (!lo_hit && !hi_hit) continue;
        lim_bounds(m, k, &lo, &hi);
        changes++;
        if (inelastic_x(m, k)) {
            if (!mode->stop) rest_on_stop(mode, s, lo_hit ? -1 : 1, lo_hit ? lo : hi);
        } else if (compliant_x(m, k)) {
            /* x - ALL falling (AUL - x falling) enters the lower (upper) stop */
            if (lo_hit) mode->contact = lo_hit < 0 ? -1 : 0;
            if (hi_hit) mode->contact = hi_hit < 0 ? 1 : 0;
        } else if (mode->hold[k] == 0) {
            mode->hold[k] = lo_hit ? -1 : 1;
            s[lim_state(k)] = lo_hit ? lo : hi;
            if (k == HYD_LIM_YV && m->p.vorder == 2) s[HYD_YVDOT] = 0.0;   /* spool stop */
        } else {
            mode->hold[k] = 0;
        }
    }
    if (dir[HYD_ROOT_RATE_LO] || dir[HYD_ROOT_RATE_HI]) {   /* spool rate limit, valve.c */
        if (mode->rate == 0) {
            mode->rate = dir[HYD_ROOT_RATE_HI] ? 1 : -1;
            if (m->p.vorder == 2) s[HYD_YVDOT] = mode->rate * m->p.rate_limit;
        } else {
            mode->rate = 0;
        }
    }
    if (dir[HYD_ROOT_RELIEF]) mode->relief = dir[HYD_ROOT_RELIEF] > 0;
    for (k = HYD_ROOT_DB_LO; k < HYD_NROOT; k++)
        if (dir[k]) changes++;          /* region follows from the state below */
    return changes + hyd_model_refresh(m, mode, s, ycmd);
}

int hyd_model_refresh(const hyd_model *m, hyd_mode *mode, double *s, double ycmd)
{
    hyd_vars v;
    int k, changes = 0, region;
    hyd_model_eval(m, mode, s, ycmd, &v);

    {   /* the spool's rate limit first: the spool velocity decides the region's tie */
        hyd_spool sp = spool_of(&v);
        int rate = hyd_valve_rate_mode(&m->p, mode->rate, m->p.vorder == 2 ? s[HYD_YVDOT] : 0.0, &sp);
        if (rate != mode->rate) {
            mode->rate = rate;
            if (rate && m->p.vorder == 2) s[HYD_YVDOT] = rate * m->p.rate_limit;
            hyd_model_eval(m, mode, s, ycmd, &v);
            changes++;
        }
    }
    if (m->p.supply_kind == HYD_SUPPLY_PUMP) {   /* relief open past crack, or at it and rising */
        const double dp = v.pacc - m->p.relief_crack;
        int open = dp > 0 || (dp == 0 && (mode->relief ? v.pdnode >= 0 : v.pdnode > 0));
        if (open != mode->relief) {
            mode->relief = open;
            hyd_model_eval(m, mode, s, ycmd, &v);
            changes++;
        }
    }
    if (hyd_model_state_at(m, HYD_PDISP) >= 0) {   /* the compensator's region */
        const int comp = hyd_comp_region(&m->p, v.pacc);
        if (comp != mode->comp) {
            mode->comp = comp;
            hyd_model_eval(m, mode, s, ycmd, &v);
            changes++;
        }
    }
    if (m->lapped) {   /* the four-edge valve: which edges are open */
        const int edges = hyd_valve_edges(&m->p, s[HYD_YV], v.ydot);
        if (edges != mode->edges) { mode->edges = edges; changes++; }
    } else {
        region = classify_region(s[HYD_YV], v.ydot, m->p.dband);
        if (region != mode->region) { mode->region = region; changes++; }
    }

    /* A stuck piston whose net force exceeds the breakaway force is not stuck; on
     * an inelastic stop only a pull away from the stop counts. */
    if (mode->stuck && (mode->stop ? -mode->stop * v.ftotl : fabs(v.ftotl)) > m->d.fbrk) {
        mode->stop = 0;
        mode->stuck = 0;
        mode->fasf = copysign(m->d.fkin, -v.ftotl);
        changes++;
    }
    if (changes) hyd_model_eval(m, mode, s, ycmd, &v);

    for (k = 0; k < HYD_NLIM; k++) {
        const int i = lim_state(k);
        double lo, hi, dv = lim_deriv(k, s, &v);
        /* For x a zero velocity says nothing; the acceleration decides. */
        double d2 = k == HYD_LIM_X ? v.xddot : k == HYD_LIM_YV ? v.yacc : 0.0;
        int out_lo = dv < 0 || (dv == 0 && d2 < 0);
        int out_hi = dv > 0 || (dv == 0 && d2 > 0);
        lim_bounds(m, k, &lo, &hi);
        if (inelastic_x(m, k)) {
            if (mode->stop) continue;
            if (s[i] <= lo && out_lo) { rest_on_stop(mode, s, -1, lo); changes++; }
            else if (s[i] >= hi && out_hi) { rest_on_stop(mode, s, 1, hi); changes++; }
            continue;
        }
        if (compliant_x(m, k)) {
            /* in contact beyond a limit; at the limit (within rounding of the
             * located root) the motion decides */
            const double tol = 1e-12 * (fabs(hi) + 1.0);
            int c = s[i] < lo - tol || (s[i] <= lo + tol && out_lo) ? -1
                  : s[i] > hi + tol || (s[i] >= hi - tol && out_hi) ? 1 : 0;
            if (c != mode->contact) { mode->contact = c; changes++; }
            continue;
        }
        if (mode->hold[k] == 0) {
            if (s[i] <= lo && out_lo) { mode->hold[k] = -1; s[i] = lo; changes++; }
            else if (s[i] >= hi && out_hi) { mode->hold[k] = 1; s[i] = hi; changes++; }
            if (mode->hold[k] && k == HYD_LIM_YV && m->p.vorder == 2) s[HYD_YVDOT] = 0.0;
        } else if ((mode->hold[k] < 0 && out_hi) || (mode->hold[k] > 0 && out_lo)) {
            mode->hold[k] = 0;
            changes++;
        }
    }
    return changes;
}

void hyd_model_lines_rest(const hyd_model *m, double *s)
{
    int l, j;
    for (l = 0; l < HYD_NLINE; l++) {
        double pend;
        if (m->line_at[l] < 0) continue;
        if (l == HYD_LINE_SUPPLY) {
            const int at = hyd_model_state_at(m, HYD_PNODE);
            pend = hyd_supply_pressure(&m->p, &m->d, s[HYD_DELVOL], at >= 0 ? s[at] : 0.0);
        } else {
            pend = l == HYD_LINE_RETURN ? m->p.pret : l == HYD_LINE_CAP ? s[HYD_PCAP] : s[HYD_PROD];
        }
        for (j = 0; j < m->line[l].n; j++) {
            s[m->line_at[l] + 2 * j] = pend;
            s[m->line_at[l] + 2 * j + 1] = 0.0;
        }
    }
}

void hyd_model_initial(const hyd_model *m, double ycmd, double *s, hyd_mode *mode)
{
    int k;
    s[HYD_YV] = 0.0;
    s[HYD_X] = m->d.x0;
    s[HYD_XDOT] = 0.0;
    /* IPCAP/IPROD balance the static load at x0, the run's external force at
     * t = 0 included (= the derived ipcap, iprod when it is 0) */
    hyd_load_balance(&m->p, &m->d, hyd_load_static(&m->p, &m->d, m->d.x0, m->fext),
                     &s[HYD_PCAP], &s[HYD_PROD]);
    s[HYD_DELVOL] = 0.0;
    if (m->p.vorder == 2) s[HYD_YVDOT] = 0.0;   /* the spool starts at rest */
    /* the pump's node starts at the system pressure, relief shut (the refresh opens
     * it when that is past crack) */
    if (hyd_model_state_at(m, HYD_PNODE) >= 0) s[hyd_model_state_at(m, HYD_PNODE)] = m->p.poilcg;
    mode->rate = 0;
    mode->relief = 0;
    mode->comp = 0;
    /* a compensated pump starts at the displacement it asks for at supply.pressure */
    if (hyd_model_state_at(m, HYD_PDISP) >= 0) {
        mode->comp = hyd_comp_region(&m->p, m->p.poilcg);
        s[hyd_model_state_at(m, HYD_PDISP)] = hyd_comp_target(&m->p, mode->comp, m->p.poilcg);
    }
    hyd_model_lines_rest(m, s);         /* the valve is shut: no flow in the lines */
    mode->stuck = 1;                    /* STUCK = XDOT .EQ. 0.0 */
    mode->stop = 0;
    mode->fasf = 0.0;
    for (k = 0; k < HYD_NLIM; k++) mode->hold[k] = 0;
    mode->region = 0;
    mode->edges = 0;
    mode->contact = 0;
    hyd_model_refresh(m, mode, s, ycmd);
}

void hyd_model_outputs(const hyd_model *m, const hyd_mode *mode, double t,
                       const double *s, double ycmd, double *row)
{
    hyd_vars v;
    double dydt[HYD_NSTATE];
    const double c = m->p.cnvrt;
    hyd_model_eval(m, mode, s, ycmd, &v);
    rhs_of(m, mode, s, &v, dydt);
    row[HYD_COL_T] = t;
    row[HYD_COL_YCMD] = ycmd;
    row[HYD_COL_YV] = s[HYD_YV];
    row[HYD_COL_YVDOT] = dydt[HYD_YV];
    row[HYD_COL_PNODE] = v.pacc;         /* the node is the source for the other kinds */
    row[HYD_COL_QPUMP] = v.qpump;
    row[HYD_COL_QRELIEF] = v.qrelief;
    row[HYD_COL_QPUMPG] = v.qpump / c;
    row[HYD_COL_QRELIEFG] = v.qrelief / c;
    row[HYD_COL_PDISP] = hyd_model_state_at(m, HYD_PDISP) >= 0 ? s[hyd_model_state_at(m, HYD_PDISP)]
                       : m->p.supply_kind == HYD_SUPPLY_PUMP ? 1.0 : 0.0;
    row[HYD_COL_Y] = v.y;
    row[HYD_COL_X] = s[HYD_X];
    row[HYD_COL_XDOT] = s[HYD_XDOT];
    row[HYD_COL_XDDOT] = dydt[HYD_XDOT];
    row[HYD_COL_XG] = dydt[HYD_XDOT] / m->p.accg;
    row[HYD_COL_PCAP] = s[HYD_PCAP];
    row[HYD_COL_PROD] = s[HYD_PROD];
    row[HYD_COL_PACC] = v.pacc;
    /* Cylinder flows positive into the chamber (section 4.1); the listing's QROD
     * is the flow out of the rod side, hence the sign. */
    row[HYD_COL_QCAP] = v.qcap;
    row[HYD_COL_QROD] = -v.qrod;
    row[HYD_COL_QSUP] = v.qsup;
    row[HYD_COL_QRET] = v.qret;
    row[HYD_COL_QCAPG] = v.qcap / c;
    row[HYD_COL_QRODG] = -v.qrod / c;
    row[HYD_COL_QSUPG] = v.qsup / c;
    row[HYD_COL_QRETG] = v.qret / c;
    row[HYD_COL_QL] = v.ql;
    row[HYD_COL_STUCK] = mode->stuck ? 1.0 : 0.0;
    row[HYD_COL_DELVOL] = s[HYD_DELVOL];
    row[HYD_COL_FTOTL] = v.ftotl;
    row[HYD_COL_FCF] = v.fcf;
    row[HYD_COL_FLOAD] = v.load.fext;
    row[HYD_COL_FSPRING] = v.load.fspring;
    row[HYD_COL_FDAMP] = v.load.fdamp;
    row[HYD_COL_FSTOP] = v.fstop;
    row[HYD_COL_PSRVP] = v.psrvp;
    row[HYD_COL_PSRVT] = v.psrvt;
    row[HYD_COL_PSRVA] = v.psrva;
    row[HYD_COL_PSRVB] = v.psrvb;
    /* a motor's names for X, XDOT and eq. (9)'s FCYL = D (PA - PB) */
    row[HYD_COL_THETA] = s[HYD_X];
    row[HYD_COL_OMEGA] = s[HYD_XDOT];
    row[HYD_COL_RPM] = s[HYD_XDOT] * (60.0 / (2.0 * 3.14159265358979323846));
    row[HYD_COL_TORQUE] = v.fcyl;
}
