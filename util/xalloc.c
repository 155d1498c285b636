#include "xalloc.h"
#include <errno.h>
#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* An open-addressing set of pointers (NULL empty, TOMB deleted) under a lock. */
struct ms_guard {
    pthread_mutex_t lock;
    void **slot;
    size_t n, used, cap;         /* live, live + deleted, slots (a power of two) */
};

#define TOMB ((void *)1)

static _Thread_local ms_guard *tl_guard;
static _Thread_local jmp_buf *tl_jmp;

static void (*fallback)(void);

void ms_oom_set_fallback(void (*fn)(void)) { fallback = fn; }

void ms_oom(void)
{
    if (tl_jmp) longjmp(*tl_jmp, 1);
    if (fallback) fallback();
    /* no guard and no program's end: a worker or solver process the library forked (core/ahead.c, fea/),
     * whose exit status tells its parent; _exit, for its stdio buffers and atexit handlers are the parent's */
    _exit(3);
}

static size_t hash(const void *p, size_t cap)
{
    uint64_t x = (uint64_t)(uintptr_t)p;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    return (size_t)x & (cap - 1);
}

/* Grows the set (lock held); -1 if that fails. */
static int grow(ms_guard *g)
{
    size_t cap = g->cap ? (2 * g->n + 2 > g->cap ? 2 * g->cap : g->cap) : 1024;
    void **s = calloc(cap, sizeof *s);
    if (!s) return -1;
    for (size_t i = 0; i < g->cap; i++) {
        void *p = g->slot[i];
        if (!p || p == TOMB) continue;
        size_t j = hash(p, cap);
        while (s[j]) j = (j + 1) & (cap - 1);
        s[j] = p;
    }
    free(g->slot);
    g->slot = s;
    g->cap = cap;
    g->used = g->n;
    return 0;
}

/* Adds p to g; -1 (p not added) if the set cannot grow. */
static int track(ms_guard *g, void *p)
{
    pthread_mutex_lock(&g->lock);
    int rc = 0;
    if (2 * (g->used + 1) > g->cap && grow(g)) rc = -1;
    else {
        size_t j = hash(p, g->cap);
        while (g->slot[j] && g->slot[j] != TOMB) j = (j + 1) & (g->cap - 1);
        if (!g->slot[j]) g->used++;
        g->slot[j] = p;
        g->n++;
    }
    pthread_mutex_unlock(&g->lock);
    return rc;
}

static void untrack(ms_guard *g, void *p)
{
    pthread_mutex_lock(&g->lock);
    if (g->cap)
        for (size_t j = hash(p, g->cap); g->slot[j]; j = (j + 1) & (g->cap - 1))
            if (g->slot[j] == p) { g->slot[j] = TOMB; g->n--; break; }
    pthread_mutex_unlock(&g->lock);
}

/* p from malloc or realloc: tracked in this thread's guard; NULL if p is
 * NULL or cannot be tracked (p freed then). */
static void *tracked(void *p)
{
    if (p && tl_guard && track(tl_guard, p)) { free(p); return NULL; }
    return p;
}

void *ms_tracked_malloc(size_t n) { return tracked(malloc(n)); }
void *ms_tracked_calloc(size_t n, size_t size) { return tracked(calloc(n, size)); }

/* Inside a guard a block moves by malloc, copy and free, so that the old
 * block is live and tracked until the new one is. */
void *ms_tracked_realloc(void *p, size_t n)
{
    if (!tl_guard) return realloc(p, n);
    void *q = ms_tracked_malloc(n);
    if (!q || !p) return q;
    size_t old = malloc_usable_size(p);
    memcpy(q, p, old < n ? old : n);
    ms_free(p);
    return q;
}

void ms_free(void *p)
{
    if (p && tl_guard) untrack(tl_guard, p);
    free(p);
}

static void *check(void *p)
{
    if (!p) ms_oom();
    return p;
}

void *ms_xmalloc(size_t n) { return check(ms_tracked_malloc(n ? n : 1)); }
void *ms_xcalloc(size_t n, size_t size) { return check(ms_tracked_calloc(n ? n : 1, size ? size : 1)); }
void *ms_xrealloc(void *p, size_t n) { return check(ms_tracked_realloc(p, n ? n : 1)); }
char *ms_xstrdup(const char *s) { return strcpy(ms_xmalloc(strlen(s) + 1), s); }

ssize_t ms_xgetline(char **line, size_t *cap, FILE *f)
{
    if (*line && tl_guard) untrack(tl_guard, *line);
    errno = 0;
    ssize_t n = getline(line, cap, f);
    int e = errno;
    if (*line && tl_guard && track(tl_guard, *line)) { free(*line); *line = NULL; *cap = 0; ms_oom(); }
    if (n < 0 && e == ENOMEM) ms_oom();
    return n;
}

FILE *ms_xfopen(const char *path, const char *mode)
{
    FILE *f = fopen(path, mode);
    if (!f && errno == ENOMEM) ms_oom();
    return f;
}

ms_guard *ms_guard_new(void)
{
    ms_guard *g = calloc(1, sizeof *g);
    if (g) pthread_mutex_init(&g->lock, NULL);
    return g;
}

ms_guard_frame ms_guard_push(ms_guard *g, jmp_buf *jb)
{
    ms_guard_frame old = {tl_guard, tl_jmp};
    tl_guard = g, tl_jmp = jb;
    return old;
}

void ms_guard_pop(ms_guard_frame saved) { tl_guard = saved.g, tl_jmp = saved.jb; }

int ms_guarded(void) { return tl_guard != NULL; }

/* A runtime library's own end in a forked child (gfortran's "Operating
 * system error: Cannot allocate memory" when an ALLOCATE without STAT=
 * fails in MUMPS or ARPACK): it calls exit(), which the children's own ends
 * never do (they _exit), so this runs only then; a failed allocation has
 * left errno ENOMEM. */
static void runtime_end(void)
{
    if (errno == ENOMEM) _exit(3);
}

/* A crash in a forked child just after an allocation failed (C code in a
 * dependency that uses what malloc returned unchecked: MUMPS's ordering)
 * is its out of memory too; any other crash ends it by the same signal. */
static void crashed(int sig)
{
    if (errno == ENOMEM) _exit(3);
    raise(sig);   /* the handler was reset: the default action now */
}

void ms_guard_leave(void)
{
    tl_guard = NULL, tl_jmp = NULL, fallback = NULL;
    if (atexit(runtime_end)) _exit(3);   /* atexit fails only for want of memory */
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = crashed;
    sa.sa_flags = SA_RESETHAND | SA_NODEFER;
    sigaction(SIGSEGV, &sa, NULL);
    sigaction(SIGBUS, &sa, NULL);
}

static void guard_free(ms_guard *g, int release)
{
    for (size_t i = 0; release && i < g->cap; i++)
        if (g->slot[i] && g->slot[i] != TOMB) free(g->slot[i]);
    free(g->slot);
    pthread_mutex_destroy(&g->lock);
    free(g);
}

void ms_guard_end(ms_guard **g)
{
    if (g && *g) guard_free(*g, 0);
    if (g) *g = NULL;
}

void ms_guard_unwind(ms_guard **g)
{
    if (g && *g) guard_free(*g, 1);
    if (g) *g = NULL;
}
