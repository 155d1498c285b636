/* Measured curves: frequency, magnitude and (optionally) phase, as the
 * measurement programs export them. Impedance files (.zma: Hz, ohm, deg)
 * and response files (.frd: Hz, dB, deg) share one text form:
 *   - blank lines, and lines starting with * ; # ! ' " or //, are comments
 *     anywhere (REW's "* Freq(Hz) SPL(dB) Phase(degrees)", quoted headers);
 *   - before the first number, any line that does not start with a number
 *     is a header ("Freq (Hz) Mag (dB) Phase (deg)" of ARTA, LIMP, DATS,
 *     VituixCAD, Klippel); after it, text is an error;
 *   - fields are separated by blanks, tabs or commas; a line holding a
 *     semicolon is separated by semicolons, and there a comma is a decimal
 *     comma (ARTA and Klippel in locales that write 1,5);
 *   - the first two fields are frequency and magnitude, the third the phase
 *     in degrees (every line or none); further numeric fields are ignored;
 *   - frequencies positive and strictly increasing, at least two lines.
 * A .csv file is read by its named columns instead (msspice's own tables,
 * or any with a header row): "freq" and the magnitude and phase columns
 * named by the caller. */
#ifndef MS_CURVE_H
#define MS_CURVE_H
#include "../util/diag.h"

typedef struct ms_curve {
    int n;
    double *f, *mag, *phase;     /* phase NULL when the file has none */
} ms_curve;

/* Reads path (a .csv by the columns magcol, phasecol: NULL for the second
 * and the third column if it has one). Errors point into the file, "path:
 * line:col: error: ...", followed by "included from" the location `from`
 * (the card naming the file; NULL: none). 0, or -1 after reporting. */
int ms_curve_read(ms_curve *c, const char *path, const char *magcol, const char *phasecol, ms_diag *dg,
                  const ms_loc *from);
void ms_curve_free(ms_curve *c);
/* The curve at frequencies f[0..n-1], each within its range: natural cubic
 * splines (GSL) over ln f of the magnitude (of its logarithm with logmag,
 * every magnitude then positive) and of the unwrapped phase in degrees
 * (phase NULL, or the curve has none: not evaluated). Smooth curves are
 * followed to fourth order in the spacing. 0, or -1 for a frequency out of
 * range or a non-positive magnitude with logmag. */
int ms_curve_eval(const ms_curve *c, int logmag, const double *f, int n, double *mag, double *phase);
/* The same, with the derivatives of the interpolants in ln f: of ln|Z| (of
 * |Z| without logmag) into dmag and of the phase (degrees) into dphase
 * (either may be NULL): the derivative of what is interpolated, exactly. */
int ms_curve_eval_d(const ms_curve *c, int logmag, const double *f, int n, double *mag, double *phase, double *dmag,
                    double *dphase);

#endif
