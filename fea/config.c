/* A shell63 card read into its model: the card's keys (one parameter
 * table, util/ptable.h), the defaults of each geometry and the checks
 * across keys. */
#include "model.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/path.h"
#include "../util/sivalue.h"
#include "../util/xalloc.h"
#include "../util/ptable.h"
#include "../util/units.h"

/* The card's keys (util/ptable.h), id: where the value goes in fea_model.
 * A number must be positive (GT0), 0 or more (GE0) or above a bound
 * (ABOVE); the unit and the plausible range of |value| (lo, hi; both 0:
 * none) for the checks of util/sivalue.h; typ: a typical value, for the
 * suggestion of a slipped suffix. */
#define OFF(f) (int)offsetof(fea_model, f)
#define NUMK(k, f, fl, ab, h, u, l, hh, ty) \
    {.name = k, .id = OFF(f), .type = MS_P_REAL, .unit = u, .help = h, .pos = -1, .flags = MS_PF_FINITE | (fl), \
     .lo = l, .hi = hh, .above = ab, .typ = ty}
#define INTK(k, f, fl, ab, h) \
    {.name = k, .id = OFF(f), .type = MS_P_INT, .unit = "", .help = h, .pos = -1, .flags = MS_PF_FINITE | (fl), .above = ab}
#define WORDK(k, wi, t, w, h) {.name = k, .id = -1 - (wi), .type = t, .unit = "", .help = h, .pos = -1, .words = w}
static const char *const geometries[] = {"microspeaker", "rectspeaker", "racetrack", "disc", "rect", NULL};
static const char *const dampings[] = {"band", "structural", "hysteretic", "rayleigh", NULL};
static const char *const methods[] = {"modal", "direct", NULL};
static const char *const eigens[] = {"block", "lanczos", NULL};
static const char *const supports[] = {"guided", "gap", "free", NULL};
static const char *const ports[] = {"mean", "coil", NULL};
enum { W_GEOMETRY, W_MESH, W_FIX, W_DRIVE, W_RADIATE, W_DAMPING, W_METHOD, W_PORT, W_SUPPORT, W_EIGEN };
static const ms_ptable keys[] = {
    NUMK("r", g.R, MS_PF_GT0, 0, "outer radius (microspeaker)", "m", 0.001, 0.5, 0),
    NUMK("t", mat[0].t, MS_PF_GT0, 0, "diaphragm thickness", "m", 1e-06, 0.005, 0),
    NUMK("hdome", g.H, MS_PF_ABOVE, -1, "inner dome height H", "m", 1e-06, 0.05, 0),
    NUMK("hroll", g.h, MS_PF_ABOVE, -1e9, "outer arc (roll) height h", "m", 1e-06, 0.05, 0),
    NUMK("d", g.d, MS_PF_GT0, 0, "roll width d", "m", 0.0001, 0.2, 0),
    NUMK("rc", g.rc, MS_PF_GT0, 0, "voice-coil radius (default r - d)", "m", 0.0001, 0.5, 0),
    NUMK("hvc", g.hvc, MS_PF_GT0, 0, "voice-coil height", "m", 1e-05, 0.05, 0),
    INTK("ncorr", g.ncorr, MS_PF_ABOVE, -1, "radial corrugations in the roll"),
    NUMK("corrdepth", g.corr_depth, MS_PF_ABOVE, -1e9, "corrugation depth", "m", 1e-06, 0.02, 0),
    INTK("nsec", g.nc, MS_PF_GT0, 0, "mesh: core cells per side (4 nsec sectors)"),
    INTK("ndome", g.ndome, MS_PF_GT0, 0, "mesh: radial divisions of the dome ring"),
    INTK("nroll", g.nroll, MS_PF_GT0, 0, "mesh: divisions across the roll"),
    INTK("ncoil", g.ncoil, MS_PF_GT0, 0, "mesh: divisions along the coil"),
    INTK("ncirc", g.ncirc, MS_PF_GT0, 0, "mesh: points around the roll and the coil (4 nsec times a power of 2)"),
    NUMK("a", a, MS_PF_GT0, 0, "disc radius", "m", 0.001, 1, 0),
    INTK("nr", nr, MS_PF_GT0, 0, "disc: radial divisions"),
    INTK("nc", nc, MS_PF_GT0, 0, "disc: core cells per side"),
    NUMK("ring", ring, MS_PF_GT0, 0, "disc: radius of an edge group 'ring' (a voice-coil drive)", "m", 0.001, 1, 0),
    NUMK("lx", lx, MS_PF_GT0, 0, "rectangle side x (rect), rim's length (rectspeaker, racetrack)", "m", 0.001, 2, 0),
    NUMK("ly", ly, MS_PF_GT0, 0, "rectangle side y (rect), rim's width (rectspeaker, racetrack)", "m", 0.001, 2, 0),
    NUMK("rcorner", rcorner, MS_PF_GT0, 0, "rectspeaker: the rim's corner radius (above d; racetrack: ly/2)", "m", 0.0001, 1, 0),
    INTK("nx", nx, MS_PF_GT0, 0, "rectangle: divisions along x"),
    INTK("ny", ny, MS_PF_GT0, 0, "rectangle: divisions along y"),
    NUMK("e", mat[0].E, MS_PF_GT0, 0, "Young's modulus of the diaphragm", "Pa", 100000, 1e+12, 3e9),
    NUMK("nu", mat[0].nu, MS_PF_ABOVE, -1, "Poisson's ratio of the diaphragm", "", 0, 0, 0),
    NUMK("rho", mat[0].rho, MS_PF_GT0, 0, "density of the diaphragm", "kg/m^3", 10, 30000, 1300),
    NUMK("ecoil", mat[1].E, MS_PF_GT0, 0, "Young's modulus of the coil", "Pa", 100000, 1e+12, 40e9),
    NUMK("nucoil", mat[1].nu, MS_PF_ABOVE, -1, "Poisson's ratio of the coil", "", 0, 0, 0),
    NUMK("rhocoil", mat[1].rho, MS_PF_GT0, 0, "density of the coil", "kg/m^3", 10, 30000, 6000),
    NUMK("tcoil", mat[1].t, MS_PF_GT0, 0, "wall thickness of the coil", "m", 1e-06, 0.01, 0),
    NUMK("force", force, MS_PF_GT0, 0, "drive force, N", "N", 1e-06, 10000, 0),
    NUMK("driveasym", asym, MS_PF_GE0, 0, "the drive's share round the coil times 1 + driveasym cos(phi - driveangle)", "",
         0.001, 1, 0),
    NUMK("driveangle", asym_angle, MS_PF_ABOVE, -1e9, "the direction of the drive's largest share, degrees from x", "deg", 0,
         360, 0),
    NUMK("zeta", damp.zeta[0], MS_PF_GE0, 0, "modal damping ratio (first band)", "", 1e-05, 1, 0),
    NUMK("zeta2", damp.zeta[1], MS_PF_GE0, 0, "modal damping ratio above fband", "", 1e-05, 1, 0),
    NUMK("fband", damp.fedge[0], MS_PF_GT0, 0, "edge between the two damping bands, Hz", "Hz", 1, 1e+06, 0),
    NUMK("eta", damp.eta, MS_PF_GE0, 0, "hysteretic loss factor", "", 1e-05, 2, 0),
    NUMK("alpha", damp.alpha, MS_PF_GE0, 0, "Rayleigh mass coefficient", "", 0, 0, 0),
    NUMK("beta", damp.beta, MS_PF_GE0, 0, "Rayleigh stiffness coefficient", "", 0, 0, 0),
    INTK("nmodes", nmodes, MS_PF_GT0, 0, "modal: number of modes (default: up to modesfactor x ftop)"),
    NUMK("modesfactor", modes_factor, MS_PF_ABOVE, 1, "modal: modes up to this multiple of ftop (2)", "", 0, 0, 0),
    NUMK("ftop", ftop, MS_PF_GT0, 0, "modal: the basis covers modesfactor x ftop whatever the sweep below it (20 kHz)", "Hz", 10,
         1e6, 0),
    NUMK("scale", scale, MS_PF_GT0, 0, "mesh=: the length of one of the file's units (1m: millimetres; default 1)", "m", 1e-06,
         1000, 0),
    /* the keys that take a word (or a file's name): id -1 - W_* */
    WORDK("geometry", W_GEOMETRY, MS_P_WORD, geometries, "built-in geometry (or mesh=FILE)"),
    WORDK("mesh", W_MESH, MS_P_FILE, NULL, "a Gmsh mesh file, read beside the deck"),
    WORDK("fix", W_FIX, MS_P_WORD, NULL, "GROUP:DOFS held (DOFS digits 1-6), or none"),
    WORDK("drive", W_DRIVE, MS_P_WORD, NULL, "the group the drive force acts on"),
    WORDK("radiate", W_RADIATE, MS_P_WORD, NULL, "the radiating group"),
    WORDK("damping", W_DAMPING, MS_P_WORD, dampings, "damping law"),
    WORDK("method", W_METHOD, MS_P_WORD, methods, "harmonic solution"),
    WORDK("eigen", W_EIGEN, MS_P_WORD, eigens, "modal: the eigensolver (block Lanczos, or ARPACK's Lanczos)"),
    WORDK("port", W_PORT, MS_P_WORD, ports, "the coil port's velocity"),
    WORDK("support", W_SUPPORT, MS_P_WORD, supports, "the coil's default constraints"),
    {NULL},
};

int fea_model_keys(const ms_ptable **model, ms_ptable *material, int max)
{
    *model = keys;
    return fea_material_keys(material, max);
}

/* A copy of n bytes of s as a string (group names: as long as the card writes them). */
static char *dupn(const char *s, size_t n)
{
    char *p = ms_xmalloc(n + 1);
    memcpy(p, s, n);
    p[n] = 0;
    return p;
}

void fea_kv_plausible(ms_diag *dg, const ms_kv *kv, const char *k, const char *model, const char *unit, double lo,
                      double hi, double typ)
{
    if (!ms_si_implausible(kv->num, lo, hi)) return;
    char owner[96];
    snprintf(owner, sizeof owner, "model '%s'", model);
    /* the text as written, where this variant's value is what it reads as (not a -D or a step) */
    const char *text = strcmp(kv->text, "{...}") ? kv->text : NULL, *trap;
    double tv;
    if (text && !(ms_parse_number(text, &tv, &trap) == 1 && tv == kv->num)) text = NULL;
    ms_si_plausible_typ(dg, &kv->vloc, k, owner, text, text ? kv->via : NULL, kv->num, unit, lo, hi, typ);
}

void fea_kv_via_note(ms_diag *dg, const ms_kv *kv)
{
    if (kv->via) ms_note(dg, &kv->vloc, "'%s' is the value of parameter '%s'", kv->text, kv->via);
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

int fea_card_has(const fea_card *card, const char *key)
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
static int rectspeaker_check(fea_model *fm, ms_diag *dg)
{
    const char *name = fm->card.name;
    if (!(fm->lx > 0 && fm->ly > 0)) {
        ms_error(dg, &fm->card.loc, "model '%s': geometry=%s needs lx= and ly= (the rim's length and width)", name,
                 fm->geometry == FEA_GEO_RACETRACK ? "racetrack" : "rectspeaker");
        return 1;
    }
    if (fm->geometry == FEA_GEO_RACETRACK) {
        if (fea_card_has(&fm->card, "rcorner")) {
            ms_error(dg, &fm->card.loc, "model '%s': a racetrack's ends are half circles (rcorner = ly/2): rcorner= is "
                     "geometry=rectspeaker's", name);
            return 1;
        }
        fm->rcorner = 0.5 * fmin(fm->lx, fm->ly);
    } else if (!fea_card_has(&fm->card, "rcorner")) fm->rcorner = fmin(1.5 * fm->g.d, 0.5 * fmin(fm->lx, fm->ly));
    if (!(fm->rcorner > fm->g.d) || fm->rcorner > 0.5 * fmin(fm->lx, fm->ly) * (1 + 1e-12)) {
        ms_error(dg, &fm->card.loc, "model '%s': the rim's corner radius %g m must lie above the surround's width d=%g m "
                 "(the coil line's corners are rounded to rcorner - d) and at most half the rim's width", name,
                 fm->rcorner, fm->g.d);
        return 1;
    }
    if (fm->g.ncirc < 8 || fm->g.ncirc % 2) {
        ms_error(dg, &fm->card.loc, "model '%s': ncirc=%d: a rectangular speaker needs an even count of points round, "
                 "8 or more", name, fm->g.ncirc);
        return 1;
    }
    return 0;
}

int fea_model_configure(fea_model *fm, const fea_card *cd, ms_diag *dg)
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
        const ms_ptable *kd = ms_ptable_find(keys, k);
        if (kd && kd->id < 0) {   /* a key that takes a word */
            int w = -1 - kd->id;
            if (kv->isnum && w != W_MESH) {
                ms_error(dg, &kv->vloc, "'%s' takes a word, not a number", k);
                nerr++;
                continue;
            }
            const char *v = kv->text;
            int i = kd->words ? ms_ptable_word(dg, &kv->vloc, kd, v, w == W_GEOMETRY ? "; or mesh=FILE" : NULL) : 0;
            if (i < 0) { nerr++; continue; }
            if (w == W_GEOMETRY) {
                static const int geo[] = {FEA_GEO_MICRO, FEA_GEO_RECTSPK, FEA_GEO_RACETRACK, FEA_GEO_DISC, FEA_GEO_RECT};
                fm->geometry = geo[i];
            } else if (w == W_MESH) {
                fm->meshfile = ms_path_beside(card->loc.file ? card->loc.file->path : NULL, v);
                fm->geometry = FEA_GEO_MESH;
            } else if (w == W_FIX) {
                if (!strcasecmp(v, "none")) {   /* a free body, meant so */
                    have_fix = 1;
                    fm->fix_none = 1;
                    none_loc = kv->vloc;
                    continue;
                }
                const char *colon = strrchr(v, ':');
                unsigned dofs;
                if (!colon || colon == v || parse_dofs(colon + 1, &dofs)) {
                    ms_error(dg, &kv->vloc, "fix=GROUP:DOFS with DOFS digits 1-6 (as fix=rim:123456), or fix=none, found '%s'", v);
                    nerr++;
                    continue;
                }
                if (fm->nfix == 16) { ms_error(dg, &kv->loc, "at most 16 fix= entries"); nerr++; continue; }
                fea_fixspec *fx = &fm->fix[fm->nfix++];
                fx->group = dupn(v, (size_t)(colon - v));
                fx->dofs = dofs;
                fx->loc = kv->vloc;
                have_fix = 1;
            } else if (w == W_DRIVE) { ms_free(fm->drive); fm->drive = ms_xstrdup(v); }
            else if (w == W_RADIATE) { ms_free(fm->radiate); fm->radiate = ms_xstrdup(v); }
            else if (w == W_DAMPING) {
                static const int kind[] = {FEA_DAMP_BAND, FEA_DAMP_STRUCT, FEA_DAMP_HYST, FEA_DAMP_RAYLEIGH};
                have_damp = 1;
                fm->damp.kind = kind[i];
            } else if (w == W_METHOD) {
                fm->method_given = 1;
                fm->method = i ? FEA_DIRECT : FEA_MODAL;
            } else if (w == W_EIGEN) fm->eigen_lanczos = i;
            else if (w == W_SUPPORT) {
                static const int sup[] = {FEA_SUPPORT_GUIDED, FEA_SUPPORT_GAP, FEA_SUPPORT_FREE};
                have_support = 1;
                support_loc = kv->vloc;
                fm->support = sup[i];
            } else fm->port_coil = i;
            continue;
        }
        /* materials: the film, its layers, its law, any group's (fea/material.c) */
        int mr = fea_material_key(fm, kv, dg);
        if (mr <= 0) {
            if (mr < 0) nerr++;
            continue;
        }
        if (!kd) {
            ms_ptable mat[64];
            fea_material_keys(mat, 64);
            const ms_ptable *tabs[] = {keys, mat};
            const char *near = strchr(k, '.') ? NULL : ms_ptable_nearest(tabs, 2, k);
            if (near) ms_error(dg, &kv->loc, "unknown parameter '%s' for shell63 model '%s': did you mean '%s'?", k, card->name, near);
            else if (strchr(k, '.'))
                ms_error(dg, &kv->loc, "unknown parameter '%s' for shell63 model '%s' (a group's material: KEY.GROUP "
                         "with KEY one of t e nu rho ey gxy theta axes, or a layer's tK eK nuK rhoK eyK gxyK thetaK)",
                         k, card->name);
            else ms_error(dg, &kv->loc, "unknown parameter '%s' for shell63 model '%s'", k, card->name);
            nerr++;
            continue;
        }
        const char *text = strcmp(kv->text, "{...}") ? kv->text : NULL;
        if (text && ms_si_text(dg, &kv->vloc, k, text, kd->unit) < 0) { fea_kv_via_note(dg, kv); nerr++; continue; }
        if (!kv->isnum) { ms_error(dg, &kv->vloc, "'%s' (%s) needs a number, found '%s'", k, kd->help, kv->text); nerr++; continue; }
        double v = kv->num;
        fea_kv_plausible(dg, kv, k, card->name, kd->unit, kd->lo, kd->hi, kd->typ);
        ms_prule rule = ms_ptable_rule(kd, v);
        if (rule != MS_PR_OK && rule != MS_PR_INT) {
            char must[48];
            ms_error(dg, &kv->vloc, "'%s' (%s) must be %s (got %g)", k, kd->help, ms_ptable_rule_text(kd, rule, must, sizeof must), v);
            nerr++;
            continue;
        }
        if (!strcmp(k, "nucoil") && v >= 0.5) { ms_error(dg, &kv->vloc, "'%s' must be below 0.5 (got %g)", k, v); nerr++; continue; }
        if (rule == MS_PR_INT) { ms_error(dg, &kv->vloc, "'%s' must be an integer (got %g)", k, v); nerr++; continue; }
        if (kd->type == MS_P_INT) *(int *)((char *)fm + kd->id) = (int)v;
        else *(double *)((char *)fm + kd->id) = v;
        if (!strcmp(k, "scale")) fm->scale_given = 1;
        if (!strcmp(k, "eta") && !have_damp) fm->damp.kind = FEA_DAMP_HYST;
        if ((!strcmp(k, "alpha") || !strcmp(k, "beta")) && !have_damp) fm->damp.kind = FEA_DAMP_RAYLEIGH;
        if (!strcmp(k, "zeta") && !fea_card_has(card, "zeta2")) fm->damp.zeta[1] = v;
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
            int given = fea_card_has(card, need[q]) || layered || (q == 0 && visco);
            size_t nk = strlen(need[q]);
            for (int i = 0; i < card->n && !given; i++)
                given = !strncmp(card->kv[i].key, need[q], nk) && card->kv[i].key[nk] == '.';
            if (!given) {
                size_t l = strlen(missing);
                snprintf(missing + l, sizeof missing - l, "%s%s= (%s)", l ? ", " : "", need[q], what[q]);
            }
        }
        if (missing[0]) {
            ms_error(dg, &card->loc, "model '%s': a %s has no default material: give %s (the PEI film is the default "
                     "of the microspeakers only: geometry=microspeaker, rectspeaker, racetrack)", card->name,
                     fm->geometry == FEA_GEO_DISC ? "disc" : fm->geometry == FEA_GEO_RECT ? "rectangle" : "mesh", missing);
            nerr++;
        }
        if (!fea_card_has(card, "nu")) fm->mat[0].nu = 0.3;
        fm->no_damping = !have_damp && !fea_card_has(card, "zeta") && !fea_card_has(card, "zeta2") && !fea_card_has(card, "eta") &&
                         !fea_card_has(card, "alpha") && !fea_card_has(card, "beta") && !(fm->visco.given & 0x17);
    }
    nerr += fea_material_finish(fm, dg);
    /* a viscoelastic film brings its own loss: the microspeaker's default
     * damping bands (the film's) stand down unless the card asks for them */
    if (fm->visco.kind && !have_damp && !fea_card_has(card, "zeta") && !fea_card_has(card, "zeta2") && !fea_card_has(card, "eta") &&
        !fea_card_has(card, "alpha") && !fea_card_has(card, "beta")) {
        fm->damp.kind = FEA_DAMP_HYST;
        fm->damp.eta = 0;
    }
    if (fm->fix_none && fm->nfix) {
        ms_error(dg, &none_loc, "model '%s': fix=none (a free body) with other fix= constraints", card->name);
        nerr++;
    }
    if (have_support && (!speaker || have_fix)) {
        ms_error(dg, &support_loc, "model '%s': support= chooses the coil's default constraints of a microspeaker "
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
    if (fm->geometry == FEA_GEO_RECTSPK || fm->geometry == FEA_GEO_RACETRACK) nerr += rectspeaker_check(fm, dg);
    if (fm->geometry == FEA_GEO_MICRO && !(fm->g.R > (fm->g.rc > 0 ? fm->g.rc : fm->g.R - fm->g.d))) {
        ms_error(dg, &card->loc, "model '%s': the coil radius must be below the outer radius", card->name);
        nerr++;
    }
    if (fm->geometry == FEA_GEO_MICRO && fm->g.rc <= 0 && !(fm->g.d < fm->g.R)) {
        ms_error(dg, &card->loc, "model '%s': roll width d=%g must be below the radius r=%g", card->name, fm->g.d, fm->g.R);
        nerr++;
    }
    if (fea_card_has(card, "nsec") && !fea_card_has(card, "ncirc")) fm->g.ncirc = 4 * fm->g.nc;   /* the default 96 is nsec 12's */
    if ((fm->geometry == FEA_GEO_MICRO) && fm->g.ncirc) {
        int n = 4 * fm->g.nc;
        while (n < fm->g.ncirc) n *= 2;
        if (n != fm->g.ncirc) {
            ms_error(dg, &card->loc, "model '%s': ncirc=%d must be 4 nsec = %d times a power of 2 (%d, %d, %d, ...)", card->name,
                     fm->g.ncirc, 4 * fm->g.nc, 4 * fm->g.nc, 8 * fm->g.nc, 16 * fm->g.nc);
            nerr++;
        }
    }
    if (fm->geometry == FEA_GEO_DISC && !(fm->a > 0)) { ms_error(dg, &card->loc, "model '%s': geometry=disc needs a=", card->name); nerr++; }
    else if (fm->ring > 0 && (fm->geometry != FEA_GEO_DISC || !(fm->ring < fm->a))) {
        if (fm->geometry != FEA_GEO_DISC) ms_error(dg, &card->loc, "model '%s': ring= is a group of geometry=disc only", card->name);
        else ms_error(dg, &card->loc, "model '%s': ring=%g must be below the disc's radius a=%g", card->name, fm->ring, fm->a);
        nerr++;
    }
    if (fm->geometry == FEA_GEO_RECT && !(fm->lx > 0 && fm->ly > 0)) { ms_error(dg, &card->loc, "model '%s': geometry=rect needs lx= and ly=", card->name); nerr++; }
    if (fm->scale_given && fm->geometry != FEA_GEO_MESH) {
        ms_error(dg, &card->loc, "model '%s': scale= is the unit of a mesh= file; a built-in geometry's keys are in m",
                 card->name);
        nerr++;
    }
    if (!fm->scale_given) fm->scale = 1;
    return nerr;
}

