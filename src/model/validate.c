/* validate.c: the validator of parameter sets: every field's own rule (from the
 * schema's table, schema.c), the cross-field rules, and that what the INITIAL
 * section derives (params.c) is usable. One definition for the C core and for
 * hyd.params (through hyd.core.check_params). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "params.h"
#include "schema.h"
#include "supply.h"

/* Fills pb for "<lhs> = lv: expected <expect> [<rhs> = rv]<note>"; returns -1. */
static int bad(hyd_param_problem *pb, const char *lhs, double lv, const char *expect,
               const char *rhs, double rv, const char *note)
{
    memset(pb, 0, sizeof *pb);
    pb->kind = HYD_PROBLEM_VALUE;
    pb->field = lhs ? hyd_param_find_path(lhs) : NULL;
    pb->lhs = lhs;
    pb->lhs_value = lv;
    pb->expect = expect;
    pb->rhs = rhs;
    pb->rhs_value = rv;
    pb->note = note;
    return -1;
}

const char *const hyd_param_cross_rules[] = {
    "exactly one of valve.tau and valve.bandwidth_hz",
    "valve.order = 2: valve.wn_hz > 0 and valve.zeta > 0",
    "exactly one of valve.deadband and valve.lap; valve.lap.pa, .pb, .at, .bt each in (-1, 1)",
    "valve.flow_curve: 2 to 32 points { opening, fraction }, the first { 0, 0 }, openings increasing, "
    "fractions not decreasing (monotonic), the last fraction > 0",
    "supply.kind = \"pump\": pump.flow > 0, or pump.displacement > 0 and pump.speed_rpm > 0",
    "supply.kind = \"pump\": supply.return_pressure < relief.crack_pressure < relief.full_flow_pressure "
    "(exactly one of relief.full_flow_pressure and relief.gradient)",
    "pump.compensator_pressure > 0 (with a pump): pump.compensator_band > 0 and pump.compensator_tau > 0",
    "actuator.rod < actuator.bore",
    "actuator.rod_cap < actuator.bore",
    "every motor.* field 0 when actuator.kind = \"linear\"",
    "motor.displacement, motor.inertia, motor.volume_a, motor.volume_b > 0 when actuator.kind = \"rotary\"",
    "no linear-only load when actuator.kind = \"rotary\": actuator.rod_cap, actuator.stribeck_velocity, "
    "load.spring_rate, load.damping 0, actuator.end_stop not \"compliant\"",
    "motor.coulomb <= motor.stick_torque",
    "motor.angle_min < motor.angle_max, or both 0 (unlimited)",
    "actuator.stop_stiffness > 0 when actuator.end_stop = \"compliant\"",
    "actuator.stroke_min < actuator.stroke_max < actuator.length",
    "0 <= actuator.x0 <= actuator.length",
    "actuator.weight_piston + actuator.weight_load > 0",
    "actuator.coulomb <= actuator.stick_force",
    "supply.return_pressure < supply.pressure",
    "accumulator.precharge < supply.pressure + constants.atm (absolute)",
    "limits.p_min >= -constants.atm (no pressure below vacuum)",
    "limits.p_min < limits.p_max",
    "constants.in3s_per_gpm = constants.in3_per_gal / 60 (within 1 %)",
    "the derived areas, mass, valve coefficient, gas volume and P V^gamma finite and > 0",
    "the initial chamber pressures (INITIAL's IPROD, IPCAP) within [limits.p_min, limits.p_max]",
    NULL
};

/* The five motor rules of the list above, in its order. */
static int motor_check(const hyd_params *p, hyd_param_problem *pb)
{
    static const struct { const char *name; size_t off; } mf[] = {
        { "motor.displacement", offsetof(hyd_params, mdisp) },
        { "motor.inertia", offsetof(hyd_params, minert) },
        { "motor.volume_a", offsetof(hyd_params, mvola) },
        { "motor.volume_b", offsetof(hyd_params, mvolb) },
        { "motor.viscous", offsetof(hyd_params, mvisc) },
        { "motor.coulomb", offsetof(hyd_params, mcol) },
        { "motor.stick_torque", offsetof(hyd_params, mstk) },
        { "motor.angle_min", offsetof(hyd_params, mthmin) },
        { "motor.angle_max", offsetof(hyd_params, mthmax) },
        { "motor.theta0", offsetof(hyd_params, mth0) },
    };
    static const struct { const char *name; size_t off; } lin[] = {
        { "actuator.rod_cap", offsetof(hyd_params, rodcap) },
        { "actuator.stribeck_velocity", offsetof(hyd_params, vstrib) },
        { "load.spring_rate", offsetof(hyd_params, kspr) },
        { "load.damping", offsetof(hyd_params, cdamp) },
    };
    size_t i;
#define FIELD(t, k) (*(const double *)((const char *)(p) + (t)[k].off))
    if (p->kind != HYD_ACT_ROTARY) {
        /* a motor's field on a cylinder would be silently ignored */
        for (i = 0; i < sizeof mf / sizeof mf[0]; i++)
            if (FIELD(mf, i) != 0)
                return bad(pb, mf[i].name, FIELD(mf, i), "0 with actuator.kind = \"linear\" "
                           "(a motor field; set actuator.kind = \"rotary\")", NULL, 0, NULL);
        return 0;
    }
    for (i = 0; i < 4; i++)     /* D, J and the volumes of eqs. (6)-(9) */
        if (!(FIELD(mf, i) > 0))
            return bad(pb, mf[i].name, FIELD(mf, i), "> 0 with actuator.kind = \"rotary\"",
                       NULL, 0, NULL);
    for (i = 0; i < sizeof lin / sizeof lin[0]; i++)
        if (FIELD(lin, i) != 0)
            return bad(pb, lin[i].name, FIELD(lin, i), "0 with actuator.kind = \"rotary\" "
                       "(a linear actuator's field)", NULL, 0, NULL);
#undef FIELD
    if (p->end_stop == HYD_STOP_COMPLIANT)
        return bad(pb, "actuator.end_stop", p->end_stop, "\"listing\" or \"inelastic\" with "
                   "actuator.kind = \"rotary\" (a compliant stop is linear)", NULL, 0, NULL);
    if (!(p->mcol <= p->mstk))
        return bad(pb, "motor.coulomb", p->mcol, "at most", "motor.stick_torque", p->mstk, NULL);
    if (!hyd_motor_unlimited(p) && !(p->mthmin < p->mthmax))
        return bad(pb, "motor.angle_min", p->mthmin, "less than", "motor.angle_max", p->mthmax,
                   " (or both 0: unlimited)");
    return 0;
}

/* valve.lap's range and valve.flow_curve's shape (their structure is the
 * reader's: l_schema.c). Paths like "valve.lap.pa" and "valve.flow_curve[3][2]"
 * are built in pb->text (lhs, then rhs after its NUL). */
static int valve_tables_check(const hyd_params *p, hyd_param_problem *pb)
{
    const hyd_curve *c = &p->curve;
    int e, k;
    for (e = 0; p->lap_given && e < HYD_NEDGE; e++)
        if (!(p->lap[e] > -1 && p->lap[e] < 1)) {
            bad(pb, NULL, p->lap[e], "a number in (-1, 1) (+ overlap, - underlap, fraction of full "
                "opening)", NULL, 0, NULL);
            snprintf(pb->text, sizeof pb->text, "valve.lap.%s", hyd_lap_keys[e]);
            pb->lhs = pb->text;
            return -1;
        }
    if (c->n == 0) return 0;
    if (c->n < 2 || c->n > HYD_CURVE_MAX)
        return bad(pb, "valve.flow_curve", c->n, "2 to 32 points", NULL, 0, NULL);
    for (k = 0; k < c->n; k++) {
        /* point k + 1's opening (j = 1) or fraction (j = 2) against point k's */
        int j = 0, w;
        double v = 0;
        if (!isfinite(c->x[k]) || !isfinite(c->q[k])) {
            j = isfinite(c->x[k]) ? 2 : 1;
            bad(pb, NULL, j == 1 ? c->x[k] : c->q[k], "a finite number", NULL, 0, NULL);
        } else if (k == 0 && (c->x[0] != 0 || c->q[0] != 0)) {
            j = c->x[0] != 0 ? 1 : 2;
            bad(pb, NULL, j == 1 ? c->x[0] : c->q[0], "0 (the curve starts at { 0, 0 }: a covered "
                "edge passes nothing)", NULL, 0, NULL);
        } else if (k > 0 && !(c->x[k] > c->x[k - 1])) {
            j = 1;
            v = c->x[k - 1];
            bad(pb, NULL, c->x[k], "greater than", "", v, " (openings increasing)");
        } else if (k > 0 && !(c->q[k] >= c->q[k - 1])) {
            j = 2;
            v = c->q[k - 1];
            bad(pb, NULL, c->q[k], "at least", "", v, " (a monotonic curve: fractions never decrease)");
        }
        if (!j) continue;
        w = snprintf(pb->text, sizeof pb->text, "valve.flow_curve[%d][%d]", k + 1, j);
        pb->lhs = pb->text;
        if (pb->rhs) {   /* the previous point's entry */
            snprintf(pb->text + w + 1, sizeof pb->text - (size_t)w - 1, "valve.flow_curve[%d][%d]", k, j);
            pb->rhs = pb->text + w + 1;
        }
        return -1;
    }
    if (!(c->q[c->n - 1] > 0)) {
        bad(pb, NULL, c->q[c->n - 1], "> 0 (the valve passes some flow)", NULL, 0, NULL);
        snprintf(pb->text, sizeof pb->text, "valve.flow_curve[%d][2]", c->n);
        pb->lhs = pb->text;
        return -1;
    }
    return 0;
}

/* The rules above in code, in that order (the first, about which fields are
 * given, belongs to whoever reads a table: see l_system.c). */
static int cross_check(const hyd_params *p, const hyd_derived *d, hyd_param_problem *pb)
{
    static const char *const lt = "less than";
    const double pabs = p->poilcg + p->atm;
    static const struct { const char *name; size_t off; } derived[] = {
        { "derived piston area (actuator.bore)", offsetof(hyd_derived, acap) },
        { "derived rod-side area (actuator.bore, actuator.rod)", offsetof(hyd_derived, arod) },
        { "derived moving mass (actuator.weight_piston + actuator.weight_load) / constants.g",
          offsetof(hyd_derived, mtotl) },
        { "derived valve coefficient KQSER (valve.rated_flow, valve.rated_dp, eq. 13)",
          offsetof(hyd_derived, kqser) },
        { "derived initial gas volume VLN20 (accumulator.volume, accumulator.precharge, eq. 14)",
          offsetof(hyd_derived, vln20) },
        { "derived accumulator constant KACCM = P V^gamma (accumulator.*, eq. 14)",
          offsetof(hyd_derived, kaccm) },
    };
    size_t i;

    /* A second-order spool needs its natural frequency and damping (valve.c). */
    if (p->vorder == 2 && !(p->wn_hz > 0))
        return bad(pb, "valve.wn_hz", p->wn_hz, "> 0 with valve.order = 2", NULL, 0, NULL);
    if (p->vorder == 2 && !(p->zeta > 0))
        return bad(pb, "valve.zeta", p->zeta, "> 0 with valve.order = 2", NULL, 0, NULL);
    if (valve_tables_check(p, pb)) return -1;
    /* A pump delivers: its flow, or displacement and speed (pump.c). */
    if (p->supply_kind == HYD_SUPPLY_PUMP && !(p->pump_flow > 0)) {
        if (!(p->pump_disp > 0))
            return bad(pb, "pump.displacement", p->pump_disp,
                       "> 0 with supply.kind = \"pump\" and pump.flow = 0", NULL, 0, NULL);
        if (!(p->pump_rpm > 0))
            return bad(pb, "pump.speed_rpm", p->pump_rpm,
                       "> 0 with supply.kind = \"pump\" and pump.flow = 0", NULL, 0, NULL);
    }
    /* The relief's characteristic rises from crack to full flow (pump.c divides by it). */
    if (p->supply_kind == HYD_SUPPLY_PUMP && !(p->relief_crack > p->pret))
        return bad(pb, "relief.crack_pressure", p->relief_crack, "greater than",
                   "supply.return_pressure", p->pret, NULL);
    if (p->supply_kind == HYD_SUPPLY_PUMP && !(p->relief_grad > 0) && !(p->relief_full > p->relief_crack))
        return bad(pb, "relief.full_flow_pressure", p->relief_full, "greater than",
                   "relief.crack_pressure", p->relief_crack, NULL);
    /* A compensator needs its band and time constant (pump.c divides by both). */
    if (p->supply_kind == HYD_SUPPLY_PUMP && p->comp_p > 0 && !(p->comp_band > 0))
        return bad(pb, "pump.compensator_band", p->comp_band,
                   "> 0 with pump.compensator_pressure > 0", NULL, 0, NULL);
    if (p->supply_kind == HYD_SUPPLY_PUMP && p->comp_p > 0 && !(p->comp_tau > 0))
        return bad(pb, "pump.compensator_tau", p->comp_tau,
                   "> 0 with pump.compensator_pressure > 0", NULL, 0, NULL);
    if (!(p->roddia < p->cydia))
        return bad(pb, "actuator.rod", p->roddia, lt, "actuator.bore", p->cydia, NULL);
    /* a cap-side rod as wide as the bore leaves the cap chamber no area */
    if (!(p->rodcap < p->cydia))
        return bad(pb, "actuator.rod_cap", p->rodcap, lt, "actuator.bore", p->cydia, NULL);
    if (motor_check(p, pb)) return -1;
    /* a compliant stop without stiffness would let the piston through the cylinder */
    if (p->end_stop == HYD_STOP_COMPLIANT && !(p->kstop > 0))
        return bad(pb, "actuator.stop_stiffness", p->kstop, "> 0 with actuator.end_stop = "
                   "\"compliant\"", NULL, 0, NULL);
    if (!(p->all < p->aul))
        return bad(pb, "actuator.stroke_min", p->all, lt, "actuator.stroke_max", p->aul, NULL);
    /* Strictly: at x = length the rod chamber has no volume, eq. (8) divides by it. */
    if (!(p->aul < p->cystk))
        return bad(pb, "actuator.stroke_max", p->aul, lt, "actuator.length", p->cystk, NULL);
    if (!(p->ix >= 0 && p->ix <= p->cystk))
        return bad(pb, "actuator.x0", p->ix, "a position in the cylinder, [0,", "actuator.length",
                   p->cystk, "]");
    if (!(p->wactr + p->wload > 0))
        return bad(pb, "actuator.weight_piston + actuator.weight_load", p->wactr + p->wload,
                   "> 0", NULL, 0, NULL);
    /* Kinetic friction above the breakaway force would push the piston against the
     * net force that freed it (and chatter at every velocity reversal). */
    if (!(p->fcol <= p->fstk))
        return bad(pb, "actuator.coulomb", p->fcol, "at most", "actuator.stick_force", p->fstk, NULL);
    if (!(p->pret < p->poilcg))
        return bad(pb, "supply.return_pressure", p->pret, lt, "supply.pressure", p->poilcg, NULL);
    if (!(p->pn2chg < pabs))
        return bad(pb, "accumulator.precharge", p->pn2chg, lt, "supply.pressure + constants.atm",
                   pabs, " (the absolute system pressure, psia)");
    if (!(p->ll >= -p->atm))
        return bad(pb, "limits.p_min", p->ll, "at least", "-constants.atm", -p->atm,
                   " (absolute vacuum)");
    if (!(p->ll < p->ul))
        return bad(pb, "limits.p_min", p->ll, lt, "limits.p_max", p->ul, NULL);
    /* CNVRT converts gal/min to in^3/s: it is INPGAL / 60 (3.85 = 231 / 60). */
    if (!(fabs(p->cnvrt - p->inpgal / 60) <= 1e-2 * (p->inpgal / 60)))
        return bad(pb, "constants.in3s_per_gpm", p->cnvrt, "", "constants.in3_per_gal / 60",
                   p->inpgal / 60, " (within 1 %)");
    /* What INITIAL derives must be finite: fields far beyond physics overflow. */
    for (i = 0; i < sizeof derived / sizeof derived[0]; i++) {
        const double v = *(const double *)((const char *)d + derived[i].off);
        if (!(isfinite(v) && v > 0))
            return bad(pb, derived[i].name, v, "a finite number > 0", NULL, 0, NULL);
    }
    /* INITIAL's chamber pressures must lie inside the pressure integrators' limits. */
    if (!(d->iprod >= p->ll))
        return bad(pb, "initial rod pressure IPROD (from supply.pressure and the weights)",
                   d->iprod, "at least", "limits.p_min", p->ll, NULL);
    if (!(d->iprod <= p->ul))
        return bad(pb, "initial rod pressure IPROD (from supply.pressure and the weights)",
                   d->iprod, "at most", "limits.p_max", p->ul, NULL);
    if (!(d->ipcap >= p->ll))
        return bad(pb, "initial cap pressure IPCAP (from supply.pressure and the weights)",
                   d->ipcap, "at least", "limits.p_min", p->ll, NULL);
    if (!(d->ipcap <= p->ul))
        return bad(pb, "initial cap pressure IPCAP (from supply.pressure and the weights)",
                   d->ipcap, "at most", "limits.p_max", p->ul, NULL);
    return 0;
}

/* Whether f's alternative holds a value of its own (a member of its own, nonzero). */
static int alt_given(const hyd_params *p, const hyd_param_field *f)
{
    const hyd_param_field *g = hyd_param_find(f->section, f->alt);
    return g && g->off != f->off && *(const double *)((const char *)p + g->off) != 0;
}

static double v0(const hyd_params *p, const hyd_param_field *f)
{
    return *(const double *)((const char *)p + f->off);
}

int hyd_params_check(const hyd_params *p, hyd_param_problem *pb)
{
    hyd_derived d;
    size_t i;
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        double v;
        /* the stored value: a bandwidth is checked as the tau it became */
        if (f->store != HYD_STORE_DOUBLE) continue;
        /* a sub-table left out (a line without segments) has no values to check;
         * in one given, its fields' own values first, then its zeros (below) */
        if (hyd_param_sub_absent(p, f) || (strchr(f->key, '.') && v0(p, f) == 0)) continue;
        v = *(const double *)((const char *)p + f->off);
        /* an alternative left out (relief.gradient beside full_flow_pressure) stays 0 */
        if (f->alt && v == 0 && alt_given(p, f)) continue;
        if (!hyd_rule_ok(f->rule, v)) {
            bad(pb, NULL, v, "", NULL, 0, NULL);
            pb->field = f;
            pb->expect = hyd_param_rule_text(f, pb->text, sizeof pb->text);
            pb->unit = f->unit;
            return -1;
        }
    }
    for (i = 0; i < hyd_param_nfields; i++) {   /* a sub-table's fields given as 0 */
        const hyd_param_field *f = &hyd_param_fields[i];
        if (f->store == HYD_STORE_DOUBLE && strchr(f->key, '.') && !hyd_param_sub_absent(p, f)
            && !hyd_rule_ok(f->rule, v0(p, f))) {
            bad(pb, NULL, 0.0, "", NULL, 0, NULL);
            pb->field = f;
            pb->expect = hyd_param_rule_text(f, pb->text, sizeof pb->text);
            pb->unit = f->unit;
            return -1;
        }
    }
    if (p->end_stop != HYD_STOP_LISTING && p->end_stop != HYD_STOP_INELASTIC
        && p->end_stop != HYD_STOP_COMPLIANT)
        return bad(pb, "actuator.end_stop", p->end_stop, "0 (listing), 1 (inelastic) or 2 (compliant)",
                   NULL, 0, NULL);
    if (p->kind != HYD_ACT_LINEAR && p->kind != HYD_ACT_ROTARY)
        return bad(pb, "actuator.kind", p->kind, "0 (linear) or 1 (rotary)", NULL, 0, NULL);
    if (p->supply_kind < HYD_SUPPLY_ACCUMULATOR || p->supply_kind > HYD_SUPPLY_PUMP)
        return bad(pb, "supply.kind", p->supply_kind, "0 (accumulator), 1 (ideal) or 2 (pump)",
                   NULL, 0, NULL);
    hyd_params_initial(p, &d);
    return cross_check(p, &d, pb);
}

/* The validator is the schema's (every field's rule, then the cross-field rules):
 * this is the last guard for tables that reach the core without hyd.params. */
int hyd_params_derive(const hyd_params *p, hyd_derived *d, char *err, int n)
{
    hyd_param_problem pb;
    if (hyd_params_check(p, &pb) != 0) {
        if (err && n > 0) hyd_param_problem_format(&pb, NULL, NULL, err, (size_t)n);
        return -1;
    }
    hyd_params_initial(p, d);
    return 0;
}
