/* YHORN name t+ t- m+ m- s1=THROAT s2=MOUTH l=LENGTH flare=con|exp|hyp|tractrix|par
 *       [t=T] [loss=0|1] [fill=SIGMA ...] [method=auto|ode]
 * A horn (or a tapered line) as a two-port from its throat (t+, t-) to its
 * mouth (m+, m-), as YWAVEGUIDE: p_t = A p_m + B U_m, U_t = C p_m + D U_m
 * (U_t into t+, U_m out of m+). The flares and their two-ports are those of
 * elements/flare.h: closed forms where Webster's equation has them
 * (lossless con, exp, hyp, par), else its numerical integration (the
 * tractrix, wall losses, fill, or method=ode). The mouth radiates through
 * whatever loads m+ (a YRADIATOR, another segment, an enclosure). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "flare.h"
#include "horn.h"

enum { P_S1, P_S2, P_L, P_FLARE, P_T, P_LOSS, P_METHOD, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT };
static const ms_param params[] = {
    {"s1", P_S1, MS_P_REAL, "m^2", "throat area", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-07, .hi = 10},
    {"s2", P_S2, MS_P_REAL, "m^2", "mouth area", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-07, .hi = 20},
    {"l", P_L, MS_P_REAL, "m", "length along the axis", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-04, .hi = 30},
    {"flare", P_FLARE, MS_P_WORD, "", "con, exp, hyp, tractrix or par", -1, MS_PF_REQ, 0},
    {"t", P_T, MS_P_REAL, "", "hyp: Salmon's T, 0 (catenoidal) to 1 (exponential) and above (default 1)", -1, MS_PF_GE0,
     0},
    {"loss", P_LOSS, MS_P_REAL, "", "1: viscothermal wall losses, 0: lossless (default)", -1, MS_PF_GE0, 0},
    {"method", P_METHOD, MS_P_WORD, "", "auto (closed form where one exists, the default) or ode", -1, 0, 0},
    EL_FILL_PARAMS(P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT),
    {0},
};

static int fill_of(const ms_elem *e, el_fill *f)
{
    return el_fill_of(e, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT, EL_FILL_MIKI, f);
}

static int flare_of(const ms_elem *e, el_flare *f, char *msg, size_t n)
{
    double t = e->given[P_T] ? e->p[P_T] : 1;
    return el_flare_init(f, el_flare_kind(ms_sval(e, P_FLARE)), e->p[P_S1], e->p[P_S2], e->p[P_L], t, msg, n);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = el_fill_check(e, dg, P_FILL, P_FMODEL, P_PHI, P_TORT, P_LAM, P_LAMT);
    if (!ms_sval(e, P_FLARE)) return n ? MS_ERR_INPUT : MS_OK;   /* missing: reported where the card was read */
    int kind = el_flare_kind(ms_sval(e, P_FLARE));
    if (kind < 0) {
        ms_error(dg, ms_ploc(e, P_FLARE), "horn '%s': unknown flare '%s' (con, exp, hyp, tractrix or par)", e->name,
                 ms_sval(e, P_FLARE));
        return MS_ERR_INPUT;
    }
    if (e->given[P_T] && kind != EL_FLARE_HYP) {
        ms_error(dg, ms_ploc(e, P_T), "horn '%s': t= is the T of flare=hyp, not of flare=%s", e->name, ms_sval(e, P_FLARE));
        n++;
    }
    const char *m = ms_sval(e, P_METHOD);
    if (m && strcmp(m, "auto") && strcmp(m, "ode")) {
        ms_error(dg, ms_ploc(e, P_METHOD), "horn '%s': unknown method '%s' (auto or ode)", e->name, m);
        n++;
    }
    el_flare f;
    char msg[256];
    if (flare_of(e, &f, msg, sizeof msg)) {
        ms_error(dg, ms_ploc(e, P_L), "horn '%s': %s", e->name, msg);
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_flare f;
    el_fill fl;
    char msg[256];
    flare_of(e, &f, msg, sizeof msg);   /* checked */
    el_duct du = {e->med, e->given[P_LOSS] && e->p[P_LOSS] != 0, fill_of(e, &fl) ? &fl : NULL};
    int ode = du.loss || du.fill || (ms_sval(e, P_METHOD) && !strcmp(ms_sval(e, P_METHOD), "ode"));
    double complex abcd[4];
    if ((ode || el_flare_exact(&f, e->med, w, abcd)) && el_flare_ode(&f, &du, w, abcd)) {
        /* the integrator gave up (it does not on a horn msspice accepts): a singular row says so */
        abcd[0] = abcd[1] = abcd[2] = abcd[3] = NAN;
    }
    el_twoport_load(e, s, abcd);
}

static int validity(const ms_elem *e, ms_validity *out)
{
    el_flare f;
    el_fill fl;
    char msg[256];
    flare_of(e, &f, msg, sizeof msg);
    int n = el_valid_crossmode(e, "Webster's horn equation", f.ra, out, 0);
    if (fill_of(e, &fl)) n += el_fill_validity(&fl, e->med, out + n);
    else if (e->given[P_LOSS] && e->p[P_LOSS] != 0) n = el_valid_wallloss(e, f.ra, out, n);
    return n;
}

int el_horn_info(const ms_elem *e, el_horninfo *h)
{
    if (e->type == &el_waveguide) {
        el_waveguide_info(e, h);
        return 1;
    }
    if (e->type != &el_horn) return 0;
    el_flare f;
    char msg[256];
    if (flare_of(e, &f, msg, sizeof msg)) return 0;
    *h = (el_horninfo){e->p[P_S1], e->p[P_S2], e->p[P_L], el_flare_cutoff(&f, e->med->c), f.kind};
    return 1;
}

const ms_elem_type el_horn = {
    .name = "horn", .prefix = "YHORN", .nterm = 4, .nbr = 2, .params = params, .nslot = 13, .nedge = 2, .nvalid = 2,
    .help = "horn or tapered line two-port (Webster: con, exp, hyp, tractrix, par; optional losses or fill)",
    .check = check, .setup = el_twoport_setup, .ac_load = ac_load, .ac_dload = el_dload_closed,
    .quantities = el_twoport_quantities, .probe = el_twoport_probe,
    .edges = el_edges_twoport, .validity = validity,
};
