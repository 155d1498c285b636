/* Writing curves in the text forms the measurement and crossover programs
 * import (REW, VituixCAD, XSim, ARTA): .frd, frequency (Hz), SPL (dB re
 * 20 uPa) and phase (degrees); .zma, frequency, |Z| (ohm) and phase. Two
 * comment lines ("* " as REW writes them) name what the curve is and its
 * columns; then one line a point, fields separated by one blank, numbers
 * with a decimal point (%.*g: no locale, no thousands separator), phases
 * from -180 to 180. */
#ifndef MS_CURVEFILE_H
#define MS_CURVEFILE_H
#include <stdio.h>

enum { MS_CURVE_FRD, MS_CURVE_ZMA };

/* n points of f, mag and phase (degrees) to out, `what` in the first
 * comment line, with `digits` significant digits. */
void ms_curve_write(FILE *out, int kind, const char *what, const double *f, const double *mag, const double *phase, int n,
                    int digits);

#endif
