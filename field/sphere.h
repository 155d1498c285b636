/* A rigid sphere with caps vibrating in it: the exact series (Morse & Ingard,
 * Theoretical Acoustics, 7.2; Rayleigh, Theory of Sound, 328).
 *
 * The sphere of radius R has its centre at (0, 0, -R): its front pole is the
 * listening origin. Cap i is the part of the sphere within half-angle
 * alpha_i of its axis dir_i (from the centre), vibrating with uniform normal
 * velocity u_i; its rim radius is R sin(alpha_i), its area
 * S_i = 2 pi R^2 (1 - cos alpha_i); amplitude = volume velocity u_i S_i.
 * alpha = pi is the pulsating sphere; alpha -> 0 at fixed volume velocity
 * the point source on a sphere.
 *
 * With mu = cos(angle from the cap's axis) and the velocity expanded as
 * u(mu) = sum u_n P_n(mu), u_n = u_i (2n+1)/2 I_n, I_n = integral of P_n
 * over [cos alpha, 1] = (P_{n-1} - P_{n+1})(cos alpha) / (2n+1) (I_0 = 1 - cos alpha),
 * the outgoing solution meeting -dp/dr = j w rho u at r = R is
 *     p(r, mu) = -j rho c sum_n u_n P_n(mu) h_n(kr) / h_n'(kR)
 * (h_n = j_n - j y_n). Averaging over cap i (Funk-Hecke: the mean of
 * P_n(c_j . x) over cap i is P_n(c_i . c_j) 2 pi R^2 I_n^(i) / S_i) gives the
 * self and mutual impedances
 *     Z_ij = -j rho c (2 pi R^2 / (S_i S_j)) sum_n (2n+1)/2 I_n^(i) I_n^(j) P_n(c_i . c_j) h_n(kR)/h_n'(kR),
 * whose real part is summed through Im(h_n/h_n') = 1/((kR)^2 |h_n'|^2)
 * (sphfun.h). Far field: h_n(kr) -> j^{n+1} e^{-jkr}/(kr). Every series is
 * summed until its remaining terms are below 1e-13 of the sum (the
 * impedance series of a small cap decays as n^-3 beyond n ~ 1/alpha: up to
 * a few 10^5 terms, microseconds each). */
#ifndef FLD_SPHERE_H
#define FLD_SPHERE_H
#include "field.h"

typedef struct fld_cap {
    double dir[3];          /* axis from the centre (normalised here) */
    double alpha;           /* half-angle, (0, pi] radians */
} fld_cap;

/* The half-angle of a cap of rim radius a (0 < a <= R): asin(a/R). */
double fld_cap_alpha(double R, double a);
fld_model *fld_sphere_new(double R, const fld_cap *cap, int n, fld_medium med, char *err, size_t errlen);

#endif
