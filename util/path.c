#include "path.h"
#include <stdio.h>
#include <string.h>
#include "hash.h"
#include "xalloc.h"

char *ms_path_beside(const char *base, const char *name)
{
    const char *slash = base ? strrchr(base, '/') : NULL;
    if (name[0] == '/' || !slash) return ms_xstrdup(name);
    size_t n = (size_t)(slash - base) + strlen(name) + 2;
    char *p = ms_xmalloc(n);
    snprintf(p, n, "%.*s/%s", (int)(slash - base), base, name);
    return p;
}

uint64_t ms_file_hash(uint64_t h, const char *path, int *ok)
{
    FILE *f = ms_xfopen(path, "rb");
    if (ok) *ok = f != NULL;
    if (!f) return h;
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) h = ms_hash(h, buf, n);
    fclose(f);
    return h;
}

uint64_t ms_path_digest(uint64_t h, const char *path)
{
    int ok;
    h = ms_hash_str(h, path);
    uint64_t g = ms_file_hash(h, path, &ok);
    return ok ? g : ms_hash_str(h, "(unreadable)");
}
