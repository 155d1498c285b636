/* .model NAME shell63 (...): a diaphragm + voice coil for the built-in
 * shell FEA (fea/model.c). A variant's card is checked when it is
 * evaluated; its impedance table comes through the run's store, so that a
 * model is built once per distinct card (its values, not their spelling)
 * and its Z(f) computed once per distinct sweep, from the disk cache when
 * that has it. Stepping a box volume beside an unchanged diaphragm never
 * runs the FEA again. */
#include "shell63.h"
#include <stdlib.h>
#include <string.h>
#include "../core/ahead.h"
#include "../core/common.h"
#include "../core/progress.h"
#include "../core/store.h"
#include "../fea/model.h"
#include "../util/hash.h"
#include "../util/xalloc.h"
#include "zfeafield.h"

static fea_card card_of(const ms_modelval *m) { return (fea_card){m->name, m->loc, m->n, m->kv}; }

static ms_status check(const ms_modelval *m, ms_diag *dg)
{
    fea_model fm;
    fea_card c = card_of(m);
    int r = fea_model_configure(&fm, &c, dg);
    fea_model_free(&fm);
    return r ? MS_ERR_INPUT : MS_OK;
}

/* area(NAME): the mesh's radiating area, remembered per distinct card in
 * the run's store (a box stepped beside it evaluates the same card in every
 * variant; a diaphragm stepped over many radii builds each mesh once). */
static int area(const ms_modelval *m, ms_diag *dg, ms_store *store, double *out)
{
    fea_model fm;
    fea_card c = card_of(m);
    if (fea_model_configure(&fm, &c, dg)) { fea_model_free(&fm); return -1; }
    uint64_t key = fea_model_key(&fm);
    const double *known = store ? ms_store_get(store, MS_STORE_AREA, key) : NULL;
    int r = 0;
    if (known) *out = *known;
    else if (!(r = fea_model_area(&fm, dg, &m->loc, out)) && store) {
        double *a = ms_xmalloc(sizeof *a);
        *a = *out;
        ms_store_put(store, MS_STORE_AREA, key, a, ms_free, 0);
    }
    fea_model_free(&fm);
    return r;
}

static const char *const file_keys[] = {"mesh", "etable", NULL};

const ms_model_type el_model_shell63 = {
    .name = "shell63", .help = "shell FEA of a diaphragm and voice-coil assembly", .check = check, .area = area,
    .file_keys = file_keys,
};

#define MODELS_KEPT 2            /* built models (mesh, matrices, modes) kept at once */

static void free_model(void *p) { fea_model_free(p); ms_free(p); }

/* the FEA's phases on the run's progress line */
static void phase(void *ctx, const char *what) { ms_progress_fea(ctx, what); }

static void free_ports(void *p)
{
    el_fea_ports *t = p;
    el_zfea_field_free(t->field);
    if (t->surface) fea_surface_free(t->surface);
    ms_free(t->surface);
    ms_free(t->ports.y);
    ms_free(t);
}

/* The keys of a configured model: its matrices' (mk) and its table's over
 * the sweep (zk). */
static void keys_of(const fea_model *fm, const ms_sweep *sw, uint64_t *mk, uint64_t *zk)
{
    *mk = fea_model_key(fm);
    *zk = ms_hash(*mk, sw->f, sizeof(double) * (size_t)sw->n);
    *zk = ms_hash(*zk, &sw->n, sizeof sw->n);
}

/* A model's solve in a worker process (core/ahead.h). */
typedef struct solve_job {
    fea_model *fm;
    double *f;
    int nf;
    const char *cache_dir;   /* the run's (NULL: none) */
    ms_loc loc;
    uint64_t zk;
} solve_job;

/* What the worker sends: the table's key and x0, then y. */
typedef struct solved { uint64_t zk; double x0[4]; } solved;

static void free_job(void *p)
{
    solve_job *j = p;
    free_model(j->fm);
    ms_free(j->f);
    ms_free(j);
}

static int solve(void *arg, ms_diag *dg, void **data, size_t *n)
{
    solve_job *j = arg;
    size_t ny = sizeof(double complex) * 4 * (size_t)j->nf;
    char *out = ms_xcalloc(1, sizeof(solved) + ny);
    fea_ports p = {(double complex *)(out + sizeof(solved)), {0}};   /* solved's size keeps y aligned */
    int r = fea_model_mobility(j->fm, j->f, j->nf, j->cache_dir, &p, dg, &j->loc);
    solved h = {j->zk, {p.x0[0], p.x0[1], p.x0[2], p.x0[3]}};
    memcpy(out, &h, sizeof h);
    *data = out;
    *n = sizeof(solved) + ny;
    return r;
}

void el_shell63_plan(const ms_prep *pp, const char *model, const ms_loc *loc, ms_ahead *a)
{
    const ms_modelval *m = ms_prep_model(pp, model);
    if (!m) return;
    const ms_sweep *sw = ms_prep_sweep(pp);
    fea_model *fm = ms_xcalloc(1, sizeof *fm);
    fea_card c = card_of(m);
    ms_diag q;   /* its diagnostics are the variant's own, when it is prepared */
    ms_diag_init(&q);
    q.quiet = 1;
    int bad = fea_model_configure(fm, &c, &q);
    ms_diag_free(&q);
    uint64_t mk, zk;
    if (!bad) keys_of(fm, sw, &mk, &zk);
    /* nothing to do ahead where the run has the table or the built model (a
     * serial run's reuse of it stays), or the cache has the table */
    if (bad || ms_store_has(pp->store, MS_STORE_FEA_Z, zk) || ms_store_has(pp->store, MS_STORE_FEA_MODEL, mk) ||
        ms_store_has(pp->store, MS_STORE_AHEAD, mk) || (!pp->cm->no_cache && fea_model_cached(fm, sw->f, sw->n, pp->cm->cache_dir))) {
        free_model(fm);
        return;
    }
    solve_job *j = ms_xmalloc(sizeof *j);
    *j = (solve_job){fm, ms_xmalloc(sizeof(double) * (size_t)(sw->n ? sw->n : 1)), sw->n,
                      pp->cm->no_cache ? NULL : pp->cm->cache_dir, *loc, zk};
    memcpy(j->f, sw->f, sizeof(double) * (size_t)sw->n);
    /* one job a model: a second sweep of it is the variant's own, as in a serial run */
    ms_ahead_add(a, mk, solve, j, free_job);
}

/* The outcome of the model's solve in a worker, for this table (zk): its
 * diagnostics reported, the table in t; the return code of
 * fea_model_mobility. 2: no such outcome. */
static int take_solved(const ms_prep *pp, uint64_t mk, uint64_t zk, fea_model *fm, el_fea_ports *t, int nf)
{
    ms_ahead_result *ar = ms_store_get(pp->store, MS_STORE_AHEAD, mk);
    solved h;
    if (!ar || ar->used) return 2;
    if (!ar->died) {
        memcpy(&h, ar->data, sizeof h);
        if (h.zk != zk) return 2;
    }
    ar->used = 1;
    ms_diag_replay(pp->d, ar->log, ar->nlog);
    int r = ar->rc;
    if (ar->died > 1000)
        ms_error(pp->d, &fm->card.loc, "model '%s': its FEA solve (in a worker process of the run) ended with status "
                 "%d and no answer", fm->card.name, ar->died - 1000);
    else if (ar->died)
        ms_error(pp->d, &fm->card.loc, "model '%s': its FEA solve (in a worker process of the run) ended by signal "
                 "%d (%s)", fm->card.name, ar->died, strsignal(ar->died));
    if (ar->died) r = -1;
    else {
        memcpy(t->ports.x0, h.x0, sizeof h.x0);
        memcpy(t->ports.y, (char *)ar->data + sizeof h, sizeof(double complex) * 4 * (size_t)nf);
    }
    ms_free(ar->log);
    ms_free(ar->data);
    ar->log = ar->data = NULL;
    return r;
}

/* The variant's card configured, and the keys of its matrices (mk) and of
 * its table over the variant's sweep (zk). NULL after reporting. */
static fea_model *configured(const ms_prep *pp, const char *model, uint64_t *mk, uint64_t *zk)
{
    const ms_modelval *m = ms_prep_model(pp, model);
    fea_model *fm = ms_xcalloc(1, sizeof *fm);
    fea_card c = card_of(m);
    if (fea_model_configure(fm, &c, pp->d)) { free_model(fm); return NULL; }
    keys_of(fm, ms_prep_sweep(pp), mk, zk);
    return fm;
}

/* The store's built model of fm's card: fm itself, kept for the next
 * variants, where the store has none (fm freed otherwise). */
static fea_model *stored(const ms_prep *pp, fea_model *fm, uint64_t mk)
{
    fea_model *built = ms_store_get(pp->store, MS_STORE_FEA_MODEL, mk);
    if (built) { free_model(fm); return built; }
    ms_store_put(pp->store, MS_STORE_FEA_MODEL, mk, fm, free_model, MODELS_KEPT);
    return fm;
}

const fea_surface *el_shell63_surface(const ms_prep *pp, const char *model, el_fea_ports *t, const ms_loc *loc)
{
    if (t->surface) return t->surface;
    uint64_t mk, zk;
    fea_model *fm = configured(pp, model, &mk, &zk);
    if (!fm) return NULL;
    fea_model *built = stored(pp, fm, mk);
    const ms_sweep *sw = ms_prep_sweep(pp);
    fea_surface *sf = ms_xcalloc(1, sizeof *sf);
    built->phase = phase;
    built->phase_ctx = &pp->cm->prog;
    int r = fea_model_surface(built, sw->f, sw->n, sf, pp->d, loc);
    built->phase = NULL;
    ms_progress_fea(&pp->cm->prog, NULL);
    if (r) { ms_free(sf); return NULL; }
    return t->surface = sf;
}

const el_fea_ports *el_shell63_ports(const ms_prep *pp, const char *model, const ms_loc *loc)
{
    const ms_sweep *sw = ms_prep_sweep(pp);
    uint64_t mk, zk;
    fea_model *fm = configured(pp, model, &mk, &zk);
    if (!fm) return NULL;
    el_fea_ports *t = ms_store_get(pp->store, MS_STORE_FEA_Z, zk);
    if (t) { free_model(fm); return t; }   /* a table the run has: no model kept for it */
    fea_model *built = stored(pp, fm, mk);
    t = ms_xcalloc(1, sizeof *t);
    t->ports.y = ms_xmalloc(sizeof *t->ports.y * (size_t)(sw->n ? sw->n : 1) * 4);
    t->port_coil = built->port_coil;
    t->free_body = built->nfix == 0;
    built->procs = ms_common_threads(pp->cm);
    /* solved in a worker (the store keeps it; the model stays unbuilt), or here */
    int r = built == fm ? take_solved(pp, mk, zk, fm, t, sw->n) : 2;
    if (r == 2) {
        built->phase = phase;
        built->phase_ctx = &pp->cm->prog;
        r = fea_model_mobility(built, sw->f, sw->n, pp->cm->no_cache ? NULL : pp->cm->cache_dir, &t->ports, pp->d, loc);
        built->phase = NULL;
        ms_progress_fea(&pp->cm->prog, NULL);
    }
    if (r >= 0 && fea_model_area(built, pp->d, loc, &t->area)) r = -1;
    if (r < 0) { free_ports(t); return NULL; }
    if (r == 1) { pp->cm->st.fea_solves++; pp->cm->prog.fea++; ms_progress_update(&pp->cm->prog); }
    ms_store_put(pp->store, MS_STORE_FEA_Z, zk, t, free_ports, 0);
    return t;
}
