#include "ahead.h"
#include "../util/numlib.h"
#include <errno.h>
#include <malloc.h>
#include <poll.h>
#include <stdatomic.h>
#include <sys/mman.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../util/xalloc.h"
#include "progress.h"
#include "store.h"
#ifdef _OPENMP
#include <omp.h>
#endif

typedef struct job {
    uint64_t key;
    ms_ahead_fn fn;
    void *arg;
    void (*free_arg)(void *);
} job;

struct ms_ahead {
    job *j;
    int n, cap;
};

/* A worker: its process, pipe and what it sent that is not yet read. */
typedef struct slot {
    int fd;
    pid_t pid;
    char *buf;
    size_t n, cap;
} slot;

/* Shared by the workers: the next job to take, and who took each (worker + 1). */
typedef struct shared {
    atomic_int next;
    int owner[];
} shared;

ms_ahead *ms_ahead_new(void) { return ms_xcalloc(1, sizeof(ms_ahead)); }

void ms_ahead_free(ms_ahead **a)
{
    if (!a || !*a) return;
    for (int i = 0; i < (*a)->n; i++)
        if ((*a)->j[i].free_arg) (*a)->j[i].free_arg((*a)->j[i].arg);
    ms_free((*a)->j);
    ms_free(*a);
    *a = NULL;
}

int ms_ahead_add(ms_ahead *a, uint64_t key, ms_ahead_fn fn, void *arg, void (*free_arg)(void *))
{
    for (int i = 0; i < a->n; i++)
        if (a->j[i].key == key) {
            if (free_arg) free_arg(arg);
            return 1;
        }
    if (a->n == a->cap) {
        a->cap = a->cap ? 2 * a->cap : 16;
        a->j = ms_xrealloc(a->j, (size_t)a->cap * sizeof *a->j);
    }
    a->j[a->n++] = (job){key, fn, arg, free_arg};
    return 0;
}

int ms_ahead_count(const ms_ahead *a) { return a->n; }

static void free_result(void *p)
{
    ms_ahead_result *r = p;
    ms_free(r->log);
    ms_free(r->data);
    ms_free(r);
}

static int write_all(int fd, const void *p, size_t n)
{
    const char *c = p;
    while (n) {
        ssize_t w = write(fd, c, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return -1;
        c += w;
        n -= (size_t)w;
    }
    return 0;
}

/* A worker: jobs taken one after another (the serial run's order within
 * it, and its memory used again) until none is left, each answer down the
 * pipe as [job, rc, log's length, log, result's length, result]; never
 * returns. */
_Noreturn static void worker(ms_ahead *a, shared *sh, int w, int fd, pid_t parent)
{
    ms_guard_leave();   /* its out of memory is its own end, not a library call's unwinding */
    /* it ends with the run, whatever ends that (a signal, a kill) */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);
    signal(SIGPIPE, SIG_DFL);
#ifdef _OPENMP
    /* every parallel region one thread: the parent's OpenMP pool is not in
     * this process, and a region (CHOLMOD's, of a fixed thread count) that
     * waited for its threads would never end */
    omp_set_max_active_levels(0);
    omp_set_num_threads(1);
#endif
    /* freed memory kept for the next job, not given back and faulted in again */
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    int bad = 0;
    for (int k; !bad && (k = atomic_fetch_add(&sh->next, 1)) < a->n;) {
        sh->owner[k] = w + 1;
        ms_diag d;
        ms_diag_record(&d);
        void *data = NULL;
        size_t ndata = 0;
        job *jb = &a->j[k];
        int rc = jb->fn(jb->arg, &d, &data, &ndata);
        bad = write_all(fd, &k, sizeof k) || write_all(fd, &rc, sizeof rc) || write_all(fd, &d.log.n, sizeof d.log.n) ||
              write_all(fd, d.log.s, d.log.n) || write_all(fd, &ndata, sizeof ndata) || write_all(fd, data, ndata);
        ms_free(data);
        ms_diag_free(&d);
        if (jb->free_arg) jb->free_arg(jb->arg);   /* this process's copy of it */
        jb->free_arg = NULL;
    }
    _exit(bad ? 1 : 0);   /* no stdio, no atexit: the run's buffers and files are the parent's */
}

/* The answers whole in a worker's buffer, into the store; the rest kept. */
static void take_answers(slot *s, const ms_ahead *a, ms_store *store, unsigned char *answered)
{
    size_t at = 0;
    for (;;) {
        int k, rc;
        size_t nlog, ndata, head = sizeof k + sizeof rc + sizeof nlog;
        if (s->n - at < head) break;
        memcpy(&k, s->buf + at, sizeof k);
        memcpy(&rc, s->buf + at + sizeof k, sizeof rc);
        memcpy(&nlog, s->buf + at + sizeof k + sizeof rc, sizeof nlog);
        if (s->n - at - head < nlog + sizeof ndata) break;
        memcpy(&ndata, s->buf + at + head + nlog, sizeof ndata);
        if (s->n - at - head - nlog - sizeof ndata < ndata) break;
        ms_ahead_result *r = ms_xcalloc(1, sizeof *r);
        r->rc = rc;
        r->log = ms_xmalloc(nlog ? nlog : 1);
        memcpy(r->log, s->buf + at + head, nlog);
        r->nlog = nlog;
        r->data = ms_xmalloc(ndata ? ndata : 1);
        memcpy(r->data, s->buf + at + head + nlog + sizeof ndata, ndata);
        r->ndata = ndata;
        if (k >= 0 && k < a->n && !answered[k]) {
            answered[k] = 1;
            ms_store_put(store, MS_STORE_AHEAD, a->j[k].key, r, free_result, 0);
        } else free_result(r);
        at += head + nlog + sizeof ndata + ndata;
    }
    memmove(s->buf, s->buf + at, s->n - at);
    s->n -= at;
}

/* A worker's pipe at its end: the jobs it took and did not answer (it
 * died in them) are kept as its way of ending. 1 if it ran out of memory
 * (its exit status 3, util/xalloc.h). */
static int finish(slot *s, int w, const shared *sh, const ms_ahead *a, ms_store *store, unsigned char *answered)
{
    close(s->fd);
    s->fd = -1;
    int ws = 0;
    pid_t got;
    while ((got = waitpid(s->pid, &ws, 0)) < 0 && errno == EINTR) {}
    int died = got != s->pid ? 1000 + 255 : WIFSIGNALED(ws) ? WTERMSIG(ws) : 1000 + WEXITSTATUS(ws);
    for (int k = 0; k < a->n; k++)
        if (sh->owner[k] == w + 1 && !answered[k]) {
            ms_ahead_result *r = ms_xcalloc(1, sizeof *r);
            r->died = died;
            answered[k] = 1;
            ms_store_put(store, MS_STORE_AHEAD, a->j[k].key, r, free_result, 0);
        }
    ms_free(s->buf);
    s->buf = NULL;
    return died == 1000 + 3;
}

void ms_ahead_run(ms_ahead *a, int nproc, ms_store *store, ms_progress *prog)
{
    if (nproc > a->n) nproc = a->n;
    if (nproc < 1) return;
    size_t bytes = sizeof(shared) + sizeof(int) * (size_t)a->n;
    shared *sh = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (sh == MAP_FAILED) ms_oom();
    atomic_init(&sh->next, 0);
    slot *s = ms_xcalloc((size_t)nproc, sizeof *s);
    struct pollfd *pf = ms_xmalloc((size_t)nproc * sizeof *pf);
    unsigned char *answered = ms_xcalloc((size_t)a->n, 1);
    int running = 0, oom = 0;
    /* the workers' solvers open from the parent: no child opens a shared object after the fork (an open on
     * another thread at the fork would leave it the dynamic loader's lock held) */
    (void)ms_numlib();
    fflush(NULL);   /* nothing buffered is written twice */
    for (int w = 0; w < nproc; w++) {
        int fd[2];
        s[w].fd = -1;
        if (pipe(fd)) break;
        pid_t parent = getpid(), p = fork();
        if (p < 0) { close(fd[0]); close(fd[1]); break; }   /* fewer workers; none: the variants do the work */
        if (p == 0) {
            close(fd[0]);
            for (int i = 0; i < w; i++) close(s[i].fd);   /* the other workers' pipes */
            worker(a, sh, w, fd[1], parent);
        }
        close(fd[1]);
        s[w] = (slot){fd[0], p, NULL, 0, 0};
        running++;
    }
    while (running) {
        int np = 0, done = 0;
        for (int k = 0; k < a->n; k++) done += answered[k];
        if (prog) ms_progress_ahead(prog, done, a->n, running);
        for (int w = 0; w < nproc; w++)
            if (s[w].fd >= 0) pf[np++] = (struct pollfd){s[w].fd, POLLIN, 0};
        if (poll(pf, (nfds_t)np, -1) < 0) {
            if (errno == EINTR) continue;
            ms_oom();   /* poll fails only for want of memory here */
        }
        for (int w = 0, q = 0; w < nproc; w++) {
            if (s[w].fd < 0) continue;
            if (!pf[q++].revents) continue;
            if (s[w].n + 65536 > s[w].cap) {
                s[w].cap = 2 * s[w].cap + 65536;
                s[w].buf = ms_xrealloc(s[w].buf, s[w].cap);
            }
            ssize_t got = read(s[w].fd, s[w].buf + s[w].n, s[w].cap - s[w].n);
            if (got < 0 && errno == EINTR) continue;
            if (got > 0) {
                s[w].n += (size_t)got;
                take_answers(&s[w], a, store, answered);
                continue;
            }
            oom |= finish(&s[w], w, sh, a, store, answered);   /* its end (or a read that fails: the same) */
            running--;
        }
    }
    if (prog) ms_progress_ahead(prog, a->n, 0, 0);
    munmap(sh, bytes);
    ms_free(answered);
    ms_free(pf);
    ms_free(s);
    if (oom) ms_oom();   /* a worker's out of memory is the run's, once every worker is reaped */
}
