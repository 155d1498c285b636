/* YRADIATOR name a+ a- a=RADIUS [model=baffle|tube|exact]: radiation
 * impedance of a rigid circular piston; the volume velocity through it is the
 * radiated flow that spl() sums.
 *  baffle (default): Beranek's analogous circuit for a piston in an infinite
 *    baffle (thesis eq. 31-34), arranged as eq. 60:
 *      Z = j w M1 || (R2 + (R1 || 1/(j w C1)))
 *      M1 = 8 rho/(3 pi^2 a), R1 = 0.4410 rho c/(pi a^2), R2 = rho c/(pi a^2), C1 = 5.94 a^3/(rho c^2)
 *  tube: the same circuit for the end of a long tube (eq. 35-38):
 *      M1 = 0.6133 rho/(pi a), R1 = 0.5045 rho c/(pi a^2), R2 = rho c/(pi a^2), C1 = 0.55 pi^2 a^3/(rho c^2)
 *  exact: the baffled piston, Z = rho c/(pi a^2) [1 - J1(2ka)/(ka) + j H1(2ka)/(ka)].
 * x=, y=: where its centre sits on the baffle, for spl() off axis and for
 * sources at different places. */
#include <math.h>
#include <string.h>
#include "../util/specfun.h"
#include "impedance.h"

enum { P_A, P_MODEL, P_X, P_Y };
static const ms_param params[] = {
    {"a", P_A, MS_P_REAL, "m", "piston radius", -1, MS_PF_REQ | MS_PF_GT0, 0, .lo = 0.0001, .hi = 1},
    {"model", P_MODEL, MS_P_WORD, "", "baffle (default), tube or exact", -1, 0, 0},
    {"x", P_X, MS_P_REAL, "m", "position of the centre on the baffle, across the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {"y", P_Y, MS_P_REAL, "m", "position of the centre on the baffle, out of the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {0},
};

enum { M_BAFFLE, M_TUBE, M_EXACT };

static int model(const ms_elem *e)
{
    const char *m = e->sval[P_MODEL];
    if (!m || !strcmp(m, "baffle")) return M_BAFFLE;
    if (!strcmp(m, "tube")) return M_TUBE;
    if (!strcmp(m, "exact")) return M_EXACT;
    return -1;
}

static int check(const ms_elem *e, ms_diag *d)
{
    if (model(e) < 0) {
        ms_error(d, &e->ploc[P_MODEL], "radiator '%s': unknown model '%s' (baffle, tube or exact)", e->name,
                 e->sval[P_MODEL]);
        return 1;
    }
    return 0;
}

/* The lumped networks' mass, resistance and compliance (baffled or free). */
static void network(double a, int mdl, double rho, double c, double *M1, double *R1, double *C1)
{
    double z0 = rho * c / (M_PI * a * a);
    if (mdl == M_BAFFLE) {
        *M1 = 8 * rho / (3 * M_PI * M_PI * a);
        *R1 = 0.4410 * z0;
        *C1 = 5.94 * a * a * a / (rho * c * c);
    } else {
        *M1 = 0.6133 * rho / (M_PI * a);
        *R1 = 0.5045 * z0;
        *C1 = 0.55 * M_PI * M_PI * a * a * a / (rho * c * c);
    }
}

double complex el_radiator_z(double a, int mdl, double rho, double c, double w)
{
    double S = M_PI * a * a, z0 = rho * c / S;
    if (mdl == M_EXACT) {
        double ka = w / c * a;
        if (ka < 1e-4)   /* series limits, avoiding 0/0: R ~ (ka)^2/2, X ~ 8ka/(3 pi) */
            return z0 * (ka * ka / 2 + I * 8 * ka / (3 * M_PI));
        return z0 * (1 - j1(2 * ka) / ka + I * ms_struve_h1(2 * ka) / ka);
    }
    double M1, R1, C1;
    network(a, mdl, rho, c, &M1, &R1, &C1);
    double complex zc = 1.0 / (I * w * C1);
    return el_par(I * w * M1, z0 + el_par(R1, zc));
}

/* dZ/domega of el_radiator_z. Exact: with x = 2ka, d/dx[J1(x)/x] = -J2(x)/x
 * and d/dx[H1(x)/x] = (x H0(x) - 2 H1(x))/x^2 (H1' = H0 - H1/x). The
 * circuits: d(a || b) with a = j w M1, b = Z0 + (R1 || 1/(j w C1)). */
static double complex dz_radiator(double a, int mdl, double rho, double c, double w)
{
    double S = M_PI * a * a, z0 = rho * c / S;
    if (mdl == M_EXACT) {
        double x = 2 * w / c * a, dx = 2 * a / c;
        if (x < 2e-4) return z0 * dx * (x / 4 + I * 4 / (3 * M_PI));   /* the series limits' slopes */
        double dj = -jn(2, x) / x, dh = (x * ms_struve_h0(x) - 2 * ms_struve_h1(x)) / (x * x);
        return z0 * dx * (-2 * dj + 2 * I * dh);   /* Z = z0 (1 - 2 J1(x)/x + 2j H1(x)/x) */
    }
    double M1, R1, C1;
    network(a, mdl, rho, c, &M1, &R1, &C1);
    double complex zc = 1.0 / (I * w * C1), dzc = -zc / w;
    double complex b = z0 + el_par(R1, zc), db = el_dpar(R1, zc, 0, dzc);
    return el_dpar(I * w * M1, b, I * M1, db);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_dload(e, s, dz_radiator(e->p[P_A], model(e), e->med->rho, e->med->c, w));
    return 0;
}

static int ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_load(e, s, el_radiator_z(e->p[P_A], model(e), e->med->rho, e->med->c, w));
    return 0;
}

/* i: the radiated volume velocity; a, x, y: the piston's radius and position,
 * for spl()'s directivity and path lengths. */
static int probe(const ms_elem *e, const ms_sol *s, const char *q, double complex *out)
{
    if (!strcmp(q, "a") || !strcmp(q, "radius")) *out = e->p[P_A];
    else if (!strcmp(q, "area")) *out = M_PI * e->p[P_A] * e->p[P_A];
    else if (!strcmp(q, "x")) *out = e->given[P_X] ? e->p[P_X] : 0;
    else if (!strcmp(q, "y")) *out = e->given[P_Y] ? e->p[P_Y] : 0;
    else return el_probe_branch(e, s, q, out);
    return 0;
}

const ms_elem_type el_radiator = {
    .name = "radiator", .prefix = "YRADIATOR", .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "radiation impedance of a piston (baffle, tube end, exact)", .check = check,
    .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload, .probe = probe,
};
