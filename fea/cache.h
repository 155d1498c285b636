/* The disk cache of a model's mobility (fea_model_mobility's entries). */
#ifndef FEA_CACHE_H
#define FEA_CACHE_H
#include <complex.h>
#include <stdint.h>
#include "model.h"
#include "../util/diskcache.h"

/* The entry of a model's mobility over f: its key's bytes (*ck, to free),
 * their hash and the entry's path in cache_dir (NULL: no cache). */
char *fea_cache_entry(const fea_model *fm, const double *f, int nf, const char *cache_dir, ms_bytes *ck,
                      uint64_t *key);
/* 0 read nf values into Z (and the mesh's count of warped elements); -1 no
 * entry (or one of an earlier format); 1 an entry that fails its checks
 * (why in *why). */
int fea_cache_read(const char *path, uint64_t key, const ms_bytes *ck, int nf, double complex *Z, int *nwarp,
                   const char **why);
void fea_cache_write(const char *path, uint64_t key, const ms_bytes *ck, int nf, int nwarp, const double complex *Z);

#endif
