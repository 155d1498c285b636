/* The minimum phase of a magnitude response, by Bode's gain-phase relation
 * on a log-frequency grid (the Hilbert transform of ln|H| written in
 * u = ln f):
 *
 *   phase(u) = (1/pi) Integral s(v) ln coth(|u - v|/2) dv,   s = d ln|H| / du
 *
 * (Bode, "Network Analysis and Feedback Amplifier Design", 1945, ch. 14;
 * a slope of -1, 6 dB per octave falling, gives -90 degrees). Inside the
 * curve's range s is the derivative of a natural cubic spline of ln|H|
 * over ln f, sampled in cells of 1/192 octave; the convolution with the
 * cells' exact kernel integrals is one FFT product (GSL). Outside it the
 * slope is taken as constant, the end slope of the curve continued to
 * 0 Hz and to infinity (the tails measurement programs append: a response
 * falling at 12 dB/octave at its top end is taken to go on falling so),
 * and those tails are integrated in closed form:
 *
 *   Integral_a^inf ln coth(t/2) dt = 2 (Li2(e^-a) - Li2(e^-2a)/4)
 *
 * The end slope is the slope at the end of the least-squares parabola of
 * ln|H| over ln f through the outermost third of an octave of points (at
 * least three), unless given. */
#ifndef MS_MINPHASE_H
#define MS_MINPHASE_H

/* The tails: an end's slope in d ln|H| / d ln f (6.02 dB/octave is 1);
 * NaN: fitted from the curve. */
typedef struct ms_tails { double lo, hi; } ms_tails;

/* Phases in radians at the curve's own frequencies f[0..n-1] (positive,
 * strictly increasing, n >= 2) of the minimum-phase response whose ln|H| is
 * lnmag[]; the slopes used in *used (may be NULL). 0, or -1 for a curve
 * that is not one (too short, frequencies not increasing). */
int ms_minphase(const double *f, const double *lnmag, int n, const ms_tails *tails, double *phase, ms_tails *used);

/* The slope of y over x = ln f at the top end (hi) or the bottom: of the
 * least-squares parabola through the outermost third of an octave of
 * points, the end slope the tails continue. */
double ms_end_slope(const double *f, const double *y, int n, int hi);

#endif
