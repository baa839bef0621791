/* test_schema.c: the parameter schema (src/model/schema.c) and the validator
 * (validate.c) without Lua: each row finds itself and stores/loads its value at
 * its own place; each cross-field rule refuses a set that breaks it with a message
 * naming the field; the problem messages' three shapes. Parameters: Table I, by
 * hand (fixtures.h). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "check.h"
#include "model/schema.h"
#include "fixtures.h"

static void test_rows(void)
{
    size_t i;
    char path[64];
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        snprintf(path, sizeof path, "%s.%s", f->section, f->key);
        CHECK(hyd_param_find(f->section, f->key) == f);
        CHECK(hyd_param_find_path(path) == f);
        CHECK(f->unit && f->si_unit && f->listing && f->meaning && f->cfield);
        CHECK(f->si_factor > 0);
        CHECK(f->si_per == NULL || hyd_param_find_path(f->si_per) != NULL);
        /* alternatives name each other; they share a member (tau) or have one each */
        if (f->alt) CHECK(strcmp(hyd_param_find(f->section, f->alt)->alt, f->key) == 0);
        if (f->rule == HYD_RULE_ENUM) CHECK(f->choices && f->choices[0] && f->store == HYD_STORE_INT);
    }
    CHECK(hyd_param_find("valve", "bandwith_hz") == NULL);
    CHECK(hyd_param_find_path("valve") == NULL);
    CHECK(hyd_param_find_path("valve.tau.x") == NULL);
}

/* Storing a value and loading it back gives it again, and touches nothing else. */
static void test_store_load(void)
{
    size_t i;
    for (i = 0; i < hyd_param_nfields; i++) {
        const hyd_param_field *f = &hyd_param_fields[i];
        hyd_params p = table1(), q = table1();
        double v = f->rule == HYD_RULE_ENUM ? 1 : 0.123;
        hyd_param_store(&p, f, v);
        if (f->store == HYD_STORE_LAP || f->store == HYD_STORE_CURVE) {
            /* table fields are no numbers: the binding reads them (l_schema.c) */
            CHECK(hyd_param_load(&p, f) == 0.0);
            CHECK(memcmp(&p, &q, sizeof p) == 0);
            continue;
        }
        if (f->store == HYD_STORE_INV_2PI) CHECK_REL(v, hyd_param_load(&p, f), 1e-15);
        else CHECK(hyd_param_load(&p, f) == v);
        hyd_param_store(&p, f, hyd_param_load(&q, f));   /* back as it was */
        if (f->store == HYD_STORE_INV_2PI) hyd_param_store(&p, hyd_param_find("valve", "tau"), q.tau);
        CHECK(memcmp(&p, &q, sizeof p) == 0);
    }
    CHECK(hyd_param_choice(hyd_param_find("actuator", "end_stop"), "inelastic") == HYD_STOP_INELASTIC);
    CHECK(hyd_param_choice(hyd_param_find("actuator", "end_stop"), "elastic") == -1);
}

/* The message hyd_params_check's first problem gives for p. */
static const char *problem(const hyd_params *p, char *buf, size_t n)
{
    hyd_param_problem pb;
    buf[0] = 0;
    if (hyd_params_check(p, &pb) == 0) return NULL;
    hyd_param_problem_format(&pb, NULL, NULL, buf, n);
    return buf;
}

static void test_cross_rules(void)
{
    char buf[512];
    hyd_params p;
    const char *m;
#define REFUSED(stmt, name) \
    (p = table1(), stmt, m = problem(&p, buf, sizeof buf), \
     CHECK(m != NULL && strstr(m, name) != NULL && strstr(m, "expected") != NULL))
    p = table1();
    CHECK(problem(&p, buf, sizeof buf) == NULL);
    REFUSED(p.vorder = 2, "valve.wn_hz = 0: expected > 0 with valve.order = 2");
    REFUSED((p.vorder = 2, p.wn_hz = 60), "valve.zeta = 0: expected > 0 with valve.order = 2");
    REFUSED(p.vorder = 3, "valve.order = 3: expected 1 or 2");
    REFUSED(p.roddia = 2.0, "actuator.rod = 2: expected less than actuator.bore = 2");
    REFUSED(p.all = 16.5, "actuator.stroke_min");
    REFUSED(p.aul = 17.0, "actuator.stroke_max");
    REFUSED(p.ix = -0.5, "actuator.x0");
    REFUSED(p.ix = 17.5, "actuator.x0");
    REFUSED((p.wactr = 0, p.wload = 0), "actuator.weight_piston + actuator.weight_load");
    REFUSED(p.fcol = 76.0, "actuator.coulomb = 76: expected at most actuator.stick_force = 75");
    REFUSED(p.pret = 3000.0, "supply.return_pressure");
    REFUSED(p.pn2chg = 3014.7, "accumulator.precharge");
    REFUSED(p.ll = -20.0, "limits.p_min = -20: expected at least -constants.atm = -14.7");
    REFUSED(p.ul = 4.0, "limits.p_min");
    REFUSED(p.cnvrt = 4.0, "constants.in3s_per_gpm");
    REFUSED(p.volacc = 1e300, "KACCM");
    REFUSED(p.wload = 1e5, "IPROD");
    REFUSED(p.poilcg = 9000.0, "limits.p_max");
    REFUSED(p.servfl = -1.0, "valve.rated_flow = -1: expected a finite number > 0 (gpm)");
    REFUSED(p.dband = NAN, "valve.deadband");
    REFUSED(p.end_stop = 7, "actuator.end_stop");
    REFUSED(p.rodcap = 2.0, "actuator.rod_cap = 2: expected less than actuator.bore = 2");
    REFUSED(p.angle = 91.0, "actuator.angle_deg = 91: expected a number in [-90, 90] (deg)");
    REFUSED(p.kspr = -1.0, "load.spring_rate = -1: expected a finite number >= 0 (lbf/in)");
    REFUSED(p.cdamp = -1.0, "load.damping = -1: expected a finite number >= 0 (lbf s/in)");
    REFUSED(p.kind = 5, "actuator.kind");
    REFUSED(p.minert = 2.0, "motor.inertia = 2: expected 0 with actuator.kind = \"linear\"");
    REFUSED((p.kind = HYD_ACT_ROTARY, p.mdisp = 1.0), "motor.inertia = 0: expected > 0");
#undef REFUSED
    /* each rule in words, for the docs: as many as there are checks above them */
    {
        size_t n = 0;
        while (hyd_param_cross_rules[n]) n++;
        CHECK(n == 26);
    }
}

static void test_formats(void)
{
    char buf[256];
    hyd_param_problem pb;
    memset(&pb, 0, sizeof pb);
    pb.kind = HYD_PROBLEM_MISSING;
    pb.field = hyd_param_find("actuator", "bore");
    pb.unit = pb.field->unit;
    hyd_param_problem_format(&pb, NULL, NULL, buf, sizeof buf);
    CHECK(strcmp(buf, "missing parameter actuator.bore (piston diameter, in)") == 0);
    memset(&pb, 0, sizeof pb);
    pb.kind = HYD_PROBLEM_ALT;
    pb.field = hyd_param_find("valve", "tau");
    pb.rhs = "valve.bandwidth_hz";
    hyd_param_problem_format(&pb, "nil", "nil", buf, sizeof buf);
    CHECK(strcmp(buf, "valve.tau = nil, valve.bandwidth_hz = nil: expected exactly one of them") == 0);
    hyd_param_problem_format(&pb, "0.01", "25.0", buf, sizeof buf);  /* both given */
    CHECK(strstr(buf, "set valve.bandwidth_hz = nil to keep valve.tau") != NULL);
    CHECK(strstr(buf, "hyd.merge") != NULL);
    hyd_param_problem_format(&pb, "nil", "nil", buf, 12);   /* truncated, terminated */
    CHECK(strlen(buf) == 11);
    CHECK(strcmp(hyd_param_rule_text(hyd_param_find("actuator", "end_stop"), buf, sizeof buf),
                 "\"listing\", \"inelastic\" or \"compliant\"") == 0);
}

int main(void)
{
    test_rows();
    test_store_load();
    test_cross_rules();
    test_formats();
    return check_summary();
}
