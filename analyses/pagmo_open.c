/* msspice-pagmo.so opened on the first search that needs it (pagmo.h). */
#include "pagmo.h"
#include <dlfcn.h>
#include <link.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void *so;
static int (*so_run)(int, int, const double *, const double *, const double *, int, int, int, unsigned, ms_pg_batch,
                     void *, double *, char *, int);
static int (*so_ranks)(int, int, const double *, int *);
static char why[4 * 4096 + 256];   /* room for the four places looked in */
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* a file that is there but will not load says why; one that is not there is only where it was looked for */
static void *try_open(const char *path)
{
    if (access(path, F_OK)) return NULL;
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    const char *e = h ? NULL : dlerror();
    if (e && !*why) snprintf(why, sizeof why, "%s", e);
    return h;
}

static void open_so(void)
{
    const char *env = getenv("MSSPICE_PAGMO");
    if (env && *env) {
        so = try_open(env);
        if (!so && !*why) snprintf(why, sizeof why, "%s (MSSPICE_PAGMO) does not exist", env);
    } else {
        /* the file holding this code: the program (its link map has no name) or libmsspice.so */
        Dl_info in;
        struct link_map *lm = NULL;
        char dir[4096] = ".";
        ssize_t n = -1;
        if (dladdr1((void *)open_so, &in, (void **)&lm, RTLD_DL_LINKMAP) && lm && lm->l_name && *lm->l_name)
            n = (ssize_t)snprintf(dir, sizeof dir, "%s", lm->l_name);
        else n = readlink("/proc/self/exe", dir, sizeof dir - 1);
        dir[n > 0 && (size_t)n < sizeof dir ? n : 1] = 0;
        if (strrchr(dir, '/')) *strrchr(dir, '/') = 0;
        else snprintf(dir, sizeof dir, ".");
        static const char *const beside[] = {"", "/..", "/../lib/msspice", "/msspice"};
        for (size_t i = 0; !so && i < sizeof beside / sizeof *beside; i++) {
            char p[4200];
            snprintf(p, sizeof p, "%s%s/msspice-pagmo.so", dir, beside[i]);
            so = try_open(p);
        }
        if (!so && !*why)
            snprintf(why, sizeof why, "msspice-pagmo.so is not installed: looked for it in %s, %s/.., %s/../lib/msspice "
                     "and %s/msspice (MSSPICE_PAGMO names another path)", dir, dir, dir, dir);
    }
    if (so) {
        *(void **)&so_run = dlsym(so, "ms_pagmo_so_run");
        *(void **)&so_ranks = dlsym(so, "ms_pagmo_so_ranks");
        if (!so_run || !so_ranks) {
            snprintf(why, sizeof why, "msspice-pagmo.so lacks its entry points (it is of another version)");
            so_run = NULL, so_ranks = NULL;
        }
    }
}

static int opened(char *err, int errlen)
{
    pthread_once(&once, open_so);
    if (!so_run && err) snprintf(err, (size_t)errlen, "%s", why);
    return so_run != NULL;
}

int ms_pagmo_run(int method, int nv, const double *lo, const double *hi, const double *x0, int nobj, int pop, int gen,
                 unsigned seed, ms_pg_batch batch, void *ctx, double *last, char *err, int errlen)
{
    if (!opened(err, errlen)) return -2;
    return so_run(method, nv, lo, hi, x0, nobj, pop, gen, seed, batch, ctx, last, err, errlen);
}

int ms_pagmo_ranks(int n, int nobj, const double *f, int *rank)
{
    return opened(NULL, 0) ? so_ranks(n, nobj, f, rank) : -1;
}
