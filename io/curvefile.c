#include "curvefile.h"
#include <math.h>

static void number(FILE *out, double v, int digits)
{
    if (v == 0) v = 0;   /* no "-0" */
    fprintf(out, "%.*g", digits, v);
}

void ms_curve_write(FILE *out, int kind, const char *what, const double *f, const double *mag, const double *phase, int n,
                    int digits)
{
    fprintf(out, "* %s\n", what);
    fputs(kind == MS_CURVE_FRD ? "* Freq(Hz) SPL(dB) Phase(degrees)\n" : "* Freq(Hz) Impedance(Ohm) Phase(degrees)\n", out);
    for (int k = 0; k < n; k++) {
        number(out, f[k], digits);
        fputc(' ', out);
        number(out, mag[k], digits);
        fputc(' ', out);
        number(out, phase[k], digits);
        fputc('\n', out);
    }
}
