/* YPASSIVE name a+ a- (mmd= | mms=) cms= rms= (sd= | a=) [madd=] [xmax=]:
 * a passive radiator, a diaphragm of area Sd on a suspension, between the
 * box side a+ and the outside a-, as the acoustic impedance
 *   Z = (Rms + j w M + 1/(j w Cms)) / Sd^2,   M = Mmd + Madd
 * (the force Sd (p+ - p-) drives the velocity U/Sd). Its current is the
 * volume velocity it radiates out of the box. mms= includes the free-air
 * load of both sides, 16 rho a^3/3, as YDRIVER's mms= does, with the same
 * rule for a side that a box loads (elements/box.c). madd= is the mass
 * added to tune it (kg). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "box.h"
#include "impedance.h"
#include "passive.h"
#include "../util/xalloc.h"

enum { P_MMD, P_MMS, P_CMS, P_RMS, P_SD, P_A, P_MADD, P_XMAX };
static const ms_param params[] = {
    {"mmd", P_MMD, MS_P_REAL, "kg", "diaphragm mass without air load", -1, MS_PF_GT0, 0, .lo = 1e-07, .hi = 10},
    {"mms", P_MMS, MS_P_REAL, "kg", "moving mass including the free-air load of both sides", -1, MS_PF_GT0, 0,
     .lo = 1e-07, .hi = 10},
    {"cms", P_CMS, MS_P_REAL, "m/N", "suspension compliance", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-07, .hi = 1},
    {"rms", P_RMS, MS_P_REAL, "N s/m", "mechanical resistance", -1, MS_PF_REQ | MS_PF_GE0, 0, .lo = 1e-05, .hi = 1000},
    {"sd", P_SD, MS_P_REAL, "m^2", "effective diaphragm area", -1, MS_PF_GT0, 0, .lo = 1e-06, .hi = 2},
    {"a", P_A, MS_P_REAL, "m", "effective diaphragm radius (sd = pi a^2)", -1, MS_PF_GT0, 0, .lo = 0.0005, .hi = 0.8},
    {"madd", P_MADD, MS_P_REAL, "kg", "mass added to the diaphragm (default 0)", -1, MS_PF_GE0, 0, .lo = 1e-06,
     .hi = 10},
    {"xmax", P_XMAX, MS_P_REAL, "m", "peak linear excursion (for xpk, vxmax, pxmax, splmax)", -1, MS_PF_GT0, 0,
     .lo = 1e-6, .hi = 0.1},
    {0},
};

static double radius(const ms_elem *e) { return el_piston_radius(e, P_SD, P_A); }
static double area(const ms_elem *e) { return el_piston_area(e, P_SD, P_A); }
static double air_load2(const ms_elem *e) { double a = radius(e); return 16.0 * e->med->rho * a * a * a / 3.0; }

void el_passive_values(const ms_elem *e, el_pr *pr)
{
    double madd = e->given[P_MADD] ? e->p[P_MADD] : 0;
    double mmd = e->given[P_MMD] ? e->p[P_MMD] : e->p[P_MMS] - air_load2(e);
    *pr = (el_pr){mmd + madd, mmd + madd + air_load2(e), madd, e->p[P_CMS], e->p[P_RMS], area(e), radius(e)};
}


static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = el_either(e, dg, P_MMD, P_MMS, "mmd", "mms") + el_either(e, dg, P_SD, P_A, "sd", "a");
    if (!n && e->given[P_MMS] && !(e->p[P_MMS] > air_load2(e))) {
        ms_error(dg, ms_ploc(e, P_MMS), "passive radiator '%s': mms=%g is not above the air load 16 rho a^3/3 = %g",
                 e->name, e->p[P_MMS], air_load2(e));
        n++;
    }
    return n ? MS_ERR_INPUT : MS_OK;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    e->priv = NULL;
    if (!e->given[P_MMS]) return MS_OK;
    static const char *const names[2] = {"a+", "a-"};
    static const el_airload_text txt = {"mms= includes", "mms", "give mmd= (the diaphragm alone)"};
    double add = el_airload_back(e, pp, e->node, names, air_load2(e) / 2, &txt, ms_ploc(e, P_MMS));
    if (add > 0) {
        double *m = ms_xmalloc(sizeof *m);
        *m = add;
        e->priv = m;
    }
    return MS_OK;
}

static void destroy(ms_elem *e) { ms_free(e->priv); e->priv = NULL; }

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_pr pr;
    el_passive_values(e, &pr);
    double m = pr.mmd + (e->priv ? *(const double *)e->priv : 0);
    double complex zm = pr.rms + I * w * m + 1.0 / (I * w * pr.cms);
    el_z_load(e, s, zm / (pr.sd * pr.sd));
}

/* d/dw (Rms + j w M + 1/(j w Cms)) / Sd^2 */
static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_pr pr;
    el_passive_values(e, &pr);
    double m = pr.mmd + (e->priv ? *(const double *)e->priv : 0);
    el_z_dload(e, s, (I * m - 1.0 / (I * w * w * pr.cms)) / (pr.sd * pr.sd));
    return 0;
}

/* its diaphragm between a+ and a-, for the validity rule: Mms/Sd^2 and Cms Sd^2 in series */
static int lumped(const ms_elem *e, ms_lumped *out)
{
    el_pr pr;
    el_passive_values(e, &pr);
    double m = pr.mmd + (e->priv ? *(const double *)e->priv : 0);
    *out = (ms_lumped){e->node[0], e->node[1], m / (pr.sd * pr.sd), pr.cms * pr.sd * pr.sd};
    return 0;
}

/* i, q: the volume velocity out of a+; u: the diaphragm's velocity U/Sd;
 * xmax: the parameter (-1 if absent), for the excursion quantities. */
static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "its volume velocity"},
    {MS_EQ_Q, NULL, "its volume velocity"},
    {MS_EQ_U, NULL, "the diaphragm's velocity"},
    {MS_EQ_XMAX, NULL, "xmax= (-1: not given)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    if (q == MS_EQ_I || q == MS_EQ_Q) *out = s->x[e->br[0]];
    else if (q == MS_EQ_U) *out = s->x[e->br[0]] / area(e);
    else if (q == MS_EQ_XMAX) *out = e->given[P_XMAX] ? e->p[P_XMAX] : -1;
    else return -1;
    return 0;
}

const ms_elem_type el_passive = {
    .name = "passive radiator", .prefix = "YPASSIVE", .flags = MS_EF_XMAX, .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "passive radiator: a diaphragm on a suspension, as an acoustic impedance", .check = check,
    .derive = derive, .destroy = destroy, .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .lumped = lumped,
};
