/* msspice run DECK.cir: every variant of the deck (its .step lines, the
 * command line's -D overrides), solved and written as one CSV (or raw
 * file), with its measures in a CSV of their own. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../analyses/doe.h"
#include "../analyses/meas.h"
#include "../analyses/optimize.h"
#include "../analyses/step.h"
#include "../core/batch.h"
#include "../parser/card.h"
#include "../util/csv.h"
#include "../util/hash.h"
#include "../util/xalloc.h"
#include "../lib/plan.h"
#include "cli.h"
#include "impulse.h"
#include "mpi.h"
#include "output.h"

typedef struct runctx {
    const ms_design *d;
    const ms_variants *V;
    const char *outpath, *measpath;   /* opened with the first variant: a deck that fails leaves files alone */
    int want_out;
    FILE *out, *meas;
    int raw, digits;
    int curve;                   /* --format frd (1) or zma (2): the sweep as a curve file */
    char **label;
    long nfail;
    ms_common *cm;
    double *mv;
    unsigned char *mok;
    double *ref;                 /* the reference design's measures, for ref() (NULL: none used) */
    double *ally;                /* .doe: every run's measures, run-major */
    unsigned char *allok;
    ms_buf rows[MS_BATCH_CHUNK]; /* each variant's formatted rows, made on any thread */
    int first;                   /* --shard, MPI: the variant index of the batch's first run */
    int mem;                     /* MPI: a chunk's output into memory (mbuf), headers only in the first */
    char *mbuf[2];
    size_t mlen[2];
    const ms_run *runs;
    int first_written;
    FILE *wout, *wmeas;          /* MPI, rank 0: the files (out and meas are each chunk's memory) */
    long nfail_all;
    char shard[160];             /* --shard: the record line that opens each file ("" unsharded) */
    long nrows;                  /* --shard: the sweep rows written, and each variant's point count */
    int npts;                    /* (-1 until the first, -2 once two differ) */
    double tfmt[MS_BATCH_CHUNK]; /* and the seconds that took (--stats) */
} runctx;

static void meas_header(runctx *x)
{
    int nm = ms_meas_count(x->d);
    for (int j = 0; j < x->V->nstep; j++) {
        ms_csv_put_field(x->meas, x->V->name[j]);
        if (j + 1 < x->V->nstep || nm) fputc(',', x->meas);
    }
    for (int j = 0; j < nm; j++) {
        ms_csv_put_field(x->meas, ms_meas_name(x->d, j));
        if (j + 1 < nm) fputc(',', x->meas);
    }
    fputc('\n', x->meas);
}

static int format_rows(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    runctx *x = ctx;
    if (x->want_out && !x->raw && !x->curve) {
        double t0 = x->cm->timing ? ms_now() : 0;
        ms_buf *b = &x->rows[i % MS_BATCH_CHUNK];
        b->n = 0;
        ms_format_csv_rows(b, x->d, x->V, i + x->first, v, r, x->digits ? x->digits : v->numdgt);
        if (x->cm->timing) x->tfmt[i % MS_BATCH_CHUNK] = ms_now() - t0;
    }
    return 0;
}

/* Opens the output files and writes what starts them: a shard's record
 * line, the headers. */
static int open_outputs(runctx *x)
{
    if (x->mem) {
        if (x->want_out && !(x->out = open_memstream(&x->mbuf[0], &x->mlen[0]))) ms_oom();
        if (x->measpath && !(x->meas = open_memstream(&x->mbuf[1], &x->mlen[1]))) ms_oom();
        if (x->first) return 0;
    } else {
        if (x->want_out && !x->curve && !(x->out = ms_open_out(x->outpath))) return 2;
        if (x->measpath && !(x->meas = ms_open_out(x->measpath))) return 2;
    }
    if (x->out && x->shard[0]) fputs(x->shard, x->out);
    if (x->meas && x->shard[0]) fputs(x->shard, x->meas);
    if (x->out && !x->raw) {
        ms_buf h = {0};
        ms_format_csv_header(&h, x->d, x->V);
        fwrite(h.s, 1, h.n, x->out);
        ms_buf_free(&h);
    }
    if (x->meas) meas_header(x);
    return 0;
}

static int sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    runctx *x = ctx;
    double t0 = x->cm->timing ? ms_now() : 0;
    if (!x->digits) x->digits = v->numdgt;
    int rc = i == 0 ? open_outputs(x) : 0;
    if (rc) return rc;
    i += x->first;
    if (x->curve && x->want_out) {
        rc = ms_write_curves(x->d, v, r, x->curve == 2, x->outpath, x->digits, x->cm->d);
        if (rc) return rc;
    }
    if (x->out) {
        if (x->raw) ms_write_raw(x->out, x->d, v, r, x->label ? x->label[i] : NULL);
        else {
            const ms_buf *b = &x->rows[(i - x->first) % MS_BATCH_CHUNK];
            fwrite(b->s, 1, b->n, x->out);
        }
        x->nrows += v->sweep.n;
        x->npts = x->npts == -1 ? v->sweep.n : x->npts == v->sweep.n ? x->npts : -2;
    }
    if (x->meas || x->ally) {
        int nm = ms_meas_count(x->d);
        ms_meas_eval(x->d, v, r, x->mv, x->mok, x->label ? x->label[i] : NULL, x->ref, x->cm->d);
        if (x->ally) {
            memcpy(x->ally + (size_t)i * nm, x->mv, (size_t)nm * sizeof *x->mv);
            memcpy(x->allok + (size_t)i * nm, x->mok, (size_t)nm);
        }
    }
    if (x->meas) {
        int nm = ms_meas_count(x->d), ns = x->V->nstep;
        for (int j = 0; j < ns; j++) {
            ms_csv_put_number(x->meas, x->V->val[(size_t)i * ns + j], x->digits);
            if (j + 1 < ns || nm) fputc(',', x->meas);
        }
        for (int j = 0; j < nm; j++) {
            if (x->mok[j]) ms_csv_put_number(x->meas, x->mv[j], x->digits);   /* not found: an empty cell */
            else if (nm == 1 && !ns) fputs("\"\"", x->meas);   /* a row of one empty cell: not a blank line */
            if (j + 1 < nm) fputc(',', x->meas);
        }
        fputc('\n', x->meas);
    }
    x->nfail += r->nfail;
    if (x->cm->timing) x->cm->st.t_output += ms_now() - t0 + x->tfmt[(i - x->first) % MS_BATCH_CHUNK];
    return 0;
}

/* MPI: variants first .. first+count-1 on this rank, their rows into memory. */
static int chunk_work(void *ctx, int first, int count, ms_chunk_out *o)
{
    runctx *x = ctx;
    x->mem = 1, x->first = first, x->nfail = 0;
    x->out = x->meas = NULL;
    x->mbuf[0] = x->mbuf[1] = NULL, x->mlen[0] = x->mlen[1] = 0;
    int rc = ms_batch(x->d, x->runs + first, count, 0, format_rows, sink, x, x->cm);
    for (int k = 0; k < 2; k++) {
        FILE *f = k ? x->meas : x->out;
        if (f && fclose(f)) ms_oom();
        o->s[k] = x->mbuf[k], o->n[k] = x->mlen[k];
    }
    x->out = x->meas = NULL;
    o->nfail = x->nfail;
    return rc;
}

/* MPI, rank 0: a chunk's rows into the files, opened with the first. */
static int chunk_write(void *ctx, const ms_chunk_out *o)
{
    runctx *x = ctx;
    if (!x->first_written) {
        x->first_written = 1;
        if (x->want_out && !(x->wout = ms_open_out(x->outpath))) return 2;
        if (x->measpath && !(x->wmeas = ms_open_out(x->measpath))) return 2;
    }
    if (x->wout && o->n[0]) fwrite(o->s[0], 1, o->n[0], x->wout);
    if (x->wmeas && o->n[1]) fwrite(o->s[1], 1, o->n[1], x->wmeas);
    x->nfail_all += o->nfail;
    return 0;
}

/* A confirmation run's measures: run i confirms measure i. */
typedef struct confirmctx {
    const ms_design *d;
    ms_common *cm;
    const double *ref;
    double *y, *mv;
    unsigned char *ok, *mok;
} confirmctx;

static int confirm_sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    confirmctx *c = ctx;
    ms_meas_eval(c->d, v, r, c->mv, c->mok, "the confirmation run", c->ref, c->cm->d);
    c->y[i] = c->mv[i];
    c->ok[i] = c->mok[i];
    return 0;
}

/* The Taguchi analysis of a .doe's runs, one confirmation run per measure
 * at its predicted optimum, written to path ("-": standard output). */
static int doe_report(runctx *x, const ms_override *base, int nbase, const char *path)
{
    const ms_design *d = x->d;
    int nm = ms_meas_count(d), rc = 0;
    ms_doe_analysis a;
    ms_doe_analyze(d, x->ally, x->allok, nm, &a);
    int nf = a.nf, nov = nbase + nf;
    ms_override *ovs = ms_xcalloc((size_t)nm * (size_t)nov + 1, sizeof *ovs);
    ms_run *runs = ms_xcalloc((size_t)nm + 1, sizeof *runs);
    for (int j = 0; j < nm; j++) {
        ms_override *o = ovs + (size_t)j * nov;
        memcpy(o, base, (size_t)nbase * sizeof *o);
        ms_doe_optimum(d, x->V, &a, j, o + nbase);
        runs[j] = (ms_run){o, nov, NULL};
    }
    confirmctx c = {d, x->cm, x->ref, ms_xcalloc((size_t)nm + 1, sizeof(double)), ms_xcalloc((size_t)nm + 1, sizeof(double)),
                    ms_xcalloc((size_t)nm + 1, 1), ms_xcalloc((size_t)nm + 1, 1)};
    int ok = 1;
    for (int j = 0; j < nm; j++) ok &= a.best[j * nf] >= 0;
    if (ok && nm) rc = ms_batch(d, runs, nm, 0, NULL, confirm_sink, &c, x->cm);
    FILE *f = rc ? NULL : ms_open_out(path);
    if (f) {
        ms_doe_write(f, d, x->V, &a, c.y, c.ok, x->digits);
        if (ms_close_out(f, strcmp(path, "-") ? path : NULL)) rc = 1;
    } else if (!rc) rc = 2;
    free(c.y); free(c.mv); free(c.ok); free(c.mok);
    free(runs);
    free(ovs);
    ms_doe_analysis_free(&a);
    return rc;
}

static void print_stats(const ms_common *cm)
{
    const ms_stats *s = &cm->st;
    fprintf(stderr, "msspice: %ld variants, %ld points, %ld factorizations, %ld refactorizations, %ld re-pivoted, "
            "%ld FEA solves; %ld enclosure solves; worst rcond %.3g, worst backward error %.3g\n", s->variants, s->points,
            s->factor, s->refactor, s->repivot, s->fea_solves, s->field_solves, s->rcond_min, s->berr_max);
    fprintf(stderr, "msspice: seconds: evaluation %.4f, preparation %.4f, load %.4f, factor+solve %.4f, "
            "quantities %.4f, output %.4f (load, factor, quantities and the formatting of output summed over threads)\n",
            s->t_eval, s->t_prep, s->t_load, s->t_factor, s->t_quant, s->t_output);
}

/* --shard K/N's slice of n variants: its count, its first in *first (all of them without shards). */
static int slice(int n, int k, int nshard, int *first)
{
    *first = nshard ? (int)((long long)n * (k - 1) / nshard) : 0;
    return nshard ? (int)((long long)n * k / nshard) - *first : n;
}

int ms_cmd_run(int argc, char **argv)
{
    const char *deck = NULL, *outpath = NULL, *format = "csv", *measpath = NULL, *doepath = NULL, *optpath = NULL,
               *impath = NULL;
    int digits = 0, no_cache = 0, stats = 0, threads = 0, shard_k = 0, shard_n = 0;
    const char **defs = ms_xcalloc((size_t)argc + 1, sizeof *defs);
    int ndefs = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        double v;
        if (!strcmp(a, "-o") && more) outpath = argv[++i];
        else if (!strcmp(a, "--format") && more) format = argv[++i];
        else if (!strcmp(a, "--meas") && more) measpath = argv[++i];
        else if (!strcmp(a, "--doe") && more) doepath = argv[++i];
        else if (!strcmp(a, "--opt") && more) optpath = argv[++i];
        else if (!strcmp(a, "--impulse") && more) impath = argv[++i];
        else if (!strcmp(a, "-D") && more) defs[ndefs++] = argv[++i];
        else if (!strncmp(a, "-D", 2) && a[2]) defs[ndefs++] = a + 2;
        else if (!strcmp(a, "--digits") && more) {
            if (ms_parse_num(a, argv[++i], &v)) { free(defs); return 2; }
            if (v != (int)v || v < 1 || v > 17) { fprintf(stderr, "msspice: error: --digits must be 1..17\n"); free(defs); return 2; }
            digits = (int)v;
        } else if (!strcmp(a, "--shard") && more) {
            const char *s = argv[++i];
            char *e1, *e2;
            long k = strtol(s, &e1, 10), n = *e1 == '/' ? strtol(e1 + 1, &e2, 10) : 0;
            if (e1 == s || *e1 != '/' || *e2 || n < 1 || n > 1000000 || k < 1 || k > n) {
                fprintf(stderr, "msspice: error: --shard takes K/N, 1 <= K <= N (the K-th of N slices), got '%s'\n", s);
                free(defs);
                return 2;
            }
            shard_k = (int)k, shard_n = (int)n;
        } else if (!strcmp(a, "--no-cache")) no_cache = 1;
        else if (!strcmp(a, "--stats")) stats = 1;
        else if (!strcmp(a, "-j") && more) {
            if (ms_parse_num(a, argv[++i], &v)) { free(defs); return 2; }
            if (v != (int)v || v < 1) { fprintf(stderr, "msspice: error: -j must be a positive integer\n"); free(defs); return 2; }
            threads = (int)v;
        } else if (a[0] == '-' && a[1]) {
            ms_bad_option("run", a);
            free(defs);
            return ms_usage(stderr, 2);
        } else if (!deck) deck = a;
        else { fprintf(stderr, "msspice: error: more than one deck given\n"); free(defs); return 2; }
    }
    if (!deck) { free(defs); return ms_usage(stderr, 2); }
    if (strcmp(format, "csv") && strcmp(format, "raw") && strcmp(format, "frd") && strcmp(format, "zma")) {
        fprintf(stderr, "msspice: error: unknown format '%s' (csv, raw, frd or zma)\n", format);
        free(defs);
        return 2;
    }
    int meas_to_stdout = measpath && !strcmp(measpath, "-"), doe_to_stdout = doepath && !strcmp(doepath, "-");
    int imp_to_stdout = impath && !strcmp(impath, "-");
    if (imp_to_stdout + meas_to_stdout + doe_to_stdout + (outpath && !strcmp(outpath, "-")) > 1) {
        fprintf(stderr, "msspice: error: two outputs ask for standard output: give the others a file (-o FILE, --meas FILE, "
                "--impulse FILE)\n");
        free(defs);
        return 2;
    }
    if ((meas_to_stdout && outpath && !strcmp(outpath, "-")) || (doe_to_stdout && (meas_to_stdout || (outpath && !strcmp(outpath, "-"))))) {
        fprintf(stderr, "msspice: error: %s ask for standard output: give the others a file (-o FILE, --meas FILE)\n",
                doe_to_stdout ? "--doe - and the sweep or the measures both" : "--meas - and -o - both");
        free(defs);
        return 2;
    }
    ms_loaded L;
    int rc = ms_load(&L, deck, 0);
    ms_common cm;
    ms_common_init(&cm, &L.d);
    ms_settings_env(&cm);
    cm.no_cache = no_cache;
    cm.threads = threads;
    cm.progress = 1;
    cm.timing = stats;
    ms_arena *a = ms_arena_new();
    ms_override *base = ms_xcalloc((size_t)ndefs + 1, sizeof *base);
    ms_variants V = {0};
    ms_plan P = {0};
    runctx x = {0};
    for (int i = 0; i < ndefs && !rc; i++) {
        if (ms_parse_define(defs[i], L.design, a, &L.d, &base[i])) rc = 2;
        else if (ms_step_is_stepped(L.design, base[i].slot))
            ms_warning(&L.d, NULL, "-D %s: '%s' is stepped, and the .step values replace this one", defs[i],
                       ms_params_name(L.design->params, base[i].slot));
    }
    if (rc) goto done;
    if (ms_step_variants(L.design, base, ndefs, &V, &cm)) { rc = 2; goto done; }
    if (measpath && !ms_meas_count(L.design))
        ms_warning(&L.d, NULL, "--meas: the deck has no .meas lines; the file has the stepped parameters only");
    if (doepath && !ms_doe_given(L.design)) ms_warning(&L.d, NULL, "--doe: the deck has no .doe line; nothing is written");
    if (!doepath && ms_doe_given(L.design))
        ms_note(&L.d, NULL, "the deck's .doe runs are its variants; --doe FILE writes their Taguchi analysis");
    ms_plan_make(&P, &V, base, ndefs);
    x.label = P.label;
    x.d = L.design;
    x.V = &V;
    x.raw = !strcmp(format, "raw");
    x.curve = !strcmp(format, "frd") ? 1 : !strcmp(format, "zma") ? 2 : 0;
    x.digits = digits;
    x.cm = &cm;
    x.mv = ms_xcalloc((size_t)ms_meas_count(L.design) + 1, sizeof *x.mv);
    x.mok = ms_xcalloc((size_t)ms_meas_count(L.design) + 1, 1);
    x.want_out = (!meas_to_stdout && !doe_to_stdout && !imp_to_stdout) || outpath;
    if (doepath && ms_doe_given(L.design)) {
        x.ally = ms_xcalloc((size_t)V.n * (size_t)ms_meas_count(L.design) + 1, sizeof *x.ally);
        x.allok = ms_xcalloc((size_t)V.n * (size_t)ms_meas_count(L.design) + 1, 1);
    }
    x.outpath = outpath;
    x.measpath = measpath;
    /* MPI ranks share the variants of .step and .doe, and an .optimize search's batches of evaluations;
     * a run that needs every variant in one process (the --doe analysis, raw output) or a shard runs
     * whole on rank 0 */
    int opt = ms_optimize_given(L.design), spread = ms_mpi_size() > 1 && !opt && !x.ally && !x.raw && !shard_n;
    if (shard_n && (opt || x.ally || x.raw)) {   /* before any work */
        ms_error(&L.d, NULL, "--shard: %s", opt ? "an .optimize run is one search, not slices of variants" :
                 x.raw ? "raw output is not sharded (use csv)" :
                 "--doe analyses every run: run the shards with --meas, merge them, or run unsharded");
        rc = 2;
        goto done;
    }
    if (ms_mpi_size() > 1 && !spread && !opt) {
        if (ms_mpi_rank()) goto done;
        ms_note(&L.d, NULL, "%s runs on rank 0 alone: MPI ranks share the variants of .step and .doe and the "
                "evaluations of .optimize", x.ally ? "a run with --doe" : x.raw ? "raw output" : "a shard");
    }
    if (ms_meas_uses_ref(L.design) && !opt && !spread) {
        /* the reference's FEA model beside the first variants', in worker processes */
        int sfirst, scount = slice(V.n, shard_k, shard_n, &sfirst);
        ms_run *both = ms_xmalloc(sizeof *both * (size_t)(scount + 1));
        both[0] = (ms_run){base, ndefs, NULL};
        memcpy(both + 1, P.runs + sfirst, sizeof *both * (size_t)scount);
        ms_batch_ahead(L.design, both, 1 + scount, &cm);
        ms_free(both);
    }
    if ((rc = ms_plan_ref(L.design, base, ndefs, &x.ref, &cm))) goto done;   /* ref(): the deck's own values, once */
    if (opt) {
        /* the search, then its start and its optimum as the two variants of the output */
        FILE *h = optpath && !ms_mpi_rank() ? ms_open_out(optpath) : NULL;
        int go = !(optpath && !ms_mpi_rank() && !h);
        ms_mpi_bcast(&go, sizeof go);   /* the other ranks serve the search only if rank 0 starts it */
        if (!go) { rc = 2; goto done; }
        ms_variants O;
        int orc = ms_optimize_run(L.design, base, ndefs, x.ref, h, &O, &cm);
        if (ms_mpi_rank()) { rc = 0; goto done; }   /* it served rank 0's search; rank 0 writes */
        if (h && ms_close_out(h, strcmp(optpath, "-") ? optpath : NULL) && !orc) orc = 1;
        if (orc) { rc = orc < 0 ? 2 : orc; goto done; }
        ms_plan_free(&P);
        ms_variants_free(&V);
        V = O;
        ms_plan_make(&P, &V, base, ndefs);
        x.label = P.label;
    } else if (optpath) ms_warning(&L.d, NULL, "--opt: the deck has no .optimize line; nothing is written");
    if (x.curve && V.n > 1) {
        ms_error(&L.d, NULL, "--format %s: a curve file holds one response, and the deck has %d variants (run one, with -D)",
                 format, V.n);
        rc = 2;
        goto done;
    }
    int first, count = slice(V.n, shard_k, shard_n, &first);
    if (shard_n) {
        /* the K-th of N contiguous slices; each file opens with a record of the deck and the slice (and its
         * last line says it is complete), which msspice merge checks */
        uint64_t h = L.design->digest;   /* the deck's files and the data files it names */
        for (int i = 0; i < ndefs; i++) h = ms_hash_str(h, defs[i]);
        h = ms_hash(h, &digits, sizeof digits);
        snprintf(x.shard, sizeof x.shard, "# msspice shard %d/%d deck=%016llx first=%d count=%d total=%d\n", shard_k,
                 shard_n, (unsigned long long)h, first, count, V.n);
        x.first = first;
    }
    x.npts = -1;
    if (spread) {
        x.runs = P.runs;
        rc = ms_mpi_run(V.n, chunk_work, chunk_write, &x);
        x.nfail = x.nfail_all;
        x.out = x.wout, x.meas = x.wmeas;   /* closed below like a serial run's */
        if (ms_mpi_rank()) goto done;
    } else
        rc = count ? ms_batch(L.design, P.runs + first, count, x.raw || x.curve, format_rows, sink, &x, &cm) : open_outputs(&x);
    if (!rc && impath && count && !ms_mpi_rank())
        rc = ms_write_impulse(L.design, P.runs + first, count, &V, first, impath, x.digits ? x.digits : 10, &cm);
    if (!rc && shard_n) {   /* what the shard holds, which msspice merge holds it to */
        if (x.out && x.npts >= 0)
            fprintf(x.out, "# msspice shard %d/%d end rows=%ld points=%d\n", shard_k, shard_n, x.nrows, x.npts);
        else if (x.out) fprintf(x.out, "# msspice shard %d/%d end rows=%ld points=%s\n", shard_k, shard_n, x.nrows,
                                x.npts == -1 ? "0" : "mixed");
        if (x.meas) fprintf(x.meas, "# msspice shard %d/%d end rows=%d points=1\n", shard_k, shard_n, count);
    }
    if (!rc && x.ally) rc = doe_report(&x, base, ndefs, doepath);
    if (!rc && x.nfail) rc = 1;
done:
    if (ms_close_out(x.out, outpath) && !rc) rc = 1;
    if (ms_close_out(x.meas, meas_to_stdout ? NULL : measpath) && !rc) rc = 1;
    if (stats) print_stats(&cm);
    ms_plan_free(&P);
    free(x.mv);
    free(x.mok);
    free(x.ally);
    free(x.allok);
    free(x.ref);
    for (int i = 0; i < MS_BATCH_CHUNK; i++) ms_buf_free(&x.rows[i]);
    free(base);
    free(defs);
    ms_variants_free(&V);
    ms_common_free(&cm);
    ms_arena_free(&a);
    ms_loaded_free(&L);
    return rc;
}
