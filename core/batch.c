#include "batch.h"
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include "../util/xalloc.h"
#include "ahead.h"
#include "common.h"
#include "store.h"
#ifdef _OPENMP
#include <omp.h>
#endif

#define CHUNK MS_BATCH_CHUNK

/* A (variant, block) piece of a chunk. */
typedef struct piece { int v, k0, k1; } piece;

/* The run's thread count: its own setting, else OpenMP's default. */
static int thread_num(void)
{
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

/* Variant i evaluated on a worker thread, its diagnostics counted but
 * not printed (an evaluation reads the design only). NULL if it has errors.
 * checked: evaluated before, its checks done (only the values are wanted). */
static ms_values *eval_quiet(const ms_design *dsn, const ms_run *ru, const ms_common *cm, int *nwarn, int checked)
{
    ms_diag q;
    ms_diag_init(&q);
    q.quiet = 1;
    ms_common c = *cm;
    c.d = &q;
    c.checked = checked;
    ms_values *v = ms_design_eval(dsn, ru->ov, ru->nov, &c);
    if (q.nerr) ms_values_free(&v);
    if (nwarn) *nwarn = q.nwarn;
    ms_diag_free(&q);
    return v;
}

/* The first variant with bad values, evaluated again to report them. */
static ms_status report_bad(const ms_design *dsn, const ms_run *ru, ms_common *cm)
{
    ms_values *v = ms_design_eval(dsn, ru->ov, ru->nov, cm);
    ms_values_free(&v);
    if (ru->label) ms_note(cm->d, NULL, "in variant %s", ru->label);
    return MS_ERR_INPUT;
}

static void check_one(const ms_design *dsn, const ms_run *runs, int i, const ms_common *cm, int *first_bad,
                      int *first_warn, int *nwarned)
{
    int nw = 0;
    ms_values *v = eval_quiet(dsn, &runs[i], cm, &nw, 0);
    if (!v && i < *first_bad) *first_bad = i;
    if (v && nw) { ++*nwarned; if (i < *first_warn) *first_warn = i; }
    ms_values_free(&v);
}

/* Every variant's values, before anything is solved: a bad value in the
 * last variant stops the run before the first is computed. A run of one
 * thread enters no OpenMP region: a library call's out of memory unwinds
 * through its frames only (util/xalloc.h). */
static int check_all(const ms_design *dsn, const ms_run *runs, int n, ms_common *cm)
{
    int first_bad = n, first_warn = n, nwarned = 0;
    if (ms_common_threads(cm) == 1)
        for (int i = 0; i < n; i++) check_one(dsn, runs, i, cm, &first_bad, &first_warn, &nwarned);
    else {
#pragma omp parallel for schedule(dynamic, 16) reduction(min : first_bad, first_warn) reduction(+ : nwarned) \
    num_threads(ms_common_threads(cm))
        for (int i = 0; i < n; i++) check_one(dsn, runs, i, cm, &first_bad, &first_warn, &nwarned);
    }
    if (first_bad < n) return report_bad(dsn, &runs[first_bad], cm);
    if (first_warn < n) {
        /* the first variant's warnings, once: the others' would differ only in their values */
        int before = cm->d->nwarn;
        ms_values *v = ms_design_eval(dsn, runs[first_warn].ov, runs[first_warn].nov, cm);
        ms_values_free(&v);
        if (cm->d->nwarn > before && runs[first_warn].label) {
            char more[64] = "";
            if (nwarned > 1) snprintf(more, sizeof more, "; %d variants have warnings", nwarned);
            ms_note(cm->d, NULL, "in variant %s%s", runs[first_warn].label, more);
        }
    }
    return 0;
}

/* The distinct FEA models of a chunk, solved side by side in worker
 * processes (their solvers are not reentrant), before the variants are
 * prepared one after another and take the outcomes from the store. One
 * model alone is solved where its variant is prepared, as in a serial run. */
static void solve_ahead(ms_values **vals, int nc, int nt, ms_common *cm, ms_store *store)
{
    double t0 = cm->timing ? ms_now() : 0;
    ms_ahead *a = ms_ahead_new();
    for (int j = 0; j < nc; j++)
        if (vals[j]) ms_values_plan(vals[j], cm, store, a);
    if (ms_ahead_count(a) > 1) ms_ahead_run(a, nt, store, &cm->prog);
    ms_ahead_free(&a);
    if (cm->timing) cm->st.t_prep += ms_now() - t0;
}

void ms_batch_ahead(const ms_design *dsn, const ms_run *runs, int n, ms_common *cm)
{
    int nt = ms_common_threads(cm);
    if (nt < 2 || n < 1) return;
    if (n > CHUNK) n = CHUNK;
    if (!cm->store) cm->store = ms_store_new();
    ms_values **vals = ms_xcalloc((size_t)n, sizeof *vals);
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt)
    for (int j = 0; j < n; j++) vals[j] = eval_quiet(dsn, &runs[j], cm, NULL, 0);
    ms_progress_start(&cm->prog, cm->progress, n);
    solve_ahead(vals, n, nt, cm, cm->store);
    ms_progress_end(&cm->prog);
    for (int j = 0; j < n; j++) ms_values_free(&vals[j]);
    ms_free(vals);
}

/* A chunk's solving and its output, on every thread of the run: each
 * thread takes the next (variant, block) piece; the one that ends a
 * variant's last piece finishes it and runs `pre` on it; the calling
 * thread (thread 0), between its pieces, reports and hands to the sink
 * every variant that is ready, in order. So the sink's writing overlaps
 * the other threads' solving instead of holding them at a barrier, and it
 * stays on the calling thread (MPI's, a library call's). */
typedef struct chunk {
    const ms_topo *t;
    const ms_run *runs;          /* the chunk's first */
    ms_values **vals;
    ms_result *res;
    const piece *pc;
    int npiece, nc, c0;
    int *left;                   /* per variant: its pieces not yet solved */
    unsigned char *ready;        /* per variant: finished, `pre` run (its status in pstat) */
    ms_status *pstat;
    ms_ac_work **work;
    ms_sink pre, sink;
    void *ctx;
    ms_common *cm;
    unsigned char *told;
    int next;                    /* the next piece to take */
    long done;                   /* pieces solved */
    int emitted;                 /* variants handed to the sink (thread 0's) */
    int stop;                    /* a status stopped the chunk: the pieces left are skipped */
    ms_status rc;
} chunk;

/* Thread 0: the ready variants, in order, to the report and the sink;
 * wait: until the chunk's last has gone. */
static void emit(chunk *ch, int wait)
{
    while (ch->emitted < ch->nc && !ch->rc) {
        int j = ch->emitted, r;
#pragma omp atomic read seq_cst
        r = ch->ready[j];
        if (!r) {
            if (!wait) return;
            sched_yield();       /* another thread finishes it: a piece's time at most */
            continue;
        }
        ms_status rc = ch->pstat[j];
        if (!rc) {
            ms_ac_report(ch->vals[j], &ch->res[j], ch->runs[j].label, ch->cm->d, ch->told);
            ch->cm->st.variants++;
            rc = ch->sink ? ch->sink(ch->ctx, ch->c0 + j, ch->vals[j], &ch->res[j]) : MS_OK;
        }
        ch->emitted++;
        if (rc) {
            ch->rc = rc;
#pragma omp atomic write seq_cst
            ch->stop = 1;
        }
    }
}

/* Variant j solved: finished, `pre` run on it, marked ready for emit. */
static void finish(chunk *ch, int j)
{
    ms_ac_finish(ch->vals[j], &ch->res[j]);
    ch->pstat[j] = ch->pre ? ch->pre(ch->ctx, ch->c0 + j, ch->vals[j], &ch->res[j]) : MS_OK;
#pragma omp atomic write seq_cst
    ch->ready[j] = 1;
}

static void run_chunk(chunk *ch, int me)
{
    ms_ac_work *w = ch->work[me];
    ms_common *cm = ch->cm;
    for (;;) {
        int p, s;
#pragma omp atomic capture
        p = ch->next++;
#pragma omp atomic read seq_cst
        s = ch->stop;
        if (p >= ch->npiece || s) break;
        const piece *pp = &ch->pc[p];
        int j = pp->v, l;
        ms_ac_block(ch->t, ch->vals[j], pp->k0, pp->k1, w, &ch->res[j]);
#pragma omp atomic capture
        l = --ch->left[j];
        if (l == 0) finish(ch, j);   /* this variant's last piece: every block of it is written */
        long now;
#pragma omp atomic capture
        now = ++ch->done;
        if (me == 0) {
            cm->prog.done = ch->c0 + (long)((double)now / ch->npiece * ch->nc);
            ms_progress_update(&cm->prog);
            emit(ch, 0);
        }
    }
    if (me == 0) emit(ch, 1);
}

static ms_status batch(const ms_design *dsn, const ms_run *runs, int n, int want_x, ms_sink pre, ms_sink sink, void *ctx,
                       ms_common *cm)
{
    double t0 = cm->timing ? ms_now() : 0;
    if (!cm->store) cm->store = ms_store_new();   /* before the checks: their area() calls memoise in it */
    if (n > 1 && check_all(dsn, runs, n, cm)) return MS_ERR_INPUT;
    ms_topo *t = ms_topo_build(dsn, cm);
    if (!t) return MS_ERR_INPUT;
    if (cm->timing) cm->st.t_eval += ms_now() - t0;
    int nt = ms_common_threads(cm), bs = ms_ac_block_size(cm);
    ms_status rc = MS_OK;
    ms_ac_work **work = ms_xcalloc((size_t)nt, sizeof *work);
    for (int i = 0; i < nt; i++) work[i] = ms_ac_work_new(t, cm);
    ms_store *store = cm->store;
    unsigned char *told = ms_xcalloc((size_t)dsn->portwatch.n + 1, 1);
    ms_values **vals = ms_xcalloc(CHUNK, sizeof *vals);
    ms_result *res = ms_xcalloc(CHUNK, sizeof *res);
    int *left = ms_xmalloc(CHUNK * sizeof *left);
    unsigned char *ready = ms_xmalloc(CHUNK);
    ms_status *pstat = ms_xmalloc(CHUNK * sizeof *pstat);
    ms_progress_start(&cm->prog, cm->progress, n);
    for (int c0 = 0; c0 < n && !rc; c0 += CHUNK) {
        int nc = n - c0 < CHUNK ? n - c0 : CHUNK, npiece = 0;
        double ta = cm->timing ? ms_now() : 0;
        if (n > 1) {   /* checked already: evaluated again on the threads, quietly */
            if (nt == 1)
                for (int j = 0; j < nc; j++) vals[j] = eval_quiet(dsn, &runs[c0 + j], cm, NULL, 1);
            else {
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt)
                for (int j = 0; j < nc; j++) vals[j] = eval_quiet(dsn, &runs[c0 + j], cm, NULL, 1);
            }
            for (int j = 0; j < nc && !rc; j++)
                if (!vals[j]) rc = report_bad(dsn, &runs[c0 + j], cm);
        } else {
            int before = cm->d->nerr;
            vals[0] = ms_design_eval(dsn, runs[0].ov, runs[0].nov, cm);
            if (cm->d->nerr != before) rc = MS_ERR_INPUT;
        }
        if (cm->timing) cm->st.t_eval += ms_now() - ta;
        if (!rc && nt > 1) solve_ahead(vals, nc, nt, cm, store);
        for (int j = 0; j < nc && !rc; j++) {
            const ms_run *ru = &runs[c0 + j];
            double tb = cm->timing ? ms_now() : 0;
            ms_progress_prep_begin(&cm->prog);
            if ((rc = ms_values_prepare(vals[j], cm, store))) {   /* a model that does not build is bad input */
                if (ru->label) ms_note(cm->d, NULL, "in variant %s", ru->label);
                break;
            }
            ms_progress_prep_end(&cm->prog);
            if (cm->timing) cm->st.t_prep += ms_now() - tb;
            ms_topo_attach(t, vals[j]);
            npiece += (vals[j]->sweep.n + bs - 1) / bs;
            ms_progress_update(&cm->prog);
        }
        /* the results' arrays, on the threads: the first chunk's are new
         * memory, whose first touch is most of the time they take */
        if (!rc && nt == 1)
            for (int j = 0; j < nc; j++) ms_result_init(&res[j], dsn, t, vals[j], want_x);
        else if (!rc) {
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt)
            for (int j = 0; j < nc; j++) ms_result_init(&res[j], dsn, t, vals[j], want_x);
        }
        if (!rc) {
            piece *pc = ms_xmalloc((size_t)(npiece ? npiece : 1) * sizeof *pc);
            int q = 0;
            for (int j = 0; j < nc; j++) {
                left[j] = 0;
                ready[j] = 0;
                for (int k0 = 0; k0 < vals[j]->sweep.n; k0 += bs) {
                    int k1 = k0 + bs;
                    pc[q++] = (piece){j, k0, k1 < vals[j]->sweep.n ? k1 : vals[j]->sweep.n};
                    left[j]++;
                }
            }
            chunk ch = {t, runs + c0, vals, res, pc, npiece, nc, c0, left, ready, pstat, work, pre, sink, ctx, cm, told,
                        0, 0, 0, 0, MS_OK};
            for (int j = 0; j < nc; j++)
                if (!left[j]) finish(&ch, j);   /* no points: ready as it is */
            if (nt == 1) run_chunk(&ch, 0);
            else {
#pragma omp parallel num_threads(nt)
                run_chunk(&ch, thread_num());
            }
            ms_free(pc);
            rc = ch.rc;
            cm->prog.done = c0 + nc;
        }
        for (int j = 0; j < nc; j++) ms_values_free(&vals[j]);   /* the results' arrays serve the next chunk */
    }
    for (int j = 0; j < CHUNK; j++) ms_result_free(&res[j]);
    ms_progress_end(&cm->prog);
    for (int i = 0; i < nt; i++) {
        ms_ac_work_stats(work[i], cm);
        ms_ac_work_free(&work[i]);
    }
    ms_free(work);
    ms_free(vals);
    ms_free(res);
    ms_free(left);
    ms_free(ready);
    ms_free(pstat);
    ms_free(told);
    ms_topo_free(&t);
    return rc;
}

ms_status ms_batch(const ms_design *dsn, const ms_run *runs, int n, int want_x, ms_sink pre, ms_sink sink, void *ctx,
                   ms_common *cm)
{
    return ms_common_fail(cm, batch(dsn, runs, n, want_x, pre, sink, ctx, cm));
}
