#include "numfmt.h"
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Exactness. A finite nonzero double is a = m 2^q with m < 2^53 an integer.
 * With E0 = floor(log10 2^b), b = floor(log2 a), a lies in [10^E0, 2 10^(E0+1)),
 * so X = a 10^k with k = digits - 1 - E0 lies in [10^(digits-1), 2 10^digits).
 * X = m 5^k 2^(q+k) (k >= 0) or m 2^(q-j) / 5^j (j = -k > 0) is formed in
 * integers, without rounding: its integer part and where its fraction stands
 * against 1/2 (zero, below, exactly, above) are then known exactly, and the
 * rounding to nearest with ties to even is printf's (glibc rounds the exact
 * binary value so, in the default rounding mode). Where X has digits + 1
 * digits, the decimal exponent is E0 + 1: X / 10 takes the last digit into
 * the fraction, which stays exact. Only numbers above about 10^(digits+26),
 * NaN and infinities go to snprintf. */

typedef unsigned __int128 u128;

static const uint64_t pow5[28] = {
    1u, 5u, 25u, 125u, 625u, 3125u, 15625u, 78125u, 390625u, 1953125u, 9765625u, 48828125u, 244140625u,
    1220703125u, 6103515625ull, 30517578125ull, 152587890625ull, 762939453125ull, 3814697265625ull,
    19073486328125ull, 95367431640625ull, 476837158203125ull, 2384185791015625ull, 11920928955078125ull,
    59604644775390625ull, 298023223876953125ull, 1490116119384765625ull, 7450580596923828125ull,
};

static const uint64_t pow10u[19] = {
    1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull, 100000000ull, 1000000000ull,
    10000000000ull, 100000000000ull, 1000000000000ull, 10000000000000ull, 100000000000000ull,
    1000000000000000ull, 10000000000000000ull, 100000000000000000ull, 1000000000000000000ull,
};

static const char pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Where the dropped fraction of X stands: zero, in (0, 1/2), 1/2, (1/2, 1). */
enum { F_ZERO, F_BELOW, F_HALF, F_ABOVE };

/* The class once X / 10 takes X's last digit d into the fraction: by d, then
 * by the class of the fraction X had (d 0: zero stays zero; d 5: 1/2 if
 * nothing followed, above it else). */
static const unsigned char div10_class[10][4] = {
    {F_ZERO, F_BELOW, F_BELOW, F_BELOW}, {F_BELOW, F_BELOW, F_BELOW, F_BELOW}, {F_BELOW, F_BELOW, F_BELOW, F_BELOW},
    {F_BELOW, F_BELOW, F_BELOW, F_BELOW}, {F_BELOW, F_BELOW, F_BELOW, F_BELOW}, {F_HALF, F_ABOVE, F_ABOVE, F_ABOVE},
    {F_ABOVE, F_ABOVE, F_ABOVE, F_ABOVE}, {F_ABOVE, F_ABOVE, F_ABOVE, F_ABOVE}, {F_ABOVE, F_ABOVE, F_ABOVE, F_ABOVE},
    {F_ABOVE, F_ABOVE, F_ABOVE, F_ABOVE},
};

int ms_fmt_printf(void)
{
    static atomic_int mode = -1;
    int m = atomic_load_explicit(&mode, memory_order_relaxed);
    if (m < 0) {
        const char *s = getenv("MSSPICE_FMT");
        m = s && !strcmp(s, "printf");
        atomic_store_explicit(&mode, m, memory_order_relaxed);
    }
    return m;
}

static char *fallback(char *p, double v, int digits)
{
    char t[64];
    int n = snprintf(t, sizeof t, "%.*e", digits - 1, v);
    if (n > MS_FMT_MAX - 1) n = MS_FMT_MAX - 1;
    memcpy(p, t, (size_t)n);
    return p + n;
}

/* P (128 bits) shifted right by s, 0 < s < 128, with the class of what drops. */
static uint64_t shift_class(u128 P, int s, int *cls)
{
    u128 rem = P & (((u128)1 << s) - 1), half = (u128)1 << (s - 1);
    *cls = (rem != 0) + (rem >= half) + (rem > half);   /* F_ZERO .. F_ABOVE, without branches */
    return (uint64_t)(P >> s);
}

/* m 5^k 2^t for k > 27 (t < -57 there, since X < 2^61): m 5^k in 64-bit
 * limbs, at most 53 + 790 bits (k <= 16 + 324). */
static uint64_t big_scale(uint64_t m, int k, int t, int *cls)
{
    uint64_t w[16] = {m};
    int n = 1;
    while (k > 0) {
        int c = k > 27 ? 27 : k;
        u128 carry = 0;
        for (int i = 0; i < n; i++) {
            carry += (u128)w[i] * pow5[c];
            w[i] = (uint64_t)carry;
            carry >>= 64;
        }
        if (carry) w[n++] = (uint64_t)carry;
        k -= c;
    }
    int s = -t, i = s >> 6, o = s & 63;          /* X = the bits of w from s up (below 2^61: one word's worth) */
    uint64_t x = i < n ? w[i] >> o : 0;
    if (o && i + 1 < n) x |= w[i + 1] << (64 - o);
    int h = s - 1, hi = h >> 6, ho = h & 63;     /* the half bit, then anything below it */
    int half = hi < n && (w[hi] >> ho & 1);
    int sticky = (w[hi] & ((1ull << ho) - 1)) != 0;
    for (int q = 0; q < hi && !sticky; q++) sticky = w[q] != 0;
    *cls = half ? (sticky ? F_ABOVE : F_HALF) : (sticky ? F_BELOW : F_ZERO);
    return x;
}

/* floor(X) and its class for a = m 2^q, X = a 10^k; 0 where X is out of reach. */
static int scale(uint64_t m, int q, int k, uint64_t *x, int *cls)
{
    if (k >= 0) {
        int t = q + k;
        if (k > 27) { *x = big_scale(m, k, t, cls); return 1; }
        u128 P = (u128)m * pow5[k];              /* below 2^116 */
        if (t >= 0) { *x = (uint64_t)(P << t); *cls = F_ZERO; return 1; }   /* t <= 5: X < 2^61 */
        *x = shift_class(P, -t, cls);            /* -t < 116, since X >= 1 */
        return 1;
    }
    int j = -k, t = q - j;
    if (j > 27 || t > 74) return 0;
    u128 N = (u128)m << (t > 0 ? t : 0), D = (u128)pow5[j] << (t < 0 ? -t : 0);   /* D <= N < 2^128: X >= 1 */
    u128 quo, rem;
    if (!(N >> 64)) { uint64_t n64 = (uint64_t)N, d64 = (uint64_t)D; quo = n64 / d64; rem = n64 % d64; }
    else { quo = N / D; rem = N % D; }
    *x = (uint64_t)quo;
    *cls = rem == 0 ? F_ZERO : 2 * rem < D ? F_BELOW : 2 * rem == D ? F_HALF : F_ABOVE;
    return 1;
}

/* The 8 decimal digits of v < 10^8 as ASCII, the first in the lowest byte,
 * by lanes of one 64-bit word: v / 10^4 and v % 10^4 in 32-bit lanes, each
 * split into / 100 and % 100 (16-bit lanes), each of those into / 10 and
 * % 10 (bytes). w / 100 = (w 10486) >> 20 for w < 10^4 (the product
 * overestimates w / 100 by under w 0.24 / 2^20 < 0.003, and a fraction of
 * w / 100 is at most 0.99) and u / 10 = (u 103) >> 10 for u < 100 (by under
 * 0.06, the fraction at most 0.9); no lane's product reaches the next. */
static uint64_t digits8(uint32_t v)
{
    uint64_t x = (uint64_t)(v / 10000) | (uint64_t)(v % 10000) << 32;
    uint64_t h = (x * 10486) >> 20 & 0x0000007F0000007Full;
    x = h | (x - h * 100) << 16;
    uint64_t t = (x * 103) >> 10 & 0x000F000F000F000Full;
    x = t | (x - t * 10) << 8;
    return x | 0x3030303030303030ull;
}

/* the 8 bytes of w at p, its lowest first */
static void put8(char *p, uint64_t w)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    memcpy(p, &w, 8);
#else
    for (int i = 0; i < 8; i++) p[i] = (char)(w >> 8 * i);
#endif
}

/* r's n digits at p (r < 10^n); up to 16 bytes written, those past p + n
 * scratch */
static void put_digits(char *p, uint64_t r, int n)
{
    if (n <= 8) { put8(p, digits8((uint32_t)r) >> 8 * (8 - n)); return; }   /* the leading zeros dropped */
    uint64_t hi = r / 100000000u;
    uint32_t lo = (uint32_t)(r - hi * 100000000u);
    if (n == 17) {   /* hi has 9 digits */
        *p++ = (char)('0' + hi / 100000000u);
        hi %= 100000000u;
        n--;
    }
    put8(p, digits8((uint32_t)hi) >> 8 * (16 - n));
    put8(p + n - 8, digits8(lo));
}

char *ms_fmt_e_to(char *p, double v, int digits)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    int be = (int)(bits >> 52 & 0x7ff);
    if (digits < 1 || digits > 17 || be == 0x7ff || ms_fmt_printf()) return fallback(p, v, digits);
    uint64_t m = bits & ((1ull << 52) - 1), r = 0;
    int e = 0;
    if (be || m) {
        int q;
        if (be) { m |= 1ull << 52; q = be - 1075; }
        else { int lz = __builtin_clzll(m) - 11; m <<= lz; q = -1074 - lz; }   /* subnormal: m normalized */
        int b = q + 52;                                       /* a in [2^b, 2^(b+1)) */
        int e0 = (int)(((int64_t)b * 315653) >> 20);          /* floor(b log10 2) for |b| < 2620 (arithmetic shift) */
        int cls;
        uint64_t x;
        if (!scale(m, q, digits - 1 - e0, &x, &cls)) return fallback(p, v, digits);
        /* log10 a >= e0 + 1: one digit fewer (chosen without a branch, which
         * the data would make unpredictable) */
        int up = x >= pow10u[digits];
        uint64_t x10 = x / 10;
        int cls10 = div10_class[x - x10 * 10][cls];
        x = up ? x10 : x;
        cls = up ? cls10 : cls;
        e = e0 + up;
        r = x + ((cls == F_ABOVE) | ((cls == F_HALF) & (int)(x & 1)));
        if (r == pow10u[digits]) { r = pow10u[digits - 1]; e++; }   /* 9.99..95 rounds to 1.00..e+1 */
    }
    if (bits >> 63) *p++ = '-';
    /* the digits from p + 1; the first then moves to p and the point takes its place */
    put_digits(p + 1, r, digits);
    p[0] = p[1];
    if (digits > 1) { p[1] = '.'; p += digits + 1; }
    else p += 1;
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    unsigned ae = (unsigned)(e < 0 ? -e : e);
    if (ae >= 100) { *p++ = (char)('0' + ae / 100); ae %= 100; }
    memcpy(p, pairs + 2 * ae, 2);
    return p + 2;   /* at most 1 + 17 + 1 + 5 bytes; the digits' scratch reaches p + 18 */
}

int ms_fmt_e(char *buf, double v, int digits)
{
    char *end = ms_fmt_e_to(buf, v, digits);
    *end = 0;
    return (int)(end - buf);
}
