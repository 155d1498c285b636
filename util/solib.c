#include "solib.h"
#include <dlfcn.h>
#include <link.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* a file that is there but will not load says why; one that is not there is only where it was looked for */
static void *try_open(const char *path, char *why, size_t whylen)
{
    if (access(path, F_OK)) return NULL;
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    const char *e = h ? NULL : dlerror();
    if (e && !*why) snprintf(why, whylen, "%s", e);
    return h;
}

void *ms_solib_open(const char *file, const char *env, char *why, size_t whylen)
{
    void *so = NULL;
    *why = 0;
    const char *path = env ? getenv(env) : NULL;
    if (path && *path) {
        so = try_open(path, why, whylen);
        if (!so && !*why) snprintf(why, whylen, "%s (%s) does not exist", path, env);
        return so;
    }
    /* the file holding this code: the program (its link map has no name) or libmsspice.so */
    Dl_info in;
    struct link_map *lm = NULL;
    char dir[4096] = ".";
    ssize_t n = -1;
    if (dladdr1((void *)ms_solib_open, &in, (void **)&lm, RTLD_DL_LINKMAP) && lm && lm->l_name && *lm->l_name)
        n = (ssize_t)snprintf(dir, sizeof dir, "%s", lm->l_name);
    else n = readlink("/proc/self/exe", dir, sizeof dir - 1);
    dir[n > 0 && (size_t)n < sizeof dir ? n : 1] = 0;
    if (strrchr(dir, '/')) *strrchr(dir, '/') = 0;
    else snprintf(dir, sizeof dir, ".");
    static const char *const beside[] = {"", "/..", "/../lib/msspice", "/msspice"};
    for (size_t i = 0; !so && i < sizeof beside / sizeof *beside; i++) {
        char p[4200];
        snprintf(p, sizeof p, "%s%s/%s", dir, beside[i], file);
        so = try_open(p, why, whylen);
    }
    if (!so && !*why)
        snprintf(why, whylen, "%s is not installed: looked for it in %s, %s/.., %s/../lib/msspice and %s/msspice%s%s%s",
                 file, dir, dir, dir, dir, env ? " (" : "", env ? env : "", env ? " names another path)" : "");
    return so;
}
