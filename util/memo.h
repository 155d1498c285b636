/* Tables of the complex values of pure functions of a few doubles (a
 * radiator's impedance, a propagation phase), keyed by the bits of the
 * inputs: a value found is the same bits as the one computed, whatever the
 * order of the calls. A stepped run asks each variant for the same values
 * at the same frequencies, so a table that holds a variant's keys computes
 * each of them once a run and thread. Each key maps to a set of two slots
 * (the older replaced), so that two keys of one set do not evict each
 * other point after point as in a table of one slot a key. Callers keep
 * one table per thread (_Thread_local). */
#ifndef MS_MEMO_H
#define MS_MEMO_H
#include <complex.h>
#include <stdint.h>
#include <string.h>

#define MS_MEMO_KEYS 5

typedef struct ms_memo_slot {
    uint64_t key[MS_MEMO_KEYS];
    double complex z;
    int used;
} ms_memo_slot;

/* A table of 2^LG sets of two slots. */
#define MS_MEMO_TABLE(LG) struct { ms_memo_slot slot[2u << (LG)]; unsigned char older[1u << (LG)]; }

static inline uint64_t ms_memo_bits(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* The slot of key in the table (slot, older) of 2^lg sets: *hit 1 if it
 * holds key's value, else 0 and the slot to fill (its key written, used set;
 * the caller stores z). */
static inline ms_memo_slot *ms_memo_find(ms_memo_slot *slot, unsigned char *older, int lg,
                                         const uint64_t key[MS_MEMO_KEYS], int *hit)
{
    uint64_t h = 0;
    for (int i = 0; i < MS_MEMO_KEYS; i++) h = (h ^ key[i]) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 31;
    h *= 0xD6E8FEB86659FD93ull;
    size_t set = (size_t)(h >> (64 - lg));
    ms_memo_slot *s = slot + 2 * set;
    for (int w = 0; w < 2; w++)
        if (s[w].used && !memcmp(s[w].key, key, sizeof s[w].key)) {
            older[set] = (unsigned char)(1 - w);
            *hit = 1;
            return &s[w];
        }
    int w = s[0].used ? s[1].used ? older[set] : 1 : 0;
    older[set] = (unsigned char)(1 - w);
    memcpy(s[w].key, key, sizeof s[w].key);
    s[w].used = 1;
    *hit = 0;
    return &s[w];
}

#endif
