/* Spherical Hankel functions of the second kind, h_n(x) = j_n(x) - j y_n(x)
 * (outgoing waves under the e^{jwt} convention: h_0(x) = j e^{-jx}/x), and
 * Legendre polynomials, by recurrences that stay in range for any n and x.
 *
 * h_n itself overflows for n >> x (|h_n| ~ (2n-1)!!/x^{n+1}); the series of
 * the sphere need only its ratios. The iterator carries, for one x,
 *   rho   = h_n / h_{n-1}           (n >= 1), upward: rho_{n+1} = (2n+1)/x - 1/rho_n,
 *                                   rho_1 = 1/x + j; stable because h_n dominates
 *                                   j_n and y_n alike (Abramowitz & Stegun 10.1.19)
 *   inv_h = 1 / h_n                 (underflows harmlessly to 0)
 *   q     = 1 / (x^2 |h_n|^2)       (the Wronskian j_n y_n' - j_n' y_n = 1/x^2 gives
 *                                   Im(h_n/h_n') = q |h_n/h_n'|^2 exactly, the
 *                                   radiating part, free of cancellation)
 * and h_n / h_n' follows from h_n' = h_{n-1} - (n+1) h_n / x. */
#ifndef FLD_SPHFUN_H
#define FLD_SPHFUN_H
#include <complex.h>

typedef struct fld_hankel {
    double x;
    int n;
    double complex rho;     /* h_n/h_{n-1}; h_1/h_0 when n = 0 (used by h_over_dh) */
    double complex inv_h;   /* 1/h_n */
    double q;               /* 1/(x^2 |h_n|^2) */
} fld_hankel;

void fld_hankel_start(fld_hankel *h, double x);     /* n = 0 */
void fld_hankel_next(fld_hankel *h);                /* n -> n + 1 */
/* h_n(x)/h_n'(x) at the iterator's n */
double complex fld_hankel_h_over_dh(const fld_hankel *h);

/* Legendre P_n(mu) by (n+1) P_{n+1} = (2n+1) mu P_n - n P_{n-1}: p1 = P_{n-1}, p = P_n. */
typedef struct fld_legendre {
    double mu, p1, p;
    int n;
} fld_legendre;

void fld_legendre_start(fld_legendre *l, double mu);   /* n = 0: p = 1, p1 = P_{-1} := 1 */
void fld_legendre_next(fld_legendre *l);
/* P_{n+1}(mu) without advancing */
double fld_legendre_peek(const fld_legendre *l);

#endif
