/* msspice align DRIVER (--sealed [qtc=Q] | --vented NAME) [--ql Q] [--port r=R [endcorr=K]]
 *                      [--driver NAME] [--drive V] [-o FILE] [--deck FILE]
 * The box of an alignment (app/alignment.h) for a driver: a deck with a
 * YDRIVER, a library holding one in a .subckt of four nodes (as msspice
 * driver import writes), or a driver file of another program (what
 * YDRIVER file= reads). Writes the figures as CSV (driver,parameter,value,
 * unit) and, with --deck, a deck of the box that measures its own fb or
 * fc and f3 (.meas). */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../core/common.h"
#include "../elements/driver.h"
#include "alignment.h"
#include "cli.h"

typedef struct opts {
    const char *path, *out, *deck, *driver, *vented;
    int sealed;
    double qtc, ql, r, endcorr, drive;
} opts;

/* A 4-node .subckt of the deck that holds a YDRIVER card: its name, or NULL. */
static const char *driver_subckt(const nl_subckt *sc)
{
    for (int i = 0; i < sc->subs.n; i++) {
        const nl_subckt *s = sc->subs.v[i];
        for (int j = 0; j < s->body.n && s->nport == 4; j++) {
            const nl_card *c = s->body.v[j];
            if (c->k == NL_C_ELEM && c->nit > 0 && !strcasecmp(c->it[0]->text, "ydriver")) return s->name;
        }
    }
    return NULL;
}

static const ms_elem *find_driver(const ms_values *v, const char *want)
{
    for (int i = 0; i < v->d->elems.n; i++) {
        const ms_elem *e = &v->el[i];
        if (e->type == &el_driver && (!want || !strcmp(e->name, want))) return e;
    }
    return NULL;
}

static int has_driver(ms_loaded *L, const char *want)
{
    if (!L->design) return 0;
    ms_common cm;
    ms_common_init(&cm, &L->d);
    ms_settings_env(&cm);
    ms_values *v = ms_design_eval(L->design, NULL, 0, &cm);
    int ok = v && !v->nerr && find_driver(v, want);
    ms_values_free(&v);
    ms_common_free(&cm);
    return ok;
}

/* Loads the driver: the file as a deck, its .subckt, or a driver file. 0 or 2;
 * label: the name its rows get (the .subckt's for a library, else the element's). */
static ms_status load(ms_loaded *L, const opts *o, char *label, size_t nlabel)
{
    *label = 0;
    if (!ms_load_text(L, o->path, NULL, MS_ELAB_NO_ANALYSIS, 1) && has_driver(L, o->driver)) return MS_OK;
    ms_loaded_free(L);
    char abs[PATH_MAX];
    if (!realpath(o->path, abs)) snprintf(abs, sizeof abs, "%s", o->path);
    char text[PATH_MAX + 640];
    ms_diag d;
    ms_diag_init(&d);
    d.quiet = 1;
    nl_deck *deck = nl_deck_load(o->path, &d);
    /* a library alone is "a deck without elements": its definitions still are there */
    const char *found = deck ? driver_subckt(&deck->top) : NULL;
    char subname[256];
    const char *sub = found ? (snprintf(subname, sizeof subname, "%s", found), subname) : NULL;
    if (sub) snprintf(text, sizeof text, "align\n.include \"%s\"\nX1 e 0 front rear %s\n.end\n", abs, sub);
    else snprintf(text, sizeof text, "align\nYDRIVER d e 0 front rear file=\"%s\"\n.end\n", abs);
    nl_deck_free(&deck);
    ms_diag_free(&d);
    /* the wrapper's own name: it includes the file by its absolute path */
    if (!ms_load_text(L, "msspice align", text, MS_ELAB_NO_ANALYSIS, 1) && has_driver(L, sub ? o->driver : NULL)) {
        if (sub) snprintf(label, nlabel, "%s", sub);
        return MS_OK;
    }
    ms_loaded_free(L);
    /* none of the three: the deck's own messages, or that it has no driver */
    ms_status rc = ms_load(L, o->path, MS_ELAB_NO_ANALYSIS);
    if (!rc) {
        if (o->driver) fprintf(stderr, "%s: error: no YDRIVER '%s' in the deck\n", o->path, o->driver);
        else fprintf(stderr, "%s: error: no YDRIVER in the deck, nor a .subckt holding one, and not a driver file\n",
                     o->path);
        rc = MS_ERR_INPUT;
    }
    return rc;
}

static int keyval(const char *arg, const char *key, double *v)
{
    size_t n = strlen(key);
    if (strncmp(arg, key, n) || arg[n] != '=') return 0;
    return ms_parse_num(key, arg + n + 1, v) ? -1 : 1;
}

static ms_status parse(int argc, char **argv, opts *o)
{
    *o = (opts){.qtc = 0.707, .ql = INFINITY, .endcorr = 0.85 + 0.61, .drive = 2.83};
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int k;
        if ((!strcmp(a, "-o") || !strcmp(a, "--deck") || !strcmp(a, "--vented") || !strcmp(a, "--driver") ||
             !strcmp(a, "--ql") || !strcmp(a, "--drive") || !strcmp(a, "--port")) && i + 1 >= argc) {
            fprintf(stderr, "msspice: error: %s needs a value\n", a);
            return MS_ERR_INPUT;
        }
        if (!strcmp(a, "-o")) o->out = argv[++i];
        else if (!strcmp(a, "--deck")) o->deck = argv[++i];
        else if (!strcmp(a, "--vented")) o->vented = argv[++i];
        else if (!strcmp(a, "--driver")) o->driver = argv[++i];
        else if (!strcmp(a, "--ql")) {
            if (ms_parse_num("--ql", argv[++i], &o->ql)) return MS_ERR_INPUT;
            if (!(o->ql > 0)) { fprintf(stderr, "msspice: error: --ql must be positive\n"); return MS_ERR_INPUT; }
        } else if (!strcmp(a, "--drive")) {
            if (ms_parse_num("--drive", argv[++i], &o->drive)) return MS_ERR_INPUT;
            if (!(o->drive > 0)) { fprintf(stderr, "msspice: error: --drive must be positive\n"); return MS_ERR_INPUT; }
        } else if (!strcmp(a, "--sealed")) {
            o->sealed = 1;
            if (i + 1 < argc && (k = keyval(argv[i + 1], "qtc", &o->qtc))) {
                if (k < 0) return MS_ERR_INPUT;
                i++;
            }
        } else if (!strcmp(a, "--port")) {
            while (i + 1 < argc && strchr(argv[i + 1], '=')) {
                const char *kv = argv[++i];
                if ((k = keyval(kv, "r", &o->r)) == 0) k = keyval(kv, "endcorr", &o->endcorr);
                if (k < 0) return MS_ERR_INPUT;
                if (k == 0) {
                    fprintf(stderr, "msspice: error: --port takes r=RADIUS and endcorr=K, not '%s'\n", kv);
                    return MS_ERR_INPUT;
                }
            }
            if (!(o->r > 0) || !(o->endcorr >= 0)) {
                fprintf(stderr, "msspice: error: --port needs r=RADIUS (m, positive) and endcorr=K not negative\n");
                return MS_ERR_INPUT;
            }
        } else if (a[0] == '-' && a[1]) return ms_bad_option("align", a);
        else if (!o->path) o->path = a;
        else { fprintf(stderr, "msspice: error: align takes one driver\n"); return MS_ERR_INPUT; }
    }
    if (!o->path) { fprintf(stderr, "msspice: error: align needs a driver (a deck, a library or a driver file)\n"); return MS_ERR_INPUT; }
    if (o->sealed == !!o->vented) {
        fprintf(stderr, "msspice: error: align needs one of --sealed [qtc=Q] and --vented ALIGNMENT\n");
        return MS_ERR_INPUT;
    }
    if (o->sealed && !(o->qtc > 0)) { fprintf(stderr, "msspice: error: qtc must be positive\n"); return MS_ERR_INPUT; }
    if (o->sealed && (!isinf(o->ql) || o->r > 0)) {
        fprintf(stderr, "msspice: error: --ql and --port belong to --vented\n");
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

typedef struct box {
    double vb, fb, fc, f3, r, l, ref;   /* fb: vented, fc: sealed */
} box;

/* The deck of the box: the driver on a baffle, the box behind it, measures of its tuning and f3. */
static ms_status write_deck(const opts *o, const ms_values *v, const ms_elem *drv, const char *name, const el_ts *t,
                      const box *b, const char *what)
{
    FILE *f = ms_open_out(o->deck);
    if (!f) return MS_ERR_INPUT;
    double c = v->med.c, ftop = 20 * fmax(t->fs, b->f3);
    /* below the ranges of the lumped box and vent, so that it runs without a warning */
    ftop = fmin(ftop, 0.9 * c / (6 * cbrt(b->vb)));
    if (b->r > 0) ftop = fmin(fmin(ftop, 0.9 * c / (8 * b->l)), 0.9 * 10 / b->r);
    double fbot = fmax(b->f3 / 10, b->r > 0 ? 1.2 * (0.01 / b->r) * (0.01 / b->r) : 0);
    fprintf(f, "* %s of driver '%s' (%s): written by msspice align\n", what, name, o->path);
    fprintf(f, "* msspice run %s --meas -\n", o->deck);
    fprintf(f, ".options rho=%.10g c=%.10g\n", v->med.rho, c);
    fprintf(f, "V1 e 0 AC %.10g\n", o->drive);
    el_driver_card(f, drv, "d", "e 0 front rear");
    fprintf(f, "YRADIATOR cone front 0 a=%.10g\n", t->a);
    if (b->r > 0) {
        fprintf(f, "YCAVITY box rear 0 v=%.10g", b->vb);
        if (!isinf(o->ql)) fprintf(f, " ql=%.10g", o->ql);
        fprintf(f, "\nYPORT vent rear 0 r=%.10g l=%.10g endcorr=%.10g\n", b->r, b->l, o->endcorr);
    } else
        fprintf(f, "YCAVITY box rear 0 v=%.10g\n", b->vb);
    fprintf(f, ".ac dec 1000 %.6g %.6g\n", fbot, ftop);
    const char *spl = b->r > 0 ? "spl(cone, vent)" : "spl(cone)";
    fprintf(f, ".print ac zm(v1) %s x(d)\n", spl);
    if (b->r > 0) {
        /* the tuning: where the cone moves least, between the two impedance peaks */
        fprintf(f, ".meas ac flo maxat zm(v1) from=%.6g to=%.6g\n", fmax(fbot, b->fb / 4), b->fb);
        fprintf(f, ".meas ac fhi maxat zm(v1) from=%.6g to=%.6g\n", b->fb, fmin(ftop, 4 * b->fb));
        fprintf(f, ".meas ac fb minat x(d) from=flo to=fhi\n");
    } else
        fprintf(f, ".meas ac fc maxat zm(v1) from=%.6g to=%.6g\n", fmax(fbot, b->fc / 3), fmin(ftop, 3 * b->fc));
    /* f3: 3 dB below the mass-controlled level of the driver on the baffle */
    fprintf(f, ".meas ac f3 when %s=%.10g rise=1\n.end\n", spl, b->ref - 3);
    return ms_close_out(f, o->deck) ? MS_ERR_IO : MS_OK;
}

static void row(FILE *f, const char *d, const char *name, double v, const char *unit, int dg)
{
    fprintf(f, "%s,%s,%.*e,%s\n", d, name, dg - 1, v, unit);
}

ms_status ms_cmd_align(int argc, char **argv)
{
    opts o;
    ms_status rc = parse(argc, argv, &o);
    if (rc) return rc;
    ms_loaded L;
    char label[256];
    if ((rc = load(&L, &o, label, sizeof label))) { ms_loaded_free(&L); return rc; }
    ms_common cm;
    ms_common_init(&cm, &L.d);
    ms_settings_env(&cm);
    ms_values *v = ms_design_eval(L.design, NULL, 0, &cm);
    const ms_elem *drv = find_driver(v, o.driver);   /* load() made sure of it */
    const char *name = *label ? label : drv->name;
    el_ts t;
    el_driver_ts(drv, &t);
    double c = v->med.c;
    box b = {0};
    char what[160], msg[256];
    ms_alignment al = {.qt = t.qts, .ql = o.ql};
    if (o.sealed) {
        if (!(o.qtc > t.qts)) {
            fprintf(stderr, "msspice: error: a closed box raises Qts: qtc=%g must be above the driver's Qts %.4g\n",
                    o.qtc, t.qts);
            rc = MS_ERR_INPUT;
            goto done;
        }
        double alpha, fc, f3;
        ms_alignment_sealed(t.qts, o.qtc, &alpha, &fc, &f3);
        b.vb = t.vas / alpha;
        b.fc = fc * t.fs;
        b.f3 = f3 * b.fc;
        snprintf(what, sizeof what, "closed box of Qtc %g (Small)", o.qtc);
    } else {
        if (ms_alignment_vented(o.vented, &al, msg, sizeof msg)) {
            fprintf(stderr, "msspice: error: %s\n", msg);
            rc = MS_ERR_INPUT;
            goto done;
        }
        b.vb = t.vas / al.alpha;
        b.fb = al.h * t.fs;
        b.f3 = al.f3 * t.fs;
        /* the vent: r given, or the area that keeps the air below 5 % of c at xmax, fb */
        b.r = o.r;
        if (!(b.r > 0)) {
            double xmax = el_driver_xmax(drv);
            if (!(xmax > 0)) {
                fprintf(stderr, "msspice: error: the vent needs --port r=RADIUS, or the driver's xmax= to size it\n");
                rc = MS_ERR_INPUT;
                goto done;
            }
            b.r = sqrt(2 * M_PI * b.fb * t.sd * xmax / (0.05 * c) / M_PI);
        }
        double S = M_PI * b.r * b.r, wb = 2 * M_PI * b.fb;
        b.l = c * c * S / (wb * wb * b.vb) - o.endcorr * b.r;
        if (!(b.l > 0)) {
            fprintf(stderr, "msspice: error: a vent of radius %g m is too narrow to tune %.4g m^3 to %.4g Hz: its end "
                    "corrections alone tune it lower: give a larger --port r=\n", b.r, b.vb, b.fb);
            rc = MS_ERR_INPUT;
            goto done;
        }
        if (b.l > c / (8 * b.fb))
            fprintf(stderr, "msspice: warning: the vent (r = %g m) is %.3g m long, more than an eighth of the wavelength "
                    "at fb: no longer a lumped mass; a narrower vent is shorter\n", b.r, b.l);
        snprintf(what, sizeof what, "%s alignment (QL = %g)", o.vented, o.ql);
    }
    b.ref = t.spl_1v + 20 * log10(o.drive);
    FILE *f = ms_open_out(o.out);
    if (!f) { rc = MS_ERR_INPUT; goto done; }
    int dg = v->numdgt;
    fputs("driver,parameter,value,unit\n", f);
    row(f, name, "qts", t.qts, "", dg);
    row(f, name, "vb", b.vb, "m^3", dg);
    row(f, name, "alpha", t.vas / b.vb, "", dg);
    if (o.sealed) {
        row(f, name, "qtc", o.qtc, "", dg);
        row(f, name, "fc", b.fc, "Hz", dg);
    } else {
        row(f, name, "ql", o.ql, "", dg);
        row(f, name, "fb", b.fb, "Hz", dg);
        row(f, name, "h", al.h, "", dg);
        row(f, name, "param", al.param, "", dg);
        row(f, name, "port_r", b.r, "m", dg);
        row(f, name, "port_l", b.l, "m", dg);
    }
    row(f, name, "f3", b.f3, "Hz", dg);
    row(f, name, "f3_fs", b.f3 / t.fs, "", dg);
    row(f, name, "spl_ref", b.ref, "dB", dg);
    if (ms_close_out(f, o.out)) rc = MS_ERR_IO;
    if (!rc && o.deck) rc = write_deck(&o, v, drv, name, &t, &b, what);
done:
    ms_values_free(&v);
    ms_common_free(&cm);
    ms_loaded_free(&L);
    return rc;
}
