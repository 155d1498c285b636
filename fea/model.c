#include "model.h"
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <dlfcn.h>
#include "check.h"
#include "gmsh.h"
#include "picture.h"
#include "ports.h"
#include "../util/diskcache.h"
#include "../util/hash.h"
#include "../util/path.h"
#include "../util/xalloc.h"
#include "../util/sivalue.h"
#include "../util/units.h"
#include "../util/strdist.h"

/* ---- configuration ------------------------------------------------------ */

/* lo: values must be above it; unit and the plausible range of |value|
 * (plo, phi; both 0: none) for the checks of util/sivalue.h */
typedef struct keydef {
    const char *key; int kind; size_t off; double lo; const char *help; const char *unit; double plo, phi;
    double typ;   /* a typical value, for the suggestion of a slipped suffix (0: none) */
} keydef;
enum { K_REAL, K_INT, K_WORD };
#define OFF(f) offsetof(fea_model, f)
static const keydef keys[] = {
    {"r", K_REAL, OFF(g.R), 0, "outer radius (microspeaker)", "m", 0.001, 0.5},
    {"t", K_REAL, OFF(mat[0].t), 0, "diaphragm thickness", "m", 1e-06, 0.005},
    {"hdome", K_REAL, OFF(g.H), -1, "inner dome height H", "m", 1e-06, 0.05},
    {"hroll", K_REAL, OFF(g.h), -1e9, "outer arc (roll) height h", "m", 1e-06, 0.05},
    {"d", K_REAL, OFF(g.d), 0, "roll width d", "m", 0.0001, 0.2},
    {"rc", K_REAL, OFF(g.rc), 0, "voice-coil radius (default r - d)", "m", 0.0001, 0.5},
    {"hvc", K_REAL, OFF(g.hvc), 0, "voice-coil height", "m", 1e-05, 0.05},
    {"ncorr", K_INT, OFF(g.ncorr), -1, "radial corrugations in the roll", ""},
    {"corrdepth", K_REAL, OFF(g.corr_depth), -1e9, "corrugation depth", "m", 1e-06, 0.02},
    {"nsec", K_INT, OFF(g.nc), 0, "mesh: core cells per side (4 nsec sectors)", ""},
    {"ndome", K_INT, OFF(g.ndome), 0, "mesh: radial divisions of the dome ring", ""},
    {"nroll", K_INT, OFF(g.nroll), 0, "mesh: divisions across the roll", ""},
    {"ncoil", K_INT, OFF(g.ncoil), 0, "mesh: divisions along the coil", ""},
    {"ncirc", K_INT, OFF(g.ncirc), 0, "mesh: points around the roll and the coil (4 nsec times a power of 2)", ""},
    {"a", K_REAL, OFF(a), 0, "disc radius", "m", 0.001, 1},
    {"nr", K_INT, OFF(nr), 0, "disc: radial divisions", ""},
    {"nc", K_INT, OFF(nc), 0, "disc: core cells per side", ""},
    {"ring", K_REAL, OFF(ring), 0, "disc: radius of an edge group 'ring' (a voice-coil drive)", "m", 0.001, 1},
    {"lx", K_REAL, OFF(lx), 0, "rectangle side x (rect), rim's length (rectspeaker, racetrack)", "m", 0.001, 2},
    {"ly", K_REAL, OFF(ly), 0, "rectangle side y (rect), rim's width (rectspeaker, racetrack)", "m", 0.001, 2},
    {"rcorner", K_REAL, OFF(rcorner), 0, "rectspeaker: the rim's corner radius (above d; racetrack: ly/2)", "m", 0.0001, 1},
    {"nx", K_INT, OFF(nx), 0, "rectangle: divisions along x", ""},
    {"ny", K_INT, OFF(ny), 0, "rectangle: divisions along y", ""},
    {"e", K_REAL, OFF(mat[0].E), 0, "Young's modulus of the diaphragm", "Pa", 100000, 1e+12, 3e9},
    {"nu", K_REAL, OFF(mat[0].nu), -1, "Poisson's ratio of the diaphragm", ""},
    {"rho", K_REAL, OFF(mat[0].rho), 0, "density of the diaphragm", "kg/m^3", 10, 30000, 1300},
    {"ecoil", K_REAL, OFF(mat[1].E), 0, "Young's modulus of the coil", "Pa", 100000, 1e+12, 40e9},
    {"nucoil", K_REAL, OFF(mat[1].nu), -1, "Poisson's ratio of the coil", ""},
    {"rhocoil", K_REAL, OFF(mat[1].rho), 0, "density of the coil", "kg/m^3", 10, 30000, 6000},
    {"tcoil", K_REAL, OFF(mat[1].t), 0, "wall thickness of the coil", "m", 1e-06, 0.01},
    {"force", K_REAL, OFF(force), 0, "drive force, N", "N", 1e-06, 10000},
    {"driveasym", K_REAL, OFF(asym), -1e-300, "the drive's share round the coil times 1 + driveasym cos(phi - driveangle)",
     "", 0.001, 1},
    {"driveangle", K_REAL, OFF(asym_angle), -1e9, "the direction of the drive's largest share, degrees from x", "deg", 0, 360},
    {"zeta", K_REAL, OFF(damp.zeta[0]), -1e-300, "modal damping ratio (first band)", "", 1e-05, 1},
    {"zeta2", K_REAL, OFF(damp.zeta[1]), -1e-300, "modal damping ratio above fband", "", 1e-05, 1},
    {"fband", K_REAL, OFF(damp.fedge[0]), 0, "edge between the two damping bands, Hz", "Hz", 1, 1e+06},
    {"eta", K_REAL, OFF(damp.eta), -1e-300, "hysteretic loss factor", "", 1e-05, 2},
    {"alpha", K_REAL, OFF(damp.alpha), -1e-300, "Rayleigh mass coefficient", ""},
    {"beta", K_REAL, OFF(damp.beta), -1e-300, "Rayleigh stiffness coefficient", ""},
    {"nmodes", K_INT, OFF(nmodes), 0, "modal: number of modes (default: up to modesfactor x ftop)", ""},
    {"modesfactor", K_REAL, OFF(modes_factor), 1, "modal: modes up to this multiple of ftop (2)", ""},
    {"ftop", K_REAL, OFF(ftop), 0, "modal: the basis covers modesfactor x ftop whatever the sweep below it (20 kHz)",
     "Hz", 10, 1e6},
    {"scale", K_REAL, OFF(scale), 0, "mesh=: the length of one of the file's units (1m: millimetres; default 1)", "m",
     1e-06, 1000},
    {NULL, 0, 0, 0, NULL},
};

/* The keys that take a word (or a file's name). */
static const char *const word_keys[] = {"geometry", "mesh", "fix", "drive", "radiate", "damping", "method", "port",
                                        "axes", "etable", "support"};

int fea_model_keydef(int i, const char **key, const char **unit, double *plo, double *phi, const char **help)
{
    int nk = (int)(sizeof keys / sizeof keys[0]) - 1;
    if (i >= nk) return fea_material_keydef(i - nk, key, unit, plo, phi, help);
    if (i < 0) return 0;
    *key = keys[i].key, *unit = keys[i].unit, *plo = keys[i].plo, *phi = keys[i].phi, *help = keys[i].help;
    return 1;
}

/* A copy of n bytes of s as a string (group names: as long as the card writes them). */
static char *dupn(const char *s, size_t n)
{
    char *p = ms_xmalloc(n + 1);
    memcpy(p, s, n);
    p[n] = 0;
    return p;
}

static const keydef *key_of(const char *k)
{
    for (const keydef *q = keys; q->key; q++) if (!strcmp(q->key, k)) return q;
    return NULL;
}

void fea_kv_plausible(ms_diag *d, const ms_kv *kv, const char *k, const char *model, const char *unit, double lo,
                      double hi, double typ)
{
    if (!ms_si_implausible(kv->num, lo, hi)) return;
    char owner[96];
    snprintf(owner, sizeof owner, "model '%s'", model);
    /* the text as written, where this variant's value is what it reads as (not a -D or a step) */
    const char *text = strcmp(kv->text, "{...}") ? kv->text : NULL, *trap;
    double tv;
    if (text && !(ms_parse_number(text, &tv, &trap) == 1 && tv == kv->num)) text = NULL;
    ms_si_plausible_typ(d, &kv->vloc, k, owner, text, text ? kv->via : NULL, kv->num, unit, lo, hi, typ);
}

void fea_kv_via_note(ms_diag *d, const ms_kv *kv)
{
    if (kv->via) ms_note(d, &kv->vloc, "'%s' is the value of parameter '%s'", kv->text, kv->via);
}

static void defaults(fea_model *fm)
{
    memset(fm, 0, sizeof *fm);
    fm->geometry = FEA_GEO_MICRO;
    /* thesis Table 3 (h_vc: see docs/fea-validation.md) */
    /* the mesh: at least 3 elements a bending wavelength of the film at 20 kHz (fea_check_resolution) */
    fm->g = (fea_microspeaker){7.8e-3, 29e-6, 0.5e-3, 0.4e-3, 3e-3, 0, 1.0e-3, 0, 0, 12, 6, 8, 4, 96};
    /* film: polyetherimide (PEI); coil: copper winding with bobbin and adhesive, smeared */
    fm->mat[0] = (fea_material){3.35e9, 0.36, 1270, 29e-6};
    fm->mat[1] = (fea_material){40e9, 0.3, 6000, 0.15e-3};
    fm->force = 0.13;
    fm->damp.kind = FEA_DAMP_BAND;
    fm->damp.nband = 2;
    fm->damp.fedge[0] = 4000;
    fm->damp.zeta[0] = 0.16;
    fm->damp.zeta[1] = 0.07;
    fm->method = FEA_MODAL;
    fm->modes_factor = 2;     /* exactly the modes below 2 ftop (40 kHz) and the static residual: within 0.1 % of the direct method to 20 kHz */
    fm->ftop = 20e3;          /* the audio band: a frequency's Z is then the same in any sweep within it */
    fm->nc = 16; fm->nr = 12; fm->nx = 16; fm->ny = 16;
}

static int card_has(const fea_card *card, const char *key)
{
    for (int i = 0; i < card->n; i++)
        if (!strcmp(card->kv[i].key, key)) return 1;
    return 0;
}

static int parse_dofs(const char *s, unsigned *dofs)
{
    *dofs = 0;
    if (!*s) return -1;
    for (; *s; s++) {
        if (*s < '1' || *s > '6') return -1;
        *dofs |= 1u << (*s - '1');
    }
    return 0;
}

/* A rectangular or racetrack speaker's dimensions: the rim's corner
 * radius above the surround's width, the coil line inside the rim, points
 * round enough for its four sides. */
static int rectspeaker_check(fea_model *fm, ms_diag *d)
{
    const char *name = fm->card.name;
    if (!(fm->lx > 0 && fm->ly > 0)) {
        ms_error(d, &fm->card.loc, "model '%s': geometry=%s needs lx= and ly= (the rim's length and width)", name,
                 fm->geometry == FEA_GEO_RACETRACK ? "racetrack" : "rectspeaker");
        return 1;
    }
    if (fm->geometry == FEA_GEO_RACETRACK) {
        if (card_has(&fm->card, "rcorner")) {
            ms_error(d, &fm->card.loc, "model '%s': a racetrack's ends are half circles (rcorner = ly/2): rcorner= is "
                     "geometry=rectspeaker's", name);
            return 1;
        }
        fm->rcorner = 0.5 * fmin(fm->lx, fm->ly);
    } else if (!card_has(&fm->card, "rcorner")) fm->rcorner = fmin(1.5 * fm->g.d, 0.5 * fmin(fm->lx, fm->ly));
    if (!(fm->rcorner > fm->g.d) || fm->rcorner > 0.5 * fmin(fm->lx, fm->ly) * (1 + 1e-12)) {
        ms_error(d, &fm->card.loc, "model '%s': the rim's corner radius %g m must lie above the surround's width d=%g m "
                 "(the coil line's corners are rounded to rcorner - d) and at most half the rim's width", name,
                 fm->rcorner, fm->g.d);
        return 1;
    }
    if (fm->g.ncirc < 8 || fm->g.ncirc % 2) {
        ms_error(d, &fm->card.loc, "model '%s': ncirc=%d: a rectangular speaker needs an even count of points round, "
                 "8 or more", name, fm->g.ncirc);
        return 1;
    }
    return 0;
}

int fea_model_configure(fea_model *fm, const fea_card *cd, ms_diag *d)
{
    defaults(fm);
    fm->card = *cd;
    ms_kv *own = ms_xmalloc(sizeof *own * (size_t)(cd->n ? cd->n : 1));
    memcpy(own, cd->kv, sizeof *own * (size_t)cd->n);
    fm->card.kv = own;
    const fea_card *card = &fm->card;
    int nerr = 0, have_fix = 0, have_damp = 0, have_support = 0;
    ms_loc none_loc = {0}, support_loc = {0};
    for (int i = 0; i < card->n; i++) {
        const ms_kv *kv = &card->kv[i];
        const char *k = kv->key;
        if (!strcmp(k, "geometry") || !strcmp(k, "mesh") || !strcmp(k, "fix") || !strcmp(k, "drive") ||
            !strcmp(k, "radiate") || !strcmp(k, "damping") || !strcmp(k, "method") || !strcmp(k, "port") ||
            !strcmp(k, "support")) {
            if (kv->isnum && strcmp(k, "mesh")) {
                ms_error(d, &kv->vloc, "'%s' takes a word, not a number", k);
                nerr++;
                continue;
            }
            const char *v = kv->text;
            if (!strcmp(k, "geometry")) {
                if (!strcasecmp(v, "microspeaker")) fm->geometry = FEA_GEO_MICRO;
                else if (!strcasecmp(v, "disc")) fm->geometry = FEA_GEO_DISC;
                else if (!strcasecmp(v, "rect")) fm->geometry = FEA_GEO_RECT;
                else if (!strcasecmp(v, "rectspeaker")) fm->geometry = FEA_GEO_RECTSPK;
                else if (!strcasecmp(v, "racetrack")) fm->geometry = FEA_GEO_RACETRACK;
                else { ms_error(d, &kv->vloc, "unknown geometry '%s' (microspeaker, rectspeaker, racetrack, disc, rect; or mesh=FILE)", v); nerr++; }
            } else if (!strcmp(k, "mesh")) {
                fm->meshfile = ms_path_beside(card->loc.file ? card->loc.file->path : NULL, v);
                fm->geometry = FEA_GEO_MESH;
            } else if (!strcmp(k, "fix")) {
                if (!strcasecmp(v, "none")) {   /* a free body, meant so */
                    have_fix = 1;
                    fm->fix_none = 1;
                    none_loc = kv->vloc;
                    continue;
                }
                const char *colon = strrchr(v, ':');
                unsigned dofs;
                if (!colon || colon == v || parse_dofs(colon + 1, &dofs)) {
                    ms_error(d, &kv->vloc, "fix=GROUP:DOFS with DOFS digits 1-6 (as fix=rim:123456), or fix=none, found '%s'", v);
                    nerr++;
                    continue;
                }
                if (fm->nfix == 16) { ms_error(d, &kv->loc, "at most 16 fix= entries"); nerr++; continue; }
                fea_fixspec *fx = &fm->fix[fm->nfix++];
                fx->group = dupn(v, (size_t)(colon - v));
                fx->dofs = dofs;
                fx->loc = kv->vloc;
                have_fix = 1;
            } else if (!strcmp(k, "drive")) { ms_free(fm->drive); fm->drive = ms_xstrdup(v); }
            else if (!strcmp(k, "radiate")) { ms_free(fm->radiate); fm->radiate = ms_xstrdup(v); }
            else if (!strcmp(k, "damping")) {
                have_damp = 1;
                if (!strcasecmp(v, "band")) fm->damp.kind = FEA_DAMP_BAND;
                else if (!strcasecmp(v, "structural")) fm->damp.kind = FEA_DAMP_STRUCT;
                else if (!strcasecmp(v, "hysteretic")) fm->damp.kind = FEA_DAMP_HYST;
                else if (!strcasecmp(v, "rayleigh")) fm->damp.kind = FEA_DAMP_RAYLEIGH;
                else { ms_error(d, &kv->vloc, "unknown damping '%s' (band, structural, hysteretic, rayleigh)", v); nerr++; }
            } else if (!strcmp(k, "method")) {
                fm->method_given = 1;
                if (!strcasecmp(v, "modal")) fm->method = FEA_MODAL;
                else if (!strcasecmp(v, "direct")) fm->method = FEA_DIRECT;
                else { ms_error(d, &kv->vloc, "unknown method '%s' (modal, direct)", v); nerr++; }
            } else if (!strcmp(k, "support")) {
                have_support = 1;
                support_loc = kv->vloc;
                if (!strcasecmp(v, "guided")) fm->support = FEA_SUPPORT_GUIDED;
                else if (!strcasecmp(v, "gap")) fm->support = FEA_SUPPORT_GAP;
                else if (!strcasecmp(v, "free")) fm->support = FEA_SUPPORT_FREE;
                else { ms_error(d, &kv->vloc, "unknown support '%s' (guided, gap, free)", v); nerr++; }
            } else {
                if (!strcasecmp(v, "mean")) fm->port_coil = 0;
                else if (!strcasecmp(v, "coil")) fm->port_coil = 1;
                else { ms_error(d, &kv->vloc, "unknown port '%s' (mean, coil)", v); nerr++; }
            }
            continue;
        }
        /* materials: the film, its layers, its law, any group's (fea/material.c) */
        int mr = fea_material_key(fm, kv, d);
        if (mr <= 0) {
            if (mr < 0) nerr++;
            continue;
        }
        const keydef *kd = key_of(k);
        if (!kd) {
            const char *names[160], *kk, *ku, *kh;
            double klo, khi;
            int nn = 0;
            for (int q = 0; nn < 140 && fea_model_keydef(q, &kk, &ku, &klo, &khi, &kh); q++)
                if (kk[strlen(kk) - 1] != 'K') names[nn++] = kk;   /* tK, eK, ...: patterns */
            for (size_t q = 0; q < sizeof word_keys / sizeof word_keys[0]; q++) names[nn++] = word_keys[q];
            const char *near = strchr(k, '.') ? NULL : ms_nearest(k, names, nn);
            if (near) ms_error(d, &kv->loc, "unknown parameter '%s' for shell63 model '%s': did you mean '%s'?", k, card->name, near);
            else if (strchr(k, '.'))
                ms_error(d, &kv->loc, "unknown parameter '%s' for shell63 model '%s' (a group's material: KEY.GROUP "
                         "with KEY one of t e nu rho ey gxy theta axes, or a layer's tK eK nuK rhoK eyK gxyK thetaK)",
                         k, card->name);
            else ms_error(d, &kv->loc, "unknown parameter '%s' for shell63 model '%s'", k, card->name);
            nerr++;
            continue;
        }
        const char *text = strcmp(kv->text, "{...}") ? kv->text : NULL;
        if (text && ms_si_text(d, &kv->vloc, k, text, kd->unit) < 0) { fea_kv_via_note(d, kv); nerr++; continue; }
        if (!kv->isnum) { ms_error(d, &kv->vloc, "'%s' (%s) needs a number, found '%s'", k, kd->help, kv->text); nerr++; continue; }
        double v = kv->num;
        fea_kv_plausible(d, kv, k, card->name, kd->unit, kd->plo, kd->phi, kd->typ);
        if (!(v > kd->lo) || !isfinite(v)) {
            char must[48];
            if (kd->lo == 0) snprintf(must, sizeof must, "positive");
            else if (kd->lo == -1e-300) snprintf(must, sizeof must, "0 or more");
            else snprintf(must, sizeof must, "larger than %g", kd->lo);
            ms_error(d, &kv->vloc, "'%s' (%s) must be %s (got %g)", k, kd->help, must, v);
            nerr++;
            continue;
        }
        if (!strcmp(k, "nucoil") && v >= 0.5) { ms_error(d, &kv->vloc, "'%s' must be below 0.5 (got %g)", k, v); nerr++; continue; }
        if (kd->kind == K_INT) {
            if (v != floor(v) || v > 1e6) { ms_error(d, &kv->vloc, "'%s' must be an integer (got %g)", k, v); nerr++; continue; }
            *(int *)((char *)fm + kd->off) = (int)v;
        } else *(double *)((char *)fm + kd->off) = v;
        if (!strcmp(k, "scale")) fm->scale_given = 1;
        if (!strcmp(k, "eta") && !have_damp) fm->damp.kind = FEA_DAMP_HYST;
        if ((!strcmp(k, "alpha") || !strcmp(k, "beta")) && !have_damp) fm->damp.kind = FEA_DAMP_RAYLEIGH;
        if (!strcmp(k, "zeta") && !card_has(card, "zeta2")) fm->damp.zeta[1] = v;
    }
    /* The PEI film, its coil and its damping are the microspeaker's defaults
     * only: another geometry states its material (nu defaults to 0.3) and,
     * for an impedance, its damping. */
    int speaker = fm->geometry == FEA_GEO_MICRO || fm->geometry == FEA_GEO_RECTSPK || fm->geometry == FEA_GEO_RACETRACK;
    if (!speaker) {
        static const char *const need[] = {"e", "rho", "t"};
        static const char *const what[] = {"Young's modulus, Pa", "density, kg/m^3", "thickness, m"};
        char missing[160] = "";
        int layered = 0, visco = fm->visco.given & 0x17;   /* a laminate's layers, a law's modulus */
        for (int k = 0; k < FEA_MAX_LAYERS; k++) layered |= fm->spec[0].lgiven[k] != 0;
        for (int q = 0; q < 3; q++) {
            int given = card_has(card, need[q]) || layered || (q == 0 && visco);
            size_t nk = strlen(need[q]);
            for (int i = 0; i < card->n && !given; i++)
                given = !strncmp(card->kv[i].key, need[q], nk) && card->kv[i].key[nk] == '.';
            if (!given) {
                size_t l = strlen(missing);
                snprintf(missing + l, sizeof missing - l, "%s%s= (%s)", l ? ", " : "", need[q], what[q]);
            }
        }
        if (missing[0]) {
            ms_error(d, &card->loc, "model '%s': a %s has no default material: give %s (the PEI film is the default "
                     "of the microspeakers only: geometry=microspeaker, rectspeaker, racetrack)", card->name,
                     fm->geometry == FEA_GEO_DISC ? "disc" : fm->geometry == FEA_GEO_RECT ? "rectangle" : "mesh", missing);
            nerr++;
        }
        if (!card_has(card, "nu")) fm->mat[0].nu = 0.3;
        fm->no_damping = !have_damp && !card_has(card, "zeta") && !card_has(card, "zeta2") && !card_has(card, "eta") &&
                         !card_has(card, "alpha") && !card_has(card, "beta") && !(fm->visco.given & 0x17);
    }
    nerr += fea_material_finish(fm, d);
    /* a viscoelastic film brings its own loss: the microspeaker's default
     * damping bands (the film's) stand down unless the card asks for them */
    if (fm->visco.kind && !have_damp && !card_has(card, "zeta") && !card_has(card, "zeta2") && !card_has(card, "eta") &&
        !card_has(card, "alpha") && !card_has(card, "beta")) {
        fm->damp.kind = FEA_DAMP_HYST;
        fm->damp.eta = 0;
    }
    if (fm->fix_none && fm->nfix) {
        ms_error(d, &none_loc, "model '%s': fix=none (a free body) with other fix= constraints", card->name);
        nerr++;
    }
    if (have_support && (!speaker || have_fix)) {
        ms_error(d, &support_loc, "model '%s': support= chooses the coil's default constraints of a microspeaker "
                 "geometry; %s", card->name, speaker ? "with fix= give them all yourself" : "this geometry has no coil");
        nerr++;
    }
    if (!have_fix) {
        fea_fixspec *fx = fm->fix;
        switch (fm->geometry) {
        case FEA_GEO_MICRO:   /* the thesis: rim clamped, the coil's X and Y fixed */
        case FEA_GEO_RECTSPK:
        case FEA_GEO_RACETRACK:
            fx[0].group = ms_xstrdup("rim"); fx[0].dofs = 077;
            fm->nfix = 1;
            if (fm->support != FEA_SUPPORT_FREE) {   /* gap: held sideways at the winding, free to rock */
                fx[1].group = ms_xstrdup(fm->support == FEA_SUPPORT_GAP ? "gap" : "coil");
                fx[1].dofs = 03;
                fm->nfix = 2;
            }
            break;
        case FEA_GEO_DISC:
        case FEA_GEO_RECT:
            fx[0].group = ms_xstrdup("edge"); fx[0].dofs = 077;
            fm->nfix = 1;
            break;
        default: break;
        }
        for (int i = 0; i < fm->nfix; i++) fx[i].loc = card->loc;
    }
    if (!fm->drive) fm->drive = ms_xstrdup(speaker ? "drive" : "all");
    if (!fm->radiate) fm->radiate = ms_xstrdup(speaker ? "diaphragm" : "all");
    if (fm->geometry == FEA_GEO_RECTSPK || fm->geometry == FEA_GEO_RACETRACK) nerr += rectspeaker_check(fm, d);
    if (fm->geometry == FEA_GEO_MICRO && !(fm->g.R > (fm->g.rc > 0 ? fm->g.rc : fm->g.R - fm->g.d))) {
        ms_error(d, &card->loc, "model '%s': the coil radius must be below the outer radius", card->name);
        nerr++;
    }
    if (fm->geometry == FEA_GEO_MICRO && fm->g.rc <= 0 && !(fm->g.d < fm->g.R)) {
        ms_error(d, &card->loc, "model '%s': roll width d=%g must be below the radius r=%g", card->name, fm->g.d, fm->g.R);
        nerr++;
    }
    if (card_has(card, "nsec") && !card_has(card, "ncirc")) fm->g.ncirc = 4 * fm->g.nc;   /* the default 96 is nsec 12's */
    if ((fm->geometry == FEA_GEO_MICRO) && fm->g.ncirc) {
        int n = 4 * fm->g.nc;
        while (n < fm->g.ncirc) n *= 2;
        if (n != fm->g.ncirc) {
            ms_error(d, &card->loc, "model '%s': ncirc=%d must be 4 nsec = %d times a power of 2 (%d, %d, %d, ...)", card->name,
                     fm->g.ncirc, 4 * fm->g.nc, 4 * fm->g.nc, 8 * fm->g.nc, 16 * fm->g.nc);
            nerr++;
        }
    }
    if (fm->geometry == FEA_GEO_DISC && !(fm->a > 0)) { ms_error(d, &card->loc, "model '%s': geometry=disc needs a=", card->name); nerr++; }
    else if (fm->ring > 0 && (fm->geometry != FEA_GEO_DISC || !(fm->ring < fm->a))) {
        if (fm->geometry != FEA_GEO_DISC) ms_error(d, &card->loc, "model '%s': ring= is a group of geometry=disc only", card->name);
        else ms_error(d, &card->loc, "model '%s': ring=%g must be below the disc's radius a=%g", card->name, fm->ring, fm->a);
        nerr++;
    }
    if (fm->geometry == FEA_GEO_RECT && !(fm->lx > 0 && fm->ly > 0)) { ms_error(d, &card->loc, "model '%s': geometry=rect needs lx= and ly=", card->name); nerr++; }
    if (fm->scale_given && fm->geometry != FEA_GEO_MESH) {
        ms_error(d, &card->loc, "model '%s': scale= is the unit of a mesh= file; a built-in geometry's keys are in m",
                 card->name);
        nerr++;
    }
    if (!fm->scale_given) fm->scale = 1;
    return nerr;
}

/* ---- build -------------------------------------------------------------- */

static const fea_set *need_set(fea_model *fm, const char *name, ms_diag *d, const ms_loc *loc, const char *what)
{
    const fea_set *s = fea_mesh_find_set(&fm->mesh, name);
    if (!s) {
        char have[400] = "";
        for (int i = 0; i < fm->mesh.nset; i++) {
            size_t l = strlen(have);
            snprintf(have + l, sizeof have - l, "%s%s", i ? ", " : "", fm->mesh.set[i]->name);
        }
        char unn[300] = "";
        for (int i = 0; i < fm->mesh.nunnamed; i++) {
            static const char *const dim[] = {"point", "curve", "surface", "volume"};
            size_t l = strlen(unn);
            snprintf(unn + l, sizeof unn - l, "%sphysical %s %d", i ? ", " : "; unnamed: ",
                     dim[fm->mesh.unnamed[i].dim & 3], fm->mesh.unnamed[i].tag);
        }
        if (unn[0]) {
            size_t l = strlen(unn);
            snprintf(unn + l, sizeof unn - l, ", which no key can name: name them in Gmsh, as Physical "
                     "Curve(\"%s\") = {...} or Physical Surface(\"%s\") = {...}", name, name);
        }
        ms_error(d, loc, "model '%s': no group '%s' for %s in the mesh (groups: %s%s)", fm->card.name, name, what,
                 have[0] ? have : "none", unn);
    }
    return s;
}

/* A threaded BLAS (OpenBLAS, when it is the system's libblas) sums in an
 * order that depends on its thread count; one BLAS thread keeps the FEA's
 * results identical for any OMP_NUM_THREADS (the frequency points carry
 * the parallelism). */
static void blas_single_thread(void)
{
    void (*set)(int) = (void (*)(int))dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
    if (set) set(1);
}

/* Each group's material onto its elements; two groups that both give one
 * to an element are an error. */
static int group_materials(fea_model *fm, ms_diag *d)
{
    int *owner = ms_xmalloc(sizeof(int) * (size_t)(fm->mesh.ne ? fm->mesh.ne : 1)), rc = 0;
    for (int e = 0; e < fm->mesh.ne; e++) owner[e] = -1;
    for (int g = 0; g < fm->ngmat && !rc; g++) {
        const fea_set *gs = need_set(fm, fm->gmat[g].group, d, &fm->gmat[g].loc, "a material");
        if (!gs) { rc = -1; break; }
        if (gs->kind != FEA_SET_ELEMS) {
            ms_error(d, &fm->gmat[g].loc, "model '%s': group '%s' is not a surface group", fm->card.name, fm->gmat[g].group);
            rc = -1;
            break;
        }
        int shared = 0, other = -1;
        for (int i = 0; i < gs->n; i++) {
            int e = gs->items[i];
            if (owner[e] >= 0 && owner[e] != g) { shared++; other = owner[e]; }
            owner[e] = g;
            fm->mesh.reg[e] = fm->gmat[g].reg;
        }
        if (shared) {
            ms_error(d, &fm->gmat[g].loc, "model '%s': groups '%s' and '%s' share %d elements and each gives them a "
                     "material of its own: one material an element (make the groups apart, or give the shared part "
                     "a group of its own)", fm->card.name, fm->gmat[other].group, fm->gmat[g].group, shared);
            rc = -1;
        }
    }
    ms_free(owner);
    return rc;
}

/* The mesh of the card (built once): scaled, checked (duplicates, span,
 * orientation), each group's material on its elements. */
static int build_mesh(fea_model *fm, ms_diag *d, const ms_loc *loc)
{
    if (fm->mesh_built) return 0;
    char err[512];
    switch (fm->geometry) {
    case FEA_GEO_MICRO: fea_build_microspeaker(&fm->mesh, &fm->g); break;
    case FEA_GEO_DISC: fea_build_disc(&fm->mesh, fm->a, fm->nc, fm->nr, fm->ring); break;
    case FEA_GEO_RECT: fea_build_rect(&fm->mesh, fm->lx, fm->ly, fm->nx, fm->ny); break;
    case FEA_GEO_RECTSPK:
    case FEA_GEO_RACETRACK: {
        fea_rectspeaker rs = {fm->lx, fm->ly, fm->rcorner, fm->g.d, fm->g.H, fm->g.h, fm->g.hvc,
                              fm->g.ncirc, fm->g.ndome, fm->g.nroll, fm->g.ncoil};
        fea_build_rectspeaker(&fm->mesh, &rs);
        break;
    }
    default:
        if (fea_gmsh_read(fm->meshfile, &fm->mesh, err, sizeof err)) {
            ms_error(d, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
    }
    if (fm->mesh.ne == 0) { ms_error(d, loc, "model '%s': the mesh has no shell elements", fm->card.name); return -1; }
    if (fm->geometry == FEA_GEO_MESH) {
        for (int i = 0; i < 3 * fm->mesh.nn; i++) fm->mesh.xyz[i] *= fm->scale;
        if (fm->mesh.nhigh)
            ms_note(d, loc, "model '%s': %d higher-order elements of the mesh are read by their corner nodes (the shell "
                    "is a flat 3- or 4-node facet: a curved mesh's facets follow its corners)", fm->card.name,
                    fm->mesh.nhigh);
    }
    for (int e = 0; e < fm->mesh.ne; e++) {   /* every element a shell before anything is measured on them */
        double x[4][3];
        int nn = fm->mesh.conn[4 * e + 3] < 0 ? 3 : 4;
        for (int k = 0; k < nn; k++) memcpy(x[k], fm->mesh.xyz + 3 * fm->mesh.conn[4 * e + k], sizeof x[k]);
        fea_frame fr;
        int r = fea_shell_frame((const double (*)[3])x, nn, &fr);
        if (r) {
            ms_error(d, loc, "model '%s': element %d is %s", fm->card.name, e + 1,
                     r == -2 ? "inverted or not convex" : "degenerate (zero area or collinear nodes)");
            return -1;
        }
    }
    if (fea_check_duplicates(fm, d, loc) || fea_check_extent(fm, d, loc)) return -1;
    int bad = 0, orient = fea_mesh_check_orientation(&fm->mesh, &bad);
    if (orient) {
        ms_error(d, loc, "model '%s': element %d's normal is flipped against its neighbours (a flipped normal "
                 "reverses its pressure and its share of the mean velocity)", fm->card.name, bad + 1);
        return -1;
    }
    if (group_materials(fm, d)) return -1;
    fm->mesh_built = 1;
    return 0;
}

int fea_model_area(fea_model *fm, ms_diag *d, const ms_loc *loc, double *area)
{
    if (build_mesh(fm, d, loc)) return -1;
    const fea_set *rad = need_set(fm, fm->radiate, d, loc, "radiate=");
    if (!rad) return -1;
    if (rad->kind != FEA_SET_ELEMS) {
        ms_error(d, loc, "model '%s': radiate=%s must be a surface group", fm->card.name, fm->radiate);
        return -1;
    }
    *area = fea_set_area(&fm->mesh, rad);
    return 0;
}

/* CHOLMOD's report of an error: out of memory ends the run as any
 * allocation does, so no constructor of it returns NULL but for bad
 * arguments; other statuses (not positive definite) are read by the caller. */
static void cholmod_failed(int status, const char *file, int line, const char *message)
{
    (void)file, (void)line, (void)message;
    if (status == CHOLMOD_OUT_OF_MEMORY || status == CHOLMOD_TOO_LARGE) ms_oom();
}

/* The mesh's warped elements: said whenever its impedance is used, from the
 * build or from the cache entry, which keeps the count. */
static void warn_warped(const fea_model *fm, int nwarp, ms_diag *d, const ms_loc *loc)
{
    if (nwarp) ms_warning(d, loc, "model '%s': %d elements are warped more than 5 %%", fm->card.name, nwarp);
}

int fea_model_build(fea_model *fm, ms_diag *d, const ms_loc *loc)
{
    if (fm->built) return 0;
    blas_single_thread();
    if (!fm->cm_started) {
        cholmod_start(&fm->cm);
        fm->cm_started = 1;
        /* AMD alone: on shell meshes of this size it orders as well as METIS, far faster */
        fm->cm.nmethods = 1;
        fm->cm.method[0].ordering = CHOLMOD_AMD;
        fm->cm.postorder = 1;
    }
    fm->cm.print = 0;
    fm->cm.error_handler = cholmod_failed;
    if (build_mesh(fm, d, loc)) return -1;
    int bad = 0;
    fea_fix fx[16];
    for (int i = 0; i < fm->nfix; i++) {
        fx[i].set = need_set(fm, fm->fix[i].group, d, &fm->fix[i].loc, "fix=");
        fx[i].dofs = fm->fix[i].dofs;
        if (!fx[i].set) return -1;
    }
    /* modes alone need neither a drive nor a radiating set: a default group
     * the mesh lacks is left out then; a group the card names must exist */
    int skip_drive = fm->modes_only && !card_has(&fm->card, "drive") && !fea_mesh_find_set(&fm->mesh, fm->drive);
    int skip_rad = fm->modes_only && !card_has(&fm->card, "radiate") && !fea_mesh_find_set(&fm->mesh, fm->radiate);
    const fea_set *drive = skip_drive ? NULL : need_set(fm, fm->drive, d, loc, "drive=");
    const fea_set *rad = skip_rad ? NULL : need_set(fm, fm->radiate, d, loc, "radiate=");
    if ((!drive && !skip_drive) || (!rad && !skip_rad)) return -1;
    if (rad && rad->kind != FEA_SET_ELEMS) {
        ms_error(d, loc, "model '%s': radiate=%s must be a surface group", fm->card.name, fm->radiate);
        return -1;
    }
    if (fea_check_drive(fm, drive, rad, d, loc)) return -1;
    fm->nmat = 2 + fm->ngmat;
    int r = fea_assemble(&fm->mesh, fm->mat, fm->nmat, fx, fm->nfix, drive, fm->force, rad, &fm->cm, &fm->sys, &bad);
    if (r) {
        ms_error(d, loc, "model '%s': element %d is %s", fm->card.name, bad + 1,
                 r == -2 ? "inverted or not convex" : "degenerate (zero area or collinear nodes)");
        return -1;
    }
    if (fm->asym != 0) fea_drive_vector(&fm->mesh, drive, fm->force, fm->asym, fm->asym_angle * M_PI / 180, &fm->sys);
    warn_warped(fm, fm->sys.nwarp, d, loc);
    fm->built = 1;
    return 0;
}

#define MAX_MODES 1500   /* the modal basis: beyond it the direct method is the cheaper one */

int fea_model_modes(fea_model *fm, int n, double fmax, ms_diag *d, const ms_loc *loc)
{
    char err[256];
    fea_modes_free(&fm->modes);
    double sigma = -pow(2 * M_PI * 1.0, 2);   /* 1 Hz below zero: safe for rigid-body modes */
    if (fmax > 0 && fm->sys.n <= FEA_DENSE_ALL) {
        /* a small model: all its modes densely, then those below fmax and two
         * more, as the count below would choose them (and whether or not it
         * could: the same basis every time) */
        if (fea_eigen(&fm->sys, fm->sys.n, sigma, &fm->modes, err, sizeof err)) {
            ms_error(d, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
        int k = 0;
        while (k < fm->modes.n && fm->modes.lambda[k] < pow(2 * M_PI * fmax, 2)) k++;
        if (k + 2 < fm->modes.n) fm->modes.n = k + 2;
        fm->modes_fmax = fmax;
        return 0;
    }
    if (fmax > 0) {
        /* exactly the modes below fmax, counted by the inertia of K - (2 pi fmax)^2 M, and two past it; the
         * extrapolation below only where the count fails (fmax on an eigenvalue, to rounding) */
        int below = fea_count_below(&fm->sys, pow(2 * M_PI * fmax, 2));
        if (below == -2) {
            ms_error(d, loc, "model '%s': counting its modes below %.6g Hz (the inertia of MUMPS's LDL' of "
                     "K - w^2 M) failed", fm->card.name, fmax);
            return -1;
        }
        if (below >= 0) n = below + 2;
        if (n > fm->sys.n - 1) n = fm->sys.n - 1;
    }
    for (;;) {
        if (fea_eigen(&fm->sys, n, sigma, &fm->modes, err, sizeof err)) {
            ms_error(d, loc, "model '%s': %s", fm->card.name, err);
            return -1;
        }
        double top = fm->modes.n ? sqrt(fabs(fm->modes.lambda[fm->modes.n - 1])) / (2 * M_PI) : 0;
        if (fmax <= 0 || top >= fmax || n >= fm->sys.n - 1) break;
        if (n >= MAX_MODES) {   /* a sum cut short would be silently wrong near the top of the sweep */
            ms_error(d, loc, "model '%s': %d modes reach %.6g Hz only, below the %.6g Hz the modal sum needs, and more "
                     "than %d modes are not computed: use method=direct, or a coarser mesh", fm->card.name, fm->modes.n,
                     top, fmax, MAX_MODES);
            fea_modes_free(&fm->modes);
            return -1;
        }
        /* size the next (normally last) run from the modes found so far; a
         * curved shell's mode count grows faster than linearly with frequency,
         * so extrapolate quadratically (an overshoot costs less than a rerun) */
        double ratio = fmax / (top > 0 ? top : 1);
        int want = (int)ceil(1.1 * n * ratio * ratio) + 8;
        if (want <= n) want = n + 8;
        n = want > fm->sys.n - 1 ? fm->sys.n - 1 : want;
        if (n > MAX_MODES) n = MAX_MODES;
        fea_modes_free(&fm->modes);
    }
    fm->modes_fmax = fmax;
    return 0;
}

/* ---- impedance and cache ------------------------------------------------ */

/* Values, not spellings: "29u" and "{t0}" with t0 = 29e-6 are one key. */
uint64_t fea_model_key(const fea_model *fm)
{
    uint64_t h = ms_hash(MS_HASH_INIT, FEA_VERSION, sizeof FEA_VERSION);
    for (int i = 0; i < fm->card.n; i++) {
        const ms_kv *kv = &fm->card.kv[i];
        h = ms_hash_str(h, kv->key);
        if (kv->isnum) h = ms_hash_double(h, kv->num);
        else h = ms_hash_str(h, kv->text);
    }
    if (fm->meshfile) h = ms_file_hash(h, fm->meshfile, NULL);   /* the mesh's bytes, not its name */
    if (fm->visco.file) h = ms_file_hash(h, fm->visco.file, NULL);
    return h;
}

/* What a cache entry stands for, as bytes: the solver version, every key
 * of the card with its value (a number's bits, a word's text), the mesh
 * file's and the viscoelastic table's digests and the frequencies (every
 * entry holds the 2x2 mobility, whatever couples it). Its hash names the
 * entry; the entry keeps the bytes themselves, so that two keys whose
 * hashes collide are told apart. */
static void canon_key(const fea_model *fm, const double *f, int nf, ms_bytes *c)
{
    memset(c, 0, sizeof *c);
    ms_bytes_str(c, FEA_VERSION);
    for (int i = 0; i < fm->card.n; i++) {
        const ms_kv *kv = &fm->card.kv[i];
        ms_bytes_str(c, kv->key);
        if (kv->isnum) { ms_bytes_put(c, "n", 1); ms_bytes_put(c, &kv->num, sizeof kv->num); }
        else { ms_bytes_put(c, "t", 1); ms_bytes_str(c, kv->text); }
    }
    uint64_t mesh = fm->meshfile ? ms_file_hash(MS_HASH_INIT, fm->meshfile, NULL) : 0;
    uint64_t table = fm->visco.file ? ms_file_hash(MS_HASH_INIT, fm->visco.file, NULL) : 0;
    ms_bytes_put(c, &mesh, sizeof mesh);
    ms_bytes_put(c, &table, sizeof table);
    ms_bytes_put(c, &nf, sizeof nf);
    ms_bytes_put(c, f, sizeof(double) * (size_t)nf);
}

/* The payload: the number of values, the mesh's count of warped elements
 * (its warning is given on a hit too), the values. Format 6: the entry
 * (util/diskcache.h) records its payload's length. */
static const char magic[16] = "MSSPICE-ZFEA-6\n";

/* 0 read; -1 no entry (or one of an earlier format); 1 an entry that fails
 * its checks (why in *why). */
static int cache_read(const char *path, uint64_t key, const ms_bytes *ck, int nf, double complex *Z, int *nwarp,
                      const char **why)
{
    unsigned char *pay;
    size_t npay;
    int rc = ms_cache_read(path, magic, key, ck, &pay, &npay, why), n = 0;
    if (rc) return rc;
    if (npay >= 2 * sizeof(int)) memcpy(&n, pay, sizeof n);
    if (npay != 2 * sizeof(int) + sizeof *Z * (size_t)nf || n != nf) *why = "it holds another number of values", rc = 1;
    else {
        memcpy(nwarp, pay + sizeof n, sizeof *nwarp);
        memcpy(Z, pay + 2 * sizeof n, sizeof *Z * (size_t)nf);
    }
    ms_free(pay);
    return rc;
}

static void cache_write(const char *path, uint64_t key, const ms_bytes *ck, int nf, int nwarp, const double complex *Z)
{
    ms_bytes pay = {0};
    ms_bytes_put(&pay, &nf, sizeof nf);
    ms_bytes_put(&pay, &nwarp, sizeof nwarp);
    ms_bytes_put(&pay, Z, sizeof *Z * (size_t)nf);
    ms_cache_write(path, magic, key, ck, pay.b, pay.n);
    ms_free(pay.b);
}

/* The cache entry of a model's mobility over f: its key's bytes (*ck, to
 * free), their hash and the entry's path in cache_dir (NULL: no cache). */
static char *entry_of(const fea_model *fm, const double *f, int nf, const char *cache_dir, ms_bytes *ck,
                      uint64_t *key)
{
    canon_key(fm, f, nf, ck);
    *key = ms_hash(MS_HASH_INIT, ck->b, ck->n);
    return cache_dir ? ms_cache_path(cache_dir, *key, "zfea") : NULL;
}

int fea_model_cached(const fea_model *fm, const double *f, int nf, const char *cache_dir)
{
    if (!cache_dir) return 0;
    ms_bytes ck;
    uint64_t key;
    char *path = entry_of(fm, f, nf, cache_dir, &ck, &key);
    int nv = 4 * nf + 3, nwarp = 0;
    double complex *buf = ms_xmalloc(sizeof *buf * (size_t)nv);
    const char *why = NULL;
    int r = cache_read(path, key, &ck, nv, buf, &nwarp, &why) == 0;
    ms_free(buf);
    ms_free(path);
    ms_free(ck.b);
    return r;
}

static int mobility(fea_model *fm, const double *f, int nf, const char *path, uint64_t key,
                    const ms_bytes *ck, fea_ports *out, ms_diag *d, const ms_loc *loc);

/* A structure its constraints do not hold (K singular, so no static
 * receptance) responds with its rigid-body motions: a mass line at low
 * frequency. Said unless fix=none says it is meant. */
static void warn_unheld(const fea_model *fm, const double x0[4], ms_diag *d)
{
    if (isfinite(x0[0]) || fm->fix_none) return;
    if (fm->nfix == 0)
        ms_warning(d, &fm->card.loc, "model '%s': no fix=, so the body is free: its rigid-body modes (0 Hz) are in "
                   "the response (a mass line at low frequency); write fix=none where a free body is meant, or "
                   "fix=GROUP:DOFS to hold it", fm->card.name);
    else
        ms_warning(d, &fm->card.loc, "model '%s': the constraints (fix=) leave rigid-body motions free (the "
                   "stiffness matrix is singular): they are in the response (a mass line at low frequency); hold "
                   "more DOFs, or write fix=none where a free body is meant", fm->card.name);
}

int fea_model_sweep_modes(fea_model *fm, double fmax, ms_diag *d, const ms_loc *loc)
{
    double want = fm->nmodes ? 0 : fm->modes_factor * (fmax > fm->ftop ? fmax : fm->ftop);
    if (fm->modes.n && fm->modes_fmax == want) return 0;
    if (fm->phase) fm->phase(fm->phase_ctx, "modes");
    return fea_model_modes(fm, fm->nmodes ? fm->nmodes : 12, want, d, loc);
}

void fea_surface_free(fea_surface *sf)
{
    ms_free(sf->xyz);
    ms_free(sf->conn);
    ms_free(sf->uz);
    ms_free(sf->h);
    ms_free(sf->g);
    ms_free(sf->w);
    memset(sf, 0, sizeof *sf);
}

int fea_model_surface(fea_model *fm, const double *f, int nf, fea_surface *out, ms_diag *d, const ms_loc *loc)
{
    memset(out, 0, sizeof *out);
    if (fm->method == FEA_DIRECT || fm->visco.kind) {
        ms_error(d, loc, "model '%s': the radiating surface's own field needs the modal method and an elastic or "
                 "hysteretic film (its velocity is kept as a few mode shapes): leave method= and the viscoelastic "
                 "law out, or radiate the diaphragm as a piston (a YRADIATOR on the surface port)", fm->card.name);
        return -1;
    }
    if (fea_model_build(fm, d, &fm->card.loc)) return -1;
    double ftop = 0;
    for (int i = 0; i < nf; i++) if (f[i] > ftop) ftop = f[i];
    if (fea_model_sweep_modes(fm, ftop, d, loc)) return -1;
    const fea_set *rad = need_set(fm, fm->radiate, d, loc, "radiate=");
    if (!rad) return -1;
    const fea_system *s = &fm->sys;
    int n = s->n, nm = fm->modes.n, nl = 2, nb = nm + nl;
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1));
    fea_coil_weights(s, wc);
    const double *L[2] = {wc, s->r};
    double *res = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1) * nl), *g = ms_xmalloc(sizeof(double) * nb * nl);
    double complex *h = ms_xmalloc(sizeof *h * (size_t)(nf ? nf : 1) * nb);
    char err[256];
    if (fea_response_basis(s, &fm->modes, &fm->damp, f, nf, L, nl, res, h, g, err, sizeof err)) {
        ms_error(d, loc, "model '%s': %s", fm->card.name, err);
        ms_free(wc); ms_free(res); ms_free(g); ms_free(h);
        return -1;
    }
    /* the surface's nodes and elements, numbered among themselves */
    int *nodes, nn = fea_set_nodes(&fm->mesh, rad, &nodes);
    int *local = ms_xmalloc(sizeof(int) * (size_t)(fm->mesh.nn ? fm->mesh.nn : 1));
    for (int i = 0; i < fm->mesh.nn; i++) local[i] = -1;
    for (int i = 0; i < nn; i++) local[nodes[i]] = i;
    out->nn = nn;
    out->xyz = ms_xmalloc(sizeof(double) * 3 * (size_t)(nn ? nn : 1));
    for (int i = 0; i < nn; i++) memcpy(out->xyz + 3 * i, fm->mesh.xyz + 3 * nodes[i], 3 * sizeof(double));
    out->ne = rad->n;
    out->conn = ms_xmalloc(sizeof(int) * 4 * (size_t)(rad->n ? rad->n : 1));
    for (int i = 0; i < rad->n; i++)
        for (int a = 0; a < 4; a++) {
            int g = fm->mesh.conn[4 * rad->items[i] + a];
            out->conn[4 * i + a] = g < 0 ? -1 : local[g];
        }
    /* the basis vectors along z at the surface's nodes; modes neither load
     * moves (those of another symmetry than the drive's) left out */
    double *vz = ms_xmalloc(sizeof(double) * (size_t)(nn ? nn : 1) * nb);
    double *amp = ms_xcalloc((size_t)nb, sizeof(double)), top = 0;
    for (int b = 0; b < nb; b++) {
        const double *v = b < nm ? fm->modes.phi + (size_t)b * n : res + (size_t)(b - nm) * n;
        double vmax = 0;
        for (int i = 0; i < nn; i++) {
            int q = s->map[6 * nodes[i] + 2];
            vz[(size_t)b * nn + i] = q >= 0 ? v[q] : 0;
            vmax = fmax(vmax, fabs(vz[(size_t)b * nn + i]));
        }
        double gmax = fmax(fabs(g[(size_t)b * nl]), fabs(g[(size_t)b * nl + 1]));
        for (int k = 0; k < nf; k++) amp[b] = fmax(amp[b], cabs(h[(size_t)k * nb + b]) * gmax * vmax);
        top = fmax(top, amp[b]);
    }
    int *keep = ms_xmalloc(sizeof(int) * (size_t)nb), nk = 0;
    for (int b = 0; b < nb; b++) if (b >= nm || amp[b] > 1e-10 * top) keep[nk++] = b;
    out->nb = nk;
    out->nl = nl;
    out->nf = nf;
    out->uz = ms_xmalloc(sizeof(double) * (size_t)(nn ? nn : 1) * nk);
    out->h = ms_xmalloc(sizeof *out->h * (size_t)(nf ? nf : 1) * nk);
    out->g = ms_xmalloc(sizeof(double) * (size_t)nk * nl);
    out->w = ms_xmalloc(sizeof(double) * (size_t)nk * nl);
    for (int c = 0; c < nk; c++) {
        int b = keep[c];
        const double *v = b < nm ? fm->modes.phi + (size_t)b * n : res + (size_t)(b - nm) * n;
        memcpy(out->uz + (size_t)c * nn, vz + (size_t)b * nn, sizeof(double) * (size_t)nn);
        for (int k = 0; k < nf; k++) out->h[(size_t)k * nk + c] = h[(size_t)k * nb + b];
        for (int j = 0; j < nl; j++) {
            out->g[(size_t)c * nl + j] = g[(size_t)b * nl + j];
            double m = 0;
            for (int q = 0; q < n; q++) m += L[j][q] * v[q];
            out->w[(size_t)j * nk + c] = m;
        }
    }
    out->area = s->area;
    ms_free(keep); ms_free(amp); ms_free(vz); ms_free(local); ms_free(nodes); ms_free(wc); ms_free(res); ms_free(g); ms_free(h);
    return 0;
}

int fea_model_mobility(fea_model *fm, const double *f, int nf, const char *cache_dir, fea_ports *out, ms_diag *d,
                       const ms_loc *loc)
{
    if (fm->no_damping) {
        ms_error(d, &fm->card.loc, "model '%s': an impedance needs damping, and only geometry=microspeaker has a "
                 "default (its film's zeta 0.16 / 0.07): give zeta= (modal damping ratio), eta= (hysteretic loss "
                 "factor) or alpha=/beta= (Rayleigh)", fm->card.name);
        return -1;
    }
    if (fm->visco.kind == FEA_VISCO_TABLE) {   /* no extrapolation of a material */
        double flo, fhi;
        fea_visco_range(&fm->visco, &flo, &fhi);
        for (int i = 0; i < nf; i++)
            if (f[i] < flo || f[i] > fhi) {
                ms_error(d, &fm->visco.loc, "model '%s': etable=%s holds %g to %g Hz, and the sweep reaches %g Hz",
                         fm->card.name, fm->visco.file, flo, fhi, f[i]);
                return -1;
            }
    }
    ms_bytes ck;
    uint64_t key;
    char *path = entry_of(fm, f, nf, cache_dir, &ck, &key);
    int r = mobility(fm, f, nf, path, key, &ck, out, d, loc);
    ms_free(path);
    ms_free(ck.b);
    if (r >= 0) warn_unheld(fm, out->x0, d);
    return r;
}

/* fea_model_mobility with the cache entry's path (NULL: no cache). The
 * entry holds the 4 nf mobilities, X0 as two complex numbers, and the modal
 * basis's top frequency (for its check on a cached result). */
static int mobility(fea_model *fm, const double *f, int nf, const char *path, uint64_t key, const ms_bytes *ck,
                    fea_ports *out, ms_diag *d, const ms_loc *loc)
{
    int nv = 4 * nf + 3;
    double fmax = 0;
    for (int i = 0; i < nf; i++) if (f[i] > fmax) fmax = f[i];
    /* the mesh's checks hold for a cached result as for a computed one */
    if (build_mesh(fm, d, &fm->card.loc)) return -1;
    fea_check_resolution(fm, fmax, d, &fm->card.loc);
    double complex *buf = ms_xmalloc(sizeof *buf * (size_t)nv);
    const char *why = NULL;
    int nwarp = 0;
    int cr = !path ? -1 : cache_read(path, key, ck, nv, buf, &nwarp, &why);
    if (cr == 0) {
        warn_warped(fm, nwarp, d, &fm->card.loc);
        memcpy(out->y, buf, sizeof *buf * (size_t)(4 * nf));
        out->x0[0] = creal(buf[4 * nf]); out->x0[1] = cimag(buf[4 * nf]);
        out->x0[2] = creal(buf[4 * nf + 1]); out->x0[3] = cimag(buf[4 * nf + 1]);
        fea_check_basis(fm, creal(buf[4 * nf + 2]), fmax, d, &fm->card.loc);
        ms_free(buf);
        return 0;
    }
    if (cr == 1)
        ms_warning(d, &fm->card.loc, "model '%s': the FEA cache entry %s is damaged (%s): computed again and "
                   "replaced", fm->card.name, path, why);

    if (fm->phase) fm->phase(fm->phase_ctx, "mesh and matrices");
    if (fea_model_build(fm, d, &fm->card.loc)) { ms_free(buf); return -1; }   /* mesh problems point at the .model card */
    const fea_system *s = &fm->sys;
    double basis_top = INFINITY;   /* the direct method: no basis */
    fea_damping dmp = fm->damp;
    int method = fm->method;
    if (fm->visco.kind) {
        dmp.visco = &fm->visco;
        if (s->Kv && method == FEA_MODAL) {   /* a viscoelastic film beside elastic parts: only the direct method is exact */
            if (fm->method_given) {
                ms_error(d, &fm->card.loc, "model '%s': method=modal cannot hold a viscoelastic film beside elastic "
                         "parts (its stiffness K_e + kappa(f) Kv is not one matrix times a number): leave method= out "
                         "(the direct method is used) or write method=direct", fm->card.name);
                ms_free(buf);
                return -1;
            }
            method = FEA_DIRECT;
        }
    }
    /* the ports: the drive set (coil) with unit-force weights wc = f/F, the
     * radiating surface with the weights r (a unit force spread as a uniform
     * pressure is r; its mean velocity is r . v): each port's load vector is
     * its velocity's weights, so that the 2x2 response is symmetric */
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(s->n ? s->n : 1));
    fea_coil_weights(s, wc);
    const double *L[2] = {wc, s->r};
    double complex *x = ms_xmalloc(sizeof *x * (size_t)(nf ? nf : 1) * 4);
    char err[256];
    int r = 0;
    if (method == FEA_DIRECT) {
        if (fm->phase) fm->phase(fm->phase_ctx, "direct response");
        r = fea_response_direct(s, &dmp, f, nf, L, 2, L, 2, fm->procs, x, err, sizeof err);
    } else {
        /* the modal basis covers modesfactor x ftop, the same for every sweep
         * within ftop, so that a frequency's Z does not depend on the others
         * in the sweep; a sweep above ftop raises it (and then its Z differs) */
        if (fea_model_sweep_modes(fm, fmax, d, loc)) {
            ms_free(wc); ms_free(x); ms_free(buf);
            return -1;
        }
        basis_top = fm->modes.n ? sqrt(fabs(fm->modes.lambda[fm->modes.n - 1])) / (2 * M_PI) : 0;
        fea_check_basis(fm, basis_top, fmax, d, &fm->card.loc);
        if (fm->phase) fm->phase(fm->phase_ctx, "response");
        r = fea_response_modal(s, &fm->modes, &dmp, f, nf, L, 2, L, 2, 1, x, err, sizeof err);
    }
    if (!r) fea_static_ports(s, L, out->x0);
    if (!r && fm->nfix == 0)   /* nothing holds it: K is singular, whatever its factorization says to rounding */
        for (int q = 0; q < 4; q++) out->x0[q] = NAN;
    ms_free(wc);
    if (r) {
        ms_error(d, &fm->card.loc, "model '%s': %s", fm->card.name, err);
        ms_free(x); ms_free(buf);
        return -1;
    }
    for (int k = 0; k < nf; k++) {   /* Y = j w X, X the 2x2 receptance */
        double complex jw = I * 2 * M_PI * f[k];
        for (int q = 0; q < 4; q++) out->y[4 * k + q] = jw * x[4 * k + q];
    }
    ms_free(x);
    if (path) {
        memcpy(buf, out->y, sizeof *buf * (size_t)(4 * nf));
        memcpy(buf + 4 * nf, out->x0, sizeof out->x0);   /* re, im pairs (C11's layout; clang has no CMPLX) */
        buf[4 * nf + 2] = basis_top;
        cache_write(path, key, ck, nv, s->nwarp, buf);
    }
    ms_free(buf);
    return 1;
}

void fea_model_free(fea_model *fm)
{
    fea_material_free(fm);
    fea_modes_free(&fm->modes);
    fea_system_free(&fm->sys);
    if (fm->cm_started) cholmod_finish(&fm->cm);
    fea_mesh_free(&fm->mesh);
    ms_free((void *)fm->meshfile);
    ms_free((void *)fm->card.kv);
    for (int i = 0; i < fm->nfix; i++) ms_free(fm->fix[i].group);
    for (int i = 0; i < fm->ngmat; i++) ms_free(fm->gmat[i].group);
    ms_free(fm->drive);
    ms_free(fm->radiate);
    memset(fm, 0, sizeof *fm);
}

/* ---- exports ------------------------------------------------------------ */

int fea_write_vtu(const fea_model *fm, const char *path)
{
    int nm = fm->modes.n;
    double **u = ms_xmalloc(sizeof *u * (size_t)(nm ? nm : 1));
    char **names = ms_xmalloc(sizeof *names * (size_t)(nm ? nm : 1));
    for (int k = 0; k < nm; k++) {
        u[k] = ms_xmalloc(sizeof(double) * 3 * (size_t)(fm->mesh.nn ? fm->mesh.nn : 1));
        fea_field_of(&fm->sys, fm->modes.phi + (size_t)k * fm->sys.n, u[k]);
        if (asprintf(&names[k], "mode%d_%.6gHz", k + 1, sqrt(fabs(fm->modes.lambda[k])) / (2 * M_PI)) < 0) ms_oom();
    }
    int r = fea_write_vtu_fields(fm, path, nm, (const double *const *)u, (const char *const *)names);
    for (int k = 0; k < nm; k++) { ms_free(u[k]); ms_free(names[k]); }
    ms_free(u);
    ms_free(names);
    return r;
}

int fea_write_inp(const fea_model *fm, const char *path, int nmodes)
{
    for (int r = 0; r < fm->nmat; r++)
        if (fm->mat[r].nlayer || fm->mat[r].ortho || fm->mat[r].visco) return -2;
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    const fea_mesh *m = &fm->mesh;
    fprintf(fp, "** msspice shell63 model %s: %d nodes, %d elements\n*NODE, NSET=NALL\n", fm->card.name, m->nn, m->ne);
    for (int i = 0; i < m->nn; i++) fprintf(fp, "%d, %.12e, %.12e, %.12e\n", i + 1, m->xyz[3 * i], m->xyz[3 * i + 1], m->xyz[3 * i + 2]);
    for (int pass = 0; pass < 2; pass++)
        for (int reg = 0; reg < fm->nmat; reg++) {
            int any = 0;
            for (int e = 0; e < m->ne; e++) {
                int tri = m->conn[4 * e + 3] < 0;
                if (m->reg[e] != reg || tri != pass) continue;
                if (!any) fprintf(fp, "*ELEMENT, TYPE=%s, ELSET=R%d%s\n", tri ? "S3" : "S4", reg, tri ? "T" : "Q");
                any = 1;
                if (tri) fprintf(fp, "%d, %d, %d, %d\n", e + 1, m->conn[4 * e] + 1, m->conn[4 * e + 1] + 1, m->conn[4 * e + 2] + 1);
                else fprintf(fp, "%d, %d, %d, %d, %d\n", e + 1, m->conn[4 * e] + 1, m->conn[4 * e + 1] + 1, m->conn[4 * e + 2] + 1, m->conn[4 * e + 3] + 1);
            }
        }
    for (int reg = 0; reg < fm->nmat; reg++) {
        int count = 0;
        for (int e = 0; e < m->ne; e++) count += m->reg[e] == reg;
        if (!count) continue;   /* no empty sets: CalculiX rejects them */
        fprintf(fp, "*ELSET, ELSET=R%d\n", reg);
        int col = 0;
        for (int e = 0; e < m->ne; e++)
            if (m->reg[e] == reg) fprintf(fp, "%d,%s", e + 1, ++col % 12 ? "" : "\n");
        fputs(col % 12 ? "\n" : "", fp);
        const fea_material *mt = &fm->mat[reg];
        fprintf(fp, "*MATERIAL, NAME=M%d\n*ELASTIC\n%.9e, %.6f\n*DENSITY\n%.9e\n*SHELL SECTION, ELSET=R%d, MATERIAL=M%d\n%.9e\n",
                reg, mt->E, mt->nu, mt->rho, reg, reg, mt->t);
    }
    for (int i = 0; i < fm->nfix; i++) {
        const fea_set *s = fea_mesh_find_set(m, fm->fix[i].group);
        if (!s) continue;
        int *nodes, n = fea_set_nodes(m, s, &nodes);
        fprintf(fp, "*BOUNDARY\n");
        for (int k = 0; k < n; k++)
            for (int dof = 0; dof < 6; dof++)
                if (fm->fix[i].dofs & (1u << dof)) fprintf(fp, "%d, %d, %d\n", nodes[k] + 1, dof + 1, dof + 1);
        ms_free(nodes);
    }
    fprintf(fp, "*STEP\n*FREQUENCY\n%d\n*END STEP\n", nmodes);
    return fclose(fp) ? -1 : 0;
}
