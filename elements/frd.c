/* YFRD name n+ n- file=F.frd | files=PATTERN [vfiles=PATTERN] [vref=2.83]
 *      [r0=1] [phase=file|minimum] [delay=S] [excess=S] [lslope= hslope=]
 *      [x= y= z=]
 * A measured driver as a source of sound: it senses the voltage across its
 * terminals (it draws no current: the driver's impedance is another
 * element beside it, a YTABLE of its .zma or a model) and gives at any
 * listening point the pressure
 *
 *   p = H(f, direction) V(n+,n-)/vref (r0/d) exp(-jk(d - r0)) exp(jw(delay - excess))
 *
 * H the file's response (SPL in dB re 20 uPa and phase in degrees, for vref
 * volts, measured at r0 on the driver's axis from its acoustic centre at
 * (x, y, z)), d the path from that centre to the point. One file: H is the
 * same in every direction (only the path changes). A polar set (files=,
 * vfiles=; io/polar.h names the files): H in the direction from the centre
 * to the point, at polar angle t off the driver's axis and azimuth f
 * around it (0 toward +x, 90 toward +y), is the horizontal set's at the
 * signed angle t (cos f >= 0) or -t and the vertical set's at t (sin f >= 0)
 * or -t, each interpolated linearly in angle on level (dB) and on phase
 * unwrapped between neighbours, weighed cos^2 f and sin^2 f; a set measured
 * on one side only is mirrored, a missing vertical set is the horizontal
 * one, and beyond a set's last angle its last response holds.
 * phase=minimum: every file's phase is the minimum phase of its level
 * (util/minphase.h; lslope= hslope= the tails in dB/octave). Between the
 * file's points, level and unwrapped phase are natural cubic splines over
 * ln f, as YTABLE's; outside them a sweep point is an error, and the
 * impulse grid continues each end (the level with its end slope, falling
 * only; above the top the phase with its end's group delay, below it held). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../core/common.h"
#include "../core/store.h"
#include "../io/polar.h"
#include "../io/curve.h"
#include "../util/hash.h"
#include "../util/minphase.h"
#include "../util/xalloc.h"
#include "registry.h"

enum { P_FILE, P_FILES, P_VFILES, P_VREF, P_R0, P_PHASE, P_DELAY, P_EXCESS, P_LSLOPE, P_HSLOPE, P_X, P_Y, P_Z };
static const ms_param params[] = {
    {"file", P_FILE, MS_P_FILE, "", "the measured response: .frd (Hz, dB SPL, deg) or another curve file", -1, 0, 0},
    {"files", P_FILES, MS_P_FILE, "", "a polar set: a pattern (* ? [..]) of files named by angle and plane", -1,
     MS_PF_GLOB, 0},
    {"vfiles", P_VFILES, MS_P_FILE, "", "a polar set whose names give no plane, in the vertical plane", -1, MS_PF_GLOB, 0},
    {"vref", P_VREF, MS_P_REAL, "V", "the drive of the measurement, RMS (default 2.83)", -1, MS_PF_GT0, 0, .lo = 0.01,
     .hi = 1000},
    {"r0", P_R0, MS_P_REAL, "m", "the distance of the measurement from the acoustic centre (default 1)", -1, MS_PF_GT0, 0,
     .lo = 0.01, .hi = 100},
    {"phase", P_PHASE, MS_P_WORD, "", "file (default: the file's phase) or minimum (from the level)", -1, 0, 0},
    {"delay", P_DELAY, MS_P_REAL, "s", "time of flight removed from the measured phase (default 0)", -1, 0, 0, .lo = 1e-7,
     .hi = 1},
    {"excess", P_EXCESS, MS_P_REAL, "s", "excess delay added to the response (default 0)", -1, 0, 0, .lo = 1e-7, .hi = 1},
    {"lslope", P_LSLOPE, MS_P_REAL, "dB/oct", "phase=minimum: the level's slope below the file (default: its end's)", -1, 0,
     0, .lo = 0.1, .hi = 100},
    {"hslope", P_HSLOPE, MS_P_REAL, "dB/oct", "phase=minimum: the level's slope above the file (default: its end's)", -1, 0,
     0, .lo = 0.1, .hi = 100},
    {"x", P_X, MS_P_REAL, "m", "acoustic centre on the baffle, across the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {"y", P_Y, MS_P_REAL, "m", "acoustic centre on the baffle, out of the listening plane (default 0)", -1, 0, 0,
     .lo = 1e-4, .hi = 10},
    {"z", P_Z, MS_P_REAL, "m", "acoustic centre's depth, toward the listener (default 0)", -1, 0, 0, .lo = 1e-4, .hi = 10},
    {0},
};

#define DB_PER_NEPER (20 / M_LN10)   /* dB of 1 in ln|H| */

static int minimum(const ms_elem *e) { return ms_sval(e, P_PHASE) && !strcmp(ms_sval(e, P_PHASE), "minimum"); }

static ms_status check(const ms_elem *e, ms_diag *dg)
{
    int n = 0;
    const char *ph = ms_sval(e, P_PHASE);
    if (e->given[P_FILE] == (e->given[P_FILES] || e->given[P_VFILES])) {
        ms_error(dg, e->given[P_FILE] ? ms_ploc(e, P_FILES) : &e->loc, "frd '%s' needs %s", e->name,
                 e->given[P_FILE] ? "file= or a polar set (files=), not both" : "file= (a response) or files= (a polar set)");
        n++;
    } else if (e->given[P_VFILES] && !e->given[P_FILES]) {
        ms_error(dg, ms_ploc(e, P_VFILES), "frd '%s': vfiles= (the vertical set) needs files= (the horizontal set)", e->name);
        n++;
    }
    if (ph && strcmp(ph, "file") && strcmp(ph, "minimum")) {
        ms_error(dg, ms_ploc(e, P_PHASE), "frd '%s': unknown phase '%s' (file or minimum)", e->name, ph);
        n++;
    }
    if (e->given[P_DELAY] && minimum(e)) {
        ms_error(dg, ms_ploc(e, P_DELAY), "frd '%s': delay= removes a time of flight from a measured phase, and a minimum "
                 "phase has none (excess= adds a delay)", e->name);
        n++;
    }
    for (int id = P_LSLOPE; id <= P_HSLOPE; id++)
        if (e->given[id] && !minimum(e)) {
            ms_error(dg, ms_ploc(e, id), "frd '%s': %s= is a tail of the minimum phase: it needs phase=minimum", e->name,
                     id == P_LSLOPE ? "lslope" : "hslope");
            n++;
        }
    return n ? MS_ERR_INPUT : MS_OK;
}

/* ---- the files, read once a run ---- */

typedef struct frdcurve {
    ms_curve c;                  /* f, level (dB), phase (degrees, unwrapped) */
    double angle;                /* degrees */
    double slo, shi;             /* end slopes of ln|H| over ln f */
    double dph_hi;               /* d phase / d omega at the top end, rad s */
    double lev[2], ph[2];        /* level (dB) and phase (degrees) at the bottom and the top */
    char *path;
} frdcurve;

typedef struct frdset {
    int n[2];                    /* curves in the horizontal and vertical planes */
    frdcurve *c[2];
    int mirror[2];               /* the plane was measured on one side of its axis only */
} frdset;

static void free_set(void *p)
{
    frdset *s = p;
    for (int q = 0; q < 2; q++) {
        for (int i = 0; i < s->n[q]; i++) ms_curve_free(&s->c[q][i].c), ms_free(s->c[q][i].path);
        ms_free(s->c[q]);
    }
    ms_free(s);
}

/* One file: read, its minimum phase made (phase=minimum), unwrapped, its ends. */
static int read_curve(const ms_elem *e, const ms_prep *pp, const char *path, const ms_loc *at, frdcurve *fc)
{
    ms_curve *c = &fc->c;
    fc->path = ms_xstrdup(path);
    if (ms_curve_read(c, path, NULL, NULL, pp->d, at)) return -1;
    double *lnm = ms_xmalloc((size_t)c->n * sizeof *lnm);
    for (int i = 0; i < c->n; i++) lnm[i] = c->mag[i] / DB_PER_NEPER;
    if (minimum(e)) {
        ms_tails want = {e->given[P_LSLOPE] ? e->p[P_LSLOPE] / (DB_PER_NEPER * M_LN2) : NAN,
                         e->given[P_HSLOPE] ? -e->p[P_HSLOPE] / (DB_PER_NEPER * M_LN2) : NAN}, used;
        if (!c->phase) c->phase = ms_xmalloc((size_t)c->n * sizeof *c->phase);
        ms_minphase(c->f, lnm, c->n, &want, c->phase, &used);   /* read_text checked the frequencies */
        for (int i = 0; i < c->n; i++) c->phase[i] *= 180 / M_PI;
        fc->slo = used.lo, fc->shi = used.hi;
    } else {
        if (!c->phase) {
            ms_error(pp->d, at, "frd '%s': '%s' has no phase column: phase=minimum derives one from the level", e->name,
                     path);
            ms_free(lnm);
            return -1;
        }
        fc->slo = ms_end_slope(c->f, lnm, c->n, 0);
        fc->shi = ms_end_slope(c->f, lnm, c->n, 1);
    }
    for (int i = 1; i < c->n; i++) c->phase[i] += 360 * round((c->phase[i - 1] - c->phase[i]) / 360);
    /* the phase's slope at the top in omega: the fitted d phase / d ln f over omega there */
    for (int i = 0; i < c->n; i++) lnm[i] = c->phase[i] * M_PI / 180;
    fc->dph_hi = ms_end_slope(c->f, lnm, c->n, 1) / (2 * M_PI * c->f[c->n - 1]);
    ms_free(lnm);
    double ends[2] = {c->f[0], c->f[c->n - 1]};
    ms_curve_eval(c, 0, ends, 2, fc->lev, fc->ph);
    return 0;
}

static const frdset *load(const ms_elem *e, const ms_prep *pp)
{
    uint64_t key = ms_hash_str(MS_HASH_INIT, "frd");
    for (int id = P_FILE; id <= P_VFILES; id++) key = ms_hash_str(key, e->given[id] ? ms_sval(e, id) : "");
    key = ms_hash_str(key, minimum(e) ? "minimum" : "file");
    for (int id = P_LSLOPE; id <= P_HSLOPE; id++) key = ms_hash_double(key, e->given[id] ? e->p[id] : NAN);
    frdset *s = ms_store_get(pp->store, MS_STORE_CURVE, key);
    if (s) return s;
    s = ms_xcalloc(1, sizeof *s);
    int rc = 0;
    if (e->given[P_FILE]) {
        s->n[0] = 1;
        s->c[0] = ms_xcalloc(1, sizeof *s->c[0]);
        rc = read_curve(e, pp, ms_sval(e, P_FILE), ms_ploc(e, P_FILE), &s->c[0][0]);
    } else {
        ms_polar_set set = {0};
        char who[160];
        snprintf(who, sizeof who, "frd '%s'", e->name);
        if (ms_polar_find(&set, ms_sval(e, P_FILES), MS_PLANE_H, who, pp->d, ms_ploc(e, P_FILES)) ||
            (e->given[P_VFILES] && ms_polar_find(&set, ms_sval(e, P_VFILES), MS_PLANE_V, who, pp->d, ms_ploc(e, P_VFILES))))
            rc = -1;
        for (int i = 0; i < set.n && !rc; i++) {
            int q = set.file[i].plane;
            s->c[q] = ms_xrealloc(s->c[q], ((size_t)s->n[q] + 1) * sizeof *s->c[q]);
            frdcurve *fc = &s->c[q][s->n[q]];
            memset(fc, 0, sizeof *fc);
            fc->angle = set.file[i].angle;
            const ms_loc *at = ms_ploc(e, e->given[P_VFILES] && q == MS_PLANE_V ? P_VFILES : P_FILES);
            rc = read_curve(e, pp, set.file[i].path, at, fc);
            s->n[q]++;
        }
        int zero = 0;
        for (int i = 0; i < s->n[0]; i++) zero |= s->c[0][i].angle == 0;
        if (!rc && !zero) {
            ms_error(pp->d, ms_ploc(e, P_FILES), "frd '%s': the set '%s' has no horizontal response at 0 degrees (the axis)",
                     e->name, ms_sval(e, P_FILES));
            rc = -1;
        }
        ms_polar_free(&set);
    }
    if (rc) { free_set(s); return NULL; }
    for (int q = 0; q < 2; q++) {
        int neg = 0, pos = 0;
        for (int i = 0; i < s->n[q]; i++) neg |= s->c[q][i].angle < 0, pos |= s->c[q][i].angle > 0;
        s->mirror[q] = !(neg && pos);
    }
    ms_store_put(pp->store, MS_STORE_CURVE, key, s, free_set, 0);
    return s;
}

/* ---- one variant: every curve at every point of its sweep ---- */

typedef struct frdtab {
    const frdset *set;
    int npts;
    double *f;                   /* the sweep's frequencies */
    double *lev[2], *ph[2], *dlev[2], *dph[2];   /* [curve * npts + k]: dB, rad, and their d/d ln f */
} frdtab;

static void destroy(ms_elem *e)
{
    frdtab *t = e->priv;
    if (!t) return;
    for (int q = 0; q < 2; q++) ms_free(t->lev[q]), ms_free(t->ph[q]), ms_free(t->dlev[q]), ms_free(t->dph[q]);
    ms_free(t->f);
    ms_free(t);
}

/* Beyond the file's range (the impulse grid): the level with its end slope
 * (falling only), the phase with its top's slope in omega, held at the bottom. */
static void extend(const frdcurve *fc, double f, double *lev, double *ph, double *dlev, double *dph)
{
    const ms_curve *c = &fc->c;
    int top = f > c->f[c->n - 1];
    double fe = top ? c->f[c->n - 1] : c->f[0], s = top ? fmin(fc->shi, 0) : fmax(fc->slo, 0);
    double le = fc->lev[top], pe = fc->ph[top];
    *lev = f > 0 ? le + s * DB_PER_NEPER * log(f / fe) : s > 0 ? -INFINITY : le;
    *dlev = s * DB_PER_NEPER;
    *ph = pe * M_PI / 180 + (top ? fc->dph_hi * 2 * M_PI * (f - fe) : 0);
    *dph = top ? fc->dph_hi * 2 * M_PI * f : 0;
}

static ms_status derive(ms_elem *e, const ms_prep *pp)
{
    const frdset *s = load(e, pp);
    if (!s) return MS_ERR_INPUT;
    const ms_sweep *sw = ms_prep_sweep(pp);
    int n = sw->n, ext = pp->cm && pp->cm->impulse;
    frdtab *t = ms_xcalloc(1, sizeof *t);
    t->set = s;
    t->npts = n;
    t->f = ms_xmalloc(((size_t)n + 1) * sizeof *t->f);
    memcpy(t->f, sw->f, (size_t)n * sizeof *t->f);
    double *f = ms_xmalloc(((size_t)n + 1) * sizeof *f);
    int *idx = ms_xmalloc(((size_t)n + 1) * sizeof *idx), rc = 0;
    double *lv = ms_xmalloc(((size_t)n + 1) * 4 * sizeof *lv);
    for (int q = 0; q < 2 && !rc; q++) {
        size_t m = (size_t)s->n[q] * (size_t)(n ? n : 1);
        t->lev[q] = ms_xmalloc(m * sizeof(double)), t->ph[q] = ms_xmalloc(m * sizeof(double));
        t->dlev[q] = ms_xmalloc(m * sizeof(double)), t->dph[q] = ms_xmalloc(m * sizeof(double));
        for (int i = 0; i < s->n[q] && !rc; i++) {
            const frdcurve *fc = &s->c[q][i];
            const ms_curve *c = &fc->c;
            size_t o = (size_t)i * (size_t)n;
            int m_in = 0;
            for (int k = 0; k < n; k++) {
                double x = sw->f[k];
                if (x >= c->f[0] * (1 - 1e-12) && x <= c->f[c->n - 1] * (1 + 1e-12)) f[m_in] = x, idx[m_in++] = k;
                else if (ext) extend(fc, x, &t->lev[q][o + k], &t->ph[q][o + k], &t->dlev[q][o + k], &t->dph[q][o + k]);
                else {
                    ms_error(pp->d, &e->loc, "frd '%s': the sweep's %g Hz is outside '%s' (%g to %g Hz): a measured "
                             "response is not extrapolated", e->name, x, fc->path,
                             c->f[0], c->f[c->n - 1]);
                    rc = -1;
                    break;
                }
            }
            if (rc) break;
            double *L = lv, *P = lv + n + 1, *dL = lv + 2 * (n + 1), *dP = lv + 3 * (n + 1);
            ms_curve_eval_d(c, 0, f, m_in, L, P, dL, dP);
            for (int j = 0; j < m_in; j++) {
                size_t at = o + (size_t)idx[j];
                t->lev[q][at] = L[j], t->ph[q][at] = P[j] * M_PI / 180;
                t->dlev[q][at] = dL[j], t->dph[q][at] = dP[j] * M_PI / 180;
            }
        }
    }
    ms_free(f), ms_free(idx), ms_free(lv);
    e->priv = t;
    return rc ? MS_ERR_INPUT : MS_OK;
}

/* Level and phase of plane q at the signed angle a (degrees), at point k:
 * out = {dB, rad, d dB/d ln f, d rad/d ln f}. */
static void in_plane(const frdtab *t, int q, double a, int k, double out[4])
{
    const frdset *s = t->set;
    int n = s->n[q];
    const frdcurve *c = s->c[q];
    if (s->mirror[q]) a = c[n - 1].angle > 0 || c[0].angle > 0 ? fabs(a) : -fabs(a);
    int i = 0;
    while (i + 1 < n && c[i + 1].angle < a) i++;
    double w = 0;
    if (n > 1 && a > c[i].angle) w = fmin((a - c[i].angle) / (c[i + 1].angle - c[i].angle), 1);
    int j = n > 1 && i + 1 < n ? i + 1 : i;
    size_t ki = (size_t)i * t->npts + k, kj = (size_t)j * t->npts + k;
    double pi = t->ph[q][ki], pj = t->ph[q][kj];
    pj += 2 * M_PI * round((pi - pj) / (2 * M_PI));
    out[0] = (1 - w) * t->lev[q][ki] + w * t->lev[q][kj];
    out[1] = (1 - w) * pi + w * pj;
    out[2] = (1 - w) * t->dlev[q][ki] + w * t->dlev[q][kj];
    out[3] = (1 - w) * t->dph[q][ki] + w * t->dph[q][kj];
}

double complex el_frd_response(const ms_elem *e, int k, double omega, const double at[3])
{
    const frdtab *t = e->priv;
    const frdset *s = t->set;
    double dx = at[0] - (e->given[P_X] ? e->p[P_X] : 0), dy = at[1] - (e->given[P_Y] ? e->p[P_Y] : 0),
           dz = at[2] - (e->given[P_Z] ? e->p[P_Z] : 0), d = sqrt(dx * dx + dy * dy + dz * dz);
    double v[4];
    if (s->n[0] + s->n[1] == 1) in_plane(t, 0, 0, k, v);
    else {
        /* the direction off the driver's axis: polar angle th, azimuth ph */
        double th = atan2(sqrt(dx * dx + dy * dy), dz) * 180 / M_PI, ph = atan2(dy, dx);
        double ch = cos(ph), sh = sin(ph), h[4], vv[4];
        in_plane(t, 0, ch >= 0 ? th : -th, k, h);
        if (s->n[1]) in_plane(t, 1, sh >= 0 ? th : -th, k, vv);
        else in_plane(t, 0, sh >= 0 ? th : -th, k, vv);
        vv[1] += 2 * M_PI * round((h[1] - vv[1]) / (2 * M_PI));
        double wv = sh * sh;
        for (int i = 0; i < 4; i++) v[i] = (1 - wv) * h[i] + wv * vv[i];
    }
    /* at an omega off the point's own (a group delay's difference): along the interpolants' slopes */
    double fk = t->f[k], lnr = fk > 0 && omega > 0 ? log(omega / (2 * M_PI * fk)) : 0;
    double lev = v[0] + v[2] * lnr, ph = v[1] + v[3] * lnr;
    double r0 = e->given[P_R0] ? e->p[P_R0] : 1, vref = e->given[P_VREF] ? e->p[P_VREF] : 2.83;
    double shift = (e->given[P_DELAY] ? e->p[P_DELAY] : 0) - (e->given[P_EXCESS] ? e->p[P_EXCESS] : 0);
    double kw = omega / e->med->c;
    return 20e-6 * pow(10, lev / 20) / vref * (r0 / d) * cexp(I * (ph - kw * (d - r0) + omega * shift));
}

static int pressure(const ms_elem *e, const ms_sol *s, const double at[3], double complex *p)
{
    double complex v = ms_sol_v(s, e->node[0]) - ms_sol_v(s, e->node[1]);
    *p = v * el_frd_response(e, s->k, s->omega, at);
    return 0;
}

static int edges(const ms_elem *e, ms_edge *out) { return 0; }

/* x, y, z: where the acoustic centre sits, for the sound-field outputs' extent (no current: none) */
static const ms_equantity quantities[] = {
    {MS_EQ_X, NULL, "x= (0: not given)"},
    {MS_EQ_Y, NULL, "y= (0: not given)"},
    {MS_EQ_Z, NULL, "z= (0: not given)"},
    {MS_EQ_NONE, NULL, NULL},
};

static int probe(const ms_elem *e, const ms_sol *s, int q, double complex *out)
{
    int id = q == MS_EQ_X ? P_X : q == MS_EQ_Y ? P_Y : q == MS_EQ_Z ? P_Z : -1;
    if (id < 0) return -1;
    *out = e->given[id] ? e->p[id] : 0;
    return 0;
}

const ms_elem_type el_frd = {
    .name = "frd", .prefix = "YFRD", .nterm = 2, .nbr = 0, .params = params, .nedge = 0,
    .help = "a measured driver's response (.frd, polar sets) as a source of sound, driven by its terminal voltage",
    .check = check, .derive = derive, .destroy = destroy, .edges = edges,
    .quantities = quantities, .probe = probe, .pressure = pressure,
};
