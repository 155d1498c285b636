/* C: linear capacitor.
 *   Cname n+ n- value [ic=v] [m=n] [scale=s] [tc1= tc2=] [temp= | dtemp=]
 *   Cname n+ n- model [value] [l=len w=width] ...
 * C = value factor(T) scale m (ngspice). A .model NAME C (...) gives the
 * capacitance when the instance has none: its cap=, else the geometry
 * cj (l - short)(w - narrow) + 2 cjsw ((l - short) + (w - narrow)), with cj
 * from di eps0 / thick when not given (di: 3.9, silicon dioxide); and the
 * temperature coefficients (elements/passive_model.h).
 * LTspice's parasitics, [Rser=] [Lser=] [RLshunt=] [Rpar=] [Cpar=], make it
 *   Rser + (j w Lser || RLshunt) + (C || Rpar)   in series,  Cpar across all,
 * one admittance between the terminals (no internal node, as LTspice);
 * m parallel copies of the whole. */
#include "passive_model.h"
#include <string.h>

enum { P_C, P_IC, P_M, P_SCALE, P_MODEL, P_L, P_W, P_TC1, P_TC2, P_TEMP, P_DTEMP, P_RSER, P_LSER, P_RLSHUNT, P_RPAR,
       P_CPAR, P_V, P_IRMS, P_MFG, P_PN, P_TYPE };
static const ms_param params[] = {
    {"c", P_C, MS_P_REAL, "F", "capacitance", 0, 0, 0},
    {"ic", P_IC, MS_P_REAL, "V", "initial condition (transient only; no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {"model", P_MODEL, MS_P_MODEL, "", "a .model NAME C card (written by name after the nodes)", -1, 0, 0,
     .model_type = &el_model_c},
    {"l", P_L, MS_P_REAL, "m", "length (with the model's cj, cjsw)", -1, MS_PF_GT0, 0},
    {"w", P_W, MS_P_REAL, "m", "width (with the model's cj, cjsw; default its defw, 10u)", -1, MS_PF_GT0, 0},
    EL_TEMP_PARAMS(P_TC1, P_TC2, P_TEMP, P_DTEMP),
    {"rser", P_RSER, MS_P_REAL, "ohm", "equivalent series resistance (LTspice)", -1, MS_PF_GE0, 0},
    {"lser", P_LSER, MS_P_REAL, "H", "equivalent series inductance (LTspice)", -1, MS_PF_GE0, 0},
    {"rlshunt", P_RLSHUNT, MS_P_REAL, "ohm", "resistance across Lser (LTspice)", -1, MS_PF_GT0, 0},
    {"rpar", P_RPAR, MS_P_REAL, "ohm", "resistance across the capacitance (LTspice)", -1, MS_PF_GT0, 0},
    {"cpar", P_CPAR, MS_P_REAL, "F", "capacitance across the terminals (LTspice)", -1, MS_PF_GE0, 0},
    {"v", P_V, MS_P_REAL, "V", "rated voltage (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},
    {"irms", P_IRMS, MS_P_REAL, "A", "rated ripple current (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},
    EL_PART_PARAMS(P_MFG, P_PN, P_TYPE),
    {0},
};
static const el_tempids tids = {P_TC1, P_TC2, -1, P_TEMP, P_DTEMP};

static double capacitance(const ms_elem *e)
{
    const double *v = el_passive_value(e);
    if (v) return *v;
    return e->p[P_C] * (e->given[P_SCALE] ? e->p[P_SCALE] : 1) * (e->given[P_M] ? e->p[P_M] : 1);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_C] || e->given[P_MODEL]) return MS_OK;
    ms_error(dg, &e->loc, "capacitor '%s' needs a capacitance: a value or a .model of type C", e->name);
    return MS_ERR_INPUT;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_modelval *m;
    if (!el_passive_wanted(e, pp, P_MODEL, tids, &m)) return MS_OK;
    double c;
    if (e->given[P_C]) c = e->p[P_C];
    else if (el_model_num(m, "cap", &c)) {
        if (!e->given[P_L]) {
            ms_error(pp->d, &e->loc, "capacitor '%s' has no capacitance: give a value, the model's cap=, or l= (and w=) "
                     "with its cj or cjsw", e->name);
            return MS_ERR_INPUT;
        }
        double cj = 0, cjsw = 0, narrow = 0, shrt = 0, w = 10e-6, thick = 0, di = 3.9;
        const double eps0 = 8.854187817620389e-12;   /* ngspice's, 1/(mu0 c^2) with mu0 = 4 pi 1e-7 */
        el_model_num(m, "cjsw", &cjsw);
        el_model_num(m, "narrow", &narrow);
        el_model_num(m, "short", &shrt);
        el_model_num(m, "defw", &w);
        if (el_model_num(m, "cj", &cj) && !el_model_num(m, "thick", &thick) && thick > 0) {
            el_model_num(m, "di", &di);
            cj = di * eps0 / thick;
        }
        /* .options scale multiplies the instance's l and w (ngspice), not defw */
        if (e->given[P_W]) w = e->p[P_W] * e->med->scale;
        double le = e->p[P_L] * e->med->scale - shrt, we = w - narrow;
        c = cj * le * we + 2 * cjsw * (le + we);
    }
    double mult = (e->given[P_SCALE] ? e->p[P_SCALE] : 1) * (e->given[P_M] ? e->p[P_M] : 1);
    return el_passive_store(e, pp, m, tids, c, mult, "capacitance", 1) ? MS_ERR_INPUT : MS_OK;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve4(s, ms_unk(e->node[0]), ms_unk(e->node[1]), e->slot);
    return 0;
}

/* The admittance between the terminals, LTspice's parasitics included. */
static double complex admittance(const ms_elem *e, double omega)
{
    const unsigned char *g = e->given;
    if (!g[P_RSER] && !g[P_LSER] && !g[P_RPAR] && !g[P_CPAR]) return I * omega * capacitance(e);
    double m = g[P_M] ? e->p[P_M] : 1;
    double complex yc = I * omega * capacitance(e) / m + (g[P_RPAR] ? 1 / e->p[P_RPAR] : 0), y = 0;
    if (yc != 0) {
        double complex z = 1 / yc + (g[P_RSER] ? e->p[P_RSER] : 0) +
                           (g[P_LSER] ? el_par_r(I * omega * e->p[P_LSER], g[P_RLSHUNT], e->p[P_RLSHUNT]) : 0);
        y = 1 / z;
    }
    return m * (y + (g[P_CPAR] ? I * omega * e->p[P_CPAR] : 0));
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, admittance(e, omega));
}

/* d(admittance)/domega: the same chain differentiated (y = 1/z, z = 1/yc
 * + Rser + Lser || RLshunt); at 0 Hz without Rpar, yc's own j C / m. */
static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    const unsigned char *g = e->given;
    if (!g[P_RSER] && !g[P_LSER] && !g[P_RPAR] && !g[P_CPAR]) { ms_stamp_y4(s, e->slot, I * capacitance(e)); return 0; }
    double m = g[P_M] ? e->p[P_M] : 1;
    double complex yc = I * omega * capacitance(e) / m + (g[P_RPAR] ? 1 / e->p[P_RPAR] : 0), dyc = I * capacitance(e) / m;
    double complex dy = dyc;
    if (yc != 0) {
        double complex zl = 0, dzl = 0;
        if (g[P_LSER]) {
            double complex jl = I * omega * e->p[P_LSER];
            zl = el_par_r(jl, g[P_RLSHUNT], e->p[P_RLSHUNT]);
            dzl = I * e->p[P_LSER];
            if (g[P_RLSHUNT]) dzl *= e->p[P_RLSHUNT] * e->p[P_RLSHUNT] / ((jl + e->p[P_RLSHUNT]) * (jl + e->p[P_RLSHUNT]));
        }
        double complex z = 1 / yc + (g[P_RSER] ? e->p[P_RSER] : 0) + zl, dz = -dyc / (yc * yc) + dzl;
        dy = -dz / (z * z);
    }
    ms_stamp_y4(s, e->slot, m * (dy + (g[P_CPAR] ? I * e->p[P_CPAR] : 0)));
    return 0;
}

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = admittance(e, s->omega) * (ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]));
    return 0;
}

const ms_elem_type el_capacitor = {
    .name = "capacitor", .prefix = "C", .flags = MS_EF_M_COPIES | MS_EF_LT_PARASITICS | MS_EF_LT_KEYS, .nterm = 2, .params = params, .nslot = 4,
    .help = "linear capacitor", .check = check, .derive = derive, .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = probe,
    .destroy = el_passive_destroy,
};

static ms_status model_check(const ms_modelval *m, ms_diag *dg)
{
    static const ms_param keys[] = {
        EL_MKEY("cap", "F", "capacitance, where the instance gives none"), EL_MKEY("cj", "F/m^2", "junction bottom capacitance"),
        EL_MKEY("cjsw", "F/m", "junction sidewall capacitance"), EL_MKEYS_ETCH,
        EL_MKEY("di", "", "relative permittivity of the dielectric"), EL_MKEY("thick", "m", "thickness of the dielectric"),
        EL_MKEYS_TC, EL_MKEY_TNOM, EL_MKEY("bv_max", "V", "largest voltage (no effect in AC)"),
        {NULL}};
    return el_model_check_keys(m, keys, dg) ? MS_ERR_INPUT : MS_OK;
}

const ms_model_type el_model_c = {
    .name = "C", .help = "capacitor model (ngspice): cap, cj, cjsw, narrow, short, defw, di, thick, tc1, tc2, tnom",
    .check = model_check,
};
