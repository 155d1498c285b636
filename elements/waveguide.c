/* YWAVEGUIDE name a+ a- b+ b- s=AREA l=LENGTH [loss=0|1] [fill=SIGMA ...]:
 * a uniform plane-wave duct as a two-port, by its exact transfer matrix
 *   p_a = cos(kl) p_b + j Z0 sin(kl) U_b,   U_a = j sin(kl)/Z0 p_b + cos(kl) U_b
 * (U_a into a+, U_b out of b+, Z0 = rho c / S). loss=1: the wide-duct
 * viscothermal k and Z0 of elements/duct.h; fill=: an absorbent fill
 * (elements/porous.h) in the whole section, k and Z0 = Zc/S of its
 * equivalent fluid. */
#include <math.h>
#include <complex.h>
#include "duct.h"
#include "horn.h"

enum { P_S, P_L, P_LOSS, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT };
static const ms_param params[] = {
    {"s", P_S, MS_P_REAL, "m^2", "cross-section area", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-08, .hi = 10},
    {"l", P_L, MS_P_REAL, "m", "length", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-05, .hi = 20},
    {"loss", P_LOSS, MS_P_REAL, "", "1: viscothermal losses, 0: lossless (default)", -1, MS_PF_GE0, 0},
    EL_FILL_PARAMS(P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT),
    {0},
};

static int fill_of(const ms_elem *e, el_fill *f)
{
    return el_fill_of(e, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT, EL_FILL_MIKI, f);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    return el_fill_check(e, dg, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT) ? MS_ERR_INPUT : MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_fill f;
    el_duct du = {e->med, e->given[P_LOSS] && e->p[P_LOSS] != 0, fill_of(e, &f) ? &f : NULL};
    double complex k, z0, abcd[4];
    el_duct_wave(&du, e->p[P_S], w, &k, &z0);
    el_duct_uniform(k, z0, e->p[P_L], abcd);
    el_twoport_load(e, s, abcd);
}

/* Lossless or with wall losses, the exact derivative of the transfer
 * matrix (elements/duct.h); a fill's equivalent fluid by the difference of
 * its closed form. */
static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_fill f;
    if (fill_of(e, &f)) return el_dload_closed(e, s, w, pt);
    el_duct du = {e->med, e->given[P_LOSS] && e->p[P_LOSS] != 0, NULL};
    double complex k, z0, dk, dz0, dabcd[4];
    el_duct_wave(&du, e->p[P_S], w, &k, &z0);
    el_duct_dwave(&du, e->p[P_S], w, &dk, &dz0);
    el_duct_duniform(k, z0, dk, dz0, e->p[P_L], dabcd);
    el_twoport_dload(e, s, dabcd);
    return 0;
}

static int validity(const ms_elem *e, ms_validity *out)
{
    el_fill f;
    double r = sqrt(e->p[P_S] / M_PI);
    int n = el_valid_crossmode(e, "the one-dimensional duct", r, out, 0);
    if (fill_of(e, &f)) n += el_fill_validity(&f, e->med, out + n);
    else if (e->given[P_LOSS] && e->p[P_LOSS] != 0) n = el_valid_wallloss(e, r, out, n);
    return n;
}

void el_waveguide_info(const ms_elem *e, el_horninfo *h)
{
    *h = (el_horninfo){e->p[P_S], e->p[P_S], e->p[P_L], 0, -1};
}

const ms_elem_type el_waveguide = {
    .name = "waveguide", .prefix = "YWAVEGUIDE", .nterm = 4, .nbr = 2, .params = params, .nslot = 13, .nedge = 2,
    .nvalid = 2, .help = "plane-wave duct two-port (exact transfer matrix, optional losses or fill)", .check = check,
    .setup = el_twoport_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_twoport_quantities, .probe = el_twoport_probe, .edges = el_edges_twoport,
    .validity = validity,
};
