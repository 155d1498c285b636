#include "ahead.h"
#include <errno.h>
#include <poll.h>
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
    char phase[96];   /* the progress line's text, while the jobs run */
};

/* A worker under way: its job, process, pipe and what it sent so far. */
typedef struct slot {
    int job, fd;
    pid_t pid;
    char *buf;
    size_t n, cap;
} slot;

ms_ahead *ms_ahead_new(void) { return ms_xcalloc(1, sizeof(ms_ahead)); }

void ms_ahead_free(ms_ahead **a)
{
    if (!a || !*a) return;
    for (int i = 0; i < (*a)->n; i++)
        if ((*a)->j[i].free_arg) (*a)->j[i].free_arg((*a)->j[i].arg);
    free((*a)->j);
    free(*a);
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
    free(r->log);
    free(r->data);
    free(r);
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

/* The worker: the job, then its answer down the pipe; never returns. */
_Noreturn static void worker(const job *jb, int fd, pid_t parent)
{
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
    ms_diag d;
    ms_diag_record(&d);
    void *data = NULL;
    size_t ndata = 0;
    int rc = jb->fn(jb->arg, &d, &data, &ndata);
    int bad = write_all(fd, &rc, sizeof rc) || write_all(fd, &d.nlog, sizeof d.nlog) ||
              write_all(fd, d.log, d.nlog) || write_all(fd, &ndata, sizeof ndata) || write_all(fd, data, ndata);
    _exit(bad ? 1 : 0);   /* no stdio, no atexit: the run's buffers and files are the parent's */
}

static int start(slot *s, int k, const ms_ahead *a, const slot *all, int nslot)
{
    int fd[2];
    if (pipe(fd)) return -1;
    fflush(NULL);   /* nothing buffered is written twice */
    pid_t parent = getpid(), p = fork();
    if (p < 0) {
        close(fd[0]);
        close(fd[1]);
        return -1;
    }
    if (p == 0) {
        close(fd[0]);
        for (int i = 0; i < nslot; i++)
            if (all[i].job >= 0) close(all[i].fd);   /* the other workers' pipes */
        worker(&a->j[k], fd[1], parent);
    }
    close(fd[1]);
    *s = (slot){k, fd[0], p, NULL, 0, 0};
    return 0;
}

/* A worker's pipe at its end: its outcome parsed into the store. */
static void finish(slot *s, const ms_ahead *a, ms_store *store)
{
    close(s->fd);
    int ws = 0;
    pid_t got;
    while ((got = waitpid(s->pid, &ws, 0)) < 0 && errno == EINTR) {}
    ms_ahead_result *r = ms_xcalloc(1, sizeof *r);
    size_t at = 0, len;
    const char *b = s->buf;
    int whole = 0;
    if (s->n >= sizeof r->rc + sizeof len) {
        memcpy(&r->rc, b, sizeof r->rc);
        memcpy(&len, b + sizeof r->rc, sizeof len);
        at = sizeof r->rc + sizeof len;
        if (len <= s->n - at) {
            r->log = ms_xmalloc(len ? len : 1);
            memcpy(r->log, b + at, len);
            r->nlog = len;
            at += len;
            if (s->n - at >= sizeof len) {
                memcpy(&len, b + at, sizeof len);
                at += sizeof len;
                if (len == s->n - at) {
                    r->data = ms_xmalloc(len ? len : 1);
                    memcpy(r->data, b + at, len);
                    r->ndata = len;
                    whole = 1;
                }
            }
        }
    }
    if (got != s->pid) r->died = 1000 + 255;
    else if (WIFSIGNALED(ws)) r->died = WTERMSIG(ws);
    else if (WEXITSTATUS(ws) || !whole) r->died = 1000 + WEXITSTATUS(ws);
    if (r->died) {   /* nothing of a broken answer is used */
        free(r->log);
        free(r->data);
        r->log = r->data = NULL;
        r->nlog = r->ndata = 0;
    }
    ms_store_put(store, MS_STORE_AHEAD, a->j[s->job].key, r, free_result, 0);
    free(s->buf);
    s->buf = NULL;
    s->job = -1;
}

void ms_ahead_run(ms_ahead *a, int nproc, ms_store *store, ms_progress *prog)
{
    if (nproc < 1) nproc = 1;
    if (nproc > a->n) nproc = a->n;
    if (!nproc) return;
    slot *s = ms_xmalloc((size_t)nproc * sizeof *s);
    struct pollfd *pf = ms_xmalloc((size_t)nproc * sizeof *pf);
    for (int i = 0; i < nproc; i++) s[i].job = -1;
    int next = 0, running = 0, done = 0;
    for (;;) {
        for (int i = 0; i < nproc && next < a->n; i++)
            if (s[i].job < 0) {
                if (start(&s[i], next, a, s, nproc)) { next++; continue; }   /* left to its variant */
                next++;
                running++;
            }
        if (prog) {
            snprintf(a->phase, sizeof a->phase, "%d of %d models, %d processes", done, a->n, running);
            ms_progress_fea(prog, a->phase);
        }
        if (!running) break;
        int np = 0;
        for (int i = 0; i < nproc; i++)
            if (s[i].job >= 0) pf[np++] = (struct pollfd){s[i].fd, POLLIN, 0};
        if (poll(pf, (nfds_t)np, -1) < 0) {
            if (errno == EINTR) continue;
            ms_oom();   /* poll fails only for want of memory here */
        }
        for (int i = 0, q = 0; i < nproc; i++) {
            if (s[i].job < 0) continue;
            short ev = pf[q++].revents;
            if (!ev) continue;
            if (s[i].n + 65536 > s[i].cap) {
                s[i].cap = 2 * s[i].cap + 65536;
                s[i].buf = ms_xrealloc(s[i].buf, s[i].cap);
            }
            ssize_t got = read(s[i].fd, s[i].buf + s[i].n, s[i].cap - s[i].n);
            if (got < 0 && errno == EINTR) continue;
            if (got > 0) { s[i].n += (size_t)got; continue; }
            finish(&s[i], a, store);   /* its end (or a read that fails: the same) */
            running--;
            done++;
        }
    }
    if (prog) ms_progress_fea(prog, NULL);
    free(pf);
    free(s);
}
