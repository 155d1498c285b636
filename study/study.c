#include "study.h"
#include <stdlib.h>
#include <string.h>
#include "../analyses/meas.h"
#include "../analyses/optimize.h"
#include "../util/xalloc.h"

ms_status ms_study_variants(ms_study *s, const ms_design *dsn, const ms_override *base, int nbase, ms_common *cm)
{
    memset(s, 0, sizeof *s);
    s->d = dsn, s->base = base, s->nbase = nbase, s->cm = cm;
    if (ms_step_variants(dsn, base, nbase, &s->V, cm)) return ms_common_fail(cm, MS_ERR_INPUT);
    ms_plan_make(&s->P, &s->V, base, nbase);
    s->count = s->V.n;
    return MS_OK;
}

/* --shard K/N's slice of n variants: its count, its first in *first (all of them without shards). */
static int slice(int n, int k, int nshard, int *first)
{
    *first = nshard ? (int)((long long)n * (k - 1) / nshard) : 0;
    return nshard ? (int)((long long)n * k / nshard) - *first : n;
}

typedef struct refctx {
    const ms_design *d;
    ms_common *cm;
    double *y;
    unsigned char *ok;
} refctx;

static ms_status ref_sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    refctx *c = ctx;
    ms_meas_eval(c->d, v, r, c->y, c->ok, "the reference design", NULL, c->cm->d);
    return MS_OK;
}

/* ref(): the reference design's measures (the deck's values with the
 * caller's overrides, run once) into s->ref, NaN where one is not found. */
static ms_status reference(ms_study *s)
{
    if (!ms_meas_uses_ref(s->d)) return MS_OK;
    int nm = ms_meas_count(s->d);
    ms_run rr = {s->base, s->nbase, NULL};
    refctx c = {s->d, s->cm, ms_xcalloc((size_t)nm + 1, sizeof(double)), ms_xcalloc((size_t)nm + 1, 1)};
    ms_status rc = ms_batch(s->d, &rr, 1, 0, NULL, ref_sink, &c, s->cm);
    ms_free(c.ok);
    s->ref = c.y;
    return rc;
}

/* The search, then its start and its optimum as the variants. */
static ms_status optimize(ms_study *s, const ms_study_opts *o)
{
    FILE *h = NULL;
    ms_status rc = MS_OK;
    if (o->history && !ms_mpi_rank()) rc = o->history(o->ctx, &h);
    int go = rc == MS_OK;
    ms_mpi_bcast(&go, sizeof go);   /* the other ranks serve the search only if rank 0 starts it */
    if (!go) return ms_common_fail(s->cm, MS_ERR_INPUT);
    ms_variants O;
    int orc = ms_optimize_run(s->d, s->base, s->nbase, s->ref, h, &O, s->cm);
    if (ms_mpi_rank()) { s->idle = 1; return MS_OK; }   /* it served rank 0's search; rank 0 writes */
    if (h) rc = o->history(o->ctx, &h);
    if (orc) return ms_common_fail(s->cm, MS_ERR_INPUT);
    if (rc) { ms_variants_free(&O); return ms_common_fail(s->cm, rc); }
    ms_plan_free(&s->P);
    ms_variants_free(&s->V);
    s->V = O;
    ms_plan_make(&s->P, &s->V, s->base, s->nbase);
    s->first = 0, s->count = s->V.n;
    return MS_OK;
}

ms_status ms_study_plan(ms_study *s, const ms_study_opts *o)
{
    const ms_design *dsn = s->d;
    ms_common *cm = s->cm;
    /* MPI ranks share the variants of .step and .doe, and an .optimize search's batches of evaluations;
     * a run that needs every variant in one process (the --doe analysis, raw output) or a shard runs
     * whole on rank 0 */
    int opt = ms_optimize_given(dsn), nrank = ms_mpi_size();
    s->spread = nrank > 1 && !opt && !o->whole && !o->shard_n;
    if (o->shard_n && (opt || o->whole)) {   /* before any work */
        ms_error(cm->d, NULL, "--shard: %s", opt ? "an .optimize run is one search, not slices of variants" : o->shard_why);
        return ms_common_fail(cm, MS_ERR_INPUT);
    }
    if (nrank > 1 && !s->spread && !opt) {
        if (ms_mpi_rank()) { s->idle = 1; return MS_OK; }
        ms_note(cm->d, NULL, "%s runs on rank 0 alone: MPI ranks share the variants of .step and .doe and the "
                "evaluations of .optimize", o->whole ? o->whole_why : "a shard");
    }
    s->count = slice(s->V.n, o->shard_k, o->shard_n, &s->first);
    if (ms_meas_uses_ref(dsn) && !opt && !s->spread) {
        /* the reference's FEA model beside the first variants', in worker processes */
        ms_run *both = ms_xmalloc(sizeof *both * (size_t)(s->count + 1));
        both[0] = (ms_run){s->base, s->nbase, NULL};
        memcpy(both + 1, s->P.runs + s->first, sizeof *both * (size_t)s->count);
        ms_batch_ahead(dsn, both, 1 + s->count, cm);
        ms_free(both);
    }
    ms_status rc = reference(s);   /* ref(): the deck's own values, once */
    if (rc || !opt) return rc;
    return optimize(s, o);
}

ms_status ms_study_batch(const ms_study *s, int first, int count, const ms_study_sink *k)
{
    return ms_batch(s->d, s->P.runs + first, count, k->want_x, k->pre, k->row, k->ctx, s->cm);
}

ms_status ms_study_run(ms_study *s, const ms_study_sink *k)
{
    if (s->idle) return MS_OK;
    if (s->spread) {
        int rc = ms_mpi_run(s->V.n, k->chunk, k->put, k->ctx);
        /* below 0: a chunk's output past one MPI message (reported), which more ranks or shards avoid */
        return ms_common_fail(s->cm, rc < 0 ? MS_ERR_INPUT : (ms_status)rc);
    }
    if (s->count) return ms_study_batch(s, s->first, s->count, k);
    return k->empty ? ms_common_fail(s->cm, k->empty(k->ctx)) : MS_OK;
}

/* A confirmation run's measures: run i confirms measure i. */
typedef struct confirmctx {
    const ms_design *d;
    ms_common *cm;
    const double *ref;
    double *y, *mv;
    unsigned char *ok, *mok;
} confirmctx;

static ms_status confirm_sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    confirmctx *c = ctx;
    ms_meas_eval(c->d, v, r, c->mv, c->mok, "the confirmation run", c->ref, c->cm->d);
    c->y[i] = c->mv[i];
    c->ok[i] = c->mok[i];
    return MS_OK;
}

ms_status ms_study_doe(const ms_study *s, const double *y, const unsigned char *ok, ms_doe_analysis *a, double *conf,
                       unsigned char *conf_ok)
{
    const ms_design *dsn = s->d;
    int nm = ms_meas_count(dsn), nbase = s->nbase;
    ms_doe_analyze(dsn, y, ok, nm, a);
    int nf = a->nf, nov = nbase + nf;
    ms_override *ovs = ms_xcalloc((size_t)nm * (size_t)nov + 1, sizeof *ovs);
    ms_run *runs = ms_xcalloc((size_t)nm + 1, sizeof *runs);
    for (int j = 0; j < nm; j++) {
        ms_override *o = ovs + (size_t)j * nov;
        memcpy(o, s->base, (size_t)nbase * sizeof *o);
        ms_doe_optimum(dsn, &s->V, a, j, o + nbase);
        runs[j] = (ms_run){o, nov, NULL};
    }
    confirmctx c = {dsn, s->cm, s->ref, conf, ms_xcalloc((size_t)nm + 1, sizeof(double)), conf_ok,
                    ms_xcalloc((size_t)nm + 1, 1)};
    int all = 1;
    ms_status rc = MS_OK;
    for (int j = 0; j < nm; j++) all &= a->best[j * nf] >= 0;
    if (all && nm) rc = ms_batch(dsn, runs, nm, 0, NULL, confirm_sink, &c, s->cm);
    ms_free(c.mv);
    ms_free(c.mok);
    ms_free(runs);
    ms_free(ovs);
    return rc;
}

void ms_study_free(ms_study *s)
{
    ms_plan_free(&s->P);
    ms_variants_free(&s->V);
    ms_free(s->ref);
    memset(s, 0, sizeof *s);
}
