/* L: linear inductor, with a branch current so that K can couple it.
 *   Lname n+ n- [model] value [ic=i] [m=n] [scale=s] [tc1= tc2=] [temp= | dtemp=]
 *         [Rser=r] [Rpar=r] [Cpar=c]
 * L = value factor(T) scale / m (ngspice); a .model NAME L (...) gives the
 * inductance when the instance has none (ind=) and the temperature
 * coefficients (elements/passive_model.h). LTspice's parasitics: Rser in
 * series with the inductance, Rpar across the inductance, Cpar across the
 * terminals; m parallel copies of the whole.
 * Branch row: v(n+) - v(n-) - Z i - sum jwM i_other = 0, Z = (Rser + jwL m
 * || Rpar) / m (K adds the M terms; it cannot couple an inductor with Rpar). */
#include "passive_model.h"

enum { P_L, P_IC, P_M, P_SCALE, P_MODEL, P_TC1, P_TC2, P_TEMP, P_DTEMP, P_RSER, P_RPAR, P_CPAR, P_IPK, P_MFG, P_PN,
       P_TYPE };
static const ms_param params[] = {
    {"l", P_L, MS_P_REAL, "H", "inductance", 0, MS_PF_NZ, 0},
    {"ic", P_IC, MS_P_REAL, "A", "initial condition (transient only; no effect in AC)", -1, MS_PF_IGNORED, 0},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier", -1, MS_PF_GT0, 0},
    {"scale", P_SCALE, MS_P_REAL, "", "scale factor", -1, MS_PF_GT0, 0},
    {"model", P_MODEL, MS_P_MODEL, "", "a .model NAME L card (written by name after the nodes)", -1, 0, 0,
     .model_type = &el_model_l},
    EL_TEMP_PARAMS(P_TC1, P_TC2, P_TEMP, P_DTEMP),
    {"rser", P_RSER, MS_P_REAL, "ohm", "series resistance (LTspice)", -1, MS_PF_GE0, 0},
    {"rpar", P_RPAR, MS_P_REAL, "ohm", "resistance across the inductance (LTspice)", -1, MS_PF_GT0, 0},
    {"cpar", P_CPAR, MS_P_REAL, "F", "capacitance across the terminals (LTspice)", -1, MS_PF_GE0, 0},
    {"ipk", P_IPK, MS_P_REAL, "A", "rated peak current (LTspice's part data, no effect)", -1, MS_PF_IGNORED, 0},
    EL_PART_PARAMS(P_MFG, P_PN, P_TYPE),
    {0},
};
static const el_tempids tids = {P_TC1, P_TC2, -1, P_TEMP, P_DTEMP};

static double mult(const ms_elem *e) { return e->given[P_M] ? e->p[P_M] : 1; }

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_L] || e->given[P_MODEL]) return MS_OK;
    ms_error(dg, &e->loc, "inductor '%s' needs an inductance: a value or a .model of type L", e->name);
    return MS_ERR_INPUT;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_modelval *m;
    if (!el_passive_wanted(e, pp, P_MODEL, tids, &m)) return MS_OK;
    double l;
    if (e->given[P_L]) l = e->p[P_L];
    else if (el_model_num(m, "ind", &l) && el_model_num(m, "l", &l)) {
        ms_error(pp->d, &e->loc, "inductor '%s' has no inductance: give a value or the model's ind=", e->name);
        return MS_ERR_INPUT;
    }
    double mult = (e->given[P_SCALE] ? e->p[P_SCALE] : 1) / (e->given[P_M] ? e->p[P_M] : 1);
    return el_passive_store(e, pp, m, tids, l, mult, "inductance", 0) ? MS_ERR_INPUT : MS_OK;
}

static int setup(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, e->br[0], e->br[0]);
    el_reserve_cpar(s, e, e->given[P_CPAR], e->slot + 5);
    return 0;
}

/* The branch's impedance: j w L, with LTspice's Rser and Rpar. */
static double complex impedance(const ms_elem *e, double omega)
{
    double m = mult(e);
    double complex z = el_par_r(I * omega * el_inductance(e), e->given[P_RPAR], e->p[P_RPAR] / m);
    return z + (e->given[P_RSER] ? e->p[P_RSER] / m : 0);
}

static void ac_load(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -impedance(e, omega));
    if (e->given[P_CPAR]) el_load_cpar(s, e->slot + 5, omega, e->p[P_CPAR] * mult(e));
}

/* dZ/domega: j L, through Rpar's parallel R^2 / (j w L + R)^2 */
static int ac_dload(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double m = mult(e), l = el_inductance(e);
    double complex dz = I * l;
    if (e->given[P_RPAR]) {
        double complex r = e->p[P_RPAR] / m, den = I * omega * l + r;
        dz *= r * r / (den * den);
    }
    ms_stamp_add(s, e->slot[4], -dz);
    if (e->given[P_CPAR]) el_dload_cpar(s, e->slot + 5, e->p[P_CPAR] * m);
    return 0;
}

/* The current into n+: the branch's, and Cpar's beside it. */
static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (el_probe_branch(e, s, q, out)) return -1;
    if (e->given[P_CPAR])
        *out += I * s->omega * e->p[P_CPAR] * mult(e) * (ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]));
    return 0;
}

const ms_elem_type el_inductor = {
    .name = "inductor", .prefix = "L", .flags = MS_EF_M_COPIES | MS_EF_LT_PARASITICS | MS_EF_LT_KEYS, .nterm = 2, .nbr = 1, .params = params, .nslot = 9,
    .help = "linear inductor", .check = check, .derive = derive, .setup = setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = probe, .destroy = el_passive_destroy,
};

static ms_status model_check(const ms_modelval *m, ms_diag *dg)
{
    static const ms_param keys[] = {
        EL_MKEY("ind", "H", "inductance, where the instance gives none"), EL_MKEY("l", "H", "the same as ind"),
        EL_MKEYS_TC, EL_MKEY_TNOM, {NULL}};
    return el_model_check_keys(m, keys, dg) ? MS_ERR_INPUT : MS_OK;
}

const ms_model_type el_model_l = {
    .name = "L", .help = "inductor model (ngspice): ind, tc1, tc2, tnom", .check = model_check,
};

int el_inductor_has_rpar(const ms_elem *e) { return e->given[P_RPAR]; }

double el_inductance(const ms_elem *e)
{
    const double *v = el_passive_value(e);
    if (v) return *v;
    return e->p[P_L] * (e->given[P_SCALE] ? e->p[P_SCALE] : 1) / (e->given[P_M] ? e->p[P_M] : 1);
}
