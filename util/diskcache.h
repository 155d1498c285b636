/* The on-disk result cache shared by the solvers whose results are worth
 * keeping between runs (the FEA's impedances, an enclosure's sound field).
 *
 * An entry is one file, named by the hash of its key, in $MSSPICE_CACHE,
 * else $XDG_CACHE_HOME/msspice, else ~/.cache/msspice. It holds a 16-byte
 * magic (the kind and format version, "MSSPICE-KIND-N\n"), the key's hash,
 * the length and bytes of the key itself (what the result stands for, so
 * that two keys whose hashes collide are told apart), the length and bytes
 * of the payload, and a hash of every byte before it: a damaged, misplaced,
 * colliding or foreign entry is never read as a result. Entries are written
 * whole under a temporary name and renamed, so that runs sharing the
 * directory never see half an entry; a cache that cannot be written is no
 * error. */
#ifndef MS_DISKCACHE_H
#define MS_DISKCACHE_H
#include <stddef.h>
#include <stdint.h>

/* A growing byte string: a key's or a payload's bytes. */
typedef struct ms_bytes { unsigned char *b; size_t n, cap; } ms_bytes;
void ms_bytes_put(ms_bytes *c, const void *p, size_t n);
void ms_bytes_str(ms_bytes *c, const char *s);   /* with its NUL */

/* The entry's path for key, ending in .ext (malloc'ed). */
char *ms_cache_path(uint64_t key, const char *ext);
/* 0: the payload read (*pay malloc'ed, *npay bytes); -1: no entry, or one of
 * an earlier version of this magic (the same kind, a lower digit); 1: an entry
 * that fails its checks, the reason in *why ("it is not a cache entry", "it is
 * cut short", "it was made for another model or sweep", "its checksum does not
 * match its content", "it runs past its end"). */
int ms_cache_read(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, unsigned char **pay,
                  size_t *npay, const char **why);
void ms_cache_write(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, const void *pay,
                    size_t npay);

#endif
