/* test_pump.c: src/model/pump.c's pump, relief and node, and where the model puts
 * the node's pressure in the state vector (hyd_model_state_at/_of). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "model/model.h"
#include "model/pump.h"
#include "model/supply.h"

static void test_flows(void)
{
    hyd_params p = table1();
    hyd_derived d;
    double qacc = -1;
    CHECK_NEAR(12.0 * 3.85, hyd_pump_flow(&p), 1e-12);      /* gpm x CNVRT */
    p.pump_flow = 0; p.pump_disp = 0.5; p.pump_rpm = 1386;
    CHECK_NEAR(0.5 * 1386 / 60.0, hyd_pump_flow(&p), 1e-12);
    hyd_params_initial(&p, &d);
    CHECK(hyd_relief_flow(&p, &d, 0, 3100) == 0.0);           /* shut */
    CHECK_NEAR(hyd_pump_flow(&p) * 0.5, hyd_relief_flow(&p, &d, 1, 3100), 1e-12);
    CHECK_NEAR(hyd_pump_flow(&p), hyd_relief_flow(&p, &d, 1, 3200), 1e-12);   /* full flow */
    CHECK_NEAR(3200.0, d.relief_pf, 1e-12);
    /* by its gradient G: QR = (P - PC)/G, full flow at PC + QP G */
    p.relief_full = 0; p.relief_grad = 10.0;
    hyd_params_initial(&p, &d);
    CHECK_NEAR(100.0 / 10.0, hyd_relief_flow(&p, &d, 1, 3100), 1e-12);
    CHECK_NEAR(3000.0 + hyd_pump_flow(&p) * 10.0, d.relief_pf, 1e-9);
    p.relief_full = 3200; p.relief_grad = 0;
    /* node alone: (QP - QR - QSUP) B / V, no accumulator flow */
    CHECK_NEAR((10.0 - 3.0 - 2.0) * 1e5 / 20.0, hyd_node_dpdt(&p, 10, 3, 2, 3000, 500, &qacc), 1e-9);
    CHECK(qacc == 0.0);
    /* with the gas: C = V/B + VOLN2/(GAMM (P + ATM)); the gas gives -C_gas dP/dt */
    p.pump_acc = 1;
    {
        const double cg = 500.0 / (1.4 * 3014.7), c = 20.0 / 1e5 + cg;
        const double dp = hyd_node_dpdt(&p, 10, 3, 2, 3000, 500, &qacc);
        CHECK_NEAR(5.0 / c, dp, 1e-9);
        CHECK_NEAR(-cg * dp, qacc, 1e-12);
    }
}

static void test_layout(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    double s[HYD_NSTATE], f[HYD_NSTATE];
    char err[256];
    p.supply_kind = HYD_SUPPLY_PUMP;
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(7, hyd_model_nstate(&m));
    CHECK_INT(6, hyd_model_state_at(&m, HYD_PNODE));
    CHECK_INT(-1, hyd_model_state_at(&m, HYD_YVDOT));
    CHECK_INT(HYD_PNODE, hyd_model_state_of(&m, 6));
    hyd_model_initial(&m, 0.0, s, &mode);
    CHECK(s[6] == 3000.0);               /* supply.pressure */
    CHECK_INT(1, mode.relief);           /* at crack and rising: open */
    hyd_model_rhs(&m, &mode, s, 0.0, f);
    CHECK_NEAR(12.0 * 3.85 * 1e5 / 20.0, f[6], 1e-6);   /* relief still passes 0 */
    p.vorder = 2; p.wn_hz = 60; p.zeta = 0.5;            /* both extra states */
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(8, hyd_model_nstate(&m));
    CHECK_INT(6, hyd_model_state_at(&m, HYD_YVDOT));
    CHECK_INT(7, hyd_model_state_at(&m, HYD_PNODE));
    p.pump_acc = 1;                                      /* the gas holds the node */
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(7, hyd_model_nstate(&m));
    CHECK_INT(-1, hyd_model_state_at(&m, HYD_PNODE));
    p.relief_full = 2999;                                /* below crack: refused */
    CHECK_INT(-1, hyd_model_init(&m, &p, err, sizeof err));
    CHECK(strstr(err, "relief.full_flow_pressure") != NULL);
}

static void test_compensator(void)
{
    hyd_params p = table1();
    hyd_model m;
    hyd_mode mode;
    double s[HYD_NSTATE], f[HYD_NSTATE];
    char err[256];
    p.supply_kind = HYD_SUPPLY_PUMP;
    p.comp_p = 2900; p.comp_band = 200; p.comp_tau = 0.01;
    CHECK_INT(-1, hyd_comp_region(&p, 2699));
    CHECK_INT(0, hyd_comp_region(&p, 2800));
    CHECK_INT(1, hyd_comp_region(&p, 2901));
    CHECK(hyd_comp_target(&p, -1, 2000) == 1.0 && hyd_comp_target(&p, 1, 3000) == 0.0);
    CHECK_NEAR(0.5, hyd_comp_target(&p, 0, 2800), 1e-15);
    p.poilcg = 2800;                     /* starts in the band, at its target 0.5 */
    CHECK_INT(0, hyd_model_init(&m, &p, err, sizeof err));
    CHECK_INT(8, hyd_model_nstate(&m));
    CHECK_INT(7, hyd_model_state_at(&m, HYD_PDISP));
    hyd_model_initial(&m, 0.0, s, &mode);
    CHECK_NEAR(0.5, s[7], 1e-15);
    hyd_model_rhs(&m, &mode, s, 0.0, f);
    CHECK_NEAR(0.0, f[7], 1e-12);                              /* at its target */
    CHECK_NEAR(0.5 * 12.0 * 3.85 * 1e5 / 20.0, f[6], 1e-6);   /* half the pump */
    p.comp_tau = 0;
    CHECK_INT(-1, hyd_model_init(&m, &p, err, sizeof err));
    CHECK(strstr(err, "pump.compensator_tau") != NULL);
}

int main(void)
{
    test_compensator();
    test_flows();
    test_layout();
    return check_summary();
}
