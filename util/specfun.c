#include "specfun.h"
#include <math.h>

double ms_struve_h0(double x)
{
    if (x <= 20.0) {
        /* H0(x) = sum_k (-1)^k (x/2)^(2k+1) / Gamma(k+3/2)^2 */
        long double h = (long double)x / 2, h2 = h * h, g = tgammal(1.5L);
        long double term = h / (g * g), sum = 0;
        for (int k = 0; k < 200; k++) {
            sum += term;
            term *= -h2 / ((k + 1.5L) * (k + 1.5L));
            if (fabsl(term) < 1e-21L * fabsl(sum)) break;
        }
        return (double)sum;
    }
    /* H0 - Y0 ~ (1/pi) sum_k Gamma(k+1/2) (x/2)^(-2k-1) / Gamma(1/2-k), to its smallest term */
    double t = 2.0 / x, sum = 0, x2 = x * x / 4;
    for (int k = 0; k < 40; k++) {
        sum += t;
        double next = t * (k + 0.5) * (-0.5 - k) / x2;   /* Gamma(1/2-k-1) = Gamma(1/2-k)/(-1/2-k) */
        if (fabs(next) >= fabs(t)) break;
        t = next;
    }
    return y0(x) + sum / M_PI;
}

double ms_struve_h1(double x)
{
    if (x <= 20.0) {
        /* H1(x) = sum_k (-1)^k (x/2)^(2k+2) / (Gamma(k+3/2) Gamma(k+5/2)) */
        long double h = (long double)x / 2, h2 = h * h;
        long double term = h2 / (tgammal(1.5L) * tgammal(2.5L)), sum = 0;
        for (int k = 0; k < 200; k++) {
            sum += term;
            term *= -h2 / ((k + 1.5L) * (k + 2.5L));
            if (fabsl(term) < 1e-21L * fabsl(sum)) break;
        }
        return (double)sum;
    }
    /* H1 - Y1 ~ (1/pi) sum_k Gamma(k+1/2) (x/2)^(-2k) / Gamma(3/2-k), to its smallest term */
    double t = 2.0, sum = 0, x2 = x * x / 4;
    for (int k = 0; k < 40; k++) {
        sum += t;
        double next = t * (k + 0.5) * (0.5 - k) / x2;   /* Gamma(3/2-k-1) = Gamma(3/2-k)/(1/2-k) */
        if (fabs(next) >= fabs(t)) break;
        t = next;
    }
    return y1(x) + sum / M_PI;
}
