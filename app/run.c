/* msspice run DECK.cir: every variant of the deck (its .step lines, the
 * command line's -D overrides), solved and written as one CSV (or raw
 * file), with its measures in a CSV of their own. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../analyses/meas.h"
#include "../analyses/optimize.h"
#include "../parser/card.h"
#include "../study/study.h"
#include "../util/csv.h"
#include "../util/hash.h"
#include "../util/xalloc.h"
#include "cli.h"
#include "impulse.h"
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
    const ms_study *study;
    ms_study_sink sinks;         /* the four below, for the study */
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

static ms_status format_rows(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    runctx *x = ctx;
    if (x->want_out && !x->raw && !x->curve) {
        double t0 = x->cm->timing ? ms_now() : 0;
        ms_buf *b = &x->rows[i % MS_BATCH_CHUNK];
        b->n = 0;
        ms_format_csv_rows(b, x->d, x->V, i + x->first, v, r, x->digits ? x->digits : v->numdgt);
        if (x->cm->timing) x->tfmt[i % MS_BATCH_CHUNK] = ms_now() - t0;
    }
    return MS_OK;
}

/* Opens the output files and writes what starts them: a shard's record
 * line, the headers. */
static ms_status open_outputs(runctx *x)
{
    if (x->mem) {
        if (x->want_out && !(x->out = open_memstream(&x->mbuf[0], &x->mlen[0]))) ms_oom();
        if (x->measpath && !(x->meas = open_memstream(&x->mbuf[1], &x->mlen[1]))) ms_oom();
        if (x->first) return MS_OK;
    } else {
        if (x->want_out && !x->curve && !(x->out = ms_open_out(x->outpath))) return MS_ERR_INPUT;
        if (x->measpath && !(x->meas = ms_open_out(x->measpath))) return MS_ERR_INPUT;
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
    return MS_OK;
}

static ms_status empty(void *ctx) { return open_outputs(ctx); }

static ms_status sink(void *ctx, int i, const ms_values *v, const ms_result *r)
{
    runctx *x = ctx;
    double t0 = x->cm->timing ? ms_now() : 0;
    if (!x->digits) x->digits = v->numdgt;
    ms_status rc = i == 0 ? open_outputs(x) : MS_OK;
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
    return MS_OK;
}

/* MPI: variants first .. first+count-1 on this rank, their rows into memory. */
static int chunk_work(void *ctx, int first, int count, ms_chunk_out *o)
{
    runctx *x = ctx;
    x->mem = 1, x->first = first, x->nfail = 0;
    x->out = x->meas = NULL;
    x->mbuf[0] = x->mbuf[1] = NULL, x->mlen[0] = x->mlen[1] = 0;
    int rc = ms_study_batch(x->study, first, count, &x->sinks);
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
        if (x->want_out && !(x->wout = ms_open_out(x->outpath))) return MS_ERR_INPUT;
        if (x->measpath && !(x->wmeas = ms_open_out(x->measpath))) return MS_ERR_INPUT;
    }
    if (x->wout && o->n[0]) fwrite(o->s[0], 1, o->n[0], x->wout);
    if (x->wmeas && o->n[1]) fwrite(o->s[1], 1, o->n[1], x->wmeas);
    x->nfail_all += o->nfail;
    return MS_OK;
}

/* The Taguchi analysis of a .doe's runs, and its confirmation runs,
 * written to path ("-": standard output). */
static ms_status doe_report(runctx *x, const char *path)
{
    int nm = ms_meas_count(x->d);
    ms_doe_analysis a;
    double *y = ms_xcalloc((size_t)nm + 1, sizeof *y);
    unsigned char *ok = ms_xcalloc((size_t)nm + 1, 1);
    ms_status rc = ms_study_doe(x->study, x->ally, x->allok, &a, y, ok);
    FILE *f = rc ? NULL : ms_open_out(path);
    if (f) {
        ms_doe_write(f, x->d, x->V, &a, y, ok, x->digits);
        if (ms_close_out(f, strcmp(path, "-") ? path : NULL)) rc = MS_ERR_IO;
    } else if (!rc) rc = MS_ERR_INPUT;
    ms_free(y);
    ms_free(ok);
    ms_doe_analysis_free(&a);
    return rc;
}

static void print_stats(const ms_common *cm)
{
    const ms_stats *s = &cm->st;
    fprintf(stderr, "msspice: %ld variants, %ld points, %ld factorizations, %ld refactorizations (%ld dense), %ld re-pivoted, "
            "%ld FEA solves; %ld enclosure solves; worst rcond %.3g, worst backward error %.3g\n", s->variants, s->points,
            s->factor, s->refactor, s->dense, s->repivot, s->fea_solves, s->field_solves, s->rcond_min, s->berr_max);
    if (s->mor_certified || s->mor_fallback)
        fprintf(stderr, "msspice: reduced basis: %ld points certified, %ld solved directly (their backward error in "
                "the basis too large), %ld basis vectors\n", s->mor_certified, s->mor_fallback, s->mor_vectors);
    if (s->mumps_ldlt || s->mumps_lu)
        fprintf(stderr, "msspice: MUMPS factored %ld points as complex symmetric (L D L^T), %ld as unsymmetric (L U)\n",
                s->mumps_ldlt, s->mumps_lu);
    fprintf(stderr, "msspice: seconds: evaluation %.4f, preparation %.4f, load %.4f, factor+solve %.4f, "
            "quantities %.4f, output %.4f (load, factor, quantities and the formatting of output summed over threads)\n",
            s->t_eval, s->t_prep, s->t_load, s->t_factor, s->t_quant, s->t_output);
}

/* --opt FILE: the .optimize search's history (ms_study_opts.history). */
static ms_status history(void *ctx, FILE **f)
{
    const char *path = ctx;
    if (*f) return ms_close_out(*f, strcmp(path, "-") ? path : NULL) ? MS_ERR_IO : MS_OK;
    *f = path ? ms_open_out(path) : NULL;
    return path && !*f ? MS_ERR_INPUT : MS_OK;
}

ms_status ms_cmd_run(int argc, char **argv)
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
        const char *js;
        if (!strcmp(a, "-o") && more) outpath = argv[++i];
        else if (!strcmp(a, "--format") && more) format = argv[++i];
        else if (!strcmp(a, "--meas") && more) measpath = argv[++i];
        else if (!strcmp(a, "--doe") && more) doepath = argv[++i];
        else if (!strcmp(a, "--opt") && more) optpath = argv[++i];
        else if (!strcmp(a, "--impulse") && more) impath = argv[++i];
        else if (!strcmp(a, "-D") && more) defs[ndefs++] = argv[++i];
        else if (!strncmp(a, "-D", 2) && a[2]) defs[ndefs++] = a + 2;
        else if (!strcmp(a, "--digits") && more) {
            if (ms_parse_num(a, argv[++i], &v)) { free(defs); return MS_ERR_INPUT; }
            if (v != (int)v || v < 1 || v > 17) { fprintf(stderr, "msspice: error: --digits must be 1..17\n"); free(defs); return MS_ERR_INPUT; }
            digits = (int)v;
        } else if (!strcmp(a, "--shard") && more) {
            const char *s = argv[++i];
            char *e1, *e2;
            long k = strtol(s, &e1, 10), n = *e1 == '/' ? strtol(e1 + 1, &e2, 10) : 0;
            if (e1 == s || *e1 != '/' || *e2 || n < 1 || n > 1000000 || k < 1 || k > n) {
                fprintf(stderr, "msspice: error: --shard takes K/N, 1 <= K <= N (the K-th of N slices), got '%s'\n", s);
                free(defs);
                return MS_ERR_INPUT;
            }
            shard_k = (int)k, shard_n = (int)n;
        } else if (!strcmp(a, "--no-cache")) no_cache = 1;
        else if (!strcmp(a, "--stats")) stats = 1;
        else if ((js = ms_opt_threads(argc, argv, &i))) {
            if (ms_parse_threads(js, &threads)) { free(defs); return MS_ERR_INPUT; }
        } else if (a[0] == '-' && a[1]) {
            ms_bad_option("run", a);
            free(defs);
            return ms_usage(stderr, MS_ERR_INPUT);
        } else if (!deck) deck = a;
        else { fprintf(stderr, "msspice: error: more than one deck given\n"); free(defs); return MS_ERR_INPUT; }
    }
    if (!deck) { free(defs); return ms_usage(stderr, MS_ERR_INPUT); }
    if (strcmp(format, "csv") && strcmp(format, "raw") && strcmp(format, "frd") && strcmp(format, "zma")) {
        fprintf(stderr, "msspice: error: unknown format '%s' (csv, raw, frd or zma)\n", format);
        free(defs);
        return MS_ERR_INPUT;
    }
    int meas_to_stdout = measpath && !strcmp(measpath, "-"), doe_to_stdout = doepath && !strcmp(doepath, "-");
    int imp_to_stdout = impath && !strcmp(impath, "-");
    if (imp_to_stdout + meas_to_stdout + doe_to_stdout + (outpath && !strcmp(outpath, "-")) > 1) {
        fprintf(stderr, "msspice: error: two outputs ask for standard output: give the others a file (-o FILE, --meas FILE, "
                "--impulse FILE)\n");
        free(defs);
        return MS_ERR_INPUT;
    }
    if ((meas_to_stdout && outpath && !strcmp(outpath, "-")) || (doe_to_stdout && (meas_to_stdout || (outpath && !strcmp(outpath, "-"))))) {
        fprintf(stderr, "msspice: error: %s ask for standard output: give the others a file (-o FILE, --meas FILE)\n",
                doe_to_stdout ? "--doe - and the sweep or the measures both" : "--meas - and -o - both");
        free(defs);
        return MS_ERR_INPUT;
    }
    ms_loaded L;
    ms_status rc = ms_load(&L, deck, 0);
    ms_common cm;
    ms_common_init(&cm, &L.d);
    ms_settings_env(&cm);
    cm.no_cache = no_cache;
    cm.threads = threads;
    cm.progress = 1;
    cm.timing = stats;
    ms_arena *a = ms_arena_new();
    ms_override *base = ms_xcalloc((size_t)ndefs + 1, sizeof *base);
    ms_study S = {0};
    runctx x = {0};
    for (int i = 0; i < ndefs && !rc; i++) {
        if (ms_parse_define(defs[i], L.design, a, &L.d, &base[i])) rc = MS_ERR_INPUT;
        else if (ms_step_is_stepped(L.design, base[i].slot))
            ms_warning(&L.d, NULL, "-D %s: '%s' is stepped, and the .step values replace this one", defs[i],
                       ms_params_name(L.design->params, base[i].slot));
    }
    if (rc || (rc = ms_study_variants(&S, L.design, base, ndefs, &cm))) goto done;
    if (measpath && !ms_meas_count(L.design))
        ms_warning(&L.d, NULL, "--meas: the deck has no .meas lines; the file has the stepped parameters only");
    if (doepath && !ms_doe_given(L.design)) ms_warning(&L.d, NULL, "--doe: the deck has no .doe line; nothing is written");
    if (!doepath && ms_doe_given(L.design))
        ms_note(&L.d, NULL, "the deck's .doe runs are its variants; --doe FILE writes their Taguchi analysis");
    x.study = &S;
    x.d = L.design;
    x.V = &S.V;
    x.raw = !strcmp(format, "raw");
    x.curve = !strcmp(format, "frd") ? 1 : !strcmp(format, "zma") ? 2 : 0;
    x.digits = digits;
    x.cm = &cm;
    x.mv = ms_xcalloc((size_t)ms_meas_count(L.design) + 1, sizeof *x.mv);
    x.mok = ms_xcalloc((size_t)ms_meas_count(L.design) + 1, 1);
    x.want_out = (!meas_to_stdout && !doe_to_stdout && !imp_to_stdout) || outpath;
    if (doepath && ms_doe_given(L.design)) {
        x.ally = ms_xcalloc((size_t)S.V.n * (size_t)ms_meas_count(L.design) + 1, sizeof *x.ally);
        x.allok = ms_xcalloc((size_t)S.V.n * (size_t)ms_meas_count(L.design) + 1, 1);
    }
    x.outpath = outpath;
    x.measpath = measpath;
    ms_study_opts so = {shard_k, shard_n, x.ally || x.raw, x.ally ? "a run with --doe" : "raw output",
                        x.raw ? "raw output is not sharded (use csv)" :
                        "--doe analyses every run: run the shards with --meas, merge them, or run unsharded",
                        history, (void *)optpath};
    if (!optpath) so.history = NULL;
    if ((rc = ms_study_plan(&S, &so)) || S.idle) goto done;
    if (optpath && !ms_optimize_given(L.design))
        ms_warning(&L.d, NULL, "--opt: the deck has no .optimize line; nothing is written");
    x.label = S.P.label;
    x.ref = S.ref;
    if (x.curve && S.V.n > 1) {
        ms_error(&L.d, NULL, "--format %s: a curve file holds one response, and the deck has %d variants (run one, with -D)",
                 format, S.V.n);
        rc = MS_ERR_INPUT;
        goto done;
    }
    int first = S.first, count = S.count;
    if (shard_n) {
        /* the K-th of N contiguous slices; each file opens with a record of the deck and the slice (and its
         * last line says it is complete), which msspice merge checks */
        uint64_t h = L.design->digest;   /* the deck's files and the data files it names */
        for (int i = 0; i < ndefs; i++) h = ms_hash_str(h, defs[i]);
        h = ms_hash(h, &digits, sizeof digits);
        snprintf(x.shard, sizeof x.shard, "# msspice shard %d/%d deck=%016llx first=%d count=%d total=%d\n", shard_k,
                 shard_n, (unsigned long long)h, first, count, S.V.n);
        x.first = first;
    }
    x.npts = -1;
    x.sinks = (ms_study_sink){format_rows, sink, empty, chunk_work, chunk_write, x.raw || x.curve, &x};
    rc = ms_study_run(&S, &x.sinks);
    if (S.spread) {
        x.nfail = x.nfail_all;
        x.out = x.wout, x.meas = x.wmeas;   /* closed below like a serial run's */
        if (ms_mpi_rank()) goto done;
    }
    if (!rc && impath && count && !ms_mpi_rank())
        rc = ms_write_impulse(L.design, S.P.runs + first, count, &S.V, first, impath, x.digits ? x.digits : 10, &cm);
    if (!rc && shard_n) {   /* what the shard holds, which msspice merge holds it to */
        if (x.out && x.npts >= 0)
            fprintf(x.out, "# msspice shard %d/%d end rows=%ld points=%d\n", shard_k, shard_n, x.nrows, x.npts);
        else if (x.out) fprintf(x.out, "# msspice shard %d/%d end rows=%ld points=%s\n", shard_k, shard_n, x.nrows,
                                x.npts == -1 ? "0" : "mixed");
        if (x.meas) fprintf(x.meas, "# msspice shard %d/%d end rows=%d points=1\n", shard_k, shard_n, count);
    }
    if (!rc && x.ally) rc = doe_report(&x, doepath);
    if (!rc && x.nfail) rc = MS_ERR_SOLVE;
done:
    if (ms_close_out(x.out, outpath) && !rc) rc = MS_ERR_IO;
    if (ms_close_out(x.meas, meas_to_stdout ? NULL : measpath) && !rc) rc = MS_ERR_IO;
    if (stats) print_stats(&cm);
    free(x.mv);
    free(x.mok);
    free(x.ally);
    free(x.allok);
    for (int i = 0; i < MS_BATCH_CHUNK; i++) ms_buf_free(&x.rows[i]);
    ms_study_free(&S);
    free(base);
    free(defs);
    ms_common_free(&cm);
    ms_arena_free(&a);
    ms_loaded_free(&L);
    return rc;
}
