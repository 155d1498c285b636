/* LAPLACE controlled sources (PSPICE's E/G ... LAPLACE {v(a,b)} {H(s)}),
 * as elaboration writes them (elab/lower.c): the control voltage v(nc+) -
 * v(nc-) through a rational transfer function evaluated at s = j omega,
 *   H = (num0 + num1 s + ...) / (den0 + den1 s + ...),
 * the coefficients being expressions of the deck's parameters. The voltage
 * form has a branch (v(n+) - v(n-) = H v_c); the current form sends m H v_c
 * from n+ through the source to n-. Not in the registry: a netlist writes
 * them as E or G lines. */
#include "registry.h"
#include <string.h>

#define NCOEF 21   /* degree 20 */
enum { P_NUM, P_DEN = P_NUM + NCOEF, P_M = P_DEN + NCOEF };
static const ms_param params[] = {
    {"num", P_NUM, MS_P_REAL, "", "numerator coefficients, s^0 first", -1, MS_PF_ARGS, NCOEF},
    {"den", P_DEN, MS_P_REAL, "", "denominator coefficients, s^0 first", -1, MS_PF_ARGS, NCOEF},
    {"m", P_M, MS_P_REAL, "", "parallel multiplier (current form)", -1, MS_PF_GT0, 0},
    {0},
};

static double complex poly(const ms_elem *e, int at, double complex s)
{
    int n = 0;
    while (n < NCOEF && e->given[at + n]) n++;
    double complex v = 0;
    for (int k = n - 1; k >= 0; k--) v = v * s + e->p[at + k];
    return v;
}

static double complex transfer(const ms_elem *e, double omega)
{
    return poly(e, P_NUM, I * omega) / poly(e, P_DEN, I * omega) * (e->given[P_M] ? e->p[P_M] : 1);
}

/* d/ds of the polynomial */
static double complex dpoly(const ms_elem *e, int at, double complex s)
{
    int n = 0;
    while (n < NCOEF && e->given[at + n]) n++;
    double complex v = 0;
    for (int k = n - 1; k >= 1; k--) v = v * s + k * e->p[at + k];
    return v;
}

/* dH/domega = j (N' D - N D') / D^2, s = j omega */
static double complex dtransfer(const ms_elem *e, double omega)
{
    double complex s = I * omega, n = poly(e, P_NUM, s), d = poly(e, P_DEN, s);
    return I * (dpoly(e, P_NUM, s) * d - n * dpoly(e, P_DEN, s)) / (d * d) * (e->given[P_M] ? e->p[P_M] : 1);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    for (int k = 0; k < NCOEF && e->given[P_DEN + k]; k++)
        if (e->p[P_DEN + k] != 0) return MS_OK;
    ms_error(dg, &e->loc, "the LAPLACE transfer function of '%s' has a zero denominator", e->name);
    return MS_ERR_INPUT;
}

static int setup_v(ms_elem *e, ms_stamp *s)
{
    el_reserve_branch(s, e->node[0], e->node[1], e->br[0], e->slot);
    e->slot[4] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[2]));
    e->slot[5] = ms_stamp_reserve(s, e->br[0], ms_unk(e->node[3]));
    return 0;
}

static void load_v(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double complex h = transfer(e, omega);
    el_load_branch(s, e->slot);
    ms_stamp_add(s, e->slot[4], -h);
    ms_stamp_add(s, e->slot[5], h);
}

static int dload_v(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    double complex h = dtransfer(e, omega);
    ms_stamp_add(s, e->slot[4], -h);
    ms_stamp_add(s, e->slot[5], h);
    return 0;
}

static int setup_i(ms_elem *e, ms_stamp *s)
{
    ms_stamp_reserve_cross(s, ms_unk(e->node[0]), ms_unk(e->node[1]), ms_unk(e->node[2]), ms_unk(e->node[3]), e->slot);
    return 0;
}

static void load_i(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, transfer(e, omega));
}

static int dload_i(const ms_elem *e, ms_stamp *s, double omega, int pt)
{
    ms_stamp_y4(s, e->slot, dtransfer(e, omega));
    return 0;
}

static int probe_i(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_I) return -1;
    *out = transfer(e, s->omega) * (ms_sol_v(s, e->node[2]) - ms_sol_v(s, e->node[3]));
    return 0;
}

const ms_elem_type el_laplace_v = {
    .name = "LAPLACE voltage source", .prefix = "E", .flags = MS_EF_M_KEEPS, .nterm = 4, .nbr = 1, .params = params, .nslot = 6, .nedge = 1,
    .help = "VCVS with a transfer function H(s)", .check = check, .setup = setup_v, .ac_load = load_v, .ac_dload = dload_v,
    .quantities = el_q_current, .probe = el_probe_branch, .edges = el_edges_vdef,
};

const ms_elem_type el_laplace_i = {
    .name = "LAPLACE current source", .prefix = "G", .flags = MS_EF_M_COPIES, .nterm = 4, .params = params, .nslot = 4, .nedge = 1,
    .help = "VCCS with a transfer function H(s)", .check = check, .setup = setup_i, .ac_load = load_i, .ac_dload = dload_i,
    .quantities = el_q_current, .probe = probe_i, .edges = el_edges_idef,
};
