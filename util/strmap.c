#include "strmap.h"
#include <stdlib.h>
#include <string.h>
#include "hash.h"
#include "xalloc.h"

static uint64_t hash(const char *s) { return ms_hash(MS_HASH_INIT, s, strlen(s)); }

void ms_strmap_init(ms_strmap *m) { memset(m, 0, sizeof *m); }

void ms_strmap_free(ms_strmap *m)
{
    ms_free(m->key);
    ms_free(m->val);
    memset(m, 0, sizeof *m);
}

int ms_strmap_get(const ms_strmap *m, const char *key)
{
    if (!m->cap) return -1;
    for (size_t i = hash(key) & (size_t)(m->cap - 1);; i = (i + 1) & (size_t)(m->cap - 1)) {
        if (!m->key[i]) return -1;
        if (!strcmp(m->key[i], key)) return m->val[i];
    }
}

static void grow(ms_strmap *m)
{
    ms_strmap n = { ms_xcalloc((size_t)(m->cap ? 2 * m->cap : 64), sizeof(char *)), NULL, m->cap ? 2 * m->cap : 64, 0 };
    n.val = ms_xcalloc((size_t)n.cap, sizeof(int));
    for (int i = 0; i < m->cap; i++)
        if (m->key[i]) ms_strmap_put(&n, m->key[i], m->val[i]);
    ms_strmap_free(m);
    *m = n;
}

void ms_strmap_put(ms_strmap *m, const char *key, int val)
{
    if (4 * (m->n + 1) > 3 * m->cap) grow(m);   /* at most 3/4 full: short probes in 2/3 the room of 1/2 */
    size_t i = hash(key) & (size_t)(m->cap - 1);
    while (m->key[i] && strcmp(m->key[i], key)) i = (i + 1) & (size_t)(m->cap - 1);
    if (!m->key[i]) { m->key[i] = key; m->n++; }
    m->val[i] = val;
}
