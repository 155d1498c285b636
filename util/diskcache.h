/* The on-disk result cache shared by the solvers whose results are worth
 * keeping between runs (the FEA's impedances, an enclosure's sound field).
 *
 * An entry is one file, named by the hash of its key, in the run's cache
 * directory (ms_common's cache_dir: the command's is $MSSPICE_CACHE, else
 * $XDG_CACHE_HOME/msspice, else ~/.cache/msspice). It holds a 16-byte
 * magic (the kind and format version, "MSSPICE-KIND-N\n"), the key's hash,
 * the length and bytes of the key itself (what the result stands for, so
 * that two keys whose hashes collide are told apart), zeros up to where
 * the payload's length ends on a multiple of 16 bytes, the length and
 * bytes of the payload (so that it starts on such a multiple: an entry
 * mapped into memory holds its arrays aligned), and the XXH3 64-bit hash
 * (libxxhash's) of every byte before it: a damaged, misplaced, colliding
 * or foreign entry is never read as a result. Entries are written whole
 * under a temporary name and renamed, so that runs sharing the directory
 * never see half an entry; a cache that cannot be written is no error. */
#ifndef MS_DISKCACHE_H
#define MS_DISKCACHE_H
#include <stddef.h>
#include <stdint.h>

/* A growing byte string: a key's or a payload's bytes. */
typedef struct ms_bytes { unsigned char *b; size_t n, cap; } ms_bytes;
void ms_bytes_put(ms_bytes *c, const void *p, size_t n);
void ms_bytes_str(ms_bytes *c, const char *s);   /* with its NUL */
void ms_bytes_align(ms_bytes *c, size_t a);      /* zeros up to a multiple of a bytes */

/* The entry's path for key in the cache directory dir, ending in .ext. */
char *ms_cache_path(const char *dir, uint64_t key, const char *ext);
/* An entry mapped into memory (read-only): its payload, 16-byte aligned. */
typedef struct ms_cache_view {
    const unsigned char *pay;
    size_t npay;
    void *map;
    size_t len;
} ms_cache_view;
/* 0: the entry mapped, its payload in *v (ms_cache_close unmaps it); -1: no entry,
 * or one of an earlier version of this magic (the same kind, a lower digit); 1: an
 * entry that fails its checks, the reason in *why ("it is not a cache entry", "it
 * is cut short", "it was made for another model or sweep", "its checksum does not
 * match its content", "it runs past its end"). */
int ms_cache_open(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, ms_cache_view *v,
                  const char **why);
void ms_cache_close(ms_cache_view *v);
void ms_cache_write(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, const void *pay,
                    size_t npay);

#endif
