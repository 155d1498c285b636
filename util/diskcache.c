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

char *ms_cache_path(uint64_t key, const char *ext)
{
    const char *dir = getenv("MSSPICE_CACHE"), *x = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    unsigned long long k = (unsigned long long)key;
    char *p;
    int r;
    if (dir && *dir) r = asprintf(&p, "%s/%016llx.%s", dir, k, ext);
    else if (x && *x) r = asprintf(&p, "%s/msspice/%016llx.%s", x, k, ext);
    else r = asprintf(&p, "%s/.cache/msspice/%016llx.%s", home && *home ? home : "/tmp", k, ext);
    if (r < 0) ms_oom();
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

int ms_cache_read(const char *path, const char magic[16], uint64_t key, const ms_bytes *ck, unsigned char **pay,
                  size_t *npay, const char **why)
{
    *pay = NULL;
    *npay = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp) return -1;
    struct stat st;
    long long size = fstat(fileno(fp), &st) ? 0 : (long long)st.st_size;
    char m[16];
    uint64_t k = 0, sum = 0, n = 0;
    uint32_t klen = 0;
    int rc = 0;
    unsigned char *kb = NULL, *p = NULL;
    if (fread(m, 1, 16, fp) != 16 || memcmp(m, magic, 16))
        rc = earlier(m, magic) ? -1 : (*why = "it is not a cache entry", 1);
    else if (fread(&k, sizeof k, 1, fp) != 1 || fread(&klen, sizeof klen, 1, fp) != 1)
        *why = "it is cut short", rc = 1;
    else if (k != key || klen != ck->n) *why = "it was made for another model or sweep", rc = 1;
    else if (kb = ms_xmalloc(klen ? klen : 1), fread(kb, 1, klen, fp) != klen) *why = "it is cut short", rc = 1;
    else if (memcmp(kb, ck->b, klen)) *why = "it was made for another model or sweep", rc = 1;
    else if (fread(&n, sizeof n, 1, fp) != 1 || n > (uint64_t)(size > 0 ? size : 0))
        *why = "it is cut short", rc = 1;   /* a length past the file's end is never allocated */
    else if (p = ms_xmalloc(n ? (size_t)n : 1), fread(p, 1, (size_t)n, fp) != n || fread(&sum, sizeof sum, 1, fp) != 1)
        *why = "it is cut short", rc = 1;
    else if (sum != entry_sum(magic, key, ck, p, n)) *why = "its checksum does not match its content", rc = 1;
    else if (fgetc(fp) != EOF) *why = "it runs past its end", rc = 1;
    free(kb);
    fclose(fp);
    if (rc) free(p);
    else {
        *pay = p;
        *npay = (size_t)n;
    }
    return rc;
}

static void mkdirs(const char *path)
{
    char *p = ms_xstrdup(path);
    for (char *q = p + 1; *q; q++)
        if (*q == '/') { *q = 0; mkdir(p, 0755); *q = '/'; }
    free(p);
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
    free(tmp);
}
