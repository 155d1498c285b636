/* The material keys of a shell63 card (fea/material.h). */
#include "material.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "model.h"
#include "../util/path.h"
#include "../util/sivalue.h"
#include "../util/xalloc.h"

/* A material property's entry (util/ptable.h): name, unit, plausible
 * range, typical value, help. */
#define PROP(k, u, l, h, ty, hl) {.name = k, .type = MS_P_REAL, .unit = u, .help = hl, .pos = -1, .lo = l, .hi = h, .typ = ty}
typedef ms_ptable propdef;
/* the film's sheet keys, as the manual's table names them */
static const char *const film_help[FEA_NMP] = {"diaphragm thickness", "Young's modulus of the diaphragm",
    "Poisson's ratio of the diaphragm", "density of the diaphragm", "orthotropic sheet: Young's modulus across the reference axis",
    "orthotropic sheet: in-plane shear modulus", "orthotropic sheet: its axis 1 from the reference axis, degrees"};
static const propdef props[FEA_NMP] = {
    PROP("t", "m", 1e-07, 0.005, 0, "thickness"),
    PROP("e", "Pa", 100000, 1e+12, 3e9, "Young's modulus (along the reference axis)"),
    PROP("nu", "", 0, 0, 0, "Poisson's ratio (nu_xy)"),
    PROP("rho", "kg/m^3", 10, 30000, 1300, "density"),
    PROP("ey", "Pa", 100000, 1e+12, 3e9, "Young's modulus across the reference axis"),
    PROP("gxy", "Pa", 10000, 5e+11, 1e9, "in-plane shear modulus"),
    PROP("theta", "deg", 0, 360, 0, "axis 1 from the reference axis, degrees"),
};

/* The viscoelastic law's numeric keys, film only (bits of fea_visco.given). */
enum { V_E0, V_EINF, V_TAU, V_ALPHA, V_TABLE, V_FREF };
static const propdef vprops[] = {
    PROP("e0", "Pa", 100000, 1e+12, 3e9, "viscoelastic film: relaxed (low-frequency) modulus of the fractional Zener model"),
    PROP("einf", "Pa", 100000, 1e+12, 3e9, "viscoelastic film: unrelaxed (high-frequency) modulus"),
    PROP("tau", "s", 1e-12, 1000, 0, "viscoelastic film: relaxation time"),
    PROP("order", "", 0, 0, 0, "viscoelastic film: the Zener model's fractional order, 0 < order <= 1 (1: the standard linear solid)"),
};
static const propdef fref = PROP("fref", "Hz", 1, 1e6, 0, "viscoelastic film: the frequency whose storage modulus the modes are computed with (1 kHz)");

int fea_material_keys(ms_ptable *out, int max)
{
    static const struct { const char *key; int prop; const char *help; } rows[] = {
        {"ey", FEA_MP_EY, "orthotropic sheet: Young's modulus across the reference axis (e along it)"},
        {"gxy", FEA_MP_GXY, "orthotropic sheet: in-plane shear modulus"},
        {"theta", FEA_MP_THETA, "orthotropic sheet: its axis 1 from the reference axis (axes=), degrees"},
        {"tK", FEA_MP_T, "laminate: thickness of layer K (1-8, from the bottom)"},
        {"eK", FEA_MP_E, "laminate: Young's modulus of layer K (along its axis 1)"},
        {"nuK", FEA_MP_NU, "laminate: Poisson's ratio of layer K (0.3)"},
        {"rhoK", FEA_MP_RHO, "laminate: density of layer K"},
        {"eyK", FEA_MP_EY, "laminate: Young's modulus of layer K across its axis 1 (eK)"},
        {"gxyK", FEA_MP_GXY, "laminate: shear modulus of layer K (isotropic: eK/(2(1+nuK)))"},
        {"thetaK", FEA_MP_THETA, "laminate: axis 1 of layer K from the reference axis, degrees (0)"},
    };
    static const char *const axes[] = {"x", "radial", NULL};
    int nr = (int)(sizeof rows / sizeof rows[0]), nv = (int)(sizeof vprops / sizeof vprops[0]), n = 0;
    for (int i = 0; i < nr && n < max - 1; i++) {
        out[n] = props[rows[i].prop];
        out[n].name = rows[i].key;
        out[n].help = rows[i].help;
        if (rows[i].key[strlen(rows[i].key) - 1] == 'K') out[n].flags |= MS_PF_PATTERN;
        n++;
    }
    for (int i = 0; i < nv && n < max - 1; i++) out[n++] = vprops[i];
    ms_ptable words[] = {
        fref,
        {.name = "etable", .type = MS_P_FILE, .unit = "", .pos = -1, .help = "viscoelastic film: a table of frequency, E' and loss factor"},
        {.name = "axes", .type = MS_P_WORD, .unit = "", .pos = -1, .words = axes, .help = "reference axis of an orthotropic sheet"},
    };
    for (size_t i = 0; i < sizeof words / sizeof words[0] && n < max - 1; i++) out[n++] = words[i];
    out[n] = (ms_ptable){0};
    return n;
}

double complex fea_visco_modulus(const fea_visco *v, double f)
{
    if (v->kind == FEA_VISCO_ZENER) {
        double complex s = cpow(I * 2 * M_PI * f * v->tau, v->alpha);
        return (v->e0 + v->einf * s) / (1 + s);
    }
    double e = 0, eta = 0;
    if (v->kind == FEA_VISCO_TABLE && !ms_curve_eval(&v->tab, 1, &f, 1, &e, &eta)) return e * (1 + I * eta);
    return NAN;
}

double complex fea_visco_kappa(const fea_visco *v, double f) { return fea_visco_modulus(v, f) / v->eref; }

void fea_visco_range(const fea_visco *v, double *flo, double *fhi)
{
    *flo = 0, *fhi = INFINITY;
    if (v->kind == FEA_VISCO_TABLE && v->tab.n) *flo = v->tab.f[0], *fhi = v->tab.f[v->tab.n - 1];
}

/* "e", "t2", "theta7": the property and its layer (0: the sheet); -1 if not one. */
static int parse_prop(const char *s, size_t n, int *layer)
{
    size_t a = 0;
    while (a < n && s[a] >= 'a' && s[a] <= 'z') a++;
    *layer = 0;
    if (a < n) {
        if (a + 1 != n || s[a] < '1' || s[a] > '8') return -1;
        *layer = s[a] - '0';
    }
    for (int p = 0; p < FEA_NMP; p++)
        if (strlen(props[p].name) == a && !strncmp(props[p].name, s, a)) return p;
    return -1;
}

/* The material spec of a group, made on its first key. NULL (reported) past six groups. */
static fea_matspec *group_spec(fea_model *fm, const char *group, const ms_kv *kv, ms_diag *dg)
{
    int g = 0;
    while (g < fm->ngmat && strcmp(fm->gmat[g].group, group)) g++;
    if (g == fm->ngmat) {
        if (g == 6) { ms_error(dg, &kv->loc, "at most 6 groups with their own material"); return NULL; }
        fm->gmat[g].group = ms_xstrdup(group);
        fm->gmat[g].reg = 2 + g;
        fm->gmat[g].loc = kv->loc;
        memset(&fm->spec[2 + g], 0, sizeof fm->spec[2 + g]);
        fm->spec[2 + g].loc = kv->loc;
        fm->ngmat++;
    }
    return &fm->spec[2 + g];
}

static int number(const ms_kv *kv, const char *model, const propdef *p, ms_diag *dg)
{
    const char *text = strcmp(kv->text, "{...}") ? kv->text : NULL;
    if (text && ms_si_text(dg, &kv->vloc, kv->key, text, p->unit) < 0) { fea_kv_via_note(dg, kv); return -1; }
    if (!kv->isnum || !isfinite(kv->num)) {
        ms_error(dg, &kv->vloc, "'%s' (%s) needs a number, found '%s'", kv->key, p->help, kv->text);
        return -1;
    }
    fea_kv_plausible(dg, kv, kv->key, model, p->unit, p->lo, p->hi, p->typ);
    return 0;
}

int fea_material_key(fea_model *fm, const ms_kv *kv, ms_diag *dg)
{
    const char *k = kv->key, *dot = strchr(k, '.'), *model = fm->card.name;
    size_t n = dot ? (size_t)(dot - k) : strlen(k);
    /* the viscoelastic law: the film's */
    for (int i = 0; i <= V_FREF; i++) {
        const char *vk = i == V_TABLE ? "etable" : i == V_FREF ? "fref" : vprops[i].name;
        if (strlen(vk) != n || strncmp(vk, k, n)) continue;
        if (dot) {
            ms_error(dg, &kv->loc, "'%s': the viscoelastic law is the film's (%s=), not a group's", k, vk);
            return -1;
        }
        fea_visco *v = &fm->visco;
        if (!v->given) v->loc = kv->loc;
        v->given |= 1u << i;
        if (i == V_TABLE) {
            ms_free(v->file);
            v->file = ms_path_beside(fm->card.loc.file ? fm->card.loc.file->path : NULL, kv->text);
            return 0;
        }
        propdef fr = fref;
        fr.help = "the modes' frequency";
        const propdef *p = i == V_FREF ? &fr : &vprops[i];
        if (number(kv, model, p, dg)) return -1;
        double x = kv->num;
        if ((i == V_ALPHA && !(x > 0 && x <= 1)) || (i != V_ALPHA && !(x > 0))) {
            ms_error(dg, &kv->vloc, "'%s' (%s) must be %s (got %g)", k, p->help, i == V_ALPHA ? "in (0, 1]" : "positive", x);
            return -1;
        }
        if (i == V_E0) v->e0 = x; else if (i == V_EINF) v->einf = x; else if (i == V_TAU) v->tau = x;
        else if (i == V_ALPHA) v->alpha = x; else v->fref = x;
        return 0;
    }
    if (n == 4 && !strncmp(k, "axes", 4)) {
        fea_matspec *sp = dot ? group_spec(fm, dot + 1, kv, dg) : &fm->spec[0];
        if (!sp) return -1;
        if (kv->isnum || (strcasecmp(kv->text, "x") && strcasecmp(kv->text, "radial"))) {
            ms_error(dg, &kv->vloc, "'%s' takes x (the global x axis) or radial, found '%s'", k, kv->text);
            return -1;
        }
        sp->axes = strcasecmp(kv->text, "x") ? FEA_AXES_RADIAL : FEA_AXES_X;
        sp->axes_given = 1;
        return 0;
    }
    int layer, p = parse_prop(k, n, &layer);
    if (p < 0) return 1;   /* not a material key */
    if (dot && !dot[1]) return 1;
    fea_matspec *sp = dot ? group_spec(fm, dot + 1, kv, dg) : &fm->spec[0];
    if (!sp) return -1;
    propdef pd = props[p];
    if (layer && p == FEA_MP_T) pd.lo = 1e-07;
    else if (!layer && p == FEA_MP_T) pd.lo = 1e-06;
    if (!layer && !dot) pd.help = film_help[p];
    if (number(kv, model, &pd, dg)) return -1;
    double x = kv->num;
    if (p == FEA_MP_NU ? !(x > -1 && x < 1e3) : p != FEA_MP_THETA && !(x > 0)) {
        ms_error(dg, &kv->vloc, "'%s' (%s) must be %s (got %g)", k, pd.help, p == FEA_MP_NU ? "above -1" : "positive", x);
        return -1;
    }
    if (!sp->loc.file && !sp->loc.line) sp->loc = kv->loc;   /* its first key: where its messages point */
    if (layer) { sp->lgiven[layer - 1] |= 1u << p; sp->lv[layer - 1][p] = x; }
    else { sp->given |= 1u << p; sp->v[p] = x; }
    return 0;
}

/* The plies of a spec's laminate onto m; errors for missing or conflicting
 * keys. */
static int laminate(const fea_matspec *sp, const char *what, const char *model, fea_material *m, ms_diag *dg)
{
    int nl = 0;
    for (int k = 0; k < FEA_MAX_LAYERS; k++) if (sp->lgiven[k]) nl = k + 1;
    int nerr = 0;
    unsigned sheetkeys = (1u << FEA_MP_T) | (1u << FEA_MP_E) | (1u << FEA_MP_NU) | (1u << FEA_MP_RHO) |
                         (1u << FEA_MP_EY) | (1u << FEA_MP_GXY) | (1u << FEA_MP_THETA);
    if (sp->given & sheetkeys) {
        ms_error(dg, &sp->loc, "model '%s': %s is given as a laminate (t1=, e1=, ...) and as a sheet (t=, e=, ...): "
                 "one or the other", model, what);
        return 1;
    }
    m->nlayer = nl;
    m->ortho = 0;
    for (int k = 0; k < nl; k++) {
        unsigned g = sp->lgiven[k];
        const double *v = sp->lv[k];
        char miss[64] = "";
        static const int need[3] = {FEA_MP_T, FEA_MP_E, FEA_MP_RHO};
        for (int q = 0; q < 3; q++)
            if (!(g & (1u << need[q]))) {
                size_t l = strlen(miss);
                snprintf(miss + l, sizeof miss - l, "%s%s%d=", l ? ", " : "", props[need[q]].name, k + 1);
            }
        if (miss[0]) {
            ms_error(dg, &sp->loc, "model '%s': layer %d of %s needs %s (each layer its thickness, modulus and "
                     "density)", model, k + 1, what, miss);
            nerr++;
            continue;
        }
        fea_layer *L = &m->layer[k];
        L->t = v[FEA_MP_T];
        L->e1 = v[FEA_MP_E];
        L->rho = v[FEA_MP_RHO];
        L->nu12 = g & (1u << FEA_MP_NU) ? v[FEA_MP_NU] : 0.3;
        L->e2 = g & (1u << FEA_MP_EY) ? v[FEA_MP_EY] : L->e1;
        L->g12 = g & (1u << FEA_MP_GXY) ? v[FEA_MP_GXY] : L->e1 / (2 * (1 + L->nu12));
        L->theta = g & (1u << FEA_MP_THETA) ? v[FEA_MP_THETA] : 0;
        if (!(1 - L->nu12 * L->nu12 * L->e2 / L->e1 > 0) || (L->e1 == L->e2 && !(L->nu12 < 0.5))) {
            ms_error(dg, &sp->loc, "model '%s': layer %d of %s: nu%d=%g is not a stable Poisson's ratio for e%d=%g, "
                     "ey%d=%g (nu^2 ey/e < 1; below 0.5 for an isotropic layer)", model, k + 1, what, k + 1, L->nu12,
                     k + 1, L->e1, k + 1, L->e2);
            nerr++;
        }
    }
    return nerr;
}

/* A sheet's keys onto m (whose other properties stay). */
static int sheet(const fea_matspec *sp, const char *what, const char *model, fea_material *m, ms_diag *dg)
{
    const double *v = sp->v;
    unsigned g = sp->given;
    if (g & (1u << FEA_MP_T)) m->t = v[FEA_MP_T];
    if (g & (1u << FEA_MP_E)) m->E = v[FEA_MP_E];
    if (g & (1u << FEA_MP_NU)) m->nu = v[FEA_MP_NU];
    if (g & (1u << FEA_MP_RHO)) m->rho = v[FEA_MP_RHO];
    if (g & ((1u << FEA_MP_EY) | (1u << FEA_MP_GXY))) {
        m->ortho = 1;
        m->ey = g & (1u << FEA_MP_EY) ? v[FEA_MP_EY] : m->E;
        m->gxy = g & (1u << FEA_MP_GXY) ? v[FEA_MP_GXY] : m->E / (2 * (1 + m->nu));
    }
    if (g & (1u << FEA_MP_THETA)) m->theta = v[FEA_MP_THETA];
    if (m->ortho ? !(1 - m->nu * m->nu * m->ey / m->E > 0) : !(m->nu < 0.5)) {
        ms_error(dg, &sp->loc, "model '%s': %s: nu=%g is not a stable Poisson's ratio%s", model, what, m->nu,
                 m->ortho ? " for its e and ey (nu^2 ey/e < 1)" : " (below 0.5)");
        return 1;
    }
    return 0;
}

static int any_layer(const fea_matspec *sp)
{
    for (int k = 0; k < FEA_MAX_LAYERS; k++) if (sp->lgiven[k]) return 1;
    return 0;
}

/* The viscoelastic law: its kind, its table, its reference modulus. */
static int visco_finish(fea_model *fm, ms_diag *dg)
{
    fea_visco *v = &fm->visco;
    const char *model = fm->card.name;
    unsigned zk = (1u << V_E0) | (1u << V_EINF) | (1u << V_TAU) | (1u << V_ALPHA);
    if (!(v->given & ~(1u << V_FREF))) {
        if (v->given) { ms_error(dg, &v->loc, "model '%s': fref= without a viscoelastic law (e0=, einf=, tau= or etable=)", model); return 1; }
        return 0;
    }
    if (!(v->given & (1u << V_FREF))) v->fref = 1000;
    if ((v->given & (1u << V_TABLE)) && (v->given & zk)) {
        ms_error(dg, &v->loc, "model '%s': a viscoelastic film by its table (etable=) or by the Zener model (e0= einf= "
                 "tau= order=), not both", model);
        return 1;
    }
    if (v->given & (1u << V_TABLE)) {
        v->kind = FEA_VISCO_TABLE;
        if (ms_curve_read(&v->tab, v->file, NULL, NULL, dg, &v->loc)) return 1;
        if (!v->tab.phase) {
            ms_error(dg, &v->loc, "model '%s': etable=%s needs three columns: frequency (Hz), storage modulus E' (Pa) "
                     "and loss factor eta", model, v->file);
            return 1;
        }
        for (int i = 0; i < v->tab.n; i++)
            if (!(v->tab.mag[i] > 0) || !(v->tab.phase[i] >= 0)) {
                ms_error(dg, &v->loc, "model '%s': etable=%s at %g Hz: E' must be positive and eta not negative", model,
                         v->file, v->tab.f[i]);
                return 1;
            }
        double flo, fhi;
        fea_visco_range(v, &flo, &fhi);
        if (v->fref < flo || v->fref > fhi) {
            if (v->given & (1u << V_FREF)) {
                ms_error(dg, &v->loc, "model '%s': fref=%g Hz lies outside etable's %g to %g Hz", model, v->fref, flo, fhi);
                return 1;
            }
            v->fref = sqrt(flo * fhi);
        }
    } else {
        v->kind = FEA_VISCO_ZENER;
        char miss[64] = "";
        static const int need[3] = {V_E0, V_EINF, V_TAU};
        for (int q = 0; q < 3; q++)
            if (!(v->given & (1u << need[q]))) {
                size_t l = strlen(miss);
                snprintf(miss + l, sizeof miss - l, "%s%s=", l ? ", " : "", vprops[need[q]].name);
            }
        if (miss[0]) {
            ms_error(dg, &v->loc, "model '%s': the fractional Zener film needs %s (e0, einf, tau; order 1 if left out)",
                     model, miss);
            return 1;
        }
        if (!(v->given & (1u << V_ALPHA))) v->alpha = 1;
        if (!(v->einf >= v->e0)) {
            ms_error(dg, &v->loc, "model '%s': einf=%g must not be below e0=%g (the modulus rises with frequency)", model,
                     v->einf, v->e0);
            return 1;
        }
    }
    v->eref = creal(fea_visco_modulus(v, v->fref));
    return 0;
}

int fea_material_finish(fea_model *fm, ms_diag *dg)
{
    const char *model = fm->card.name;
    int nerr = visco_finish(fm, dg);
    fea_matspec *sp = &fm->spec[0];
    fea_material *film = &fm->mat[0];
    if (fm->visco.kind) {
        if ((sp->given & (1u << FEA_MP_E)) || (sp->given & ((1u << FEA_MP_EY) | (1u << FEA_MP_GXY))) || any_layer(sp)) {
            ms_error(dg, &fm->visco.loc, "model '%s': a viscoelastic film (its law gives E*(f)) takes no e=, ey=, gxy= or "
                     "layers", model);
            nerr++;
        }
        film->E = fm->visco.eref;
        film->visco = 1;
    }
    if (any_layer(sp)) nerr += laminate(sp, "the film", model, film, dg);
    else nerr += sheet(sp, "the film", model, film, dg);
    if (sp->axes_given) film->axes = sp->axes;
    for (int g = 0; g < fm->ngmat; g++) {
        fea_matspec *gs = &fm->spec[2 + g];
        fea_material *m = &fm->mat[2 + g];
        char what[96];
        snprintf(what, sizeof what, "group '%s'", fm->gmat[g].group);
        *m = *film;   /* the properties a group leaves out are the film's */
        if (any_layer(gs)) { m->visco = 0; nerr += laminate(gs, what, model, m, dg); }
        else if (gs->given) {
            if (film->nlayer) {
                ms_error(dg, &gs->loc, "model '%s': %s changes a sheet's property of a laminate film: give its own "
                         "layers (t1.%s=, ...)", model, what, fm->gmat[g].group);
                nerr++;
                continue;
            }
            if (gs->given & (1u << FEA_MP_E)) m->visco = 0;   /* a modulus of its own: elastic */
            nerr += sheet(gs, what, model, m, dg);
        }
        if (gs->axes_given) m->axes = gs->axes;
    }
    return nerr;
}

void fea_material_free(fea_model *fm)
{
    ms_curve_free(&fm->visco.tab);
    ms_free(fm->visco.file);
}
