/* YSLIT name a+ a- t=HEIGHT w=WIDTH l=LENGTH: narrow slit (Beranek), valid
 * for t < 0.003/sqrt(f); end corrections neglected. The printed eq. 42 is
 * garbled (omega in both denominators); the form used here is
 *   R = 12 eta l / (w t^3),   M = 6 rho l / (5 w t). */
#include <math.h>
#include <stdio.h>
#include "impedance.h"

enum { P_T, P_W, P_L };
static const ms_param params[] = {
    {"t", P_T, MS_P_REAL, "m", "slit height (gap)", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-06, .hi = 0.01},
    {"w", P_W, MS_P_REAL, "m", "slit width", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-05, .hi = 1},
    {"l", P_L, MS_P_REAL, "m", "length in the flow direction", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-06, .hi = 1},
    {0},
};

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double t = e->p[P_T], wd = e->p[P_W], l = e->p[P_L];
    double R = 12 * e->med->eta * l / (wd * t * t * t), M = 6 * e->med->rho * l / (5 * wd * t);
    el_z_load(e, s, R + I * w * M);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_dload(e, s, I * 6 * e->med->rho * e->p[P_L] / (5 * e->p[P_W] * e->p[P_T]));
    return 0;
}

static int validity(const ms_elem *e, ms_validity *out)
{
    double t = e->p[P_T];
    out[0] = (ms_validity){0, (0.003 / t) * (0.003 / t), ""};
    snprintf(out[0].what, sizeof out[0].what, "the narrow-slit model needs t < 0.003/sqrt(f) (t = %g m)", t);
    return el_valid_lumped(e, "a lumped slit", e->p[P_L], out, 1);
}

static int lumped(const ms_elem *e, ms_lumped *out)
{
    return el_lumped2(e, 6 * e->med->rho * e->p[P_L] / (5 * e->p[P_W] * e->p[P_T]), 0, out);
}

/* u: the air's mean particle velocity in the open area, m/s */
static const ms_equantity quantities[] = {
    {MS_EQ_I, "m^3/s", "its volume velocity"},
    {MS_EQ_U, NULL, "the mean particle velocity in its open area"},
    {MS_EQ_RADIUS, NULL, "the radius of its open area"},
    {MS_EQ_AREA, NULL, "its open area"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    return el_probe_duct(e, s, q, out, e->p[P_T] * e->p[P_W]);
}

const ms_elem_type el_slit = {
    .name = "slit", .prefix = "YSLIT", .nterm = 2, .nbr = 1, .params = params, .nslot = 5, .nvalid = 2,
    .help = "narrow slit: viscous resistance and mass", .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .validity = validity, .lumped = lumped,
};
