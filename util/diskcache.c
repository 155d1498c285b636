#include "diskcache.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "hash.h"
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

char *ms_cache_path(const char *dir, uint64_t key, const char *ext)
{
    size_t n = strlen(dir) + strlen(ext) + 20;
    char *p = ms_xmalloc(n);
    snprintf(p, n, "%s/%016llx.%s", dir, (unsigned long long)key, ext);
    return p;
}

static uint64_t entry_sum(const char magic[16], uint64_t key, const ms_bytes *ck, const void *pay, uint64_t npay)
{
    uint32_t klen = (uint32_t)ck->n;
    uint64_t h = ms_hash(ms_hash(ms_hash(MS_HASH_INIT, magic, 16), &key, sizeof key), &klen, sizeof klen);
    h = ms_hash(ms_hash(h, ck->b, ck->n), &npay, sizeof npay);
    return ms_hash(h, pay, (size_t)npay);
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

int ms_cache_read(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, unsigned char **pay,
                  size_t *npay, const char **why)
{
    *pay = NULL;
    *npay = 0;
    struct stat st;
    if (stat(path, &st)) return -1;
    /* the whole entry read at once (one byte more shows one that grew), nothing allocated while it is open */
    size_t cap = (size_t)(st.st_size > 0 ? st.st_size : 0) + 1, len = 0, at = 0;
    unsigned char *b = ms_xmalloc(cap);
    FILE *fp = ms_xfopen(path, "rb");
    if (!fp) { ms_free(b); return -1; }
    len = fread(b, 1, cap, fp);
    fclose(fp);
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
    else if (at += klen, !take(b, len, &at, &n, sizeof n) || n > len - at) *why = "it is cut short", rc = 1;
    else if (len - at - (size_t)n < sizeof sum) *why = "it is cut short", rc = 1;
    else {
        const unsigned char *p = b + at;
        at += (size_t)n;
        take(b, len, &at, &sum, sizeof sum);
        if (sum != entry_sum(magic, key, ck, p, n)) *why = "its checksum does not match its content", rc = 1;
        else if (at != len) *why = "it runs past its end", rc = 1;
        else {
            /* the payload moved to the front of the bytes read: no second buffer of its size */
            memmove(b, p, (size_t)n);
            *pay = b;
            *npay = (size_t)n;
            b = NULL;
        }
    }
    ms_free(b);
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
        uint64_t n = npay, sum = entry_sum(magic, key, ck, pay, n);
        uint32_t klen = (uint32_t)ck->n;
        int ok = fwrite(magic, 1, 16, fp) == 16 && fwrite(&key, sizeof key, 1, fp) == 1 &&
                 fwrite(&klen, sizeof klen, 1, fp) == 1 && fwrite(ck->b, 1, ck->n, fp) == ck->n &&
                 fwrite(&n, sizeof n, 1, fp) == 1 && fwrite(pay, 1, npay, fp) == npay &&
                 fwrite(&sum, sizeof sum, 1, fp) == 1;
        if (fclose(fp) || !ok || rename(tmp, path)) remove(tmp);
    }
    free(tmp);   /* asprintf's */
}
