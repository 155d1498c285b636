#include "diskcache.h"
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
/* the checksum inlined (libxxhash-dev's header, no library to load at the start) */
#define XXH_INLINE_ALL
#include <xxhash.h>
#include "xalloc.h"

void ms_bytes_put(ms_bytes *c, const void *p, size_t n)
{
    if (c->n + n > c->cap) {
        c->cap = 2 * (c->n + n) + 256;
        c->b = ms_xrealloc(c->b, c->cap);
    }
    if (n) memcpy(c->b + c->n, p, n);
    c->n += n;
}

void ms_bytes_str(ms_bytes *c, const char *s) { ms_bytes_put(c, s, strlen(s) + 1); }

void ms_bytes_align(ms_bytes *c, size_t a)
{
    static const unsigned char zero[64];
    if (c->n % a) ms_bytes_put(c, zero, a - c->n % a);
}

char *ms_cache_path(const char *dir, uint64_t key, const char *ext)
{
    size_t n = strlen(dir) + strlen(ext) + 20;
    char *p = ms_xmalloc(n);
    snprintf(p, n, "%s/%016llx.%s", dir, (unsigned long long)key, ext);
    return p;
}

/* where the payload's length goes after a key of klen bytes: it ends on a multiple of 16 */
static size_t len_at(size_t klen)
{
    size_t at = 16 + sizeof(uint64_t) + sizeof(uint32_t) + klen;
    return at + (16 - (at + sizeof(uint64_t)) % 16) % 16;
}

/* the same kind ("MSSPICE-KIND-"), an earlier version digit */
static int earlier(const char *m, const char *magic)
{
    const char *v = memchr(magic, '\n', 16);
    if (!v || v - magic < 2) return 0;
    size_t at = (size_t)(v - magic) - 1;
    return !memcmp(m, magic, at) && m[at] >= '1' && m[at] < magic[at] && m[at + 1] == '\n';
}

/* n bytes at *at of the entry's bytes b[0, len), or 0 if it is cut short */
static int take(const unsigned char *b, size_t len, size_t *at, void *out, size_t n)
{
    if (len - *at < n) return 0;
    memcpy(out, b + *at, n);
    *at += n;
    return 1;
}

void ms_cache_close(ms_cache_view *v)
{
    if (v->map) munmap(v->map, v->len);
    memset(v, 0, sizeof *v);
}

int ms_cache_open(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, ms_cache_view *v,
                  const char **why)
{
    memset(v, 0, sizeof *v);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    struct stat st;
    /* the whole entry mapped at once, its pages read in one go: no copy of it */
    size_t len = !fstat(fd, &st) && st.st_size > 0 ? (size_t)st.st_size : 0, at = 0;
    void *map = len ? mmap(NULL, len, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0) : NULL;
    close(fd);
    if (map == MAP_FAILED) return -1;
    const unsigned char *b = map;
    char m[16];
    uint64_t k = 0, sum = 0, n = 0;
    uint32_t klen = 0;
    int rc = 0;
    if (!take(b, len, &at, m, 16) || memcmp(m, magic, 16))
        rc = len >= 16 && earlier(m, magic) ? -1 : (*why = "it is not a cache entry", 1);
    else if (!take(b, len, &at, &k, sizeof k) || !take(b, len, &at, &klen, sizeof klen))
        *why = "it is cut short", rc = 1;
    else if (k != key || klen != ck->n) *why = "it was made for another model or sweep", rc = 1;
    else if (len - at < klen) *why = "it is cut short", rc = 1;
    else if (memcmp(b + at, ck->b, klen)) *why = "it was made for another model or sweep", rc = 1;
    else if (at = len_at(klen), at > len || !take(b, len, &at, &n, sizeof n) || n > len - at)
        *why = "it is cut short", rc = 1;
    else if (len - at - (size_t)n < sizeof sum) *why = "it is cut short", rc = 1;
    else {
        const unsigned char *p = b + at;
        at += (size_t)n;
        take(b, len, &at, &sum, sizeof sum);
        if (at != len) *why = "it runs past its end", rc = 1;
        else if (sum != XXH3_64bits(b, len - sizeof sum)) *why = "its checksum does not match its content", rc = 1;
        else {
            *v = (ms_cache_view){p, (size_t)n, map, len};
            return 0;
        }
    }
    if (map) munmap(map, len);
    return rc;
}

static void mkdirs(const char *path)
{
    char *p = ms_xstrdup(path);
    for (char *q = p + 1; *q; q++)
        if (*q == '/') { *q = 0; mkdir(p, 0755); *q = '/'; }
    ms_free(p);
}

void ms_cache_write(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, const void *pay,
                    size_t npay)
{
    mkdirs(path);
    char *tmp;
    /* a name no other writer has, on this host or another sharing the directory; renamed when whole */
    if (asprintf(&tmp, "%s.XXXXXX", path) < 0) ms_oom();
    int fd = mkstemp(tmp);
    if (fd >= 0) fchmod(fd, 0644);   /* as fopen would make it, not mkstemp's 0600 */
    FILE *fp = fd >= 0 ? fdopen(fd, "wb") : NULL;
    if (fd >= 0 && !fp) { close(fd); remove(tmp); }
    if (fp) {
        static const unsigned char zero[16];
        uint64_t n = npay, sum;
        uint32_t klen = (uint32_t)ck->n;
        size_t pad = len_at(ck->n) - (16 + sizeof key + sizeof klen + ck->n);
        XXH3_state_t h;
        XXH3_64bits_reset(&h);
        XXH3_64bits_update(&h, magic, 16);
        XXH3_64bits_update(&h, &key, sizeof key);
        XXH3_64bits_update(&h, &klen, sizeof klen);
        XXH3_64bits_update(&h, ck->b, ck->n);
        XXH3_64bits_update(&h, zero, pad);
        XXH3_64bits_update(&h, &n, sizeof n);
        XXH3_64bits_update(&h, pay, npay);
        sum = XXH3_64bits_digest(&h);
        int ok = fwrite(magic, 1, 16, fp) == 16 && fwrite(&key, sizeof key, 1, fp) == 1 &&
                 fwrite(&klen, sizeof klen, 1, fp) == 1 && fwrite(ck->b, 1, ck->n, fp) == ck->n &&
                 fwrite(zero, 1, pad, fp) == pad && fwrite(&n, sizeof n, 1, fp) == 1 &&
                 fwrite(pay, 1, npay, fp) == npay && fwrite(&sum, sizeof sum, 1, fp) == 1;
        if (fclose(fp) || !ok || rename(tmp, path)) remove(tmp);
    }
    free(tmp);   /* asprintf's */
}
