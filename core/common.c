#include "common.h"
#include <stdlib.h>
#include "store.h"
#include "../util/xalloc.h"
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

void ms_common_init(ms_common *cm, ms_diag *dg)
{
    memset(cm, 0, sizeof *cm);
    cm->d = dg;
    cm->st.rcond_min = 1;
}

int ms_common_threads(const ms_common *cm)
{
#ifdef _OPENMP
    return cm->threads > 0 ? cm->threads : omp_get_max_threads();
#else
    return cm->threads > 0 ? cm->threads : 1;
#endif
}

ms_status ms_common_fail(ms_common *cm, ms_status st)
{
    cm->status = ms_status_join(cm->status, st);
    return st;
}

void ms_common_free(ms_common *cm)
{
    ms_store_free(&cm->store);
    ms_free(cm->validity_told);
    cm->validity_told = NULL;
    ms_free(cm->cache_dir);
    cm->cache_dir = NULL;
}

double ms_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
