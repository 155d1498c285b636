/* Small vector helpers the solvers share (internal to field/). */
#ifndef FLD_VEC_H
#define FLD_VEC_H
#include <complex.h>
#include <math.h>

static inline double fld_dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static inline void fld_sub3(const double *a, const double *b, double *r)
{
    r[0] = a[0] - b[0];
    r[1] = a[1] - b[1];
    r[2] = a[2] - b[2];
}

static inline void fld_cross3(const double *a, const double *b, double *r)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* e^{-jx} */
static inline double complex fld_expmj(double x)
{
    double s, c;
    sincos(x, &s, &c);
    return c - I * s;
}

#endif
