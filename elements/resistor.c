/* R: linear resistor.
 *   Rname n+ n- value [model] | Rname n+ n- model [r=value | l=len w=width]
 *   [ac=value] [m=n] [scale=s] [tc1= tc2= tce=] [temp= | dtemp=]
 * ngspice's meanings: ac= the resistance in AC analysis (in place of the
 * value), m= parallel copies, scale= a factor; a .model NAME R (...) gives
 * the resistance when the instance has none (rsh (l - 2 short) / (w - 2 narrow)
 * when rsh is nonzero, l defaulting to 10u and w to the model's defw, else
 * its r=) and the temperature coefficients (elements/passive_model.h):
 *   R = (ac or value) factor(T) scale / m.
 * A resistance of 0, or none at all, is ngspice's least one, 1 mOhm (with a
 * warning), before the temperature factor, scale and m. */
#include "passive_model.h"
#include <string.h>

enum { P_R, P_AC, P_M, P_SCALE, P_MODEL, P_L, P_W, P_TC1, P_TC2, P_TCE, P_TEMP, P_DTEMP, P_NOISY, P_NOISELESS, P_TOL,
       P_PWR, P_MFG, P_PN, P_TYPE };
static const ms_param params[] = {
    {"r", P_R, MS_P_REAL, "ohm", "resistance (0 or none: ngspice's 1 mOhm)", 0, 0, 0},
    {"ac", P_AC, MS_P_REAL, "ohm", "resistance in AC analysis, in place of the value", -1, MS_PF_NZ, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {"model", P_MODEL, MS_P_MODEL, "", "a .model NAME R card (written by name after the nodes or the value)", -1, 0, 0,
     .model_type = &el_model_r},
    {"l", P_L, MS_P_REAL, "m", "length (with the model's rsh; default 10u)", -1, MS_PF_GT0, 0},
    {"w", P_W, MS_P_REAL, "m", "width (with the model's rsh; default its defw, 10u)", -1, MS_PF_GT0, 0},
    EL_TEMP_PARAMS(P_TC1, P_TC2, P_TEMP, P_DTEMP),
    {"tc", P_TC1, MS_P_REAL, "1/C", "tc1, or the list tc1, tc2 (ngspice's other name)", -1, 0, 2},
    {"tce", P_TCE, MS_P_REAL, "%/C", "exponential temperature coefficient", -1, 0, 0},
    {"noisy", P_NOISY, MS_P_REAL, "", "noise switch (no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"noiseless", P_NOISELESS, MS_P_REAL, "", "LTspice's noise switch, a flag (no effect in AC)", -1,
     MS_PF_ARGS | MS_PF_IGNORED, 0},
    {"tol", P_TOL, MS_P_REAL, "%", "tolerance (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},
    {"pwr", P_PWR, MS_P_REAL, "W", "rated power (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},
    EL_PART_PARAMS(P_MFG, P_PN, P_TYPE),
    {0},
};
static const el_tempids tids = {P_TC1, P_TC2, P_TCE, P_TEMP, P_DTEMP};

#define R_LEAST 1e-3   /* ngspice's resistance of a resistor of 0 ohm or without one */

static double resistance(const ms_elem *e)
{
    const double *v = el_passive_value(e);
    if (v) return *v;
    double r = e->given[P_AC] ? e->p[P_AC] : e->given[P_R] && e->p[P_R] != 0 ? e->p[P_R] : R_LEAST;
    if (e->given[P_SCALE]) r *= e->p[P_SCALE];
    if (e->given[P_M]) r /= e->p[P_M];
    return r;
}

static void no_resistance(const ms_elem *e, ms_diag *dg)
{
    ms_warning(dg, &e->loc, "resistor '%s' has no resistance: ngspice 39 gives it 1 mOhm (\"resistance to low, set to 1 "
               "mOhm\"), and so does msspice", e->name);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_AC] || e->given[P_MODEL]) return MS_OK;
    if (!e->given[P_R]) no_resistance(e, dg);
    else if (e->p[P_R] == 0)
        ms_warning(dg, ms_ploc(e, P_R), "resistor '%s' of 0 ohm is 1 mOhm, as ngspice 39 reads it", e->name);
    return MS_OK;
}

/* With a model or temperature values: the resistance of this variant. */
static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_modelval *m;
    if (!el_passive_wanted(e, pp, P_MODEL, tids, &m)) return MS_OK;
    double r;
    if (e->given[P_AC]) r = e->p[P_AC];
    else if (e->given[P_R]) r = e->p[P_R] != 0 ? e->p[P_R] : R_LEAST;
    else {
        /* .options scale multiplies the instance's l and w (ngspice), not defw; l defaults to 10u (ngspice 39) */
        double rsh = 0, narrow = 0, shrt = 0, w = 10e-6, l = e->given[P_L] ? e->p[P_L] * e->med->scale : 10e-6;
        el_model_num(m, "rsh", &rsh);
        el_model_num(m, "narrow", &narrow);
        el_model_num(m, "short", &shrt);
        el_model_num(m, "defw", &w);
        if (e->given[P_W]) w = e->p[P_W] * e->med->scale;
        if (rsh * l * w > 0) r = rsh * (l - 2 * shrt) / (w - 2 * narrow);   /* ngspice 39: both ends, both sides */
        else if ((el_model_num(m, "r", &r) && el_model_num(m, "res", &r)) || r == 0) {
            no_resistance(e, pp->d);
            r = R_LEAST;
        }
    }
    double mult = (e->given[P_SCALE] ? e->p[P_SCALE] : 1) / (e->given[P_M] ? e->p[P_M] : 1);
    return el_passive_store(e, pp, m, tids, r, mult, "resistance", 0) ? MS_ERR_INPUT : MS_OK;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve4(s, ms_unk(e->node[0]), ms_unk(e->node[1]), e->slot);
    return 0;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, 1.0 / resistance(e));
}

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = (ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1])) / resistance(e);
    return 0;
}

const ms_elem_type el_resistor = {
    .name = "resistor", .prefix = "R", .flags = MS_EF_M_COPIES | MS_EF_LT_KEYS, .nterm = 2, .params = params, .nslot = 4,
    .help = "linear resistor", .check = check, .derive = derive, .setup = setup, .ac_load = ac_load, .ac_dload = el_dload_none,
    .quantities = el_q_current, .probe = probe,
    .destroy = el_passive_destroy,
};

static ms_status model_check(const ms_modelval *m, ms_diag *dg)
{
    static const ms_param keys[] = {
        EL_MKEY("r", "ohm", "resistance, where the instance gives none"), EL_MKEY("res", "ohm", "the same as r"),
        EL_MKEY("rsh", "ohm", "sheet resistance, of an instance's l= and w="), EL_MKEYS_ETCH, EL_MKEYS_TC,
        EL_MKEY("tce", "%/C", "exponential temperature coefficient"), EL_MKEY_TNOM,
        EL_MKEY("kf", "", "flicker noise coefficient (no effect in AC)"), EL_MKEY("af", "", "flicker noise exponent (no effect in AC)"),
        EL_MKEY("lf", "", "flicker noise length exponent (no effect in AC)"), EL_MKEY("wf", "", "flicker noise width exponent (no effect in AC)"),
        EL_MKEY("ef", "", "flicker noise frequency exponent (no effect in AC)"), EL_MKEY("bv_max", "V", "largest voltage (no effect in AC)"),
        {NULL}};
    return el_model_check_keys(m, keys, dg) ? MS_ERR_INPUT : MS_OK;
}

const ms_model_type el_model_r = {
    .name = "R", .help = "resistor model (ngspice): r, rsh, narrow, short, defw, tc1, tc2, tce, tnom", .check = model_check,
};
