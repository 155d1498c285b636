/* YTABLE name n+ n- file=FILE [mag=COL phase=COL]: an impedance from a
 * measured curve (io/curve.h: .zma and the other text exports, or a CSV
 * by named columns), so that a measured driver, crossover part or load sits
 * in a circuit. Z(f) = |Z| exp(j phase), |Z| in the circuit's units of
 * impedance (ohm on the electrical side) and the phase in degrees, between
 * the file's points by natural cubic splines of ln|Z| and of the unwrapped
 * phase over ln f (ms_curve_eval): smooth curves are followed to fourth
 * order in the spacing.
 * Outside the file's frequencies there is no value: a sweep point there is
 * an error, not an extrapolation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "../core/common.h"
#include "../core/store.h"
#include "../io/curve.h"
#include "../util/hash.h"
#include "../util/xalloc.h"
#include "impedance.h"

enum { P_FILE, P_MAG, P_PHASE };
static const ms_param params[] = {
    {"file", P_FILE, MS_P_FILE, "", "measured impedance: .zma (Hz, ohm, deg) or another curve file", -1, MS_PF_REQ, 0},
    {"mag", P_MAG, MS_P_WORD, "", "a CSV's magnitude column, quoted: mag=\"zm(v1)\" (default: the second)", -1, 0, 0},
    {"phase", P_PHASE, MS_P_WORD, "", "a CSV's phase column in degrees, quoted (default: the third)", -1, 0, 0},
    {0},
};

static void free_curve(void *p)
{
    ms_curve_free(p);
    ms_free(p);
}

/* The file's curve, read once for all variants (the run's store). */
static const ms_curve *load(const ms_elem *e, const ms_prep *pp)
{
    const char *path = ms_sval(e, P_FILE), *mag = e->given[P_MAG] ? ms_sval(e, P_MAG) : NULL,
               *ph = e->given[P_PHASE] ? ms_sval(e, P_PHASE) : NULL;
    uint64_t key = ms_hash_str(ms_hash_str(ms_hash_str(MS_HASH_INIT, path), mag ? mag : ""), ph ? ph : "");
    ms_curve *c = ms_store_get(pp->store, MS_STORE_CURVE, key);
    if (c) return c;
    c = ms_xmalloc(sizeof *c);
    if (ms_curve_read(c, path, mag, ph, pp->d, ms_ploc(e, P_FILE))) { ms_free(c); return NULL; }
    char why[128] = "";
    if (!c->phase) snprintf(why, sizeof why, "has no phase column: an impedance needs its phase");
    for (int i = 0; i < c->n && !why[0]; i++)
        if (!(c->mag[i] > 0))
            snprintf(why, sizeof why, "gives |Z| = %g at %g Hz: a magnitude is positive", c->mag[i], c->f[i]);
    if (why[0]) {
        ms_error(pp->d, ms_ploc(e, P_FILE), "table '%s': '%s' %s", e->name, path, why);
        free_curve(c);
        return NULL;
    }
    ms_store_put(pp->store, MS_STORE_CURVE, key, c, free_curve, 0);
    return c;
}

/* Z at every point of the variant's sweep, and its derivative in omega. */
typedef struct tab { double complex *z, *dz; } tab;

/* Z at every point of the variant's sweep into e->priv. */
static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const ms_curve *c = load(e, pp);
    if (!c) return MS_ERR_INPUT;
    const ms_sweep *sw = ms_prep_sweep(pp);
    int n = sw->n ? sw->n : 1;
    double *mag = ms_xmalloc((size_t)n * sizeof *mag), *ph = ms_xmalloc((size_t)n * sizeof *ph);
    double *dm = ms_xmalloc((size_t)n * sizeof *dm), *dp = ms_xmalloc((size_t)n * sizeof *dp);
    /* the impulse grid (--impulse) goes beyond the file: its ends hold there */
    double *fc = pp->cm && pp->cm->impulse ? ms_xmalloc((size_t)n * sizeof *fc) : NULL;
    for (int k = 0; fc && k < sw->n; k++) fc[k] = fmin(fmax(sw->f[k], c->f[0]), c->f[c->n - 1]);
    int bad = ms_curve_eval_d(c, 1, fc ? fc : sw->f, sw->n, mag, ph, dm, dp);
    ms_free(fc);
    if (bad) {
        int k = 0;
        while (k < sw->n && sw->f[k] >= c->f[0] * (1 - 1e-12) && sw->f[k] <= c->f[c->n - 1] * (1 + 1e-12)) k++;
        ms_error(pp->d, &e->loc, "table '%s': the sweep's %g Hz is outside '%s' (%g to %g Hz): a measured "
                 "impedance is not extrapolated", e->name, sw->f[k], ms_sval(e, P_FILE), c->f[0], c->f[c->n - 1]);
        ms_free(mag), ms_free(ph), ms_free(dm), ms_free(dp);
        return MS_ERR_INPUT;
    }
    /* Z at each point, then dZ/domega = Z (d ln|Z|/d ln f + j d phase/d ln f) / omega: the interpolant's own */
    tab *t = ms_xmalloc(sizeof *t);
    t->z = ms_xmalloc((size_t)n * sizeof *t->z);
    t->dz = ms_xmalloc((size_t)n * sizeof *t->dz);
    for (int k = 0; k < sw->n; k++) {
        t->z[k] = mag[k] * cexp(I * ph[k] * (M_PI / 180));
        t->dz[k] = t->z[k] * (dm[k] + I * dp[k] * (M_PI / 180)) / (2 * M_PI * sw->f[k]);
    }
    ms_free(mag), ms_free(ph), ms_free(dm), ms_free(dp);
    e->priv = t;
    return MS_OK;
}

static void destroy(ms_elem *e)
{
    tab *t = e->priv;
    if (t) ms_free(t->z), ms_free(t->dz);
    ms_free(t);
}

static void ac_load(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_load(e, s, ((const tab *)e->priv)->z[pt]);
}

static int ac_dload(const ms_elem *e, ms_stamp *s, double w, int pt)
{
    el_z_dload(e, s, ((const tab *)e->priv)->dz[pt]);
    return 0;
}

const ms_elem_type el_table = {
    .name = "table", .prefix = "YTABLE", .nterm = 2, .nbr = 1, .params = params, .nslot = 5,
    .help = "impedance from a measured curve file (.zma, CSV), interpolated in log frequency", .derive = derive,
    .destroy = destroy, .setup = el_z_setup, .ac_load = ac_load, .ac_dload = ac_dload,
    .quantities = el_q_current, .probe = el_probe_branch,
};
