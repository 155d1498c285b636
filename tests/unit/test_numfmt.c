/* The fast "%.*e" against snprintf's, byte for byte: random doubles over
 * the whole exponent range, values next to ties and powers of ten, and the
 * numbers output tables are made of; then each path of the integer scaling
 * (m 5^k in 128 bits, with and without a fraction; in limbs; a division)
 * over every binary exponent, and the tables' own spellings. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "../../util/csv.h"
#include "../../util/numfmt.h"
#include "unit.h"

static uint64_t state = 88172645463325252ull;
static uint64_t next(void) { state ^= state << 13; state ^= state >> 7; state ^= state << 17; return state; }

static int same(double v, int digits, char *why, size_t n)
{
    char a[MS_FMT_MAX + 8], b[64];
    memset(a, '#', sizeof a);
    int len = ms_fmt_e(a, v, digits);
    snprintf(b, sizeof b, "%.*e", digits - 1, v);
    if (strcmp(a, b) || len != (int)strlen(b)) {
        snprintf(why, n, "%.17g at %d digits: '%s' vs snprintf '%s'", v, digits, a, b);
        return 0;
    }
    for (size_t i = MS_FMT_MAX; i < sizeof a; i++)   /* nothing written past the room promised */
        if (a[i] != '#') { snprintf(why, n, "%.17g at %d digits: byte %zu written past the room", v, digits, i); return 0; }
    return 1;
}

/* v and its two neighbours at every digit count; returns the failures. */
static long around(double v, long *n, char *why, size_t wn)
{
    long bad = 0;
    double w[3] = {nextafter(v, -INFINITY), v, nextafter(v, INFINITY)};
    for (int i = 0; i < 3; i++)
        if (isfinite(w[i]))
            for (int dg = 1; dg <= 17; dg++, (*n)++) bad += !same(w[i], dg, why, wn);
    return bad;
}

/* A random integer of exactly dg decimal digits, as text. */
static void digits_text(char *s, int dg)
{
    s[0] = (char)('1' + next() % 9);
    for (int i = 1; i < dg; i++) s[i] = (char)('0' + next() % 10);
    s[dg] = 0;
}

static int table_text(double v, int digits, const char *want)
{
    char buf[MS_FMT_MAX];
    *ms_put_number(buf, v, digits) = 0;
    ms_buf b = {0};
    ms_buf_number(&b, v, digits);
    int ok = !strcmp(buf, want) && b.n == strlen(want) && !memcmp(b.s, want, b.n);
    ms_buf_free(&b);
    return ok;
}

int main(void)
{
    char why[256] = "";
    long bad = 0, n = 0;
    /* random bit patterns: every exponent, every digit count */
    for (long i = 0; i < 2000000; i++) {
        uint64_t u = next();
        double v;
        memcpy(&v, &u, sizeof v);
        if (v != v) continue;
        n++;
        if (!same(v, 1 + (int)(next() % 17), why, sizeof why)) bad++;
    }
    CHECK("numfmt.random", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* values of the size tables hold, at the digits they are written with */
    bad = 0; n = 0;
    for (long i = 0; i < 2000000; i++) {
        double v = ldexp((double)(next() >> 11), -53) * pow(10, (double)(next() % 40) - 20);
        if (next() & 1) v = -v;
        n++;
        if (!same(v, i % 3 ? 10 : 16, why, sizeof why)) bad++;
    }
    CHECK("numfmt.tables", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* ties, powers of ten and their neighbours, round values */
    bad = 0; n = 0;
    static const double special[] = {0.125, 0.5, 1.5, 2.5, 0.375, 1e-6, 3e-6, 1e-300, 1e300, 9.5, 99.5, 0.05, 1234.5,
                                     20, 20000, 1e23, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 0};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        for (int dg = 1; dg <= 17; dg++) {
            double v = special[i];
            for (int s = 0; s < 3; s++, v = nextafter(v, INFINITY)) { n++; if (!same(v, dg, why, sizeof why)) bad++; }
        }
    for (int p = -30; p <= 30; p++)
        for (int dg = 1; dg <= 17; dg++) {
            double v = pow(10, p), lo = nextafter(v, 0), hi = nextafter(v, INFINITY);
            n += 3;
            bad += !same(v, dg, why, sizeof why) + !same(lo, dg, why, sizeof why) + !same(hi, dg, why, sizeof why);
            double nine = v * (1 - 0.5 * pow(10, -dg));   /* 9.99..95: rounds up across the decade */
            n += 3;
            bad += !same(nine, dg, why, sizeof why) + !same(nextafter(nine, 0), dg, why, sizeof why) +
                   !same(nextafter(nine, INFINITY), dg, why, sizeof why);
        }
    /* exact ties and their neighbours at 13-17 digits: n + 1/2 (and n + 1/4,
     * 3/4 below 2^52) written with as many digits as n has */
    for (int dg = 13; dg <= 17; dg++)
        for (int i = 0; i < 20000; i++) {
            double base = pow(10, dg - 1), n0 = floor(base + (double)(next() % 1000000000000ull) * (base / 1e12));
            for (int q = 1; q <= 3; q++) {
                double v = n0 + 0.25 * q;
                if (v - n0 != 0.25 * q) continue;   /* beyond 2^52 a quarter is not held */
                for (int s = -1; s <= 1; s++, n++) bad += !same(s ? nextafter(v, s * INFINITY) : v, dg, why, sizeof why);
            }
        }
    CHECK("numfmt.edges", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* every binade: 2^b (where the decimal exponent's estimate from b is
     * decided) and its neighbours, and random mantissas in it, every digit
     * count: the 128-bit product (k <= 27, with and without a fraction), the
     * limbs (the smallest numbers, subnormals) and the division (the
     * largest, up to snprintf's range) */
    bad = 0; n = 0;
    for (int b = -1074; b <= 1023; b++) {
        double v = ldexp(1, b);
        bad += around(v, &n, why, sizeof why);
        for (int i = 0; i < 4; i++) {
            double w = ldexp(1 + ldexp((double)(next() >> 12), -52), b);   /* a random 52-bit fraction */
            if (b < -1022) {   /* subnormal: M 2^-1074, M in [2^(b+1074), 2^(b+1075)) */
                int nb = b + 1074;
                w = ldexp(ldexp(1, nb) + (nb ? (double)(next() >> (64 - nb)) : 0), -1074);
            }
            for (int dg = 1; dg <= 17; dg++, n++) bad += !same(w, dg, why, sizeof why) + !same(-w, dg, why, sizeof why);
        }
    }
    CHECK("numfmt.binades", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* every decimal exponent: 10^p, 9.99..95 10^p (which rounds up across the
     * decade) and n.5 10^p with a random n (the nearest doubles to a tie, and
     * exact ties where the double holds one), each at the digit count the
     * tie is of, with the neighbours, and the 3-digit exponents' edges */
    bad = 0; n = 0;
    for (int p = -324; p <= 308; p++) {
        char t[64], d[24];
        snprintf(t, sizeof t, "1e%d", p);
        bad += around(strtod(t, NULL), &n, why, sizeof why);
        for (int dg = 1; dg <= 17; dg++) {
            memset(d, '9', (size_t)dg);
            d[dg] = 0;
            snprintf(t, sizeof t, "%.1s.%s5e%d", d, d + 1, p);
            double v = strtod(t, NULL);
            for (int s = -1; s <= 1; s++, n++) bad += isfinite(v) && !same(s ? nextafter(v, s * INFINITY) : v, dg, why, sizeof why);
            for (int i = 0; i < 8; i++) {
                digits_text(d, dg);
                snprintf(t, sizeof t, "%.1s.%s5e%d", d, d + 1, p);
                v = strtod(t, NULL);
                for (int s = -1; s <= 1; s++, n++) bad += isfinite(v) && !same(s ? nextafter(v, s * INFINITY) : v, dg, why, sizeof why);
            }
        }
    }
    /* exact ties above 10^digits, a 64-bit division's: (2n + 1) 5^j 2^(j-1) */
    for (int dg = 1; dg <= 15; dg++)
        for (int j = 1; j <= 22; j++)
            for (int i = 0; i < 200; i++) {
                uint64_t lo = 1, f = 1;
                for (int q = 1; q < dg; q++) lo *= 10;
                for (int q = 0; q < j; q++) f *= 5;
                uint64_t m = 2 * (lo + next() % (9 * lo)) + 1;
                if (m > (1ull << 53) / f) continue;   /* (2n + 1) 5^j not held exactly */
                double v = ldexp((double)(m * f), j - 1);
                for (int s = -1; s <= 1; s++, n++) bad += !same(s ? nextafter(v, s * INFINITY) : v, dg, why, sizeof why);
            }
    CHECK("numfmt.decades", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* zeros, the extremes and snprintf's own cases */
    bad = 0; n = 0;
    static const double ends[] = {0.0, -0.0, 5e-324, -5e-324, 2.2250738585072009e-308, 2.2250738585072014e-308,
                                  1.7976931348623157e308, -1.7976931348623157e308, 1e-100, 9.9999999999999999e-100,
                                  1e100, 9.999999999999999e99, 1e28, 1e44, 1.8446744073709552e19, 3.4028236692093846e38};
    for (size_t i = 0; i < sizeof ends / sizeof ends[0]; i++) bad += around(ends[i], &n, why, sizeof why);
    for (int dg = 1; dg <= 17; dg++, n += 3)
        bad += !same(INFINITY, dg, why, sizeof why) + !same(-INFINITY, dg, why, sizeof why) + !same(NAN, dg, why, sizeof why);
    CHECK("numfmt.ends", bad == 0, "%ld of %ld differ, e.g. %s", bad, n, why);
    /* the tables' spellings: nan and inf whatever the platform's, no -0 */
    CHECK("numfmt.table-text",
          table_text(NAN, 6, "nan") && table_text(-NAN, 6, "nan") && table_text(INFINITY, 6, "inf") &&
              table_text(-INFINITY, 3, "-inf") && table_text(-0.0, 4, "0.000e+00") && table_text(0.0, 1, "0e+00") &&
              table_text(-2.5, 1, "-2e+00") && table_text(1234.5, 4, "1.234e+03") && table_text(-1e-310, 2, "-1.0e-310"),
          "a table number's text differs from nan, inf, -inf, 0.0..e+00 or %%.*e");
    return unit_failures != 0;
}
