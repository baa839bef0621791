/* params.c: the listing's INITIAL section (derived constants and initial state). */
#include "params.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>

static const double PI = 3.14159265358979323846;

static int fail(char *err, int n, const char *msg, double v)
{
    if (err && n > 0) snprintf(err, (size_t)n, "%s (got %.17g)", msg, v);
    return -1;
}

/* Each field's rule, named as lua/hyd/params.lua names the field. This is the
 * last guard (hyd.core.system can be called without the Lua validation): it
 * refuses what the right-hand side cannot evaluate, not everything unphysical. */
enum { R_ANY, R_POS, R_NONNEG, R_FRAC, R_GAMMA };
static const struct prule {
    const char *name;
    size_t off;
    int rule;
} prules[] = {
    { "valve.rated_flow", offsetof(hyd_params, servfl), R_POS },
    { "valve.rated_dp", offsetof(hyd_params, servpr), R_POS },
    { "valve.deadband", offsetof(hyd_params, dband), R_FRAC },
    { "valve.tau (= 1/(2 pi valve.bandwidth_hz))", offsetof(hyd_params, tau), R_POS },
    { "valve.laminar_dp", offsetof(hyd_params, laminar_dp), R_NONNEG },
    { "accumulator.precharge", offsetof(hyd_params, pn2chg), R_POS },
    { "accumulator.volume", offsetof(hyd_params, volacc), R_POS },
    { "accumulator.gamma", offsetof(hyd_params, gamm), R_GAMMA },
    { "piping.k_supply", offsetof(hyd_params, kqsup), R_NONNEG },
    { "piping.k_return", offsetof(hyd_params, kqret), R_NONNEG },
    { "piping.k_cap", offsetof(hyd_params, kqcap), R_NONNEG },
    { "piping.k_rod", offsetof(hyd_params, kqrod), R_NONNEG },
    { "supply.pressure", offsetof(hyd_params, poilcg), R_POS },
    { "supply.return_pressure", offsetof(hyd_params, pret), R_NONNEG },
    { "fluid.bulk_modulus", offsetof(hyd_params, bulk), R_POS },
    { "actuator.length", offsetof(hyd_params, cystk), R_POS },
    { "actuator.bore", offsetof(hyd_params, cydia), R_POS },
    { "actuator.rod", offsetof(hyd_params, roddia), R_NONNEG },
    { "actuator.weight_piston", offsetof(hyd_params, wactr), R_NONNEG },
    { "actuator.weight_load", offsetof(hyd_params, wload), R_NONNEG },
    { "actuator.viscous", offsetof(hyd_params, kfv), R_NONNEG },
    { "actuator.stick_force", offsetof(hyd_params, fstk), R_NONNEG },
    { "actuator.coulomb", offsetof(hyd_params, fcol), R_NONNEG },
    { "actuator.leakage", offsetof(hyd_params, kqact), R_NONNEG },
    { "actuator.stroke_min", offsetof(hyd_params, all), R_POS },
    { "actuator.stroke_max", offsetof(hyd_params, aul), R_POS },
    { "actuator.x0", offsetof(hyd_params, ix), R_ANY },
    { "limits.p_min", offsetof(hyd_params, ll), R_ANY },
    { "limits.p_max", offsetof(hyd_params, ul), R_POS },
    { "constants.atm", offsetof(hyd_params, atm), R_POS },
    { "constants.g", offsetof(hyd_params, accg), R_POS },
    { "constants.in3_per_gal", offsetof(hyd_params, inpgal), R_POS },
    { "constants.in3s_per_gpm", offsetof(hyd_params, cnvrt), R_POS },
};

static int check_fields(const hyd_params *p, char *err, int n)
{
    static const char *const expect[] = {
        "must be finite", "must be finite and > 0", "must be finite and >= 0",
        "must be in [0, 1)", "must be in (1, 2]"
    };
    char msg[96];
    size_t i;
    for (i = 0; i < sizeof prules / sizeof prules[0]; i++) {
        const double v = *(const double *)((const char *)p + prules[i].off);
        int ok = isfinite(v);
        switch (prules[i].rule) {
        case R_POS: ok = ok && v > 0; break;
        case R_NONNEG: ok = ok && v >= 0; break;
        case R_FRAC: ok = ok && v >= 0 && v < 1; break;
        case R_GAMMA: ok = ok && v > 1 && v <= 2; break;
        default: break;
        }
        if (!ok) {
            snprintf(msg, sizeof msg, "%s %s", prules[i].name, expect[prules[i].rule]);
            return fail(err, n, msg, v);
        }
    }
    return 0;
}

/* A derived quantity the right-hand side divides by or raises to a power. */
static int check_derived(const char *name, double v, char *err, int n)
{
    char msg[128];
    if (isfinite(v) && v > 0) return 0;
    snprintf(msg, sizeof msg, "derived %s must be finite and > 0 (the parameters overflow)", name);
    return fail(err, n, msg, v);
}

int hyd_params_derive(const hyd_params *p, hyd_derived *d, char *err, int n)
{
    if (check_fields(p, err, n) != 0) return -1;
    if (!(p->roddia >= 0 && p->roddia < p->cydia))
        return fail(err, n, "rod diameter must be in [0, bore)", p->roddia);
    /* upper < length: at x = length the rod chamber would have no volume (eq. 8) */
    if (!(p->all < p->aul && p->aul < p->cystk && p->all > 0))
        return fail(err, n, "stroke limits must satisfy 0 < lower < upper < length", p->all);
    if (!(p->wactr + p->wload > 0)) return fail(err, n, "moving weight must be > 0", p->wactr + p->wload);
    if (!(p->poilcg + p->atm > 0)) return fail(err, n, "absolute system pressure must be > 0", p->poilcg);
    if (!(p->pn2chg > 0 && p->pn2chg < p->poilcg + p->atm))
        return fail(err, n, "gas precharge must be in (0, system pressure) absolute", p->pn2chg);
    if (!(p->ll < p->ul)) return fail(err, n, "pressure limits must satisfy p_min < p_max", p->ll);

    d->acap = (PI / 4.0) * p->cydia * p->cydia;
    d->arod = d->acap - (PI / 4.0) * p->roddia * p->roddia;
    d->fstat = p->wactr + p->wload;
    d->mtotl = d->fstat / p->accg;
    d->kqser = p->cnvrt * p->servfl / sqrt(p->servpr);                  /* eq. (13) */
    d->vln20 = p->volacc * p->inpgal * p->pn2chg / (p->poilcg + p->atm); /* eq. (14) */
    d->kaccm = (p->poilcg + p->atm) * pow(d->vln20, p->gamm);
    /* IPROD/IPCAP: split POILCG so that PCAP*ACAP - PROD*AROD = FSTAT exactly. */
    d->iprod = (p->poilcg * d->acap - d->fstat) / (d->arod + d->acap);
    d->ipcap = p->poilcg - d->iprod;
    /* X = LIMINT(XDOT, IX, ALL, AUL): an IC outside the limits starts at the bound. */
    d->x0 = p->ix < p->all ? p->all : (p->ix > p->aul ? p->aul : p->ix);

    if (check_derived("cap area", d->acap, err, n) || check_derived("rod-side area", d->arod, err, n)
        || check_derived("moving mass", d->mtotl, err, n)
        || check_derived("valve coefficient KQSER", d->kqser, err, n)
        || check_derived("initial gas volume VLN20", d->vln20, err, n)
        || check_derived("accumulator constant KACCM", d->kaccm, err, n))
        return -1;
    if (!isfinite(d->iprod) || !isfinite(d->ipcap))
        return fail(err, n, "initial chamber pressures must be finite", d->iprod);
    return 0;
}
