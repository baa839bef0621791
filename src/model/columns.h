/* columns.h: the output columns of a run, in one table: every column a run can
 * show (the model's, an SI run's *_lpm, a closed loop's ref and u), with its unit
 * in the core's inch-lbf units, its SI unit and factor, when it appears and what
 * it means. The binding (src/lua/l_run.c, l_sweep.c), hyd.columns, the docs and
 * the unit conversion all read this table; to add a column, add a row here (and,
 * for a new stored quantity, an enum entry below and its value in
 * hyd_model_outputs). Plain C99: no Lua, no SUNDIALS. */
#ifndef HYD_COLUMNS_H
#define HYD_COLUMNS_H

/* The stored columns of a result row (hyd_result.data), in the order
 * hyd_model_outputs fills them (a rotary run's theta ... torque too: shown by
 * rows of when HYD_WHEN_ROTARY instead of an always row). */
enum {
    HYD_COL_T, HYD_COL_YCMD, HYD_COL_YV, HYD_COL_Y, HYD_COL_X, HYD_COL_XDOT,
    HYD_COL_XDDOT, HYD_COL_XG, HYD_COL_PCAP, HYD_COL_PROD, HYD_COL_PACC,
    HYD_COL_QCAP, HYD_COL_QROD, HYD_COL_QSUP, HYD_COL_QRET, HYD_COL_QCAPG,
    HYD_COL_QRODG, HYD_COL_QSUPG, HYD_COL_QRETG, HYD_COL_QL, HYD_COL_STUCK,
    HYD_COL_DELVOL, HYD_COL_FTOTL, HYD_COL_FCF, HYD_COL_FLOAD,
    HYD_COL_FSPRING, HYD_COL_FDAMP, HYD_COL_FSTOP,
    HYD_COL_YVDOT, HYD_COL_PNODE, HYD_COL_QPUMP, HYD_COL_QRELIEF, HYD_COL_QPUMPG,
    HYD_COL_QRELIEFG, HYD_COL_PDISP,
    HYD_COL_PSRVP, HYD_COL_PSRVT, HYD_COL_PSRVA, HYD_COL_PSRVB,
    HYD_COL_THETA, HYD_COL_OMEGA, HYD_COL_RPM, HYD_COL_TORQUE,
    HYD_NCOL
};

/* What a closed-loop run stores beside them (hyd_result.xdata), so that data
 * keeps its HYD_NCOL layout whatever the loop. */
enum { HYD_XCOL_REF, HYD_XCOL_U, HYD_NXCOL };

/* When a column appears in a run. */
enum hyd_col_when {
    HYD_WHEN_ALWAYS,     /* every run */
    HYD_WHEN_SI,         /* runs of a system built from an SI set */
    HYD_WHEN_CLOSED,     /* closed-loop runs (reference + controller) */
    HYD_WHEN_ROTARY,     /* runs of a rotary actuator (actuator.kind = "rotary") */
    HYD_WHEN_LINES       /* runs of a system with a segmented line (piping.<line> = {...}) */
};
/* hyd_column_shown's kinds: a motor's run, a run with segmented lines */
enum { HYD_KIND_ROTARY = 1, HYD_KIND_LINES = 2 };

/* Where a column belongs in a system of several axes (axes.h): each axis's own
 * ("<axis>.x"), the supply's once (unprefixed "pacc"), or a flow every axis
 * has whose sum the supply sees: the total unprefixed ("qsup") and each axis's
 * own prefixed ("aileron.qsup"). A legacy (one-axis) run shows every column
 * unprefixed, as it always did. */
enum hyd_col_scope { HYD_SCOPE_AXIS = 0, HYD_SCOPE_SHARED = 1, HYD_SCOPE_TOTAL = 2 };

typedef struct hyd_column {
    const char *name;
    int src;             /* the stored value: HYD_COL_* (data) or HYD_NCOL + HYD_XCOL_* */
    int when;            /* enum hyd_col_when */
    const char *unit;    /* in the core's inch-lbf units */
    const char *si_unit; /* in an SI run */
    double si_factor;    /* an SI run shows the stored value times this */
    const char *meaning;
    int scope;           /* enum hyd_col_scope (0, the default: per axis) */
} hyd_column;

/* All of them, in the order a run shows them: each stored value once, the loop's
 * two, and HYD_NALTCOL more that show a stored value in another unit (an SI run's
 * *_lpm). columns.c fails to compile with more rows; test_columns with fewer. */
#define HYD_NALTCOL 4
#define HYD_NCOLUMN (HYD_NCOL + HYD_NXCOL + HYD_NALTCOL)
extern const hyd_column hyd_columns[HYD_NCOLUMN];

/* The row of hyd_columns named name, or -1. */
int hyd_column_find(const char *name);

/* 1 when column c appears in a run of that kind (si: an SI system's run; closed:
 * a closed loop; rotary: HYD_KIND_ROTARY for a motor's run, | HYD_KIND_LINES for
 * one with segmented lines). */
int hyd_column_shown(const hyd_column *c, int si, int closed, int rotary);

/* "SI", "closed-loop" or "rotary": the kind of run a column not always shown
 * needs, for messages. */
const char *hyd_column_when_name(const hyd_column *c);

/* The factor each stored column (HYD_COL_*) is shown with in a run of that kind:
 * its SI factor when si, else 1. For the binding's conversions (runs, studies,
 * controllers' measurements), so they all take the same factors from here. */
void hyd_columns_scale(int si, double scale[HYD_NCOL]);

#endif
