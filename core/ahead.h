/* Work a batch's variants will need, done side by side in worker processes
 * before they are prepared one after another: the distinct FEA models of a
 * chunk, whose solvers (ARPACK, MUMPS) are not reentrant, so that threads
 * cannot share them. Each job runs in a process forked from the run, with
 * a recording ms_diag; its return code, its diagnostics and its result's
 * bytes come back through a pipe and are kept in the run's store (class
 * MS_STORE_AHEAD, under the job's key), where the variant's preparation
 * finds them, reports the diagnostics as if it had made them itself and
 * uses the result: the run's output is the same as a serial run's. */
#ifndef MS_AHEAD_H
#define MS_AHEAD_H
#include <stddef.h>
#include <stdint.h>
#include "../util/diag.h"

typedef struct ms_store ms_store;
typedef struct ms_progress ms_progress;
typedef struct ms_ahead ms_ahead;

/* A job, run in the worker: its return code (any int), its diagnostics
 * into d, its result as *data (malloc'ed, *n bytes; NULL for none). */
typedef int (*ms_ahead_fn)(void *arg, ms_diag *dg, void **data, size_t *n);

/* A job's outcome, as the store keeps it. */
typedef struct ms_ahead_result {
    int rc;              /* the job's return code */
    int died;            /* the worker ended without a whole answer: its signal, or 1000 + its exit status */
    char *log;           /* its diagnostics (ms_diag_replay) */
    size_t nlog;
    void *data;          /* its result */
    size_t ndata;
    int used;            /* taken by the variant it was made for */
} ms_ahead_result;

ms_ahead *ms_ahead_new(void);
void ms_ahead_free(ms_ahead **a);
/* Adds a job under key unless one is there already (1 then, and
 * free_arg(arg) is called now); 0 when added. */
int ms_ahead_add(ms_ahead *a, uint64_t key, ms_ahead_fn fn, void *arg, void (*free_arg)(void *));
int ms_ahead_count(const ms_ahead *a);
/* Runs the jobs, at most nproc at once, and keeps each outcome in the
 * store. A job whose worker cannot be started is left out (its variant
 * does the work itself). prog, if not NULL, shows the work under way. */
void ms_ahead_run(ms_ahead *a, int nproc, ms_store *store, ms_progress *prog);

#endif
