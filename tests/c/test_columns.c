/* test_columns.c: the tables of output columns and states (src/model/columns.c,
 * states.c): each stored value is shown by exactly one always-present column, the
 * extra columns of SI and closed-loop runs sit where runs show them, names are
 * unique and found, SI factors are the exact ones of units.h. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model/model.h"
#include "model/units.h"

static void test_stored_columns_once(void)
{
    int seen[HYD_NCOL + HYD_NXCOL] = { 0 };
    int c, k;
    for (c = 0; c < HYD_NCOLUMN; c++) {
        const hyd_column *h = &hyd_columns[c];
        if (!CHECK(h->name != NULL)) continue;        /* a row short of HYD_NCOLUMN */
        CHECK(h->src >= 0 && h->src < HYD_NCOL + HYD_NXCOL);
        CHECK(h->unit && h->si_unit && h->meaning && h->meaning[0]);
        CHECK(h->si_factor > 0);
        CHECK_INT(c, hyd_column_find(h->name));          /* names are unique */
        /* a motor's four replace no always row: they are its own quantities */
        if (h->when == HYD_WHEN_ALWAYS || h->when == HYD_WHEN_ROTARY || h->when == HYD_WHEN_LINES)
            seen[h->src]++;
        /* a closed loop's columns, and only they, come from xdata */
        CHECK((h->when == HYD_WHEN_CLOSED) == (h->src >= HYD_NCOL));
    }
    for (k = 0; k < HYD_NCOL; k++) CHECK_INT(1, seen[k]);
    CHECK_INT(-1, hyd_column_find("nope"));
}

static void test_column_kinds(void)
{
    int c, n_in = 0, n_si = 0, n_cl = 0, n_si_cl = 0, n_rot = 0, n_all = 0, n_lines = 0;
    for (c = 0; c < HYD_NCOLUMN; c++) {
        n_in += hyd_column_shown(&hyd_columns[c], 0, 0, 0);
        n_si += hyd_column_shown(&hyd_columns[c], 1, 0, 0);
        n_cl += hyd_column_shown(&hyd_columns[c], 0, 1, 0);
        n_si_cl += hyd_column_shown(&hyd_columns[c], 1, 1, 0);
        n_rot += hyd_column_shown(&hyd_columns[c], 0, 0, 1);
        n_all += hyd_column_shown(&hyd_columns[c], 1, 1, HYD_KIND_ROTARY | HYD_KIND_LINES);
        n_lines += hyd_column_shown(&hyd_columns[c], 0, 0, HYD_KIND_LINES);
    }
    CHECK_INT(35, n_in);
    CHECK_INT(39, n_si);
    CHECK_INT(37, n_cl);
    CHECK_INT(HYD_NCOLUMN - 8, n_si_cl);    /* less the rotary and the lines' four */
    CHECK_INT(39, n_rot);                /* theta, omega, rpm, torque */
    CHECK_INT(HYD_NCOLUMN, n_all);
    CHECK_INT(39, n_lines);              /* psrvp, psrvt, psrva, psrvb */
    CHECK_STR("segmented-line", hyd_column_when_name(&hyd_columns[hyd_column_find("psrvp")]));
    c = hyd_column_find("theta");
    CHECK_STR("torque", hyd_columns[c + 3].name);
    CHECK_STR("rotary", hyd_column_when_name(&hyd_columns[c]));
    /* an SI run shows the L/min flows right after the gpm ones */
    c = hyd_column_find("qretg");
    CHECK_STR("qcap_lpm", hyd_columns[c + 1].name);
    CHECK_STR("qret_lpm", hyd_columns[c + 4].name);
    CHECK_STR("ql", hyd_columns[c + 5].name);
    CHECK(hyd_columns[c + 2].src == HYD_COL_QROD);
    CHECK_STR("u", hyd_columns[HYD_NCOLUMN - 1].name);
    CHECK_STR("ref", hyd_columns[HYD_NCOLUMN - 2].name);
}

static void test_column_factors(void)
{
    double in[HYD_NCOL], si[HYD_NCOL];
    hyd_columns_scale(0, in);
    hyd_columns_scale(1, si);
    CHECK(in[HYD_COL_X] == 1.0 && in[HYD_COL_PCAP] == 1.0);
    CHECK(si[HYD_COL_X] == 0.0254);
    CHECK(si[HYD_COL_XDDOT] == 0.0254);
    CHECK(si[HYD_COL_PACC] == 4.4482216152605 / (0.0254 * 0.0254));
    CHECK(si[HYD_COL_FTOTL] == 4.4482216152605);
    CHECK(si[HYD_COL_TORQUE] == 4.4482216152605 * 0.0254);    /* lbf in -> N m */
    CHECK(si[HYD_COL_THETA] == 1.0 && si[HYD_COL_RPM] == 1.0);
    CHECK(si[HYD_COL_DELVOL] == 0.0254 * 0.0254 * 0.0254);
    CHECK(si[HYD_COL_QCAPG] == 1.0 && si[HYD_COL_XG] == 1.0 && si[HYD_COL_T] == 1.0);
    /* 1 in^3/s = 0.98322... L/min */
    CHECK_NEAR(0.98322384, hyd_columns[hyd_column_find("qsup_lpm")].si_factor, 1e-8);
    CHECK_STR("Pa", hyd_columns[hyd_column_find("prod")].si_unit);
}

static void test_states(void)
{
    int i;
    static const char *const names[HYD_LINE0] = { "yv", "x", "xdot", "pcap", "prod", "delvol", "yvdot", "pnode", "pdisp" };
    static const char *const lines[HYD_NLINE] = { "supply", "return", "cap", "rod" };
    char name[32];
    for (i = 0; i < HYD_LINE0; i++) {
        CHECK_STR(names[i], hyd_states[i].name);
        CHECK_INT(i, hyd_state_find(names[i]));
        CHECK(hyd_states[i].scale > 0 && hyd_states[i].si_factor > 0);
    }
    /* the segmented lines' rows: <line>_p<j>, <line>_q<j> at HYD_LINE_STATE */
    for (i = 0; i < HYD_NLINE * HYD_LINE_NMAX; i++) {
        int l = i / HYD_LINE_NMAX, j = i % HYD_LINE_NMAX;
        snprintf(name, sizeof name, "%s_p%d", lines[l], j + 1);
        CHECK_STR(name, hyd_states[HYD_LINE_STATE(l, j, 0)].name);
        CHECK_STR("psig", hyd_states[HYD_LINE_STATE(l, j, 0)].unit);
        snprintf(name, sizeof name, "%s_q%d", lines[l], j + 1);
        CHECK_INT(HYD_LINE_STATE(l, j, 1), hyd_state_find(name));
        CHECK(hyd_states[HYD_LINE_STATE(l, j, 1)].si_factor == HYD_M3_PER_IN3);
    }
    CHECK_INT(-1, hyd_state_find("ycmd"));
    /* a state and the column showing it agree on units and factors (a line's
     * states have no columns: the valve ports' pressures psrv* show their ends) */
    for (i = 0; i < HYD_LINE0; i++) {
        int c = hyd_column_find(hyd_states[i].name);
        if (!CHECK(c >= 0)) continue;
        CHECK_STR(hyd_columns[c].unit, hyd_states[i].unit);
        CHECK_STR(hyd_columns[c].si_unit, hyd_states[i].si_unit);
        CHECK(hyd_columns[c].si_factor == hyd_states[i].si_factor);
    }
    CHECK(hyd_states[HYD_DELVOL].si_factor == HYD_M3_PER_IN3);
    CHECK(hyd_states[HYD_PROD].scale == 1000.0);
}

int main(void)
{
    test_stored_columns_once();
    test_column_kinds();
    test_column_factors();
    test_states();
    return check_summary();
}
