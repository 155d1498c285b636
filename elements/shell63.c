/* .model NAME shell63 (...): a diaphragm + voice coil for the built-in
 * shell FEA (fea/model.c). A variant's card is checked when it is
 * evaluated; its impedance table comes through the run's store, so that a
 * model is built once per distinct card (its values, not their spelling)
 * and its Z(f) computed once per distinct sweep, from the disk cache when
 * that has it. Stepping a box volume beside an unchanged diaphragm never
 * runs the FEA again. */
#include "shell63.h"
#include <stdlib.h>
#include "../core/common.h"
#include "../core/progress.h"
#include "../core/store.h"
#include "../fea/model.h"
#include "../util/hash.h"
#include "../util/xalloc.h"
#include "zfeafield.h"

static fea_card card_of(const ms_modelval *m) { return (fea_card){m->name, m->loc, m->n, m->kv}; }

static int check(const ms_modelval *m, ms_diag *d)
{
    fea_model fm;
    fea_card c = card_of(m);
    int r = fea_model_configure(&fm, &c, d);
    fea_model_free(&fm);
    return r;
}

/* area(NAME): the mesh's radiating area, remembered per distinct card in
 * the run's store (a box stepped beside it evaluates the same card in every
 * variant; a diaphragm stepped over many radii builds each mesh once). */
static int area(const ms_modelval *m, ms_diag *d, ms_store *store, double *out)
{
    fea_model fm;
    fea_card c = card_of(m);
    if (fea_model_configure(&fm, &c, d)) { fea_model_free(&fm); return -1; }
    uint64_t key = fea_model_key(&fm);
    const double *known = store ? ms_store_get(store, MS_STORE_AREA, key) : NULL;
    int r = 0;
    if (known) *out = *known;
    else if (!(r = fea_model_area(&fm, d, &m->loc, out)) && store) {
        double *a = ms_xmalloc(sizeof *a);
        *a = *out;
        ms_store_put(store, MS_STORE_AREA, key, a, free, 0);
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

static void free_model(void *p) { fea_model_free(p); free(p); }

/* the FEA's phases on the run's progress line */
static void phase(void *ctx, const char *what) { ms_progress_fea(ctx, what); }

static void free_ports(void *p)
{
    el_fea_ports *t = p;
    el_zfea_field_free(t->field);
    if (t->surface) fea_surface_free(t->surface);
    free(t->surface);
    free(t->ports.y);
    free(t);
}

/* The store's built model of the variant's card (configured now, kept for
 * the next), and the key of its table over the variant's sweep. */
static fea_model *stored_model(const ms_prep *pp, const char *model, uint64_t *zk)
{
    const ms_modelval *m = ms_prep_model(pp, model);
    const ms_sweep *sw = ms_prep_sweep(pp);
    fea_model *fm = ms_xcalloc(1, sizeof *fm);
    fea_card c = card_of(m);
    if (fea_model_configure(fm, &c, pp->d)) { free_model(fm); return NULL; }
    uint64_t mk = fea_model_key(fm);
    *zk = ms_hash(ms_hash(mk, sw->f, sizeof(double) * (size_t)sw->n), &sw->n, sizeof sw->n);
    fea_model *built = ms_store_get(pp->store, MS_STORE_FEA_MODEL, mk);
    if (built) free_model(fm);
    else {
        built = fm;
        ms_store_put(pp->store, MS_STORE_FEA_MODEL, mk, built, free_model, MODELS_KEPT);
    }
    return built;
}

const fea_surface *el_shell63_surface(const ms_prep *pp, const char *model, el_fea_ports *t, const ms_loc *loc)
{
    if (t->surface) return t->surface;
    uint64_t zk;
    fea_model *built = stored_model(pp, model, &zk);
    if (!built) return NULL;
    const ms_sweep *sw = ms_prep_sweep(pp);
    fea_surface *sf = ms_xcalloc(1, sizeof *sf);
    built->phase = phase;
    built->phase_ctx = &pp->cm->prog;
    int r = fea_model_surface(built, sw->f, sw->n, sf, pp->d, loc);
    built->phase = NULL;
    ms_progress_fea(&pp->cm->prog, NULL);
    if (r) { free(sf); return NULL; }
    return t->surface = sf;
}

const el_fea_ports *el_shell63_ports(const ms_prep *pp, const char *model, const ms_loc *loc)
{
    const ms_sweep *sw = ms_prep_sweep(pp);
    uint64_t zk;
    fea_model *built = stored_model(pp, model, &zk);
    if (!built) return NULL;
    el_fea_ports *t = ms_store_get(pp->store, MS_STORE_FEA_Z, zk);
    if (t) return t;
    t = ms_xcalloc(1, sizeof *t);
    t->ports.y = ms_xmalloc(sizeof *t->ports.y * (size_t)(sw->n ? sw->n : 1) * 4);
    t->port_coil = built->port_coil;
    t->free_body = built->nfix == 0;
    built->phase = phase;
    built->phase_ctx = &pp->cm->prog;
    int r = fea_model_mobility(built, sw->f, sw->n, pp->cm->no_cache, &t->ports, pp->d, loc);
    built->phase = NULL;
    ms_progress_fea(&pp->cm->prog, NULL);
    if (r >= 0 && fea_model_area(built, pp->d, loc, &t->area)) r = -1;
    if (r < 0) { free_ports(t); return NULL; }
    if (r == 1) { pp->cm->st.fea_solves++; pp->cm->prog.fea++; ms_progress_update(&pp->cm->prog); }
    ms_store_put(pp->store, MS_STORE_FEA_Z, zk, t, free_ports, 0);
    return t;
}
