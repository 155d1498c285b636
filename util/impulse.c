#include "impulse.h"
#include <gsl/gsl_fft_halfcomplex.h>
#include <math.h>
#include <stdlib.h>
#include "xalloc.h"

int ms_impulse_grid(const double *f, int n, double **grid, int *npts, double *df)
{
    double lo = INFINITY, hi = 0;
    for (int i = 0; i < n; i++) {
        if (f[i] > 0 && f[i] < lo) lo = f[i];
        if (f[i] > hi) hi = f[i];
    }
    if (!(hi > 0)) return -1;
    double d = lo / 2;
    long half = 16;
    while (half * d < 32 * hi) half <<= 1;
    int coarse = 0;
    if (half > MS_IMPULSE_MAXHALF) {
        half = MS_IMPULSE_MAXHALF;
        d = 32 * hi / half;
        coarse = 1;
    }
    *npts = (int)half;
    *df = d;
    *grid = ms_xmalloc((size_t)*npts * sizeof **grid);
    for (int k = 0; k < *npts; k++) (*grid)[k] = (k + 1) * d;
    return coarse;
}

int ms_impulse_nout(int npts) { return 2 * npts / MS_IMPULSE_DECIMATE; }

/* A real system's real part is even in omega: c0 + c2 w^2 + c4 w^4 through
 * the points at df, 2 df, 3 df (Lagrange in w^2 at 1, 4, 9), at 0. */
double complex ms_impulse_dc(const double complex *X) { return 1.5 * creal(X[0]) - 0.6 * creal(X[1]) + 0.1 * creal(X[2]); }

void ms_impulse_response(double complex X0, const double complex *X, int npts, double df, double *t, double *h,
                         double *step)
{
    int N = 2 * npts, half = npts, k0 = 3 * half / 4;
    double *z = ms_xcalloc((size_t)N, sizeof *z), dt = 1 / (N * df);
    for (int k = 0; k <= half; k++) {
        double w = k <= k0 ? 1 : 0.5 * (1 + cos(M_PI * (k - k0) / (double)(half - k0)));
        double complex xk = k ? X[k - 1] : X0;
        double complex x = isfinite(creal(xk)) && isfinite(cimag(xk)) ? xk * w : 0;
        if (k == 0) z[0] = creal(x);
        else if (k == half) z[half] = creal(x);
        else z[k] = creal(x), z[N - k] = cimag(x);
    }
    gsl_fft_halfcomplex_radix2_inverse(z, 1, (size_t)N);
    /* from -T/8: the samples in order, the step by the trapezoid over every one */
    int lead = N / 8;
    double s = 0, prev = 0;
    for (int j = 0; j < N; j++) {
        double hj = z[(j - lead + N) % N] * N * df;
        if (j) s += 0.5 * (prev + hj) * dt;
        prev = hj;
        if (j % MS_IMPULSE_DECIMATE) continue;
        int o = j / MS_IMPULSE_DECIMATE;
        t[o] = (j - lead) * dt;
        h[o] = hj;
        step[o] = s;
    }
    ms_free(z);
}
