#include "eseries.h"
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <strings.h>

static const double e24[24] = {1.0, 1.1, 1.2, 1.3, 1.5, 1.6, 1.8, 2.0, 2.2, 2.4, 2.7, 3.0,
                               3.3, 3.6, 3.9, 4.3, 4.7, 5.1, 5.6, 6.2, 6.8, 7.5, 8.2, 9.1};
static const double e96[96] = {
    1.00, 1.02, 1.05, 1.07, 1.10, 1.13, 1.15, 1.18, 1.21, 1.24, 1.27, 1.30, 1.33, 1.37, 1.40, 1.43,
    1.47, 1.50, 1.54, 1.58, 1.62, 1.65, 1.69, 1.74, 1.78, 1.82, 1.87, 1.91, 1.96, 2.00, 2.05, 2.10,
    2.15, 2.21, 2.26, 2.32, 2.37, 2.43, 2.49, 2.55, 2.61, 2.67, 2.74, 2.80, 2.87, 2.94, 3.01, 3.09,
    3.16, 3.24, 3.32, 3.40, 3.48, 3.57, 3.65, 3.74, 3.83, 3.92, 4.02, 4.12, 4.22, 4.32, 4.42, 4.53,
    4.64, 4.75, 4.87, 4.99, 5.11, 5.23, 5.36, 5.49, 5.62, 5.76, 5.90, 6.04, 6.19, 6.34, 6.49, 6.65,
    6.81, 6.98, 7.15, 7.32, 7.50, 7.68, 7.87, 8.06, 8.25, 8.45, 8.66, 8.87, 9.09, 9.31, 9.53, 9.76};

int ms_eseries_parse(const char *w)
{
    if (!w || (w[0] != 'e' && w[0] != 'E')) return 0;
    static const char *const names[] = {"6", "12", "24", "48", "96"};
    static const int n[] = {6, 12, 24, 48, 96};
    for (int i = 0; i < 5; i++)
        if (!strcasecmp(w + 1, names[i])) return n[i];
    return 0;
}

double ms_eseries_nearest(int n, double v)
{
    if (!(v > 0) || !isfinite(v)) return v;
    const double *t = n <= 24 ? e24 : e96;
    int stride = n <= 24 ? 24 / n : 96 / n, count = n <= 24 ? 24 : 96;
    if (stride < 1 || count % n) return v;
    double dec = pow(10, floor(log10(v))), m = v / dec;
    if (m < 1) m *= 10, dec /= 10;   /* log10's rounding at a decade's edge */
    if (m >= 10) m /= 10, dec *= 10;
    double best = 10, err = fabs(log(10 / m));
    for (int i = 0; i < count; i += stride) {
        double e = fabs(log(t[i] / m));
        if (e < err) err = e, best = t[i];
    }
    /* the value as its figures, without the decade's rounding: 3.3e-6, not 3.3000000000000004e-6 */
    double r = best * dec;
    char buf[32];
    snprintf(buf, sizeof buf, "%.3g", r);
    return strtod(buf, NULL);
}
