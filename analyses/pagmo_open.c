/* msspice-pagmo.so opened on the first search that needs it (pagmo.h). */
#include "pagmo.h"
#include "../util/solib.h"
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>

static void *so;
static int (*so_run)(int, int, const double *, const double *, const double *, int, int, int, unsigned, ms_pg_batch,
                     void *, double *, char *, int);
static int (*so_ranks)(int, int, const double *, int *);
static char why[4 * 4096 + 256];   /* room for the four places looked in */
static pthread_once_t once = PTHREAD_ONCE_INIT;

static void open_so(void)
{
    so = ms_solib_open("msspice-pagmo.so", "MSSPICE_PAGMO", why, sizeof why);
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
