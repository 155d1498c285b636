#include "share.h"
#include "xalloc.h"
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

struct ms_share {
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t cv, cv_done;   /* a job's change, for the helper; its end, for the caller */
    /* under mu: the job and its generation, which the helper waits to change */
    unsigned gen;
    int quit, n;
    ms_share_fn fn;
    void *ctx;
    /* the generation in the high half, the next chunk in the low: a helper
     * that wakes late claims nothing of a job that has moved on */
    _Atomic uint64_t ticket;
    atomic_int done;   /* chunks of this generation finished */
};

static int claim(ms_share *sh, unsigned g, int n)
{
    uint64_t t = atomic_load(&sh->ticket);
    for (;;) {
        if ((unsigned)(t >> 32) != g || (uint32_t)t >= (uint32_t)n) return -1;
        if (atomic_compare_exchange_weak(&sh->ticket, &t, t + 1)) return (int)(uint32_t)t;
    }
}

static void work(ms_share *sh, unsigned g, ms_share_fn fn, void *ctx, int n, int caller)
{
    for (int c; (c = claim(sh, g, n)) >= 0;) {
        fn(ctx, c);
        if (atomic_fetch_add(&sh->done, 1) + 1 == n && !caller) {   /* the last chunk: the caller may be asleep */
            pthread_mutex_lock(&sh->mu);
            pthread_cond_signal(&sh->cv_done);
            pthread_mutex_unlock(&sh->mu);
        }
    }
}

static void *helper(void *arg)
{
    ms_share *sh = arg;
    unsigned seen = 0;
    for (;;) {
        pthread_mutex_lock(&sh->mu);
        while (!sh->quit && sh->gen == seen) pthread_cond_wait(&sh->cv, &sh->mu);
        if (sh->quit) { pthread_mutex_unlock(&sh->mu); return NULL; }
        seen = sh->gen;
        ms_share_fn fn = sh->fn;
        void *ctx = sh->ctx;
        int n = sh->n;
        pthread_mutex_unlock(&sh->mu);
        work(sh, seen, fn, ctx, n, 0);
    }
}

ms_share *ms_share_start(void)
{
    /* a library call's out of memory would free the helper's state under it */
    if (ms_guarded()) return NULL;
#ifdef _OPENMP
    if (omp_get_max_threads() < 2) return NULL;
#endif
    if (sysconf(_SC_NPROCESSORS_ONLN) < 2) return NULL;
    ms_share *sh = ms_xcalloc(1, sizeof *sh);
    pthread_mutex_init(&sh->mu, NULL);
    pthread_cond_init(&sh->cv, NULL);
    pthread_cond_init(&sh->cv_done, NULL);
    atomic_init(&sh->ticket, 0);
    atomic_init(&sh->done, 0);
    if (pthread_create(&sh->th, NULL, helper, sh)) {
        pthread_cond_destroy(&sh->cv);
        pthread_cond_destroy(&sh->cv_done);
        pthread_mutex_destroy(&sh->mu);
        ms_free(sh);
        return NULL;
    }
    return sh;
}

void ms_share_run(ms_share *sh, ms_share_fn fn, void *ctx, int nchunks)
{
    if (!sh || nchunks < 2) {
        for (int c = 0; c < nchunks; c++) fn(ctx, c);
        return;
    }
    pthread_mutex_lock(&sh->mu);
    unsigned g = ++sh->gen;
    if (g == 0) g = ++sh->gen;   /* 0 is the helper's "none seen" */
    sh->fn = fn;
    sh->ctx = ctx;
    sh->n = nchunks;
    atomic_store(&sh->done, 0);
    atomic_store(&sh->ticket, (uint64_t)g << 32);
    pthread_cond_signal(&sh->cv);
    pthread_mutex_unlock(&sh->mu);
    work(sh, g, fn, ctx, nchunks, 1);
    /* what is left is the chunk the helper is in, if any: a short wait on
     * the counter, then asleep until the helper's signal (a helper the
     * scheduler holds back costs no CPU time) */
    for (int spin = 0; spin < 2000 && atomic_load(&sh->done) < nchunks; spin++) {}
    if (atomic_load(&sh->done) < nchunks) {
        pthread_mutex_lock(&sh->mu);
        while (atomic_load(&sh->done) < nchunks) pthread_cond_wait(&sh->cv_done, &sh->mu);
        pthread_mutex_unlock(&sh->mu);
    }
}

void ms_share_stop(ms_share *sh)
{
    if (!sh) return;
    pthread_mutex_lock(&sh->mu);
    sh->quit = 1;
    pthread_cond_signal(&sh->cv);
    pthread_mutex_unlock(&sh->mu);
    pthread_join(sh->th, NULL);
    pthread_cond_destroy(&sh->cv);
    pthread_cond_destroy(&sh->cv_done);
    pthread_mutex_destroy(&sh->mu);
    ms_free(sh);
}
