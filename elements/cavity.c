/* YCAVITY name a+ a- v=VOLUME [q=Q] [ql=QL] [qa=QA] [fb=F] [fill=SIGMA phi= lambdat= fillfrac=]:
 * enclosed air, acoustic compliance C = V/(rho c^2) (thesis eq. 27).
 * q: a loss factor 1/q on the air stiffness, Z = (1 + j/q)/(j w C).
 * Box losses as Small (and WinISD) define them, by the resistances that
 * give those Q's at the box's tuning w_B (fb=, else the tuning of the
 * chamber on a+, elements/box.h):
 *   qa (absorption) Rab = 1/(w_B C qa), in series with the compliance;
 *   ql (leakage)    Ral = ql/(w_B C), across the cavity,
 * so Z = (Zc + Rab) || Ral. fill=: an absorbent fill in the fraction
 * fillfrac of the volume, with the Champoux-Allard bulk modulus K~ of
 * elements/porous.h (jca): C(w) = fillfrac V/K~ + (1 - fillfrac) V/(rho c^2),
 * the isothermal shift (C up to gamma phi V/(rho c^2) at low frequency)
 * and its loss (Im K~). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "box.h"
#include "impedance.h"
#include "porous.h"
#include "../core/design.h"
#include "../util/xalloc.h"

enum { P_V, P_Q, P_QL, P_QA, P_FB, P_FILL, P_PHI, P_LAMT, P_FRAC };
static const ms_param params[] = {
    {"v", P_V, MS_P_REAL, "m^3", "volume", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-09, .hi = 10},
    {"q", P_Q, MS_P_REAL, "", "quality factor of the air-spring loss (none if absent)", -1, MS_PF_GT0, 0},
    {"ql", P_QL, MS_P_REAL, "", "leakage Q at the box's tuning (Small's QL; none if absent)", -1, MS_PF_GT0, 0,
     .lo = 0.5, .hi = 1000},
    {"qa", P_QA, MS_P_REAL, "", "absorption Q at the box's tuning (Small's QA; none if absent)", -1, MS_PF_GT0, 0,
     .lo = 0.5, .hi = 1000},
    {"fb", P_FB, MS_P_REAL, "Hz", "the frequency at which ql and qa hold (default: the box's tuning)", -1, MS_PF_GT0,
     0, .lo = 1, .hi = 1e5},
    {"fill", P_FILL, MS_P_REAL, "N s/m^4", "flow resistivity of an absorbent fill (none if absent)", -1, MS_PF_GT0, 0,
     .lo = 100, .hi = 1e6},
    {"phi", P_PHI, MS_P_REAL, "", "porosity of the fill, 0 to 1 (default 0.99)", -1, MS_PF_GT0, 0},
    {"lambdat", P_LAMT, MS_P_REAL, "m", "thermal characteristic length of the fill (default 2 sqrt(8 eta/(fill phi)))",
     -1, MS_PF_GT0, 0, .lo = 1e-6, .hi = 0.01},
    {"fillfrac", P_FRAC, MS_P_REAL, "", "fraction of the volume the fill occupies, 0 to 1 (default 1)", -1, MS_PF_GT0,
     0},
    {0},
};

/* what derive finds: the box-loss resistances (0: none) */
typedef struct cavloss { double rab, ral; } cavloss;

static double compliance(const ms_elem *e) { return e->p[P_V] / (e->med->rho * e->med->c * e->med->c); }

static int fill_of(const ms_elem *e, el_fill *f)
{
    int n = el_fill_of(e, P_FILL, -1, P_PHI, -1, -1, P_LAMT, EL_FILL_JCA, f);
    f->model = EL_FILL_JCA;
    return n;
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = el_fill_check(e, dg, P_FILL, -1, P_PHI, -1, -1, P_LAMT);
    if (e->given[P_FRAC] && !e->given[P_FILL]) {
        ms_error(dg, ms_ploc(e, P_FRAC), "cavity '%s': fillfrac= describes a fill, but the card has no fill=", e->name);
        n++;
    }
    if (e->given[P_FRAC] && e->p[P_FRAC] > 1) {
        ms_error(dg, ms_ploc(e, P_FRAC), "cavity '%s': fillfrac=%g is a fraction of the volume, at most 1", e->name,
                 e->p[P_FRAC]);
        n++;
    }
    if (e->given[P_FB] && !e->given[P_QL] && !e->given[P_QA]) {
        ms_error(dg, ms_ploc(e, P_FB), "cavity '%s': fb= is where ql= and qa= hold, and the card has neither", e->name);
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

int el_cavity_losses(const ms_elem *e, const ms_values *v, ms_diag *dg, double *rab, double *ral)
{
    *rab = *ral = 0;
    if (!e->given[P_QL] && !e->given[P_QA]) return 0;
    double wb = el_box_wq(e, v, P_FB, dg, e->given[P_QL] ? (e->given[P_QA] ? "ql= and qa=" : "ql=") : "qa=");
    if (!(wb > 0)) return -1;
    double C = compliance(e);
    if (e->given[P_QA]) *rab = 1 / (wb * C * e->p[P_QA]);
    if (e->given[P_QL]) *ral = e->p[P_QL] / (wb * C);
    return 0;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    e->priv = NULL;
    if (!e->given[P_QL] && !e->given[P_QA]) return MS_OK;
    cavloss l;
    if (el_cavity_losses(e, pp->v, pp->d, &l.rab, &l.ral)) return MS_ERR_INPUT;
    cavloss *m = ms_xmalloc(sizeof *m);
    *m = l;
    e->priv = m;
    return MS_OK;
}

static void destroy(ms_elem *e) { ms_free(e->priv); e->priv = NULL; }

static double complex z(const ms_elem *e, double w)
{
    double complex C = compliance(e);
    el_fill f;
    if (fill_of(e, &f)) {
        double frac = e->given[P_FRAC] ? e->p[P_FRAC] : 1;
        C = frac * e->p[P_V] / el_fill_bulk(&f, e->med, w) + (1 - frac) * compliance(e);
    }
    double complex zc = el_recip(I * w * C);
    if (e->given[P_Q]) zc *= 1.0 + I / e->p[P_Q];
    const cavloss *l = e->priv;
    if (!l) return zc;
    zc += l->rab;
    return l->ral > 0 ? el_par(zc, l->ral) : zc;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_load(e, s, z(e, w));
}

/* Without a fill, zc = (1 + j/q)/(j w C) goes as 1/w, and the box losses
 * are constant: d[(zc + Rab) || Ral]. A fill's bulk modulus (the
 * Champoux-Allard form) by the difference of the closed form. */
static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_fill f;
    if (fill_of(e, &f)) return el_dload_closed(e, s, w, pt);
    double complex zc = 1.0 / (I * w * compliance(e));
    if (e->given[P_Q]) zc *= 1.0 + I / e->p[P_Q];
    const cavloss *l = e->priv;
    double complex dz = -zc / w;
    if (l && l->ral > 0) dz = el_dpar(zc + l->rab, l->ral, dz, 0);
    el_z_dload(e, s, dz);
    return 0;
}

double el_cavity_volume(const ms_elem *e) { return e->p[P_V]; }

static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "the volume velocity into it"},
    {MS_EQ_VOLUME, NULL, "v="},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q != MS_EQ_VOLUME) return el_probe_branch(e, s, q, out);
    *out = e->p[P_V];
    return 0;
}

static int lumped(const ms_elem *e, ms_lumped *out)
{
    return el_lumped2(e, 0, e->p[P_V] / (e->med->rho * e->med->c * e->med->c), out);
}

static int validity(const ms_elem *e, ms_validity *out)
{
    double d = cbrt(e->p[P_V]);
    out[0] = (ms_validity){0, e->med->c / (6 * d), "", ""};
    snprintf(out[0].what, sizeof out[0].what,
             "a lumped compliance needs the box (V^(1/3) = %g m) below a sixth of the wavelength", d);
    snprintf(out[0].why, sizeof out[0].why, "its standing waves, the first near c/(2 V^(1/3)) = %.4g Hz, are not in the "
             "model", e->med->c / (2 * d));
    return 1;
}

const ms_elem_type el_cavity = {
    .name = "cavity", .prefix = "YCAVITY", .nterm = 2, .nbr = 1, .params = params, .nslot = 5, .nvalid = 1,
    .help = "acoustic compliance of an enclosed volume (box losses, absorbent fill)", .check = check,
    .derive = derive, .destroy = destroy, .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .validity = validity, .lumped = lumped,
};
