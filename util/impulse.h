/* Time responses from a frequency response: the impulse and step responses
 * of a quantity whose complex value X(f) is known on a linear grid.
 *
 * The grid of a band fmin .. fmax (the lowest positive and the highest
 * frequency of a sweep): f_k = k df, k = 0 .. N/2, with df = fmin/2 (a
 * window T = 1/df of two periods of the band's lowest frequency) and N the
 * smallest power of two that takes the grid to F = N df/2 >= 32 fmax: the
 * spectrum beyond the band is sampled too, since cutting it off is what
 * limits the accuracy near a kink of the response (a second-order
 * low-pass's impulse at t = 0 is within 0.5 % of its peak for F above 160
 * times its corner, so for corners up to fmax/5). X is multiplied by 1 up to 3F/4 and by a half Hann
 * window, (1 + cos(pi (f - 3F/4)/(F/4)))/2, from there to F, where it is
 * 0. N/2 is at most MS_IMPULSE_MAXHALF; a wider band gets a coarser df.
 *
 *   h(t_j) = df sum_k X_k w_k exp(j 2 pi k j/N) + conj,  t_j = j dt, dt = 1/(N df)
 *
 * (GSL's half-complex inverse FFT), so that sum_j h_j dt = X(0): the
 * impulse response of the quantity to a Dirac impulse of the deck's
 * sources (each of area its AC value), in the quantity's unit per second.
 * The step response is its running integral by the trapezoid rule; its
 * final value is X(0). Every MS_IMPULSE_DECIMATE-th sample is written
 * (F/4 samples a second: 8 or more a period of fmax), the period from -T/8 to
 * 7T/8, so that what comes before t = 0 (a response whose time of flight
 * was removed, a window's ringing) shows. */
#ifndef MS_IMPULSE_H
#define MS_IMPULSE_H
#include <complex.h>

#define MS_IMPULSE_MAXHALF (1 << 20)
#define MS_IMPULSE_DECIMATE 8

/* The grid of the band of f[0..n-1] above 0 Hz: *npts = N/2 frequencies
 * k df, k = 1 .. N/2, into *grid (malloc'ed), and df. 0, or 1 when the
 * band needed a coarser df than fmin/2 (N at its largest), or -1 for a
 * band with no positive frequency. */
int ms_impulse_grid(const double *f, int n, double **grid, int *npts, double *df);

/* The written samples of a grid of npts points: N / MS_IMPULSE_DECIMATE. */
int ms_impulse_nout(int npts);

/* X0 = X(0) and X at the npts = N/2 points of a grid of step df: h, step
 * and their times t, ms_impulse_nout(npts) of each (from -T/8). X0's
 * imaginary part is dropped (a real system's is 0). */
void ms_impulse_response(double complex X0, const double complex *X, int npts, double df, double *t, double *h,
                         double *step);
/* X(0) from the grid's first three points where the quantity has no value
 * at 0 Hz (a circuit singular there): a real system's real part is even in
 * omega, so the polynomial of its real part in omega^2 through them, at 0. */
double complex ms_impulse_dc(const double complex *X);

#endif
