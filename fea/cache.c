/* The disk cache of a model's mobility (util/diskcache.h): an entry's key
 * from the card's evaluated values, the mesh's and the tables' bytes and
 * the frequencies; its payload. */
#include "cache.h"
#include <string.h>
#include "../util/diskcache.h"
#include "../util/hash.h"
#include "../util/path.h"
#include "../util/xalloc.h"

/* Values, not spellings: "29u" and "{t0}" with t0 = 29e-6 are one key. */
uint64_t fea_model_key(const fea_model *fm)
{
    uint64_t h = ms_hash(MS_HASH_INIT, FEA_VERSION, sizeof FEA_VERSION);
    for (int i = 0; i < fm->card.n; i++) {
        const ms_kv *kv = &fm->card.kv[i];
        h = ms_hash_str(h, kv->key);
        if (kv->isnum) h = ms_hash_double(h, kv->num);
        else h = ms_hash_str(h, kv->text);
    }
    if (fm->meshfile) h = ms_file_hash(h, fm->meshfile, NULL);   /* the mesh's bytes, not its name */
    if (fm->visco.file) h = ms_file_hash(h, fm->visco.file, NULL);
    return h;
}

/* What a cache entry stands for, as bytes: the solver version, every key
 * of the card with its value (a number's bits, a word's text), the mesh
 * file's and the viscoelastic table's digests and the frequencies (every
 * entry holds the 2x2 mobility, whatever couples it). Its hash names the
 * entry; the entry keeps the bytes themselves, so that two keys whose
 * hashes collide are told apart. */
static void canon_key(const fea_model *fm, const double *f, int nf, ms_bytes *c)
{
    memset(c, 0, sizeof *c);
    ms_bytes_str(c, FEA_VERSION);
    for (int i = 0; i < fm->card.n; i++) {
        const ms_kv *kv = &fm->card.kv[i];
        ms_bytes_str(c, kv->key);
        if (kv->isnum) { ms_bytes_put(c, "n", 1); ms_bytes_put(c, &kv->num, sizeof kv->num); }
        else { ms_bytes_put(c, "t", 1); ms_bytes_str(c, kv->text); }
    }
    uint64_t mesh = fm->meshfile ? ms_file_hash(MS_HASH_INIT, fm->meshfile, NULL) : 0;
    uint64_t table = fm->visco.file ? ms_file_hash(MS_HASH_INIT, fm->visco.file, NULL) : 0;
    ms_bytes_put(c, &mesh, sizeof mesh);
    ms_bytes_put(c, &table, sizeof table);
    ms_bytes_put(c, &nf, sizeof nf);
    ms_bytes_put(c, f, sizeof(double) * (size_t)nf);
}

/* The payload: the number of values, the mesh's count of warped elements
 * (its warning is given on a hit too), the values. Format 6: the entry
 * (util/diskcache.h) records its payload's length; 7: its checksum is
 * XXH3's, its payload aligned. */
static const char magic[16] = "MSSPICE-ZFEA-7\n";

/* 0 read; -1 no entry (or one of an earlier format); 1 an entry that fails
 * its checks (why in *why). */
int fea_cache_read(const char *path, uint64_t key, const ms_bytes *ck, int nf, double complex *Z, int *nwarp,
                   const char **why)
{
    ms_cache_view v;
    int rc = ms_cache_open(path, magic, key, ck, &v, why), n = 0;
    if (rc) return rc;
    if (v.npay >= 2 * sizeof(int)) memcpy(&n, v.pay, sizeof n);
    if (v.npay != 2 * sizeof(int) + sizeof *Z * (size_t)nf || n != nf) *why = "it holds another number of values", rc = 1;
    else {
        memcpy(nwarp, v.pay + sizeof n, sizeof *nwarp);
        memcpy(Z, v.pay + 2 * sizeof n, sizeof *Z * (size_t)nf);
    }
    ms_cache_close(&v);
    return rc;
}

void fea_cache_write(const char *path, uint64_t key, const ms_bytes *ck, int nf, int nwarp, const double complex *Z)
{
    ms_bytes pay = {0};
    ms_bytes_put(&pay, &nf, sizeof nf);
    ms_bytes_put(&pay, &nwarp, sizeof nwarp);
    ms_bytes_put(&pay, Z, sizeof *Z * (size_t)nf);
    ms_cache_write(path, magic, key, ck, pay.b, pay.n);
    ms_free(pay.b);
}

/* The cache entry of a model's mobility over f: its key's bytes (*ck, to
 * free), their hash and the entry's path in cache_dir (NULL: no cache). */
char *fea_cache_entry(const fea_model *fm, const double *f, int nf, const char *cache_dir, ms_bytes *ck,
                      uint64_t *key)
{
    canon_key(fm, f, nf, ck);
    *key = ms_hash(MS_HASH_INIT, ck->b, ck->n);
    return cache_dir ? ms_cache_path(cache_dir, *key, "zfea") : NULL;
}

int fea_model_cached(const fea_model *fm, const double *f, int nf, const char *cache_dir)
{
    if (!cache_dir) return 0;
    ms_bytes ck;
    uint64_t key;
    char *path = fea_cache_entry(fm, f, nf, cache_dir, &ck, &key);
    int nv = 4 * nf + 3, nwarp = 0;
    double complex *buf = ms_xmalloc(sizeof *buf * (size_t)nv);
    const char *why = NULL;
    int r = fea_cache_read(path, key, &ck, nv, buf, &nwarp, &why) == 0;
    ms_free(buf);
    ms_free(path);
    ms_free(ck.b);
    return r;
}
