/* YTUBE name a+ a- r=RADIUS l=LENGTH [endcorr=K]: narrow tube (Beranek).
 * x = r sqrt(f) (m Hz^0.5):
 *   x < 0.002  (thesis eq. 40, Poiseuille):  R = 8 eta l/(pi r^4),  M = 4 rho l'/(3 pi r^2)
 *   x > 0.01   (eq. 41, wide tube):          R = rho/(pi r^2) sqrt(2 w nu) (l/r + 2),  M = rho l'/(pi r^2)
 *   between: R and M interpolated linearly in x.
 * l' = l + K r, K = 1.7 (two flanged ends) unless given. The printed eq. 41
 * reads "(l/s + 2)"; Beranek's form, used here, is (l/a + 2). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "impedance.h"

enum { P_R, P_L, P_K };
static const ms_param params[] = {
    {"r", P_R, MS_P_REAL, "m", "radius", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-05, .hi = 0.5},
    {"l", P_L, MS_P_REAL, "m", "length", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 1e-05, .hi = 10},
    {"endcorr", P_K, MS_P_REAL, "", "end correction of the mass in radii (default 1.7)", -1, MS_PF_GE0, 0, .lo = 0.1, .hi = 5},
    {0},
};

/* Z, and with dz its derivative in omega: R2 goes as sqrt(w), t as sqrt(f) */
static double complex z(const ms_elem *e, double w, double complex *dz)
{
    double a = e->p[P_R], l = e->p[P_L], S = M_PI * a * a, f = w / (2 * M_PI);
    double lp = l + (e->given[P_K] ? e->p[P_K] : 1.7) * a;
    double rho = e->med->rho;
    double R1 = 8 * e->med->eta * l / (M_PI * a * a * a * a), M1 = 4 * rho * lp / (3 * S);
    double R2 = el_wide_tube_r(e->med, a, l, w), M2 = rho * lp / S, dR2 = R2 / (2 * w);
    double x = a * sqrt(f), t = (x - 0.002) / (0.01 - 0.002), dt = x / (2 * w) / (0.01 - 0.002);
    if (t <= 0) { *dz = I * M1; return R1 + I * w * M1; }
    if (t >= 1) { *dz = dR2 + I * M2; return R2 + I * w * M2; }
    *dz = dt * (R2 - R1) + t * dR2 + I * ((1 - t) * M1 + t * M2) + I * w * dt * (M2 - M1);
    return (1 - t) * R1 + t * R2 + I * w * ((1 - t) * M1 + t * M2);
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double complex dz;
    el_z_load(e, s, z(e, w, &dz));
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    double complex dz;
    z(e, w, &dz);
    el_z_dload(e, s, dz);
    return 0;
}

static int validity(const ms_elem *e, ms_validity *out)
{
    out[0] = (ms_validity){0, 10 / e->p[P_R], ""};
    snprintf(out[0].what, sizeof out[0].what, "the wide-tube resistance needs r < 10/f (r = %g m)", e->p[P_R]);
    return el_valid_lumped(e, "a lumped acoustic mass (for a long tube, YWAVEGUIDE)", e->p[P_L], out, 1);
}

/* the wide-tube mass rho l'/(pi r^2) (the narrow tube's is 4/3 of it) */
static int lumped(const ms_elem *e, ms_lumped *out)
{
    double a = e->p[P_R], lp = e->p[P_L] + (e->given[P_K] ? e->p[P_K] : 1.7) * a;
    return el_lumped2(e, e->med->rho * lp / (M_PI * a * a), 0, out);
}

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

const ms_elem_type el_tube = {
    .name = "tube", .prefix = "YTUBE", .nterm = 2, .nbr = 1, .params = params, .nslot = 5, .nvalid = 2,
    .help = "narrow tube: viscous resistance and mass, Poiseuille to wide-tube",
    .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = quantities, .probe = probe, .validity = validity,
    .lumped = lumped,
};
