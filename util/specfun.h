/* Special functions not in libm: the Struve functions H0 and H1. */
#ifndef MS_SPECFUN_H
#define MS_SPECFUN_H

/* Struve H1(x), x >= 0: power series (long double) up to x = 20, above it
 * Y1(x) plus the asymptotic series of H1 - Y1; relative error below 1e-9. */
double ms_struve_h1(double x);
/* Struve H0(x), x >= 0, the same way (H1'(x) = H0(x) - H1(x)/x). */
double ms_struve_h0(double x);

#endif
