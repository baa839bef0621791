/* schema.c: the parameter table, its rules and the cross-field rules (see
 * schema.h). To add a parameter: a member in hyd_params (params.h), one row
 * here, a row in docs/MODEL.md's parameter table; see docs/EXTENDING.md. */
#include "schema.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "numtext.h"
#include "units.h"

static const double PI = 3.14159265358979323846;

#define IN HYD_M_PER_IN
#define LBF HYD_N_PER_LBF
#define PSI HYD_PA_PER_PSI
#define IN3 HYD_M3_PER_IN3

/* Where a member lands: its name and offset, written once. */
#define AT(member) #member, offsetof(hyd_params, member)
#define D HYD_STORE_DOUBLE

static const char *const actuator_kinds[] = { "linear", "rotary", NULL };
static const char *const end_stops[] = { "listing", "inelastic", "compliant", NULL };
/* enum hyd_supply_kind (supply.h), in its order */
static const char *const supply_kinds[] = { "accumulator", "ideal", "pump", NULL };
static const char *const pump_accs[] = { "none", "node", NULL };

/* A segmented line's three fields: a sub-table piping.<name> of the section
 * (a dotted key), given whole or not at all (hyd_param_sub_absent). */
#define LINE(name, i) \
    { "piping", name ".length", AT(line[i].length), D, "in", "m", IN, NULL, "-", \
      name " line as segments: its length", HYD_RULE_POS, NULL, NULL }, \
    { "piping", name ".diameter", AT(line[i].diameter), D, "in", "m", IN, NULL, "-", \
      name " line as segments: its inside diameter", HYD_RULE_POS, NULL, NULL }, \
    { "piping", name ".segments", AT(line[i].segments), D, "-", "-", 1, NULL, "-", \
      name " line as segments: how many lumped segments N (2 states each)", HYD_RULE_SEGMENTS, NULL, NULL }

/* Gauge, absolute and differential pressures convert alike (a scale, no offset).
 * The gal and gpm fields convert with the set's own gallon (si_per). */
const hyd_param_field hyd_param_fields[] = {
    { "valve", "rated_flow", AT(servfl), D, "gpm", "m^3/s", IN3, "constants.in3s_per_gpm",
      "SERVFL", "servovalve flow at rated pressure drop", HYD_RULE_POS, NULL, NULL },
    { "valve", "rated_dp", AT(servpr), D, "psid", "Pa (diff)", PSI, NULL,
      "SERVPR", "servovalve pressure drop at rated flow", HYD_RULE_POS, NULL, NULL },
    { "valve", "deadband", AT(dband), D, "-", "-", 1, NULL,
      "DBAND", "spool overlap, fraction of full opening (give this or lap)", HYD_RULE_FRAC, "lap", NULL },
    /* Per metering edge (valve.c, model.c's four-edge valve); a uniform lap d >= 0
     * is the deadband d. A = cap port, B = rod port. */
    { "valve", "lap", AT(lap), HYD_STORE_LAP, "-", "-", 1, NULL,
      "-", "overlap of each metering edge P->A, P->B, A->T, B->T, fraction of full opening: "
      "+ overlap, - underlap (give this or deadband)", HYD_RULE_LAP, "deadband", NULL },
    { "valve", "flow_curve", AT(curve), HYD_STORE_CURVE, "-", "-", 1, NULL,
      "-", "each edge's rated-flow fraction by its opening, { { 0, 0 }, { opening, fraction }, ... } "
      "(monotone cubic between the points); absent = linear", HYD_RULE_CURVE, NULL, NULL },
    /* Table I gives the bandwidth, the listing TAU: tau = 1/(2 pi f). */
    { "valve", "bandwidth_hz", AT(tau), HYD_STORE_INV_2PI, "Hz", "Hz", 1, NULL,
      "-", "servovalve bandwidth f; tau = 1/(2 pi f) (give this or tau)", HYD_RULE_POS, "tau", NULL },
    { "valve", "tau", AT(tau), D, "s", "s", 1, NULL,
      "TAU", "servovalve time constant (give this or bandwidth_hz)", HYD_RULE_POS, "bandwidth_hz", NULL },
    { "valve", "laminar_dp", AT(laminar_dp), D, "psid", "Pa (diff)", PSI, NULL,
      "-", "laminar transition of the orifice law; 0 = pure square root", HYD_RULE_NONNEG, NULL, NULL },
    /* Spool dynamics (src/model/valve.c): the listing's lag, or a catalogue's wn, zeta. */
    { "valve", "order", AT(vorder), D, "-", "-", 1, NULL,
      "-", "spool dynamics: 1 first-order lag (tau), 2 second order (wn_hz, zeta)", HYD_RULE_ORDER, NULL, NULL },
    { "valve", "wn_hz", AT(wn_hz), D, "Hz", "Hz", 1, NULL,
      "-", "order 2: spool natural frequency (0 with order 1)", HYD_RULE_NONNEG, NULL, NULL },
    { "valve", "zeta", AT(zeta), D, "-", "-", 1, NULL,
      "-", "order 2: spool damping ratio (0 with order 1)", HYD_RULE_NONNEG, NULL, NULL },
    { "valve", "rate_limit", AT(rate_limit), D, "1/s", "1/s", 1, NULL,
      "-", "spool velocity limit, fraction of full stroke per s; 0 = none", HYD_RULE_NONNEG, NULL, NULL },
    { "accumulator", "volume", AT(volacc), D, "gal", "m^3", IN3, "constants.in3_per_gal",
      "VOLACC", "accumulator volume", HYD_RULE_POS, NULL, NULL },
    { "accumulator", "precharge", AT(pn2chg), D, "psia", "Pa (abs)", PSI, NULL,
      "PN2CHG", "initial nitrogen charge", HYD_RULE_POS, NULL, NULL },
    { "accumulator", "gamma", AT(gamm), D, "-", "-", 1, NULL,
      "GAMM", "ratio of specific heats of the gas", HYD_RULE_GAMMA, NULL, NULL },
    { "piping", "k_supply", AT(kqsup), D, "lbf s^2/in^8", "Pa s^2/m^6", PSI / (IN3 * IN3), NULL,
      "KQSUP", "supply line loss, DP = K Q|Q|", HYD_RULE_NONNEG, NULL, NULL },
    { "piping", "k_return", AT(kqret), D, "lbf s^2/in^8", "Pa s^2/m^6", PSI / (IN3 * IN3), NULL,
      "KQRET", "return line loss", HYD_RULE_NONNEG, NULL, NULL },
    { "piping", "k_cap", AT(kqcap), D, "lbf s^2/in^8", "Pa s^2/m^6", PSI / (IN3 * IN3), NULL,
      "KQCAP", "cap line loss", HYD_RULE_NONNEG, NULL, NULL },
    { "piping", "k_rod", AT(kqrod), D, "lbf s^2/in^8", "Pa s^2/m^6", PSI / (IN3 * IN3), NULL,
      "KQROD", "rod line loss", HYD_RULE_NONNEG, NULL, NULL },
    /* piping.<line> = { length, diameter, segments }: a segmented line (line.c)
     * in place of that line's K Q|Q| loss; the table absent (all 0 here) = the loss */
    LINE("supply", 0), LINE("return", 1), LINE("cap", 2), LINE("rod", 3),
    { "supply", "pressure", AT(poilcg), D, "psig", "Pa (gauge)", PSI, NULL,
      "POILCG", "initial system (supply) pressure", HYD_RULE_POS, NULL, NULL },
    { "supply", "return_pressure", AT(pret), D, "psig", "Pa (gauge)", PSI, NULL,
      "PRET", "return pressure", HYD_RULE_NONNEG, NULL, NULL },
    { "supply", "kind", AT(supply_kind), HYD_STORE_INT, "-", "-", 1, NULL,
      "-", "\"accumulator\" (the listing's gas accumulator), \"ideal\" (constant supply.pressure) "
      "or \"pump\" (pump + relief into a node)", HYD_RULE_ENUM, NULL, supply_kinds },
    /* supply.kind = "pump" (src/model/pump.c); unused by the other kinds */
    { "pump", "flow", AT(pump_flow), D, "gpm", "m^3/s", IN3, "constants.in3s_per_gpm",
      "-", "pump delivery; 0 = displacement x speed_rpm", HYD_RULE_NONNEG, NULL, NULL },
    { "pump", "displacement", AT(pump_disp), D, "in^3", "m^3", IN3, NULL,
      "-", "pump displacement per revolution (with speed_rpm, when flow = 0)", HYD_RULE_NONNEG, NULL, NULL },
    { "pump", "speed_rpm", AT(pump_rpm), D, "rpm", "rpm", 1, NULL,
      "-", "pump shaft speed", HYD_RULE_NONNEG, NULL, NULL },
    { "pump", "node_volume", AT(node_vol), D, "in^3", "m^3", IN3, NULL,
      "-", "oil volume of the pressure-line node between pump and valve", HYD_RULE_POS, NULL, NULL },
    { "pump", "accumulator", AT(pump_acc), HYD_STORE_INT, "-", "-", 1, NULL,
      "-", "\"none\" or \"node\" (the accumulator.* gas accumulator on the pump's node)",
      HYD_RULE_ENUM, NULL, pump_accs },
    { "pump", "compensator_pressure", AT(comp_p), D, "psig", "Pa (gauge)", PSI, NULL,
      "-", "pressure-compensated pump: zero displacement at this pressure; 0 = fixed displacement",
      HYD_RULE_NONNEG, NULL, NULL },
    { "pump", "compensator_band", AT(comp_band), D, "psid", "Pa (diff)", PSI, NULL,
      "-", "compensator: full displacement this far below compensator_pressure", HYD_RULE_NONNEG, NULL, NULL },
    { "pump", "compensator_tau", AT(comp_tau), D, "s", "s", 1, NULL,
      "-", "compensator: time constant of the displacement's first-order response", HYD_RULE_NONNEG, NULL, NULL },
    { "relief", "crack_pressure", AT(relief_crack), D, "psig", "Pa (gauge)", PSI, NULL,
      "-", "relief valve cracking pressure", HYD_RULE_POS, NULL, NULL },
    { "relief", "full_flow_pressure", AT(relief_full), D, "psig", "Pa (gauge)", PSI, NULL,
      "-", "relief pressure passing the whole pump flow (linear from crack; give this or gradient)",
      HYD_RULE_POS, "gradient", NULL },
    { "relief", "gradient", AT(relief_grad), D, "psi/(in^3/s)", "Pa s/m^3", PSI / IN3, NULL,
      "-", "relief pressure rise per flow past crack, QR = (P - crack)/gradient "
      "(give this or full_flow_pressure)", HYD_RULE_POS, "full_flow_pressure", NULL },
    { "fluid", "bulk_modulus", AT(bulk), D, "psi", "Pa", PSI, NULL,
      "B", "fluid bulk modulus", HYD_RULE_POS, NULL, NULL },
    /* the segmented lines' inertance and friction (line.c) */
    { "fluid", "density", AT(rho), D, "lbf s^2/in^4", "kg/m^3", LBF / (IN * IN * IN * IN), NULL,
      "-", "fluid mass density", HYD_RULE_POS, NULL, NULL },
    { "fluid", "viscosity", AT(nu), D, "in^2/s", "m^2/s", IN * IN, NULL,
      "-", "fluid kinematic viscosity", HYD_RULE_POS, NULL, NULL },
    { "actuator", "kind", AT(kind), HYD_STORE_INT, "-", "-", 1, NULL,
      "-", "\"linear\" (the paper's cylinder) or \"rotary\" (a hydraulic motor: the motor.* fields)",
      HYD_RULE_ENUM, NULL, actuator_kinds },
    { "actuator", "length", AT(cystk), D, "in", "m", IN, NULL,
      "CYSTK", "cylinder length", HYD_RULE_POS, NULL, NULL },
    { "actuator", "bore", AT(cydia), D, "in", "m", IN, NULL,
      "CYDIA", "piston diameter", HYD_RULE_POS, NULL, NULL },
    { "actuator", "rod", AT(roddia), D, "in", "m", IN, NULL,
      "RODDIA", "rod diameter", HYD_RULE_NONNEG, NULL, NULL },
    /* A through-rod (double-rod) cylinder: ACAP loses the cap rod's section. */
    { "actuator", "rod_cap", AT(rodcap), D, "in", "m", IN, NULL,
      "-", "diameter of a rod on the cap side (double-rod cylinder); 0 = single rod", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "weight_piston", AT(wactr), D, "lbf", "N", LBF, NULL,
      "WACTR", "piston and rod weight", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "weight_load", AT(wload), D, "lbf", "N", LBF, NULL,
      "WLOAD", "load weight", HYD_RULE_NONNEG, NULL, NULL },
    /* Gravity along the rod is (WACTR + WLOAD) sin(angle); the mass does not change. */
    { "actuator", "angle_deg", AT(angle), D, "deg", "deg", 1, NULL,
      "-", "rod angle above horizontal: 90 vertical, extending upward (the paper's); 0 horizontal",
      HYD_RULE_ANGLE, NULL, NULL },
    { "actuator", "viscous", AT(kfv), D, "lbf s/in", "N s/m", LBF / IN, NULL,
      "KFV", "viscous damping", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "stick_force", AT(fstk), D, "lbf", "N", LBF, NULL,
      "FSTK", "sticking (breakaway) force", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "coulomb", AT(fcol), D, "lbf", "N", LBF, NULL,
      "FCOL", "Coulomb friction force", HYD_RULE_NONNEG, NULL, NULL },
    /* Optional Stribeck curve (load.c): breakaway -> Coulomb with speed. */
    { "actuator", "stribeck_velocity", AT(vstrib), D, "in/s", "m/s", IN, NULL,
      "-", "Stribeck velocity: moving friction FCOL + (FSTK - FCOL) exp(-(xdot/v)^2); 0 = constant FCOL",
      HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "leakage", AT(kqact), D, "in^5/(lbf s)", "m^5/(N s)", IN3 / PSI, NULL,
      "KQACT", "piston seal leakage, QL = K (PCAP - PROD)", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "stroke_min", AT(all), D, "in", "m", IN, NULL,
      "ALL", "lower limit of the X integrator", HYD_RULE_POS, NULL, NULL },
    { "actuator", "stroke_max", AT(aul), D, "in", "m", IN, NULL,
      "AUL", "upper limit of the X integrator", HYD_RULE_POS, NULL, NULL },
    { "actuator", "x0", AT(ix), D, "in", "m", IN, NULL,
      "IX", "initial position (clamped to the stroke limits)", HYD_RULE_ANY, NULL, NULL },
    { "actuator", "end_stop", AT(end_stop), HYD_STORE_INT, "-", "-", 1, NULL,
      "-", "\"listing\" (x held, XDOT integrates) or \"inelastic\" (velocity zeroed)",
      HYD_RULE_ENUM, NULL, end_stops },
    /* The compliant stop (stop.c): spring and damper beyond ALL and AUL. */
    { "actuator", "stop_stiffness", AT(kstop), D, "lbf/in", "N/m", LBF / IN, NULL,
      "-", "compliant end stop stiffness (end_stop = \"compliant\")", HYD_RULE_NONNEG, NULL, NULL },
    { "actuator", "stop_damping", AT(cstop), D, "lbf s/in", "N s/m", LBF / IN, NULL,
      "-", "compliant end stop damping (end_stop = \"compliant\")", HYD_RULE_NONNEG, NULL, NULL },
    /* A rotary actuator (actuator.kind = "rotary"): the linear model with both
     * areas = D, mass -> inertia, x -> angle, force -> torque, constant volumes
     * (model.c, params.c; docs/MODEL.md section 10). All 0 for a linear one. */
    { "motor", "displacement", AT(mdisp), D, "in^3/rad", "m^3/rad", IN3, NULL,
      "-", "motor displacement D: torque D (PA - PB), flow D omega", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "inertia", AT(minert), D, "lbf in s^2", "kg m^2", LBF * IN, NULL,
      "-", "inertia of the rotor and load", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "viscous", AT(mvisc), D, "lbf in s/rad", "N m s/rad", LBF * IN, NULL,
      "-", "viscous torque coefficient", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "coulomb", AT(mcol), D, "lbf in", "N m", LBF * IN, NULL,
      "-", "Coulomb friction torque", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "stick_torque", AT(mstk), D, "lbf in", "N m", LBF * IN, NULL,
      "-", "sticking (breakaway) torque", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "volume_a", AT(mvola), D, "in^3", "m^3", IN3, NULL,
      "-", "port A chamber volume (fed like the cap side)", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "volume_b", AT(mvolb), D, "in^3", "m^3", IN3, NULL,
      "-", "port B chamber volume (fed like the rod side)", HYD_RULE_NONNEG, NULL, NULL },
    { "motor", "angle_min", AT(mthmin), D, "rad", "rad", 1, NULL,
      "-", "lower angle limit; angle_min = angle_max = 0: unlimited", HYD_RULE_ANY, NULL, NULL },
    { "motor", "angle_max", AT(mthmax), D, "rad", "rad", 1, NULL,
      "-", "upper angle limit; angle_min = angle_max = 0: unlimited", HYD_RULE_ANY, NULL, NULL },
    { "motor", "theta0", AT(mth0), D, "rad", "rad", 1, NULL,
      "-", "initial angle (clamped to the angle limits)", HYD_RULE_ANY, NULL, NULL },
    /* The load besides gravity (src/model/load.c): spring and damper to ground. */
    { "load", "spring_rate", AT(kspr), D, "lbf/in", "N/m", LBF / IN, NULL,
      "-", "spring to ground, force -k (x - spring_x0)", HYD_RULE_NONNEG, NULL, NULL },
    { "load", "spring_x0", AT(xspr), D, "in", "m", IN, NULL,
      "-", "the spring's free position", HYD_RULE_ANY, NULL, NULL },
    { "load", "damping", AT(cdamp), D, "lbf s/in", "N s/m", LBF / IN, NULL,
      "-", "damper to ground, force -c xdot", HYD_RULE_NONNEG, NULL, NULL },
    { "limits", "p_min", AT(ll), D, "psig", "Pa (gauge)", PSI, NULL,
      "LL", "lower limit of the pressure integrators", HYD_RULE_ANY, NULL, NULL },
    { "limits", "p_max", AT(ul), D, "psig", "Pa (gauge)", PSI, NULL,
      "UL", "upper limit of the pressure integrators", HYD_RULE_POS, NULL, NULL },
    { "constants", "atm", AT(atm), D, "psia", "Pa (abs)", PSI, NULL,
      "ATM", "local atmospheric pressure", HYD_RULE_POS, NULL, NULL },
    { "constants", "g", AT(accg), D, "in/s^2", "m/s^2", IN, NULL,
      "ACCG", "gravitational acceleration", HYD_RULE_POS, NULL, NULL },
    { "constants", "in3_per_gal", AT(inpgal), D, "in^3/gal", "in^3/gal", 1, NULL,
      "INPGAL", "cubic inches per gallon", HYD_RULE_POS, NULL, NULL },
    { "constants", "in3s_per_gpm", AT(cnvrt), D, "(in^3/s)/gpm", "(in^3/s)/gpm", 1, NULL,
      "CNVRT", "in^3/s per gal/min", HYD_RULE_POS, NULL, NULL },
};
const size_t hyd_param_nfields = sizeof hyd_param_fields / sizeof hyd_param_fields[0];

#undef LINE
const char *const hyd_lap_keys[HYD_NEDGE] = { "pa", "pb", "at", "bt" };

#undef D
#undef AT

const hyd_param_field *hyd_param_find(const char *section, const char *key)
{
    size_t i;
    for (i = 0; i < hyd_param_nfields; i++)
        if (strcmp(hyd_param_fields[i].section, section) == 0
            && strcmp(hyd_param_fields[i].key, key) == 0)
            return &hyd_param_fields[i];
    return NULL;
}

const hyd_param_field *hyd_param_find_path(const char *path)
{
    size_t i, n;
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        n = strlen(f->section);
        if (strncmp(path, f->section, n) == 0 && path[n] == '.' && strcmp(path + n + 1, f->key) == 0)
            return f;
    }
    return NULL;
}

static const char *const rule_names[] = { "any", "pos", "nonneg", "frac", "gamma", "angle",
    "order", "segments", "enum", "lap", "curve" };
#define STR_(x) #x
#define STR(x) STR_(x)
/* 1.4 for nitrogen; 5/3 (monatomic ideal gas) is the physical ceiling, 2 leaves
 * room for real-gas fits while keeping VLN20^GAMM (eq. 14) far from overflow. */
static const char *const rule_texts[] = { "a finite number", "a finite number > 0",
    "a finite number >= 0", "a number in [0, 1)", "a number in (1, 2]", "a number in [-90, 90]", "1 or 2",
    "an integer in [1, " STR(HYD_LINE_NMAX) "]",
    "", "a table { pa =, pb =, at =, bt = } of numbers in (-1, 1)",
    "an array of 2 to 32 points { opening, fraction }, increasing from { 0, 0 }" };

const char *hyd_rule_name(int rule)
{
    return rule >= 0 && rule <= HYD_RULE_CURVE ? rule_names[rule] : "?";
}

const char *hyd_param_rule_text(const hyd_param_field *f, char *buf, size_t n)
{
    size_t i, len = 0;
    if (n == 0) return buf;
    buf[0] = 0;
    if (f->rule != HYD_RULE_ENUM) {
        snprintf(buf, n, "%s", rule_texts[f->rule]);
        return buf;
    }
    for (i = 0; f->choices[i]; i++) {   /* "a", "a" or "b", "a", "b" or "c" */
        const char *sep = i == 0 ? "" : f->choices[i + 1] ? ", " : " or ";
        int w = snprintf(buf + len, n - len, "%s\"%s\"", sep, f->choices[i]);
        if (w < 0 || (size_t)w >= n - len) break;
        len += (size_t)w;
    }
    return buf;
}

int hyd_rule_ok(int rule, double v)
{
    if (!isfinite(v)) return 0;
    switch (rule) {
    case HYD_RULE_ANY: return 1;
    case HYD_RULE_POS: return v > 0;
    case HYD_RULE_NONNEG: return v >= 0;
    case HYD_RULE_FRAC: return v >= 0 && v < 1;
    case HYD_RULE_GAMMA: return v > 1 && v <= 2;
    case HYD_RULE_ANGLE: return v >= -90 && v <= 90;
    case HYD_RULE_ORDER: return v == 1 || v == 2;
    case HYD_RULE_SEGMENTS: return v == floor(v) && v >= 1 && v <= HYD_LINE_NMAX;
    default: return 0;
    }
}

void hyd_param_store(hyd_params *p, const hyd_param_field *f, double v)
{
    char *at = (char *)p + f->off;
    switch (f->store) {
    case HYD_STORE_INV_2PI: *(double *)at = 1.0 / (2.0 * PI * v); break;
    case HYD_STORE_INT: *(int *)at = (int)v; break;
    case HYD_STORE_LAP: case HYD_STORE_CURVE: break;   /* tables: the binding reads them */
    default: *(double *)at = v; break;
    }
}

double hyd_param_load(const hyd_params *p, const hyd_param_field *f)
{
    const char *at = (const char *)p + f->off;
    switch (f->store) {
    case HYD_STORE_INV_2PI: return 1.0 / (2.0 * PI * *(const double *)at);
    case HYD_STORE_INT: return *(const int *)at;
    case HYD_STORE_LAP: case HYD_STORE_CURVE: return 0.0;
    default: return *(const double *)at;
    }
}

int hyd_param_sub_absent(const hyd_params *p, const hyd_param_field *f)
{
    const char *dot = strchr(f->key, '.');
    size_t i, n;
    if (!dot) return 0;
    n = (size_t)(dot - f->key) + 1;   /* "supply." */
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *g = &hyd_param_fields[i];
        if (strcmp(g->section, f->section) == 0 && strncmp(g->key, f->key, n) == 0
            && hyd_param_load(p, g) != 0)
            return 0;
    }
    return 1;
}

int hyd_param_choice(const hyd_param_field *f, const char *name)
{
    int i;
    for (i = 0; f->choices && f->choices[i]; i++)
        if (strcmp(f->choices[i], name) == 0) return i;
    return -1;
}

void hyd_param_problem_format(const hyd_param_problem *pb, const char *lv, const char *rv,
                              char *buf, size_t n)
{
    char l[HYD_NUMTEXT_SIZE], r[HYD_NUMTEXT_SIZE], path[64];
    const char *lhs = pb->lhs;
    if (n == 0) return;
    if (!lhs) {
        snprintf(path, sizeof path, "%s.%s", pb->field ? pb->field->section : "?",
                 pb->field ? pb->field->key : "?");
        lhs = path;
    }
    if (!lv) { hyd_numtext(l, pb->lhs_value); lv = l; }
    if (!rv) { hyd_numtext(r, pb->rhs_value); rv = r; }
    if (pb->kind == HYD_PROBLEM_MISSING) {
        snprintf(buf, n, "missing parameter %s (%s, %s)", lhs,
                 pb->field ? pb->field->meaning : "?", pb->unit ? pb->unit : "-");
    } else if (pb->kind == HYD_PROBLEM_ALT) {
        /* Both given (a preset has one, the user set the other): say which to clear,
         * and that hyd.merge drops the other by itself. */
        if (strcmp(lv, "nil") != 0 && strcmp(rv, "nil") != 0)
            snprintf(buf, n, "%s = %s, %s = %s: expected exactly one of them; clear one "
                     "(set %s = nil to keep %s, or %s = nil to keep %s), or set it with "
                     "hyd.merge(p, { ... }), which drops the other", lhs, lv, pb->rhs, rv,
                     pb->rhs, lhs, lhs, pb->rhs);
        else
            snprintf(buf, n, "%s = %s, %s = %s: expected exactly one of them", lhs, lv,
                     pb->rhs, rv);
    } else {
        snprintf(buf, n, "%s = %s: expected%s%s%s%s%s%s%s%s%s", lhs, lv,
                 pb->expect[0] ? " " : "", pb->expect,
                 pb->rhs ? " " : "", pb->rhs ? pb->rhs : "", pb->rhs ? " = " : "",
                 pb->rhs ? rv : "", pb->note ? pb->note : "",
                 pb->unit ? " (" : "", pb->unit ? pb->unit : "");
        if (pb->unit && strlen(buf) + 1 < n) strcat(buf, ")");
    }
}

/* --- derived quantities ------------------------------------------------------- */

#define AT(member) offsetof(hyd_derived, member)
const hyd_derived_field hyd_derived_fields[] = {
    { "acap", AT(acap), "in^2", "ACAP = (PI/4) CYDIA^2", "cap-side piston area (less a cap-side rod's)" },
    { "arod", AT(arod), "in^2", "AROD = ACAP - (PI/4) RODDIA^2", "rod-side piston area" },
    { "fstat", AT(fstat), "lbf", "FSTAT = WACTR + WLOAD",
      "static (gravity) force along the rod, times sin(actuator.angle_deg)" },
    { "mtotl", AT(mtotl), "lbf s^2/in", "MTOTL = FSTAT/ACCG", "moving mass, (WACTR + WLOAD)/ACCG at any angle" },
    { "kqser", AT(kqser), "in^4/(s lbf^0.5)", "KQSER = CNVRT SERVFL / SQRT(SERVPR)",
      "valve flow coefficient Kv, eq. (13)" },
    { "vln20", AT(vln20), "in^3", "VLN20 = VOLACC INPGAL PN2CHG / (POILCG + ATM)",
      "initial gas volume" },
    { "kaccm", AT(kaccm), "psia in^(3 gamma)", "KACCM = (POILCG + ATM) VLN20^GAMM",
      "isentropic constant P V^gamma, eq. (14)" },
    { "iprod", AT(iprod), "psig", "IPROD = (POILCG ACAP - FSTAT)/(AROD + ACAP)",
      "initial rod-side pressure" },
    { "ipcap", AT(ipcap), "psig", "IPCAP = POILCG - IPROD", "initial cap-side pressure" },
    { "x0", AT(x0), "in", "X = LIMINT(XDOT, IX, ALL, AUL)",
      "initial position: IX clamped to [ALL, AUL]" },
};
#undef AT
const size_t hyd_derived_nfields = sizeof hyd_derived_fields / sizeof hyd_derived_fields[0];
