/* msspice fit FREE.zma [second measurement] [options]: Thiele-Small
 * identification (analyses/tsfit.c) from measured impedance curves; a CSV
 * report of every parameter with its standard error, a .subckt holding the
 * YDRIVER, the measured and fitted curves for msspice plot. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "../analyses/tsfit.h"
#include "../core/medium.h"
#include "../elements/driver.h"
#include "../util/csv.h"
#include "../util/sivalue.h"
#include "cli.h"

static const char *const coil_name[] = {"le", "rle", "lr2", "semi"};

typedef struct options {
    const char *free_path, *second_path, *out, *subckt, *curves, *plot, *name;
    int boxed, coil;             /* coil: index into coil_name */
    double x, sd, flo, fhi, temp, pressure, rho, c;
    int have_sd, have_rho, have_c;
} options;

static void row(FILE *f, const char *name, double v, double se, const char *unit)
{
    ms_csv_put_field(f, name);
    fputc(',', f);
    ms_csv_put_number(f, v, 10);
    fputc(',', f);
    if (isfinite(se)) ms_csv_put_number(f, se, 3);
    fprintf(f, ",%s\n", unit);
}

static int fit_file(const options *o, const char *path, ms_curve *c, ms_tsfit *r)
{
    ms_diag d;
    ms_diag_init(&d);
    int rc = ms_curve_read(c, path, NULL, NULL, &d, NULL);
    ms_diag_free(&d);
    if (rc) return -1;
    memset(r, 0, sizeof *r);
    r->coil = o->coil == 2 ? EL_COIL_LR2 : o->coil == 3 ? EL_COIL_SEMI : EL_COIL_RLE;
    r->lossy = o->coil == 1;
    r->flo = o->flo, r->fhi = o->fhi;
    char err[256];
    if (ms_tsfit_run(c, r, err, sizeof err)) {
        fprintf(stderr, "%s: error: %s\n", path, err);
        return -1;
    }
    return 0;
}

/* The data's noise over the fit's range: each point against the straight
 * line in ln f through its neighbours, relative to |Z| (complex where the
 * file has phase), the RMS over sqrt(1.5) (that of white noise of that
 * size; a smooth curve sampled densely adds only its curvature). */
static double noise_of(const ms_curve *c, const ms_tsfit *r)
{
    double sum = 0;
    int n = 0;
    for (int k = 1; k + 1 < c->n; k++) {
        if (c->f[k] < r->lo || c->f[k] > r->hi) continue;
        double x0 = log(c->f[k - 1]), x1 = log(c->f[k]), x2 = log(c->f[k + 1]), u = (x1 - x0) / (x2 - x0);
        double complex z[3];
        for (int j = 0; j < 3; j++)
            z[j] = c->phase ? c->mag[k - 1 + j] * cexp(I * c->phase[k - 1 + j] * M_PI / 180) : c->mag[k - 1 + j];
        double complex e = (z[1] - ((1 - u) * z[0] + u * z[2])) / cabs(z[1]);
        sum += creal(e * conj(e));
        n++;
    }
    return n ? sqrt(sum / n / 1.5) : 0;
}

/* The fit against the data's noise and against the other coil models: a
 * residual well above the noise, or another model that fits markedly
 * better, is a warning naming the better model and both residuals (LR-2
 * data fitted with a plain Le gives Re and Qes 10 % high at a residual
 * that looks small). */
static void judge(const options *o, const char *path, const ms_curve *c, const ms_tsfit *r)
{
    double noise = noise_of(c, r), best = r->resid_rms;
    int which = o->coil;
    for (int m = 0; m < 4; m++) {
        if (m == o->coil) continue;
        ms_tsfit t;
        memset(&t, 0, sizeof t);
        t.coil = m == 2 ? EL_COIL_LR2 : m == 3 ? EL_COIL_SEMI : EL_COIL_RLE;
        t.lossy = m == 1;
        t.flo = r->lo, t.fhi = r->hi;
        char err[256];
        if (ms_tsfit_run(c, &t, err, sizeof err)) continue;
        if (t.resid_rms < best) best = t.resid_rms, which = m;
    }
    int above = r->resid_rms > 5 * noise && r->resid_rms > 1e-3;
    int better = which != o->coil && best < r->resid_rms / 3 && r->resid_rms > 1e-4;
    if (better)
        fprintf(stderr, "%s: warning: the coil model %s fits the curve markedly better: residual %.3g %% against "
                "%.3g %% with --coil %s (the data's noise: %.2g %%): fit again with --coil %s\n", path,
                coil_name[which], 100 * best, 100 * r->resid_rms, coil_name[o->coil], 100 * noise, coil_name[which]);
    else if (above)
        fprintf(stderr, "%s: warning: the fit's residual, %.3g %%, is well above the data's noise, %.2g %%, and no "
                "coil model does better: the curve is not that of a driver in free air over %.4g to %.4g Hz "
                "(a box, a port, a resonance of its own: --range)\n", path, 100 * r->resid_rms, 100 * noise, r->lo,
                r->hi);
}

static void report_fit(FILE *f, const ms_tsfit *r, const char *suffix)
{
    static const char *const name[TS_NPAR] = {"re", "fs", "qms", "qes", "le", "rle", "l2", "r2", "ke", "n"};
    static const char *const unit[TS_NPAR] = {"ohm", "Hz", "", "", "H", "ohm", "H", "ohm", "ohm s^n", ""};
    char n[32];
    for (int i = 0; i < TS_NPAR; i++) {
        if (!r->used[i]) continue;
        snprintf(n, sizeof n, "%s%s", name[i], suffix);
        row(f, n, r->p[i], r->se[i], unit[i]);
    }
    snprintf(n, sizeof n, "qts%s", suffix);
    row(f, n, r->qts, NAN, "");
    snprintf(n, sizeof n, "residual_rms%s", suffix);
    row(f, n, r->resid_rms, NAN, "");
    snprintf(n, sizeof n, "fit_from%s", suffix), row(f, n, r->lo, NAN, "Hz");
    snprintf(n, sizeof n, "fit_to%s", suffix), row(f, n, r->hi, NAN, "Hz");
    snprintf(n, sizeof n, "points%s", suffix), row(f, n, r->npts, NAN, "");
    snprintf(n, sizeof n, "fs_3pt%s", suffix), row(f, n, r->tp_fs, NAN, "Hz");
    snprintf(n, sizeof n, "f1_3pt%s", suffix), row(f, n, r->tp_f1, NAN, "Hz");
    snprintf(n, sizeof n, "f2_3pt%s", suffix), row(f, n, r->tp_f2, NAN, "Hz");
    snprintf(n, sizeof n, "r0_3pt%s", suffix), row(f, n, r->tp_r0, NAN, "");
    snprintf(n, sizeof n, "qms_3pt%s", suffix), row(f, n, r->tp_qms, NAN, "");
    snprintf(n, sizeof n, "qes_3pt%s", suffix), row(f, n, r->tp_qes, NAN, "");
    snprintf(n, sizeof n, "qts_3pt%s", suffix), row(f, n, r->tp_qts, NAN, "");
}

/* The YDRIVER, in a .subckt to .include and place with X. */
static ms_status write_subckt(const options *o, const ms_tsfit *r, const ms_tsabs *a)
{
    FILE *f = ms_open_out(o->subckt);
    if (!f) return MS_ERR_INPUT;
    const double *p = r->p;
    fprintf(f, "* %s: fitted by msspice fit from %s%s%s\n", o->name, o->free_path, o->second_path ? " and " : "",
            o->second_path ? o->second_path : "");
    fprintf(f, ".subckt %s ep em front rear\nYDRIVER d ep em front rear re=%.6g", o->name, p[TS_RE]);
    switch (r->coil) {
    case EL_COIL_LR2: fprintf(f, " le=%.6g model=lr2 l2=%.6g r2=%.6g", p[TS_LE], p[TS_L2], p[TS_R2]); break;
    case EL_COIL_SEMI: fprintf(f, " model=semi ke=%.6g n=%.6g", p[TS_KE], p[TS_N]); break;
    default:
        fprintf(f, " le=%.6g", p[TS_LE]);
        if (r->lossy) fprintf(f, " rle=%.6g", p[TS_RLE]);
    }
    fprintf(f, " bl=%.6g mms=%.6g cms=%.6g rms=%.6g sd=%.6g\n.ends %s\n", a->p[TA_BL], a->p[TA_MMS], a->p[TA_CMS],
            a->p[TA_RMS], o->sd, o->name);
    return ms_close_out(f, o->subckt) ? MS_ERR_IO : MS_OK;
}

static ms_status write_curves(const options *o, const ms_curve *c, const ms_tsfit *r)
{
    FILE *f = ms_open_out(o->curves);
    if (!f) return MS_ERR_INPUT;
    fprintf(f, "freq,zm(measured)%s,zm(fit),zp(fit),residual\n", c->phase ? ",zp(measured)" : "");
    for (int k = 0; k < c->n; k++) {
        if (c->f[k] < r->lo || c->f[k] > r->hi) continue;
        double complex z = ms_tsfit_z(r, c->f[k]);
        double complex m = c->phase ? c->mag[k] * cexp(I * c->phase[k] * M_PI / 180) : c->mag[k];
        double v[6] = {c->f[k], c->mag[k], c->phase ? c->phase[k] : 0, cabs(z), carg(z) * 180 / M_PI,
                       c->phase ? cabs(z - m) / c->mag[k] : cabs(z) / c->mag[k] - 1};
        for (int i = 0; i < 6; i++) {
            if (i == 2 && !c->phase) continue;
            if (i) fputc(',', f);
            ms_csv_put_number(f, v[i], 10);
        }
        fputc('\n', f);
    }
    return ms_close_out(f, o->curves) ? MS_ERR_IO : MS_OK;
}

/* A value of the command line outside the plausible range of the YDRIVER
 * parameter it stands for: the warning a deck would get. */
static void plausible(const char *opt, const char *text, double v, const char *unit, double lo, double hi, const char *what)
{
    ms_diag d;
    ms_diag_init(&d);
    ms_si_plausible(&d, NULL, opt, what, text, v, unit, lo, hi);
    ms_diag_free(&d);
}

static ms_status parse(options *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->temp = 20, o->pressure = 101325, o->name = "fitted";
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int takes = !strcmp(a, "--mass") || !strcmp(a, "--box") || !strcmp(a, "--sd") || !strcmp(a, "--a") ||
                    !strcmp(a, "--coil") || !strcmp(a, "--range") || !strcmp(a, "--temp") || !strcmp(a, "--pressure") ||
                    !strcmp(a, "--rho") || !strcmp(a, "--c") || !strcmp(a, "-o") || !strcmp(a, "--subckt") ||
                    !strcmp(a, "--curves") || !strcmp(a, "--plot") || !strcmp(a, "--name");
        if (takes && i + 1 + (!strcmp(a, "--mass") || !strcmp(a, "--box")) >= argc) {
            fprintf(stderr, "msspice: error: %s needs %s\n", a,
                    !strcmp(a, "--mass") ? "a mass in kg and the loaded curve's file" :
                    !strcmp(a, "--box") ? "a volume in m^3 and the boxed curve's file" : "a value");
            return MS_ERR_INPUT;
        }
        double v;
        if (!strcmp(a, "--mass") || !strcmp(a, "--box")) {
            if (o->second_path) { fprintf(stderr, "msspice: error: one second measurement: --mass or --box\n"); return MS_ERR_INPUT; }
            if (ms_parse_si(a, argv[++i], a[2] == 'b' ? "m^3" : "kg", &o->x)) return MS_ERR_INPUT;
            if (!(o->x > 0)) { fprintf(stderr, "msspice: error: %s must be positive, got '%s'\n", a, argv[i]); return MS_ERR_INPUT; }
            o->boxed = a[2] == 'b';
            if (o->boxed) plausible(a, argv[i], o->x, "m^3", 1e-9, 10, "the box volume");
            else plausible(a, argv[i], o->x, "kg", 1e-7, 1, "the added mass");
            o->second_path = argv[++i];
        } else if (!strcmp(a, "--sd") || !strcmp(a, "--a")) {
            if (ms_parse_si(a, argv[++i], a[2] == 's' ? "m^2" : "m", &v)) return MS_ERR_INPUT;
            if (!(v > 0)) { fprintf(stderr, "msspice: error: %s must be positive, got '%s'\n", a, argv[i]); return MS_ERR_INPUT; }
            o->sd = a[2] == 's' ? v : M_PI * v * v;
            if (a[2] == 's') plausible(a, argv[i], v, "m^2", 1e-6, 1, "the diaphragm");
            else plausible(a, argv[i], v, "m", 0.0005, 0.6, "the diaphragm");
            o->have_sd = 1;
        } else if (!strcmp(a, "--coil")) {
            o->coil = -1;
            for (int k = 0; k < 4; k++) if (!strcmp(argv[i + 1], coil_name[k])) o->coil = k;
            if (o->coil < 0) { fprintf(stderr, "msspice: error: --coil takes le, rle, lr2 or semi, got '%s'\n", argv[i + 1]); return MS_ERR_INPUT; }
            i++;
        } else if (!strcmp(a, "--range")) {
            const char *s = argv[++i], *colon = strchr(s, ':');
            char lo[64];
            if (!colon || colon - s >= (long)sizeof lo || ms_parse_range_end(s, colon, "Hz", lo, &o->flo) ||
                ms_parse_si("--range", colon + 1, "Hz", &o->fhi) || !(o->fhi > o->flo) || !(o->flo > 0)) {
                fprintf(stderr, "msspice: error: --range takes LO:HI in Hz, 0 < LO < HI, got '%s'\n", s);
                return MS_ERR_INPUT;
            }
        } else if (!strcmp(a, "--temp") || !strcmp(a, "--pressure") || !strcmp(a, "--rho") || !strcmp(a, "--c")) {
            if (ms_parse_si(a, argv[++i], a[2] == 't' ? "C" : a[2] == 'p' ? "Pa" : a[2] == 'r' ? "kg/m^3" : "m/s", &v))
                return MS_ERR_INPUT;
            if (a[2] == 't') o->temp = v;
            else if (a[2] == 'p') o->pressure = v;
            else if (a[2] == 'r') o->rho = v, o->have_rho = 1;
            else o->c = v, o->have_c = 1;
        } else if (!strcmp(a, "-o")) o->out = argv[++i];
        else if (!strcmp(a, "--subckt")) o->subckt = argv[++i];
        else if (!strcmp(a, "--curves")) o->curves = argv[++i];
        else if (!strcmp(a, "--plot")) o->plot = argv[++i];
        else if (!strcmp(a, "--name")) o->name = argv[++i];
        else if (a[0] == '-' && a[1]) return ms_bad_option("fit", a);
        else if (!o->free_path) o->free_path = a;
        else { fprintf(stderr, "msspice: error: fit takes one free-air curve (a second one with --mass or --box)\n"); return MS_ERR_INPUT; }
    }
    if (!o->free_path) return ms_usage(stderr, MS_ERR_INPUT);
    if (o->second_path && !o->have_sd) {
        fprintf(stderr, "msspice: error: the absolute parameters need the diaphragm's area: --sd M2 or --a M\n");
        return MS_ERR_INPUT;
    }
    if (o->subckt && !o->second_path) {
        fprintf(stderr, "msspice: error: --subckt needs the absolute parameters: a second measurement, --mass or --box\n");
        return MS_ERR_INPUT;
    }
    return MS_OK;
}

ms_status ms_cmd_fit(int argc, char **argv)
{
    options o;
    ms_status rc = parse(&o, argc, argv);
    if (rc) return rc;
    ms_curve c1 = {0}, c2 = {0};
    ms_tsfit r1, r2;
    ms_tsabs ab;
    FILE *f = NULL;
    if (fit_file(&o, o.free_path, &c1, &r1) || (o.second_path && fit_file(&o, o.second_path, &c2, &r2))) { rc = MS_ERR_INPUT; goto done; }
    judge(&o, o.free_path, &c1, &r1);
    if (o.second_path) judge(&o, o.second_path, &c2, &r2);
    ms_medium m = {.temp = o.temp, .pressure = o.pressure, .rho = o.rho, .c = o.c};
    ms_medium_resolve(&m, o.have_rho, o.have_c);
    if (o.second_path) {
        char err[256];
        if (ms_tsabs_run(&r1, &r2, o.boxed, o.x, o.sd, m.rho, m.c, &ab, err, sizeof err)) {
            fprintf(stderr, "msspice: error: %s\n", err);
            rc = MS_ERR_INPUT;
            goto done;
        }
    }
    if (!(f = ms_open_out(o.out))) { rc = MS_ERR_INPUT; goto done; }
    fputs("parameter,value,stderr,unit\n", f);
    report_fit(f, &r1, "");
    if (o.second_path) {
        report_fit(f, &r2, o.boxed ? "_box" : "_mass");
        static const char *const name[TA_NPAR] = {"mms", "cms", "rms", "bl", "vas"};
        static const char *const unit[TA_NPAR] = {"kg", "m/N", "N s/m", "T m", "m^3"};
        for (int i = 0; i < TA_NPAR; i++) row(f, name[i], ab.p[i], ab.se[i], unit[i]);
        row(f, "sd", o.sd, NAN, "m^2");
        row(f, o.boxed ? "vb" : "added_mass", o.x, NAN, o.boxed ? "m^3" : "kg");
        row(f, "rho", m.rho, NAN, "kg/m^3");
        row(f, "c", m.c, NAN, "m/s");
    }
    if (ms_close_out(f, o.out)) rc = MS_ERR_IO;
    if (!rc && o.subckt) rc = write_subckt(&o, &r1, &ab);
    char tmp[4096];
    snprintf(tmp, sizeof tmp, "%s/msspice-fit-XXXXXX.csv", ms_tmpdir());
    if (!rc && o.plot && !o.curves) {   /* the curves for the plot only: a temporary file */
        int fd = mkstemps(tmp, 4);
        if (fd < 0) { fprintf(stderr, "msspice: error: cannot write a temporary file\n"); rc = MS_ERR_INPUT; }
        else { close(fd); o.curves = tmp; }
    }
    if (!rc && o.curves) rc = write_curves(&o, &c1, &r1);
    if (!rc && o.plot) {   /* measurement, fit and residual, drawn by msspice plot */
        char *av[] = {(char *)o.curves, "-o", (char *)o.plot, "--title", "msspice fit: measured and fitted impedance", NULL};
        rc = ms_cmd_plot(5, av);
    }
    if (o.curves == tmp) remove(tmp);
done:
    ms_curve_free(&c1);
    ms_curve_free(&c2);
    return rc;
}
