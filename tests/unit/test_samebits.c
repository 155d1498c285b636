/* Shortcuts of the per-point path that must give the bits of what they
 * replace: el_recip (elements/registry.h) against the complex division
 * 1.0 / z it stands for, over every exponent, the edges of its range and
 * the values the elements give it; the tables of util/memo.h (a value found
 * is the value stored for those key bits; two keys of one set both kept). */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "../../elements/registry.h"
#include "../../util/memo.h"
#include "unit.h"

static int same(double complex a, double complex b) { return !memcmp(&a, &b, sizeof a); }

/* 1.0 / z through the library's division (volatile: not folded) */
static double complex divide(double complex z)
{
    volatile double re = creal(z), im = cimag(z);
    double complex d = CMPLX(re, im);
    return 1.0 / d;
}

static uint64_t rng = 0x2545F4914F6CDD1Dull;
static uint64_t next(void)
{
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return rng;
}

/* a double of random bits: every exponent, sign and the specials alike */
static double any_double(void)
{
    uint64_t u = next();
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static int bad_count(double complex z, int *fast)
{
    if (creal(z) == 0 && !signbit(creal(z)) && cimag(z) >= DBL_MIN && cimag(z) < 0x1p960) ++*fast;
    return !same(el_recip(z), divide(z));
}

int main(void)
{
    int bad = 0, fast = 0, n = 0;
    /* +0 + j x, x of random bits (half of them negative, NaN or infinite) */
    for (int i = 0; i < 2000000; i++, n++) bad += bad_count(CMPLX(0.0, any_double()), &fast);
    CHECK("samebits.1", bad == 0 && fast > 900000, "%d of %d quotients differ from 1.0 / z (%d by the short way)", bad, n,
          fast);
    /* the edges: DBL_MIN and 2^960 and their neighbours, subnormals, the
     * scaling thresholds of the division (DBL_EPSILON, 2^971), 0, -0, inf, NaN */
    static const double edge[] = {0x1p-1022, 0x1.0000000000001p-1022, 0x1.fffffffffffffp-1023, 0x1p-1074, 0x1p-1060,
                                  DBL_EPSILON, DBL_EPSILON * (1 + DBL_EPSILON), DBL_EPSILON * (1 - DBL_EPSILON / 2),
                                  0x1p960, 0x1.fffffffffffffp959, 0x1p971, 0x1p1000, DBL_MAX, 0.0, -0.0, 1.0, -1.0,
                                  INFINITY, -INFINITY, NAN, 3.0, 0.1};
    bad = 0;
    for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++)
        for (int s = 0; s < 4; s++) {   /* real part +0, -0, a small number, NaN */
            double re = s == 0 ? 0.0 : s == 1 ? -0.0 : s == 2 ? 1e-300 : NAN;
            bad += bad_count(CMPLX(re, edge[i]), &fast);
        }
    CHECK("samebits.2", bad == 0, "%d edge quotients differ from 1.0 / z", bad);
    /* what the elements give it: I * w * C for a sweep's omegas and compliances
     * of 1e-15 to 1e3 (the real part +0 as that product makes it) */
    bad = 0, n = 0;
    volatile double one = 1;
    for (double w = 2 * M_PI * 1e-3 * one; w < 2 * M_PI * 1e7; w *= 1.0137)
        for (double c = 1e-15 * one; c < 1e3; c *= 3.7, n++) bad += bad_count(I * w * c, &fast);
    CHECK("samebits.3", bad == 0, "%d of %d reactances' admittances differ from 1.0 / (I w C)", bad, n);
    /* a real part other than +0: the division itself */
    bad = 0;
    for (int i = 0; i < 200000; i++) bad += bad_count(CMPLX(any_double(), any_double()), &fast);
    CHECK("samebits.4", bad == 0, "%d general quotients differ from 1.0 / z", bad);

    /* util/memo.h: what was stored comes back for the same key bits only */
    static MS_MEMO_TABLE(4) t;   /* 16 sets */
    int hit;
    uint64_t k1[MS_MEMO_KEYS] = {ms_memo_bits(1.0), ms_memo_bits(2.0)}, k0[MS_MEMO_KEYS] = {ms_memo_bits(-0.0)},
             kz[MS_MEMO_KEYS] = {ms_memo_bits(0.0)};
    ms_memo_slot *m = ms_memo_find(t.slot, t.older, 4, k1, &hit);
    CHECK("samebits.5", !hit, "an empty table found a key");
    m->z = CMPLX(3.0, 4.0);
    m = ms_memo_find(t.slot, t.older, 4, k1, &hit);
    CHECK("samebits.6", hit && same(m->z, CMPLX(3.0, 4.0)), "the key stored was not found (hit %d)", hit);
    m = ms_memo_find(t.slot, t.older, 4, k0, &hit);
    m->z = 5;
    m = ms_memo_find(t.slot, t.older, 4, kz, &hit);
    CHECK("samebits.7", !hit, "-0 and +0 are one key");
    m->z = 6;
    /* three keys of one set: the two last used both stay, used in turn;
     * a third replaces the older of them */
    uint64_t keys[256][MS_MEMO_KEYS];
    memset(keys, 0, sizeof keys);
    int set[256], same_set[3], nsame = 0;
    for (int i = 0; i < 256; i++) {
        keys[i][0] = ms_memo_bits(i * 0.25);
        keys[i][4] = 7;
        memset(&t, 0, sizeof t);
        set[i] = (int)((ms_memo_find(t.slot, t.older, 4, keys[i], &hit) - t.slot) / 2);
    }
    for (int i = 0; i < 256 && nsame < 3; i++)
        if (set[i] == set[0]) same_set[nsame++] = i;
    const uint64_t *A = keys[same_set[0]], *B = keys[same_set[1]], *C = keys[same_set[2]];
    memset(&t, 0, sizeof t);
    int hits = 0;
    ms_memo_find(t.slot, t.older, 4, A, &hit)->z = 1;
    ms_memo_find(t.slot, t.older, 4, B, &hit)->z = 2;
    for (int r = 0; r < 5; r++) {
        m = ms_memo_find(t.slot, t.older, 4, A, &hit);
        hits += hit && creal(m->z) == 1;
        m = ms_memo_find(t.slot, t.older, 4, B, &hit);
        hits += hit && creal(m->z) == 2;
    }
    CHECK("samebits.8", nsame == 3 && hits == 10, "two keys of one set used in turn: %d of 10 found", hits);
    ms_memo_find(t.slot, t.older, 4, C, &hit)->z = 3;   /* A, the older, goes */
    int hb, ha, hc;
    m = ms_memo_find(t.slot, t.older, 4, B, &hb);
    int bval = hb && creal(m->z) == 2;
    m = ms_memo_find(t.slot, t.older, 4, C, &hc);
    int cval = hc && creal(m->z) == 3;
    ms_memo_find(t.slot, t.older, 4, A, &ha);
    CHECK("samebits.9", bval && cval && !ha, "after a third key: B %d, C %d found, A %d (gone)", bval, cval, ha);
    return unit_failures != 0;
}
