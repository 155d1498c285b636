/* YPORT name a+ a- r=RADIUS l=LENGTH [endcorr=K] [qp=QP [fb=F]]: vent / duct.
 * Mass rho L_eff / S with L_eff = l + K r and S = pi r^2; K defaults to one
 * flanged and one free end, 0.85 + 0.61. Viscous resistance (thesis eq. 65,
 * Beranek's wide-tube form): R = rho/(pi r^2) sqrt(2 w nu) (l/r + 2).
 * endcorr=0 gives eq. 66 exactly. qp: Small's vent-loss Q at the box's
 * tuning w_B (fb=, else the chamber's, elements/box.h), the resistance
 * Rap = w_B Map/qp in place of the viscous one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "box.h"
#include "driver.h"
#include "impedance.h"
#include "../core/design.h"
#include "../util/xalloc.h"

enum { P_R, P_L, P_K, P_QP, P_FB };
static const ms_param params[] = {
    {"r", P_R, MS_P_REAL, "m", "radius", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 0.0001, .hi = 0.5},
    {"l", P_L, MS_P_REAL, "m", "length", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 0.0001, .hi = 5},
    {"endcorr", P_K, MS_P_REAL, "", "end correction in radii (default 1.46)", -1, MS_PF_GE0, 0, .lo = 0.1, .hi = 5},
    {"qp", P_QP, MS_P_REAL, "", "vent-loss Q at the box's tuning (Small's QP), in place of the viscous resistance", -1,
     MS_PF_GT0, 0, .lo = 0.5, .hi = 1000},
    {"fb", P_FB, MS_P_REAL, "Hz", "the frequency at which qp holds (default: the box's tuning)", -1, MS_PF_GT0, 0,
     .lo = 1, .hi = 1e5},
    {0},
};

static double complex z(const ms_elem *e, double w)
{
    double a = e->p[P_R], l = e->p[P_L];
    double R = e->priv ? *(const double *)e->priv : el_wide_tube_r(e->med, a, l, w);
    return R + I * w * el_port_mass(e);
}

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->given[P_FB] && !e->given[P_QP]) {
        ms_error(dg, ms_ploc(e, P_FB), "port '%s': fb= is where qp= holds, and the card has no qp=", e->name);
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

int el_port_loss(const ms_elem *e, const ms_values *v, ms_diag *dg, double *rap)
{
    *rap = -1;
    if (!e->given[P_QP]) return 0;
    double wb = el_box_wq(e, v, P_FB, dg, "qp=");
    if (!(wb > 0)) return -1;
    *rap = wb * el_port_mass(e) / e->p[P_QP];
    return 0;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    e->priv = NULL;
    double rap;
    if (el_port_loss(e, pp->v, pp->d, &rap)) return MS_ERR_INPUT;
    if (rap < 0) return MS_OK;
    double *r = ms_xmalloc(sizeof *r);
    *r = rap;
    e->priv = r;
    return MS_OK;
}

static void destroy(ms_elem *e) { ms_free(e->priv); e->priv = NULL; }

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_load(e, s, z(e, w));
}

/* the viscous resistance goes as sqrt(w); Small's vent loss (qp=) is constant */
static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double a = e->p[P_R], l = e->p[P_L];
    el_z_dload(e, s, (e->priv ? 0 : el_wide_tube_r(e->med, a, l, w) / (2 * w)) + I * el_port_mass(e));
    return 0;
}

static int validity(const ms_elem *e, ms_validity *out)
{
    int n = el_valid_wide("the wide-tube resistance (for a narrower tube, YTUBE)", e->p[P_R], out, 0);
    return el_valid_lumped(e, "a lumped acoustic mass (for a long duct, YWAVEGUIDE)", e->p[P_L], out, n);
}

double el_port_mass(const ms_elem *e)
{
    double a = e->p[P_R], k = e->given[P_K] ? e->p[P_K] : 0.85 + 0.61;
    return e->med->rho * (e->p[P_L] + k * a) / (M_PI * a * a);
}

static int lumped(const ms_elem *e, ms_lumped *out) { return el_lumped2(e, el_port_mass(e), 0, out); }

/* u: the air's mean particle velocity in the open area, m/s */
static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "its volume velocity"},
    {MS_EQ_U, NULL, "the mean particle velocity in it"},
    {MS_EQ_RADIUS, NULL, "r="},
    {MS_EQ_AREA, NULL, "its cross-section"},
    {MS_EQ_LENGTH, NULL, "l="},
    {MS_EQ_VOLUME, NULL, "the air it holds"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    double S = M_PI * e->p[P_R] * e->p[P_R];
    if (q == MS_EQ_LENGTH) *out = e->p[P_L];
    else if (q == MS_EQ_VOLUME) *out = S * e->p[P_L];   /* the air it holds */
    else return el_probe_duct(e, s, q, out, S);
    return 0;
}

const ms_elem_type el_port = {
    .name = "port", .prefix = "YPORT", .flags = MS_EF_PORT, .nterm = 2, .nbr = 1, .params = params, .nslot = 5, .nvalid = 2,
    .help = "vent or duct: acoustic mass with end corrections and viscous resistance",
    .check = check, .derive = derive, .destroy = destroy, .setup = el_z_setup, .ac_load = ac_load,
    .ac_dload = ac_dload, .quantities = quantities, .probe = probe, .validity = validity, .lumped = lumped,
};
