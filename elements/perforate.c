/* YPERFORATE name a+ a- a=HOLE_RADIUS b=SPACING t=THICKNESS n=HOLES:
 * perforated sheet (thesis eq. 39, Beranek), for centres more than a
 * diameter apart and 0.01/sqrt(f) < a < 10/f:
 *   Z = rho/(N pi a^2) { sqrt(2 w nu) [t/a + 2 (1 - pi a^2/b^2)] + j w [t + 1.7 a (1 - a/b)] }
 * The printed eq. 39 drops the factor a in the mass end correction
 * (1.7 (1 - a/b) is not a length); Beranek's 1.7 a (1 - a/b) is used. */
#include <math.h>
#include "impedance.h"

enum { P_A, P_B, P_T, P_N };
static const ms_param params[] = {
    {"a", P_A, MS_P_REAL, "m", "hole radius", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-06, .hi = 0.05},
    {"b", P_B, MS_P_REAL, "m", "distance between hole centres", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-06, .hi = 0.5},
    {"t", P_T, MS_P_REAL, "m", "sheet thickness", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-06, .hi = 0.1},
    {"n", P_N, MS_P_REAL, "", "number of holes", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1, .hi = 1e+08},
    {0},
};

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    if (e->p[P_B] <= 2 * e->p[P_A]) {
        ms_error(dg, ms_ploc(e, P_B), "perforate '%s': hole spacing b=%g must exceed the hole diameter 2a=%g",
                 e->name, e->p[P_B], 2 * e->p[P_A]);
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double a = e->p[P_A], b = e->p[P_B], t = e->p[P_T], n = e->p[P_N];
    double k = e->med->rho / (n * M_PI * a * a);
    double R = k * sqrt(2 * w * e->med->nu) * (t / a + 2 * (1 - M_PI * a * a / (b * b)));
    double M = k * (t + 1.7 * a * (1 - a / b));
    el_z_load(e, s, R + I * w * M);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double a = e->p[P_A], b = e->p[P_B], t = e->p[P_T], n = e->p[P_N];
    double k = e->med->rho / (n * M_PI * a * a);
    double R = k * sqrt(2 * w * e->med->nu) * (t / a + 2 * (1 - M_PI * a * a / (b * b)));
    el_z_dload(e, s, R / (2 * w) + I * k * (t + 1.7 * a * (1 - a / b)));
    return 0;
}

static int validity(const ms_elem *e, ms_validity *out)
{
    return el_valid_wide("the holes' wide-tube resistance", e->p[P_A], out, 0);
}

static int lumped(const ms_elem *e, ms_lumped *out)
{
    double a = e->p[P_A], b = e->p[P_B];
    return el_lumped2(e, e->med->rho / (e->p[P_N] * M_PI * a * a) * (e->p[P_T] + 1.7 * a * (1 - a / b)), 0, out);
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
    return el_probe_duct(e, s, q, out, e->p[P_N] * M_PI * e->p[P_A] * e->p[P_A]);
}

const ms_elem_type el_perforate = {
    .name = "perforate", .prefix = "YPERFORATE", .nterm = 2, .nbr = 1, .params = params, .nslot = 5, .nvalid = 1,
    .help = "perforated sheet: resistance and mass of N holes", .check = check, .setup = el_z_setup,
    .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .validity = validity, .lumped = lumped,
};
