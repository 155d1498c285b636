/* The library's API (msspice.h) over the core: a deck is the command's
 * loaded design; a run is `msspice run`'s study (study/study.h), whose sink
 * keeps every variant's numbers instead of formatting them. Each call runs under an out-of-memory guard
 * (util/xalloc.h) on the calling thread alone, its diagnostics into a
 * string of its own. */
#include "msspice.h"
#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <SuiteSparse_config.h>
#include "../analyses/meas.h"
#include "../core/quantity.h"
#include "../study/study.h"
#include "../util/xalloc.h"
#include "load.h"

_Static_assert((int)MS_OK == MSSPICE_OK && (int)MS_ERR_INPUT == MSSPICE_ERR_INPUT && (int)MS_ERR_SOLVE == MSSPICE_ERR_SOLVE &&
               (int)MS_ERR_NOMEM == MSSPICE_ERR_NOMEM && (int)MS_ERR_IO == MSSPICE_ERR_IO &&
               (int)MS_ERR_INTERNAL == MSSPICE_ERR_INTERNAL,
               "the internal status codes are the public ones");

#define VISIBLE __attribute__((visibility("default")))

struct msspice_deck {
    int status;
    char *diag;                  /* malloc'ed by open_memstream; NULL: none */
    ms_loaded L;
};

struct msspice_result {
    int status;
    char *diag;
    int nvar, ncol, nmeas, npar;
    char **colname, **measname, **parname;
    int *npts;
    double **freq;               /* nvar arrays */
    double **col;                /* nvar x ncol arrays, variant-major */
    double *meas;                /* nvar x nmeas */
    double *par;                 /* nvar x npar */
};

static pthread_once_t once = PTHREAD_ONCE_INIT;

/* SuiteSparse's allocations (KLU's, CHOLMOD's) into the call's guard, so
 * that an unwinding releases them too; outside a guard they are malloc's. */
static void init(void)
{
    SuiteSparse_config.malloc_func = ms_tracked_malloc;
    SuiteSparse_config.calloc_func = ms_tracked_calloc;
    SuiteSparse_config.realloc_func = ms_tracked_realloc;
    SuiteSparse_config.free_func = ms_free;
}

/* fn(arg) under a guard: 0, or -1 if it ran out of memory (everything it
 * had allocated released). */
static int guarded(void (*fn)(void *), void *arg)
{
    pthread_once(&once, init);
    ms_guard *g = ms_guard_new();
    if (!g) return -1;
    jmp_buf jb;
    ms_guard_frame old = ms_guard_push(g, &jb);
    if (setjmp(jb)) {
        ms_guard_pop(old);
        ms_guard_unwind(&g);
        return -1;
    }
    fn(arg);
    ms_guard_pop(old);
    ms_guard_end(&g);
    return 0;
}

static void set(int *status, int s)
{
    if (status) *status = s;
}

static const char oom_text[] = "msspice: error: out of memory\n";

/* A deck or result object (size bytes, zeroed) with its diagnostics'
 * stream into its char * at offset text_at; NULL (*status set) if either
 * cannot be made. *len must live until the stream is closed. */
static void *object_new(size_t size, size_t text_at, size_t *len, FILE **out, int *status)
{
    char *o = calloc(1, size);
    *out = o ? open_memstream((char **)(void *)(o + text_at), len) : NULL;
    if (!*out) {
        free(o);
        set(status, MSSPICE_ERR_NOMEM);
    }
    return *out ? o : NULL;
}

/* The stream closed: status, or out of memory if its text did not fit. */
static int text_close(FILE *out, int status)
{
    return fclose(out) && status == MSSPICE_OK ? MSSPICE_ERR_NOMEM : status;
}

/* ---- decks ---- */

typedef struct loadcall {
    msspice_deck *d;
    const char *name, *text;
    FILE *out;
} loadcall;

static void load(void *arg)
{
    loadcall *c = arg;
    msspice_deck *d = c->d;
    ms_load_into(&d->L, c->name, c->text, 0, 0, c->out, NULL);
    ms_diag_finish(&d->L.d);
    d->status = d->L.deck && d->L.deck->nunread ? MSSPICE_ERR_IO : d->L.d.nerr ? MSSPICE_ERR_INPUT
              : d->L.design ? MSSPICE_OK : MSSPICE_ERR_INTERNAL;
}

static msspice_deck *deck_load(const char *name, const char *text, int *status)
{
    size_t len = 0;
    FILE *out;
    msspice_deck *d = object_new(sizeof *d, offsetof(msspice_deck, diag), &len, &out, status);
    if (!d) return NULL;
    loadcall c = {d, name, text, out};
    if (guarded(load, &c)) {
        memset(&d->L, 0, sizeof d->L);   /* released by the unwinding */
        d->status = MSSPICE_ERR_NOMEM;
        fputs(oom_text, out);
    }
    d->status = text_close(out, d->status);
    d->L.d.out = NULL;
    set(status, d->status);
    return d;
}

VISIBLE msspice_deck *msspice_deck_open(const char *path, int *status)
{
    if (!path) { set(status, MSSPICE_ERR_ARGUMENT); return NULL; }
    return deck_load(path, NULL, status);
}

VISIBLE msspice_deck *msspice_deck_parse(const char *text, const char *name, int *status)
{
    if (!text) { set(status, MSSPICE_ERR_ARGUMENT); return NULL; }
    return deck_load(name ? name : "<text>", text, status);
}

VISIBLE int msspice_deck_status(const msspice_deck *d) { return d ? d->status : MSSPICE_ERR_ARGUMENT; }

VISIBLE const char *msspice_deck_diagnostics(const msspice_deck *d) { return d && d->diag ? d->diag : ""; }

VISIBLE void msspice_deck_free(msspice_deck *d)
{
    if (!d) return;
    ms_diag_free(&d->L.d);
    ms_design_free(&d->L.design);
    nl_deck_free(&d->L.deck);
    free(d->diag);
    free(d);
}

/* ---- runs ---- */

typedef struct runcall {
    const msspice_deck *d;
    int n;
    const char *const *names;
    const double *values;
    msspice_result *r;
    FILE *out;
    const ms_variants *V;
    const double *ref;
    char *const *label;          /* each variant's, for messages (NULL: one variant) */
    unsigned char *mok;
    long nfail;
    ms_common *cm;
} runcall;

static char **names_copy(int n, const char *(*name)(const void *, int), const void *ctx)
{
    char **v = ms_xcalloc((size_t)n + 1, sizeof *v);
    for (int i = 0; i < n; i++) v[i] = ms_xstrdup(name(ctx, i));
    return v;
}

static const char *col_name(const void *d, int j) { return ms_print_header(d, j); }
static const char *meas_name(const void *d, int j) { return ms_meas_name(d, j); }
static const char *par_name(const void *V, int j) { return ((const ms_variants *)V)->name[j]; }

/* The result's tables for every variant of V, before the batch fills them. */
static void tables(msspice_result *r, const ms_design *D, const ms_variants *V)
{
    int ncol = 0;
    for (int i = 0; i < D->nprint; i++) ncol += ms_print_width(D->prints.v[i]);
    r->nvar = V->n, r->ncol = ncol, r->nmeas = ms_meas_count(D), r->npar = V->nstep;
    r->colname = names_copy(ncol, col_name, D);
    r->measname = names_copy(r->nmeas, meas_name, D);
    r->parname = names_copy(r->npar, par_name, V);
    r->npts = ms_xcalloc((size_t)r->nvar + 1, sizeof *r->npts);
    r->freq = ms_xcalloc((size_t)r->nvar + 1, sizeof *r->freq);
    r->col = ms_xcalloc((size_t)r->nvar * (size_t)ncol + 1, sizeof *r->col);
    r->meas = ms_xcalloc((size_t)r->nvar * (size_t)r->nmeas + 1, sizeof *r->meas);
    r->par = ms_xcalloc((size_t)r->nvar * (size_t)r->npar + 1, sizeof *r->par);
    if (r->npar) memcpy(r->par, V->val, (size_t)r->nvar * (size_t)r->npar * sizeof *r->par);
}

static void tables_free(msspice_result *r)
{
    for (int i = 0; r->colname && i < r->ncol; i++) ms_free(r->colname[i]);
    for (int i = 0; r->measname && i < r->nmeas; i++) ms_free(r->measname[i]);
    for (int i = 0; r->parname && i < r->npar; i++) ms_free(r->parname[i]);
    for (int i = 0; r->freq && i < r->nvar; i++) ms_free(r->freq[i]);
    for (size_t i = 0; r->col && i < (size_t)r->nvar * (size_t)r->ncol; i++) ms_free(r->col[i]);
    ms_free(r->colname), ms_free(r->measname), ms_free(r->parname);
    ms_free(r->npts), ms_free(r->freq), ms_free(r->col), ms_free(r->meas), ms_free(r->par);
    int status = r->status;
    char *diag = r->diag;
    memset(r, 0, sizeof *r);
    r->status = status, r->diag = diag;
}

/* Variant i solved: its frequencies, its columns (the batch's rows
 * transposed) and its measures. */
static ms_status keep(void *ctx, int i, const ms_values *v, const ms_result *res)
{
    runcall *c = ctx;
    msspice_result *r = c->r;
    int np = res->npts;
    r->npts[i] = np;
    r->freq[i] = ms_xmalloc(sizeof(double) * (size_t)(np ? np : 1));
    if (np) memcpy(r->freq[i], v->sweep.f, sizeof(double) * (size_t)np);
    for (int j = 0; j < r->ncol; j++) {
        double *y = r->col[(size_t)i * r->ncol + j] = ms_xmalloc(sizeof(double) * (size_t)(np ? np : 1));
        for (int k = 0; k < np; k++) y[k] = res->val[(size_t)k * (size_t)res->ncols + j];
    }
    if (r->nmeas) {
        double *mv = r->meas + (size_t)i * r->nmeas;
        ms_meas_eval(c->d->L.design, v, res, mv, c->mok, c->label ? c->label[i] : NULL, c->ref, c->cm->d);
        for (int j = 0; j < r->nmeas; j++)
            if (!c->mok[j]) mv[j] = NAN;
    }
    c->nfail += res->nfail;
    return MS_OK;
}

/* The overrides by name, as -D NAME=VALUE: 0, or -1 after reporting. */
static int overrides(const ms_design *D, int n, const char *const *names, const double *values, ms_override *base,
                     ms_diag *dg)
{
    int bad = 0;
    for (int i = 0; i < n; i++) {
        char *name = ms_xstrdup(names[i] ? names[i] : "");
        for (char *p = name; *p; p++) *p = (char)tolower((unsigned char)*p);
        base[i] = (ms_override){ms_scope_find_local(D->global, name), NULL, values[i]};
        if (base[i].slot < 0) {
            ms_error(dg, NULL, "override %s: the deck has no top-level .param '%s'", names[i] ? names[i] : "(null)",
                     name);
            bad = 1;
        } else if (ms_step_is_stepped(D, base[i].slot))
            ms_warning(dg, NULL, "override %s: '%s' is stepped, and the .step values replace this one", names[i],
                       name);
        ms_free(name);
    }
    return bad ? -1 : 0;
}

static void run(void *arg)
{
    runcall *c = arg;
    const ms_design *D = c->d->L.design;
    ms_diag dg;
    ms_diag_init(&dg);
    dg.out = c->out;
    ms_common cm;
    ms_common_init(&cm, &dg);
    ms_settings_env(&cm);
    cm.threads = 1;   /* the calling thread's: see guarded() */
    c->cm = &cm;
    ms_override *base = ms_xcalloc((size_t)c->n + 1, sizeof *base);
    ms_study S = {0};
    ms_study_opts so = {0};
    ms_status rc = overrides(D, c->n, c->names, c->values, base, &dg) ? MS_ERR_INPUT : MS_OK;
    if (!rc) rc = ms_study_variants(&S, D, base, c->n, &cm);
    if (!rc) rc = ms_study_plan(&S, &so);
    if (!rc) {
        tables(c->r, D, &S.V);
        c->ref = S.ref;
        c->label = S.P.label;
        c->mok = ms_xcalloc((size_t)c->r->nmeas + 1, 1);
        ms_study_sink k = {NULL, keep, NULL, NULL, NULL, 0, c};
        rc = ms_study_run(&S, &k);
    }
    ms_diag_finish(&dg);
    c->r->status = rc ? (int)rc : c->nfail ? MSSPICE_ERR_SOLVE : MSSPICE_OK;
    if (rc) tables_free(c->r);
    ms_free(c->mok);
    ms_study_free(&S);
    ms_free(base);
    ms_common_free(&cm);
    ms_diag_free(&dg);
}

VISIBLE msspice_result *msspice_run(const msspice_deck *d, int n, const char *const *names, const double *values,
                                    int *status)
{
    if (!d) { set(status, MSSPICE_ERR_ARGUMENT); return NULL; }
    size_t len = 0;
    FILE *out;
    msspice_result *r = object_new(sizeof *r, offsetof(msspice_result, diag), &len, &out, status);
    if (!r) return NULL;
    if (d->status != MSSPICE_OK) r->status = d->status;
    else if (n < 0 || (n > 0 && (!names || !values))) r->status = MSSPICE_ERR_ARGUMENT;
    else {
        runcall c = {d, n, names, values, r, out};
        if (guarded(run, &c)) {
            char *diag = r->diag;
            memset(r, 0, sizeof *r);   /* its tables were released by the unwinding */
            r->diag = diag;
            r->status = MSSPICE_ERR_NOMEM;
            fputs(oom_text, out);
        }
    }
    r->status = text_close(out, r->status);
    set(status, r->status);
    return r;
}

VISIBLE void msspice_result_free(msspice_result *r)
{
    if (!r) return;
    tables_free(r);
    free(r->diag);
    free(r);
}

VISIBLE int msspice_result_status(const msspice_result *r) { return r ? r->status : MSSPICE_ERR_ARGUMENT; }
VISIBLE const char *msspice_result_diagnostics(const msspice_result *r) { return r && r->diag ? r->diag : ""; }
VISIBLE int msspice_result_variants(const msspice_result *r) { return r ? r->nvar : 0; }
VISIBLE int msspice_result_columns(const msspice_result *r) { return r ? r->ncol : 0; }
VISIBLE int msspice_result_measures(const msspice_result *r) { return r ? r->nmeas : 0; }
VISIBLE int msspice_result_params(const msspice_result *r) { return r ? r->npar : 0; }

static int in(int i, int n) { return i >= 0 && i < n; }

VISIBLE int msspice_result_points(const msspice_result *r, int variant)
{
    return r && in(variant, r->nvar) ? r->npts[variant] : -1;
}

VISIBLE const char *msspice_result_column_name(const msspice_result *r, int column)
{
    return r && in(column, r->ncol) ? r->colname[column] : NULL;
}

VISIBLE const char *msspice_result_measure_name(const msspice_result *r, int m)
{
    return r && in(m, r->nmeas) ? r->measname[m] : NULL;
}

VISIBLE const char *msspice_result_param_name(const msspice_result *r, int j)
{
    return r && in(j, r->npar) ? r->parname[j] : NULL;
}

VISIBLE const double *msspice_result_freq(const msspice_result *r, int variant)
{
    return r && in(variant, r->nvar) ? r->freq[variant] : NULL;
}

VISIBLE const double *msspice_result_column(const msspice_result *r, int variant, int column)
{
    return r && in(variant, r->nvar) && in(column, r->ncol) ? r->col[(size_t)variant * r->ncol + column] : NULL;
}

VISIBLE double msspice_result_measure(const msspice_result *r, int variant, int m)
{
    return r && in(variant, r->nvar) && in(m, r->nmeas) ? r->meas[(size_t)variant * r->nmeas + m] : NAN;
}

VISIBLE double msspice_result_param(const msspice_result *r, int variant, int j)
{
    return r && in(variant, r->nvar) && in(j, r->npar) ? r->par[(size_t)variant * r->npar + j] : NAN;
}

VISIBLE const char *msspice_status_string(int status)
{
    switch (status) {
    case MSSPICE_OK: return "success";
    case MSSPICE_ERR_INPUT: return "error in the input";
    case MSSPICE_ERR_SOLVE: return "points that could not be solved";
    case MSSPICE_ERR_NOMEM: return "out of memory";
    case MSSPICE_ERR_IO: return "a file could not be read";
    case MSSPICE_ERR_INTERNAL: return "internal error";
    case MSSPICE_ERR_ARGUMENT: return "invalid argument";
    }
    return "unknown status";
}

VISIBLE const char *msspice_version(void) { return MSSPICE_VERSION; }
