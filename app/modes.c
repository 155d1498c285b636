/* msspice modes DECK.cir: the modal analysis of a shell63 model (the
 * deck's own values): CSV mode,freq,meff_z (Hz ascending; effective mass
 * along z, kg: (phi^T M d_z)^2 with d_z a rigid z motion), and optionally
 * the mode shapes as pictures (--png) and VTK, the operating deflection
 * shapes at given frequencies (--ods), the model as a CalculiX input, or
 * its lumped twin (--lumped). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../core/common.h"
#include "../elements/registry.h"
#include "../fea/model.h"
#include "../fea/ports.h"
#include "../util/units.h"
#include "../util/xalloc.h"
#include "cli.h"
#include "shape.h"
#include "twin.h"
#include "../fea/picture.h"

static void write_modes(FILE *out, const fea_model *fm, int n, int digits)
{
    fputs("mode,freq,meff_z\n", out);
    const fea_system *s = &fm->sys;
    double *mdz = fea_mass_z(s);
    for (int k = 0; k < fm->modes.n && k < n; k++) {
        const double *ph = fm->modes.phi + (size_t)k * s->n;
        double g = 0;
        for (int i = 0; i < s->n; i++) g += ph[i] * mdz[i];
        fprintf(out, "%d,%.*e,%.*e\n", k + 1, digits - 1, sqrt(fabs(fm->modes.lambda[k])) / (2 * M_PI), digits - 1, g * g);
    }
    free(mdz);
}

/* "800,5k,12k": the frequencies of --ods (SPICE numbers). 0, or -1 after reporting. */
static int parse_freqs(const char *arg, double **f, int *nf)
{
    *nf = 0;
    *f = ms_xmalloc(sizeof **f * (strlen(arg) / 2 + 2));
    char *copy = ms_xstrdup(arg), *save = NULL;
    for (char *t = strtok_r(copy, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        double v;
        int len, n = ms_number_prefix(t, &v);   /* a SPICE number: 800, 1.45k, 12k */
        if (n) v *= ms_scale_suffix(t + n, &len);
        if (!n || (t[n] && t[n + len])) {
            fprintf(stderr, "msspice: error: --ods expects frequencies as SPICE numbers (800,1.45k), got '%s'\n", t);
            free(copy);
            return -1;
        }
        if (!(v > 0)) { fprintf(stderr, "msspice: error: --ods: frequencies are positive, found '%s'\n", t); free(copy); return -1; }
        (*f)[(*nf)++] = v;
    }
    free(copy);
    if (!*nf) { fprintf(stderr, "msspice: error: --ods needs frequencies, as --ods 800,5k\n"); return -1; }
    return 0;
}

/* BASE-WHAT.png */
static char *png_path(const char *base, const char *what)
{
    size_t n = strlen(base);
    if (n > 4 && !strcmp(base + n - 4, ".png")) n -= 4;   /* --png modes.png: modes-mode1.png */
    char *p;
    if (asprintf(&p, "%.*s-%s.png", (int)n, base, what) < 0) ms_oom();
    return p;
}

/* The fields for the VTK file and the pictures: the printed modes, then
 * each ODS's real and imaginary parts. */
typedef struct fields { int n; double **u; char **name; } fields;
static void add_field(fields *fs, double *u, char *name)
{
    fs->u = ms_xrealloc(fs->u, sizeof *fs->u * (size_t)(fs->n + 1));
    fs->name = ms_xrealloc(fs->name, sizeof *fs->name * (size_t)(fs->n + 1));
    fs->u[fs->n] = u;
    fs->name[fs->n++] = name;
}

/* The operating deflection shapes at f[0..nf-1] per unit force on the
 * drive set: the modal basis a sweep up to them would have, its response
 * (and static residual) at every DOF. 0, or 2 after reporting. */
static ms_status ods(fea_model *fm, const double *f, int nf, const char *png, fields *fs, ms_diag *dg)
{
    if (fm->no_damping) {
        ms_error(dg, &fm->card.loc, "model '%s': an operating deflection shape needs damping: give zeta=, eta= or "
                 "alpha=/beta=", fm->card.name);
        return MS_ERR_INPUT;
    }
    if (!(fm->sys.F > 0)) {
        ms_error(dg, &fm->card.loc, "model '%s': an operating deflection shape needs a drive (drive=)", fm->card.name);
        return MS_ERR_INPUT;
    }
    double fmax = 0;
    for (int i = 0; i < nf; i++) if (f[i] > fmax) fmax = f[i];
    if (fea_model_sweep_modes(fm, fmax, dg, &fm->card.loc)) return MS_ERR_INPUT;
    const fea_system *s = &fm->sys;
    double *wc = ms_xmalloc(sizeof(double) * (size_t)(s->n ? s->n : 1));
    fea_coil_weights(s, wc);
    double complex *x = ms_xmalloc(sizeof *x * (size_t)(s->n ? s->n : 1));
    fea_damping dmp = fm->damp;
    if (fm->visco.kind) dmp.visco = &fm->visco;
    ms_status rc = MS_OK;
    for (int i = 0; i < nf && !rc; i++) {
        char err[256];
        if (fea_response_shape(s, &fm->modes, &dmp, f[i], wc, x, err, sizeof err)) {
            ms_error(dg, &fm->card.loc, "model '%s': %s", fm->card.name, err);
            rc = MS_ERR_INPUT;
            break;
        }
        size_t nn3 = 3 * (size_t)(fm->mesh.nn ? fm->mesh.nn : 1);
        double *re = ms_xmalloc(sizeof(double) * nn3), *im = ms_xmalloc(sizeof(double) * nn3);
        double *pk = ms_xmalloc(sizeof(double) * nn3), *tmp = ms_xmalloc(sizeof(double) * (size_t)(s->n ? s->n : 1));
        for (int q = 0; q < s->n; q++) tmp[q] = creal(x[q]);
        fea_field_of(s, tmp, re);
        for (int q = 0; q < s->n; q++) tmp[q] = cimag(x[q]);
        fea_field_of(s, tmp, im);
        fea_field_of_complex(s, x, pk);
        free(tmp);
        char *nre, *nim;
        if (asprintf(&nre, "ods_%.6gHz_re", f[i]) < 0 || asprintf(&nim, "ods_%.6gHz_im", f[i]) < 0) ms_oom();
        add_field(fs, re, nre);
        add_field(fs, im, nim);
        if (png) {
            char what[64], title[256];
            snprintf(what, sizeof what, "ods-%.6gHz", f[i]);
            snprintf(title, sizeof title, "model %s: operating deflection shape at %.6g Hz (per unit force on the "
                     "drive, at its peak phase)", fm->card.name, f[i]);
            char *path = png_path(png, what);
            if (ms_shape_png(fm, pk, path, title)) rc = MS_ERR_INPUT;
            free(path);
        }
        free(pk);
    }
    free(x);
    free(wc);
    return rc;
}

ms_status ms_cmd_modes(int argc, char **argv)
{
    const char *deck = NULL, *outpath = NULL, *mname = NULL, *vtk = NULL, *inp = NULL, *png = NULL;
    const char **defs = ms_xcalloc((size_t)argc + 1, sizeof *defs);
    int n = 20, ndefs = 0, lumped = 0, nods = 0;
    double *fods = NULL;
    fields fs = {0};
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        double v;
        if (!strcmp(a, "-o") && more) outpath = argv[++i];
        else if (!strcmp(a, "--model") && more) mname = argv[++i];
        else if (!strcmp(a, "--vtk") && more) vtk = argv[++i];
        else if (!strcmp(a, "--inp") && more) inp = argv[++i];
        else if (!strcmp(a, "--lumped")) lumped = 1;
        else if (!strcmp(a, "--png") && more) png = argv[++i];
        else if (!strcmp(a, "--ods") && more) {
            free(fods);
            if (parse_freqs(argv[++i], &fods, &nods)) { free(defs); free(fods); return MS_ERR_INPUT; }
        }
        else if (!strcmp(a, "-D") && more) defs[ndefs++] = argv[++i];
        else if (!strncmp(a, "-D", 2) && a[2]) defs[ndefs++] = a + 2;
        else if (!strcmp(a, "-n") && more) {
            if (ms_parse_num(a, argv[++i], &v)) { free(defs); return MS_ERR_INPUT; }
            if (v != (int)v || v < 1 || v > 5000) { fprintf(stderr, "msspice: error: -n must be 1..5000\n"); free(defs); return MS_ERR_INPUT; }
            n = (int)v;
        } else if (a[0] == '-' && a[1]) { free(defs); return ms_bad_option("modes", a); }
        else if (!deck) deck = a;
        else { fprintf(stderr, "msspice: error: more than one deck given\n"); free(defs); return MS_ERR_INPUT; }
    }
    if (!deck) { free(defs); free(fods); return ms_usage(stderr, MS_ERR_INPUT); }
    if (nods && !png && !vtk) {
        fprintf(stderr, "msspice: error: --ods draws its shapes with --png PREFIX or writes them with --vtk FILE\n");
        free(defs); free(fods);
        return MS_ERR_INPUT;
    }
    ms_loaded L;
    ms_status rc = ms_load(&L, deck, MS_ELAB_NO_ANALYSIS);
    ms_values *v = NULL;
    fea_model fm = {0};
    int configured = 0;
    ms_arena *arena = ms_arena_new();
    ms_override *ov = ms_xcalloc((size_t)ndefs + 1, sizeof *ov);
    ms_common cm;
    ms_common_init(&cm, &L.d);
    ms_settings_env(&cm);
    if (rc) goto done;
    for (int i = 0; i < ndefs && !rc; i++)
        if (ms_parse_define(defs[i], L.design, arena, &L.d, &ov[i])) rc = MS_ERR_INPUT;
    if (rc) goto done;
    v = ms_design_eval(L.design, ov, ndefs, &cm);
    if (!v || v->nerr) { rc = MS_ERR_INPUT; goto done; }
    const ms_modelval *card = NULL;
    for (int i = 0; i < L.design->models.n && !card; i++) {
        const ms_modelval *m = &v->model[i];
        if (m->type == &el_model_shell63 && (!mname || !strcasecmp(m->name, mname))) card = m;
    }
    if (!card) {
        if (mname) fprintf(stderr, "%s: error: no shell63 model '%s' in the deck\n", deck, mname);
        else fprintf(stderr, "%s: error: no shell63 model in the deck\n", deck);
        rc = MS_ERR_INPUT;
        goto done;
    }
    if (lumped) {   /* the twin instead of the table */
        fea_twin tw;
        FILE *out = NULL;
        if (ms_twin_of_card(card, &L.d, &tw) || !(out = ms_open_out(outpath))) { rc = MS_ERR_INPUT; goto done; }
        fputs("model,parameter,value,unit\n", out);
        ms_twin_rows(out, card->name, &tw, v->numdgt);
        if (ms_close_out(out, outpath)) rc = MS_ERR_IO;
        goto done;
    }
    fea_card fc = {card->name, card->loc, card->n, card->kv};
    configured = 1;
    int bad = fea_model_configure(&fm, &fc, &L.d);
    fm.modes_only = 1;
    if (bad || fea_model_build(&fm, &L.d, &card->loc) ||
        fea_model_modes(&fm, n, 0, &L.d, &card->loc)) { rc = MS_ERR_INPUT; goto done; }
    double fcut = fm.modes_factor * fm.ftop;   /* the default modal basis's cut, for a sweep within ftop */
    int below = fea_count_below(&fm.sys, pow(2 * M_PI * fcut, 2));
    char area[64] = "no radiating set";
    if (fm.sys.area > 0) snprintf(area, sizeof area, "radiating area %.5e m^2", fm.sys.area);
    char count[32] = "?";
    if (below >= 0) snprintf(count, sizeof count, "%d", below);
    ms_note(&L.d, &card->loc, "model '%s': %d nodes, %d elements, %d free DOF, %s, mass %.5e kg; "
            "%s modes below %.6g Hz (modesfactor x ftop: the modal basis of a sweep within ftop)", card->name,
            fm.mesh.nn, fm.mesh.ne, fm.sys.n, area, fm.sys.mass, count, fcut);
    if (fm.modes.n < n)
        ms_note(&L.d, &card->loc, "model '%s' has %d modes (its %d free DOF less the drilling rotations, which carry "
                "no mass): all of them are printed", card->name, fm.modes.n, fm.sys.n);
    /* rigid-body motions come out at 0 Hz to rounding: a thousandth of the
     * first mode above 1 Hz or less */
    int rigid = 0, first = 0;
    while (first < fm.modes.n && sqrt(fabs(fm.modes.lambda[first])) / (2 * M_PI) <= 1) first++;
    double fe = first < fm.modes.n ? sqrt(fm.modes.lambda[first]) / (2 * M_PI) : 1e3;
    while (rigid < fm.modes.n && sqrt(fabs(fm.modes.lambda[rigid])) / (2 * M_PI) < 1e-3 * fe) rigid++;
    if (rigid)
        ms_note(&L.d, &card->loc, "model '%s': mode%s %s%d (0 Hz) %s rigid-body motion%s: %s", card->name,
                rigid > 1 ? "s" : "", rigid > 1 ? "1-" : "", rigid, rigid > 1 ? "are" : "is a", rigid > 1 ? "s" : "",
                fm.nfix == 0 ? (fm.fix_none ? "a free body (fix=none)" : "no fix= holds the body")
                             : "the constraints (fix=) leave them free");
    FILE *out = ms_open_out(outpath);
    if (!out) { rc = MS_ERR_INPUT; goto done; }
    write_modes(out, &fm, n, v->numdgt);
    if (ms_close_out(out, outpath)) rc = MS_ERR_IO;
    int wr = inp ? fea_write_inp(&fm, inp, n) : 0;
    if (wr == -2)
        fprintf(stderr, "msspice: error: --inp writes isotropic, elastic sheets only (one *ELASTIC a *SHELL SECTION): "
                "model '%s' has a laminate, an orthotropic or a viscoelastic material\n", card->name);
    else if (wr) fprintf(stderr, "msspice: error: cannot write '%s'\n", inp);
    if (wr) rc = MS_ERR_INPUT;
    for (int k = 0; k < fm.modes.n && k < n; k++) {   /* the printed modes, for the VTK file and the pictures */
        double *u = ms_xmalloc(sizeof(double) * 3 * (size_t)(fm.mesh.nn ? fm.mesh.nn : 1));
        double fk = sqrt(fabs(fm.modes.lambda[k])) / (2 * M_PI);
        fea_field_of(&fm.sys, fm.modes.phi + (size_t)k * fm.sys.n, u);
        char *name;
        if (asprintf(&name, "mode%d_%.6gHz", k + 1, fk) < 0) ms_oom();
        add_field(&fs, u, name);
        if (png && !rc) {
            char what[32], title[200];
            snprintf(what, sizeof what, "mode%d", k + 1);
            snprintf(title, sizeof title, "model %s: mode %d, %.6g Hz", card->name, k + 1, fk);
            char *path = png_path(png, what);
            if (ms_shape_png(&fm, u, path, title)) rc = MS_ERR_INPUT;
            free(path);
        }
    }
    if (nods && !rc) rc = ods(&fm, fods, nods, png, &fs, &L.d);
    if (vtk && !rc && fea_write_vtu_fields(&fm, vtk, fs.n, (const double *const *)fs.u, (const char *const *)fs.name)) {
        fprintf(stderr, "msspice: error: cannot write '%s'\n", vtk);
        rc = MS_ERR_INPUT;
    }
done:
    for (int k = 0; k < fs.n; k++) { free(fs.u[k]); free(fs.name[k]); }
    free(fs.u);
    free(fs.name);
    free(fods);
    if (configured) fea_model_free(&fm);
    ms_values_free(&v);
    ms_common_free(&cm);
    ms_loaded_free(&L);
    ms_arena_free(&arena);
    free(ov);
    free(defs);
    return rc;
}
