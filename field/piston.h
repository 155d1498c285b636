/* Rigid circular pistons in an infinite rigid baffle (the plane z = 0, the
 * fluid in z > 0): closed forms where they exist (Kinsler et al.,
 * Fundamentals of Acoustics, 7.4-7.5; Beranek, Acoustics, 5.2; Morse &
 * Ingard 7.4), the Rayleigh integral by quadrature elsewhere.
 *
 * Piston i of radius a_i centred at (x_i, y_i, 0), area S_i = pi a_i^2,
 * amplitude = volume velocity (uniform velocity 1/S_i per unit amplitude).
 *   Self impedance:  Z_ii = rho c / S [1 - J1(2ka)/(ka) + j H1(2ka)/(ka)]
 *                    (H1 Struve; ka < 1e-4: rho c/S [(ka)^2/2 + j 8ka/(3 pi)])
 *   Mutual:          Z_ij = j w rho / (2 pi S_i S_j) double integral of e^{-jkr}/r over
 *                    the two discs, reduced to a double integral over their
 *                    separation weighted by the discs' lens area (piston.c),
 *                    by quadrature of smooth integrands
 *   Far field:       r e^{jkr} p = j w rho / (2 pi) 2 J1(ka sin t)/(ka sin t) e^{jk d.c}
 *                    (t from the axis, c the centre, d the direction; 0 behind the baffle)
 *   Near field:      p(x) = j w rho / (2 pi S) integral of e^{-jkr}/r over the disc,
 *                    reduced to one integral over the distance (piston.c);
 *                    on the axis p(z) = rho c / S (e^{-jkz} - e^{-jk sqrt(z^2 + a^2)}).
 * Power 1/2 Re(a^H Z a) is then exact, and DI on the axis of one piston
 * 10 log10((ka)^2 / (1 - J1(2ka)/(ka))), 3 dB as ka -> 0. */
#ifndef FLD_PISTON_H
#define FLD_PISTON_H
#include "field.h"

typedef struct fld_piston {
    double x, y;            /* centre in the baffle plane (m) */
    double a;               /* radius (m) */
} fld_piston;

fld_model *fld_piston_new(const fld_piston *p, int n, fld_medium med, char *err, size_t errlen);
/* The self impedance of one piston (Pa s/m^3), for callers that need no model. */
double complex fld_piston_z(double a, double k, fld_medium med);

#endif
