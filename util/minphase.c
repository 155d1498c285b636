#include "minphase.h"
#include <gsl/gsl_fft_complex.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_sf_dilog.h>
#include <math.h>
#include <stdlib.h>
#include "xalloc.h"

#define CELLS_PER_OCTAVE 192

/* Integral from a (>= 0) to infinity of ln coth(t/2) dt. */
static double tail(double a)
{
    double x = exp(-a);
    return 2 * (gsl_sf_dilog(x) - gsl_sf_dilog(x * x) / 4);
}

double ms_end_slope(const double *f, const double *y, int n, int hi)
{
    /* a parabola in ln f through the points within a third of an octave of
     * the end (least squares), its slope at the end: a slope that still
     * changes there is taken where the file stops, not a sixth of an octave
     * in; at least three points (two: the line through them) */
    double lim = log(2) / 3;
    int k = 1;
    if (hi) while (k < n - 1 && log(f[n - 1] / f[n - 1 - k]) < lim) k++;
    else while (k < n - 1 && log(f[k] / f[0]) < lim) k++;
    if (k < 2 && n >= 3) k = 2;
    int m = k + 1;
    double x0 = log(f[hi ? n - 1 : 0]);
    if (m < 3) return (y[hi ? n - 1 : 1] - y[hi ? n - 2 : 0]) / (log(f[hi ? n - 1 : 1]) - log(f[hi ? n - 2 : 0]));
    /* normal equations of y = a + b x + c x^2, x = ln f - x0: b is the end's slope */
    double S[5] = {0}, T[3] = {0};
    for (int i = 0; i < m; i++) {
        int j = hi ? n - 1 - i : i;
        double x = log(f[j]) - x0, p = 1;
        for (int q = 0; q < 5; q++) { if (q < 3) T[q] += p * y[j]; S[q] += p; p *= x; }
    }
    double A[3][4] = {{S[0], S[1], S[2], T[0]}, {S[1], S[2], S[3], T[1]}, {S[2], S[3], S[4], T[2]}};
    for (int c = 0; c < 3; c++) {
        int piv = c;
        for (int r = c + 1; r < 3; r++) if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
        for (int q = 0; q < 4; q++) { double t = A[c][q]; A[c][q] = A[piv][q]; A[piv][q] = t; }
        if (A[c][c] == 0) return 0;
        for (int r = 0; r < 3; r++) {
            if (r == c) continue;
            double g = A[r][c] / A[c][c];
            for (int q = c; q < 4; q++) A[r][q] -= g * A[c][q];
        }
    }
    return A[1][3] / A[1][1];
}

static gsl_interp *spline(const double *x, const double *y, int n)
{
    gsl_interp *s = gsl_interp_alloc(n >= 3 ? gsl_interp_cspline : gsl_interp_linear, (size_t)n);
    if (!s || gsl_interp_init(s, x, y, (size_t)n)) ms_oom();
    return s;
}

int ms_minphase(const double *f, const double *lnmag, int n, const ms_tails *tails, double *phase, ms_tails *used)
{
    if (n < 2) return -1;
    for (int i = 0; i < n; i++)
        if (!(f[i] > 0) || (i && !(f[i] > f[i - 1])) || !isfinite(lnmag[i])) return -1;
    double *u = ms_xmalloc((size_t)n * sizeof *u);
    for (int i = 0; i < n; i++) u[i] = log(f[i]);
    ms_tails s = {tails && !isnan(tails->lo) ? tails->lo : ms_end_slope(f, lnmag, n, 0),
                  tails && !isnan(tails->hi) ? tails->hi : ms_end_slope(f, lnmag, n, 1)};
    if (used) *used = s;
    double span = u[n - 1] - u[0];
    int M = (int)ceil(span / (log(2) / CELLS_PER_OCTAVE));
    if (M < 16) M = 16;
    double du = span / M;
    /* the slope at the cells' centres */
    gsl_interp *sp = spline(u, lnmag, n);
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    if (!acc) ms_oom();
    size_t L = 1;
    while (L < 3 * (size_t)M) L <<= 1;
    double *a = ms_xcalloc(2 * L, sizeof *a), *b = ms_xcalloc(2 * L, sizeof *b);
    for (int c = 0; c < M; c++) a[2 * c] = gsl_interp_eval_deriv(sp, u, lnmag, fmin(u[0] + (c + 0.5) * du, u[n - 1]), acc);
    gsl_interp_free(sp);
    /* the kernel's integral over each cell, seen from node j = c + m: W_m, m = -(M-1) .. M, at b[m + M - 1] */
    for (int m = -(M - 1); m <= M; m++)
        b[2 * (m + M - 1)] = m >= 1 ? tail((m - 1) * du) - tail(m * du) : tail(-m * du) - tail((1 - m) * du);
    if (gsl_fft_complex_radix2_forward(a, 1, L) || gsl_fft_complex_radix2_forward(b, 1, L)) ms_oom();
    for (size_t i = 0; i < L; i++) {
        double re = a[2 * i] * b[2 * i] - a[2 * i + 1] * b[2 * i + 1], im = a[2 * i] * b[2 * i + 1] + a[2 * i + 1] * b[2 * i];
        a[2 * i] = re, a[2 * i + 1] = im;
    }
    if (gsl_fft_complex_radix2_inverse(a, 1, L)) ms_oom();
    /* the phase at the nodes u[0] + j du: the cells and the two tails */
    double *w = ms_xmalloc(((size_t)M + 1) * sizeof *w), *ph = ms_xmalloc(((size_t)M + 1) * sizeof *ph);
    for (int j = 0; j <= M; j++) {
        w[j] = u[0] + j * du;
        ph[j] = (a[2 * (j + M - 1)] + s.lo * tail(j * du) + s.hi * tail((M - j) * du)) / M_PI;
    }
    w[M] = u[n - 1];
    ms_free(a);
    ms_free(b);
    gsl_interp *pp = spline(w, ph, M + 1);
    for (int i = 0; i < n; i++) phase[i] = gsl_interp_eval(pp, w, ph, fmin(fmax(u[i], w[0]), w[M]), acc);
    gsl_interp_free(pp);
    gsl_interp_accel_free(acc);
    ms_free(w);
    ms_free(ph);
    ms_free(u);
    return 0;
}
