#include "numfmt.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* 10^0 .. 10^27 are exact in long double (5^27 < 2^64), 10^0 .. 10^22 in
 * double (5^22 < 2^53). */
#define NEXACT 28
#define NEXACT_D 23
#define MAXDIGITS_D 12           /* up to here double's 53 bits decide all but rare ties */

static const double p10d[NEXACT_D] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
    1e20, 1e21, 1e22,
};

static const char pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

static long double pow10l_exact(int k)
{
    static const long double t[NEXACT] = {
        1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L, 1e10L, 1e11L, 1e12L, 1e13L,
        1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L,
    };
    return t[k];
}

static int fallback(char *buf, double v, int digits) { return snprintf(buf, MS_FMT_MAX, "%.*e", digits - 1, v); }

/* 13 to 17 digits with 10^k exact in double (0 <= k < 23): a 10^k is
 * exactly hi + tail (fma), so its rounding to an integer is decided exactly.
 * Sets *shift to the correction of the exponent guess (-1 or +1);
 * returns 0 on an exact tie (printf rounds those to even) or where hi + tail
 * straddles a power of ten, for the caller's fallback. */
static int round_exact(double a, double p, double pmin, int *shift, uint64_t *r)
{
    double hi = a * p, tail = fma(a, p, -hi);
    *shift = 0;
    if (hi < pmin) { *shift = -1; return 1; }
    if (hi >= 10 * pmin) {
        if (hi == 10 * pmin && tail < 0) return 0;
        *shift = 1;
        return 1;
    }
    if (hi == pmin && tail < 0) return 0;
    if (hi < 0x1p53) {                          /* hi has a fraction: tail is below half its ulp */
        double fl = (double)(uint64_t)hi, s = (hi - fl - 0.5) + tail;   /* hi - fl - 0.5 is exact; s has the sign of the exact sum */
        if (s == 0 || (hi == fl && tail == -0.5)) return 0;
        *r = (uint64_t)fl + (s > 0);
    } else {                                    /* hi is an integer: the tail holds the fraction */
        double fl = floor(tail), f = tail - fl;
        if (f == 0.5) return 0;
        *r = (uint64_t)hi + (uint64_t)(int64_t)fl + (f > 0.5);
    }
    return 1;
}

int ms_fmt_e(char *buf, double v, int digits)
{
    if (!isfinite(v) || v == 0 || digits < 1 || digits > 17) return fallback(buf, v, digits);
    double a = fabs(v);
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    int be = (int)(bits >> 52) - 1022;                   /* a in [2^(be-1), 2^be) where a is normal */
    if (!(bits >> 52)) frexp(a, &be);
    double lg = (be - 1) * 0.30102999566398120;
    int e = (int)lg;                                     /* log10(a) within one: the loop below corrects it */
    e -= e > lg;                                         /* floor: (int) truncates towards zero */
    if (e < -290 || e > 290) return fallback(buf, v, digits);
    uint64_t pmin = 1;
    for (int i = 1; i < digits; i++) pmin *= 10;        /* 10^(digits-1) */
    uint64_t r = 0;
    int done = 0;
    for (int pass = 0; pass < 4 && !done; pass++) {
        /* m = a 10^(digits-1-e), in [10^(digits-1), 10^digits) once e is right;
         * one rounding when the power of ten is exact */
        int k = digits - 1 - e;
        if (digits <= MAXDIGITS_D && k > -NEXACT_D && k < NEXACT_D) {
            /* double: one rounding, relative error below 2^-53 */
            double m = k >= 0 ? a * p10d[k] : a / p10d[-k];
            if (m < (double)pmin) { e--; continue; }
            if (m >= 10.0 * (double)pmin) { e++; continue; }
            double fl = (double)(uint64_t)m, frac = m - fl;
            if (fabs(frac - 0.5) <= m * 0x1p-51) return fallback(buf, v, digits);   /* too near a tie */
            r = (uint64_t)fl + (frac > 0.5);
            if (r == 10 * pmin) { r = pmin; e++; }
            done = 1;
            continue;
        }
        if (k >= 0 && k < NEXACT_D) {
            int shift;
            if (!round_exact(a, p10d[k], (double)pmin, &shift, &r)) return fallback(buf, v, digits);
            if (shift) { e += shift; continue; }
            if (r == 10 * pmin) { r = pmin; e++; }
            done = 1;
            continue;
        }
        long double m, err;
        if (k >= 0 && k < NEXACT) { m = (long double)a * pow10l_exact(k); err = 1; }
        else if (k < 0 && -k < NEXACT) { m = (long double)a / pow10l_exact(-k); err = 1; }
        else { m = (long double)a * powl(10.0L, (long double)k); err = 8; }
        if (m < (long double)pmin) { e--; continue; }            /* log10 rounded up across a power of ten */
        if (m >= 10.0L * (long double)pmin) { e++; continue; }   /* or down */
        /* the relative error of m is below err 2^-63 */
        long double fl = (long double)(uint64_t)m, frac = m - fl;
        if (fabsl(frac - 0.5L) <= m * err * 0x1p-62L) return fallback(buf, v, digits);   /* too near a tie */
        r = (uint64_t)fl + (frac > 0.5L);
        if (r == 10 * pmin) { r = pmin; e++; }                      /* 9.99..95 rounds to 1.00..e+1 */
        done = 1;
    }
    if (!done) return fallback(buf, v, digits);
    char dg[20];
    int i = digits;
    if (i > 8) {   /* the last 8 digits apart: two short chains of divisions in place of one long one */
        uint32_t lo = (uint32_t)(r % 100000000u);
        r /= 100000000u;
        for (int q = 0; q < 4; q++) { memcpy(dg + i - 2, pairs + 2 * (lo % 100), 2); lo /= 100; i -= 2; }
    }
    uint32_t hi = (uint32_t)r;   /* below 10^9 */
    while (i >= 2) { memcpy(dg + i - 2, pairs + 2 * (hi % 100), 2); hi /= 100; i -= 2; }
    if (i) dg[0] = (char)('0' + hi);
    char *p = buf;
    if (v < 0) *p++ = '-';
    *p++ = dg[0];
    if (digits > 1) {
        *p++ = '.';
        for (int i = 1; i < digits; i++) *p++ = dg[i];
    }
    *p++ = 'e';
    int ae = e < 0 ? -e : e;
    *p++ = e < 0 ? '-' : '+';
    if (ae >= 100) { *p++ = (char)('0' + ae / 100); ae %= 100; *p++ = (char)('0' + ae / 10); *p++ = (char)('0' + ae % 10); }
    else { *p++ = (char)('0' + ae / 10); *p++ = (char)('0' + ae % 10); }
    *p = 0;
    return (int)(p - buf);
}
