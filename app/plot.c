/* msspice plot A.csv [B.csv ...]: sweeps drawn by gnuplot on log-frequency
 * axes, one panel per unit (levels in dB, impedances in ohm, excursion in
 * m, velocity in m/s, volume velocity in m^3/s, voltage, current, power,
 * group delay, the rest), phases on the right axis of their magnitude's
 * panel; the panels share their margins, so their frequency axes line up.
 * Every curve has a colour of its own across all panels; a stepped sweep
 * (the columns before freq are its stepped parameters) is one colour per
 * variant, named by its parameter values, in every panel, and the
 * quantities of one panel differ by their dash. */
#include <errno.h>
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>
#include "../util/csv.h"
#include "../io/curve.h"
#include "../util/xalloc.h"
#include "cli.h"
#include "frontplot.h"
#include "polarmap.h"
#include "../util/units.h"
#include "../core/design.h"
#include "../elements/registry.h"
#include "../elements/source_ac.h"

#define MAXFILES 16
#define MAXTITLED 24             /* curves of a panel named in its key; the rest only coloured */

/* time responses (msspice run --impulse): a panel of impulses and one of steps for each of pressures, impedances
 * and the rest (voltages, currents, motions) */
enum { P_DB, P_OHM, P_M, P_MS, P_M3S, P_V, P_A, P_W, P_S, P_IMP, P_STEP, P_ZIMP, P_ZSTEP, P_VIMP, P_VSTEP, P_OTHER, P_DIFF,
       NPANEL };
static const char *const panel_name[NPANEL] = {"dB", "ohm", "m", "m/s", "m^3/s", "V", "A", "W", "s", "impulse", "step",
                                               "zimpulse", "zstep", "vimpulse", "vstep", "other", "diff"};
static const char *const ylabel[NPANEL] = {"level (dB)", "impedance (ohm)", "excursion", "velocity",
                                           "volume velocity (m^3/s)", "voltage (V), force (N) or pressure (Pa)",
                                           "current (A)", "power", "group delay", "pressure impulse (Pa/s)",
                                           "pressure step (Pa)", "impedance impulse (ohm/s)", "impedance step (ohm)",
                                           "impulse (unit/s)", "step response (unit)", "",
                                           "difference: a - b (dB, deg), else (a - b)/|b|"};
/* tick labels for the quantity: SI prefixes where the unit takes them (10 mm, 2 ms), exponents for m^3/s */
static const char *const yformat[NPANEL] = {"%g", "%g", "%.0s %cm", "%.0s %cm/s", "%.0e", "%.0s %c", "%.0s %cA",
                                            "%.1s %cW", "%.3s %cs", "%g", "%g", "%g", "%g", "%g", "%g", "%g", "%g"};
/* the same on a linear axis of signed values (vr, vi, ir, ii) */
static const char *const yformat_lin[NPANEL] = {"%g", "%g", "%.1s %cm", "%.1s %cm/s", "%.1e", "%.1s %c", "%.1s %cA",
                                                "%.1s %cW", "%.3s %cs", "%g", "%g", "%g", "%g", "%g", "%g", "%g", "%g"};

static int starts(const char *h, const char *p) { return !strncmp(h, p, strlen(p)); }

static int is_phase(const char *h) { return starts(h, "zp(") || starts(h, "vp(") || starts(h, "ip(") || starts(h, "splp("); }
static int in_radians(const char *h) { return starts(h, "vp(") || starts(h, "ip("); }

/* magnitudes that span decades and are never negative: a logarithmic axis */
static int is_magnitude(const char *h)
{
    static const char *const m[] = {"vm(", "im(", "x(", "xpk(", "u(", "q(", "vxmax(", "pxmax(", NULL};
    for (int i = 0; m[i]; i++) if (starts(h, m[i])) return 1;
    return 0;
}

static int panel_of(const char *h)
{
    if (starts(h, "gd(") || starts(h, "egd(")) return P_S;
    if (starts(h, "impulse(") || starts(h, "step(")) {
        int imp = h[0] == 'i';
        const char *in = strchr(h, '(') + 1;
        if (starts(in, "spl(")) return imp ? P_IMP : P_STEP;
        if (starts(in, "z(")) return imp ? P_ZIMP : P_ZSTEP;
        return imp ? P_VIMP : P_VSTEP;
    }
    if (starts(h, "lw(") || starts(h, "swl(") || starts(h, "di(")) return P_DB;
    if (starts(h, "spl") || starts(h, "vdb(") || starts(h, "idb(") || starts(h, "vp(") || starts(h, "ip(")) return P_DB;
    if (starts(h, "zm(") || starts(h, "zr(") || starts(h, "zi(") || starts(h, "zp(")) return P_OHM;
    if (starts(h, "x(") || starts(h, "xpk(")) return P_M;
    if (starts(h, "u(")) return P_MS;
    if (starts(h, "q(")) return P_M3S;
    if (starts(h, "vm(") || starts(h, "vr(") || starts(h, "vi(") || starts(h, "vxmax(")) return P_V;
    if (starts(h, "im(") || starts(h, "ir(") || starts(h, "ii(")) return P_A;
    if (starts(h, "pin(") || starts(h, "pxmax(")) return P_W;
    return P_OTHER;
}

/* --yrange PANEL=LO:HI */
typedef struct yrange { int set; double lo, hi; } yrange;

/* What a deck says of its nodes (--deck): each one's domain in the
 * impedance analogy, and the node a lone unit current source drives (its
 * voltage is then the impedance seen there). */
enum { D_ELEC, D_MECH, D_ACOU };
typedef struct nodes { int n; int *domain; char **name; int driven; } nodes;

static int node_index(const nodes *nd, const char *name)
{
    for (int i = 0; i < nd->n; i++) if (!strcmp(nd->name[i], name)) return i;
    return -1;
}

/* Acoustic: the terminals of the acoustic elements, a YDRIVER's front and
 * rear, a YTRANSFORMER's secondary; mechanical: a YGYRATOR's secondary, a
 * YTRANSFORMER's primary, a YZFEA's terminals; then through R, L, C to
 * the nodes they join. */
static int read_deck(nodes *nd, const char *path)
{
    ms_loaded L;
    memset(nd, 0, sizeof *nd);
    if (ms_load(&L, path, MS_ELAB_NO_ANALYSIS)) { ms_loaded_free(&L); return -1; }
    const ms_design *dsn = L.design;
    nd->n = dsn->nnodes;
    nd->domain = ms_xcalloc((size_t)nd->n, sizeof *nd->domain);
    nd->name = ms_xcalloc((size_t)nd->n, sizeof *nd->name);
    for (int i = 0; i < nd->n; i++) nd->name[i] = ms_xstrdup(dsn->nodes.v[i]), nd->domain[i] = -1;
    static const struct { const ms_elem_type *t; int from, to, dom; } seed[] = {
        {&el_cavity, 0, 2, D_ACOU}, {&el_port, 0, 2, D_ACOU}, {&el_tube, 0, 2, D_ACOU}, {&el_slit, 0, 2, D_ACOU},
        {&el_perforate, 0, 2, D_ACOU}, {&el_screen, 0, 2, D_ACOU}, {&el_radiator, 0, 2, D_ACOU},
        {&el_waveguide, 0, 4, D_ACOU}, {&el_driver, 2, 4, D_ACOU}, {&el_transformer, 2, 4, D_ACOU},
        {&el_transformer, 0, 2, D_MECH}, {&el_gyrator, 2, 4, D_MECH}, {&el_zfea, 0, 2, D_MECH},
        {&el_zfea2, 0, 4, D_MECH}};
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_elem *e = &ms_design_elem(dsn, i)->e;
        for (size_t s = 0; s < sizeof seed / sizeof seed[0]; s++)
            if (e->type == seed[s].t)
                for (int t = seed[s].from; t < seed[s].to; t++) if (e->node[t] > 0) nd->domain[e->node[t]] = seed[s].dom;
    }
    for (int changed = 1; changed;) {   /* through R, L and C */
        changed = 0;
        for (int i = 0; i < dsn->elems.n; i++) {
            const ms_elem *e = &ms_design_elem(dsn, i)->e;
            if (e->type != &el_resistor && e->type != &el_inductor && e->type != &el_capacitor) continue;
            int a = e->node[0], b = e->node[1];
            if (a > 0 && b > 0 && nd->domain[a] != nd->domain[b]) {
                if (nd->domain[a] < 0) nd->domain[a] = nd->domain[b], changed = 1;
                else if (nd->domain[b] < 0) nd->domain[b] = nd->domain[a], changed = 1;
            }
        }
    }
    for (int i = 0; i < nd->n; i++) if (nd->domain[i] < 0) nd->domain[i] = D_ELEC;
    /* a unit current into one node, and no other source: that node's voltage is an impedance */
    int nsrc = 0, node = -1;
    for (int i = 0; i < dsn->elems.n; i++) {
        const ms_delem *de = ms_design_elem(dsn, i);
        if (de->e.type != &el_vsource && de->e.type != &el_isource) continue;
        nsrc++;
        double mag = NAN;
        if (de->e.type == &el_isource && de->e.given[SRC_ACMAG] && ms_delem_pv(de, SRC_ACMAG)->e->k == ME_NUM)
            mag = ms_delem_pv(de, SRC_ACMAG)->e->num;
        int gnd = de->e.node[0] == 0 ? 1 : de->e.node[1] == 0 ? 0 : -1;
        if (mag == 1 && gnd >= 0 && !(de->e.given[SRC_ACPHASE] && ms_delem_pv(de, SRC_ACPHASE)->e->num != 0))
            node = de->e.node[gnd];
    }
    nd->driven = nsrc == 1 ? node : -1;
    ms_loaded_free(&L);
    return 0;
}

static void nodes_free(nodes *nd)
{
    for (int i = 0; i < nd->n; i++) free(nd->name[i]);
    free(nd->name);
    free(nd->domain);
}

/* The label of the voltage panel from its columns' nodes (NULL: the generic one). */
static const char *volt_label(const nodes *nd, char **hdr, int ncols, const int *pan)
{
    int seen = -1, mixed = 0, all_driven = 1;
    for (int j = 0; j < ncols; j++) {
        if (pan[j] != P_V || !strchr(hdr[j], '(')) continue;
        char name[256];
        const char *a = strchr(hdr[j], '(') + 1;
        size_t n = strcspn(a, ",)");
        if (n >= sizeof name) return NULL;
        memcpy(name, a, n), name[n] = 0;
        int k = node_index(nd, name);
        if (k < 0) return NULL;
        if (seen >= 0 && nd->domain[k] != seen) mixed = 1;
        seen = nd->domain[k];
        all_driven &= k == nd->driven && a[n] == ')';
    }
    if (seen < 0 || mixed) return NULL;
    static const char *const what[3] = {"voltage (V)", "force (N)", "pressure (Pa)"};
    static const char *const imp[3] = {"impedance (ohm)", "mechanical impedance (N s/m)", "acoustic impedance (Pa s/m^3)"};
    return all_driven ? imp[seen] : what[seen];
}

static void quoted(FILE *g, const char *s) { ms_gnuplot_quoted(g, s); }

static const char *base(const char *p) { const char *s = strrchr(p, '/'); return s ? s + 1 : p; }

/* One input: its table, where freq is, and its variants (runs of rows with
 * the same stepped values). */
typedef struct input {
    const char *path;
    ms_table t;
    int freq;                    /* column of freq (of time, in msspice run --impulse's files) = number of stepped parameters */
    int time;                    /* a time response: time in s, not freq */
    int nvar, *first;            /* variant v: rows first[v] .. first[v+1]-1 */
    char data[4200];             /* the blocks gnuplot reads, one a variant */
} input;

static int same_step(const ms_table *t, int nk, int a, int b)
{
    for (int c = 0; c < nk; c++)
        if (t->v[(size_t)a * t->ncols + c] != t->v[(size_t)b * t->ncols + c]) return 0;
    return 1;
}

/* A measured curve (io/curve.h) as a table: freq, then zm(measured) and
 * zp(measured) for an impedance file (.zma), spl(measured) and
 * splp(measured) for a response file (.frd), so that it lands in the panels
 * of the simulated curves. */
static int read_measured(ms_table *t, const char *path)
{
    size_t n = strlen(path);
    const char *ext = n > 4 ? path + n - 4 : "";
    int z = !strcasecmp(ext, ".zma");
    if (!z && strcasecmp(ext, ".frd")) {
        fprintf(stderr, "%s: error: not a sweep (.csv) nor a measured curve (.zma impedance, .frd response)\n", path);
        return -1;
    }
    ms_diag d;
    ms_diag_init(&d);
    ms_curve c;
    int rc = ms_curve_read(&c, path, NULL, NULL, &d, NULL);
    ms_diag_free(&d);
    if (rc) return -1;
    memset(t, 0, sizeof *t);
    t->path = path;
    t->ncols = c.phase ? 3 : 2;
    t->nrows = c.n;
    t->hdr = ms_xmalloc(3 * sizeof *t->hdr);
    t->hdr[0] = ms_xstrdup("freq");
    t->hdr[1] = ms_xstrdup(z ? "zm(measured)" : "spl(measured)");
    if (c.phase) t->hdr[2] = ms_xstrdup(z ? "zp(measured)" : "splp(measured)");
    t->v = ms_xmalloc((size_t)c.n * 3 * sizeof *t->v);
    t->empty = ms_xcalloc((size_t)c.n * 3, 1);
    for (int k = 0; k < c.n; k++) {
        double *r = t->v + (size_t)k * (size_t)t->ncols;
        r[0] = c.f[k], r[1] = c.mag[k];
        if (c.phase) r[2] = c.phase[k];
    }
    ms_curve_free(&c);
    return 0;
}

static int load(input *in, const char *path)
{
    in->path = path;
    size_t n = strlen(path);
    int csv = n > 4 && !strcasecmp(path + n - 4, ".csv");
    if (csv ? ms_table_read(&in->t, path, stderr) : read_measured(&in->t, path)) return -1;
    in->freq = ms_table_col(&in->t, "freq");
    if (in->freq < 0 && (in->freq = ms_table_col(&in->t, "time")) >= 0) in->time = 1;
    if (in->freq < 0) {
        fprintf(stderr, "%s:1:1: error: not an msspice sweep (no 'freq' column) nor time responses (no 'time')\n", path);
        return -1;
    }
    in->first = ms_xmalloc(((size_t)in->t.nrows + 1) * sizeof *in->first);
    for (int k = 0; k < in->t.nrows; k++)
        if (k == 0 || !same_step(&in->t, in->freq, k - 1, k)) in->first[in->nvar++] = k;
    in->first[in->nvar] = in->t.nrows;
    /* gnuplot's data: one block a variant, blocks apart by two blank lines */
    snprintf(in->data, sizeof in->data, "%s/msspice-plot-XXXXXX", ms_tmpdir());
    int fd = mkstemp(in->data);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        fprintf(stderr, "msspice: error: cannot write a temporary file: %s\n", strerror(errno));
        in->data[0] = 0;
        return -1;
    }
    for (int v = 0; v < in->nvar; v++) {
        if (v) fputs("\n\n", f);
        for (int k = in->first[v]; k < in->first[v + 1]; k++) {
            for (int c = in->freq; c < in->t.ncols; c++) {
                double x = in->t.v[(size_t)k * in->t.ncols + c];
                fprintf(f, c > in->freq ? " %.17g" : "%.17g", x);
            }
            fputc('\n', f);
        }
    }
    return fclose(f) ? -1 : 0;
}

/* "vb=3e-06, lp=0.028": variant v's parameter values. */
static void variant_name(const input *in, int v, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = 0;
    for (int c = 0; c < in->freq && n < cap; c++)
        n += (size_t)snprintf(buf + n, cap - n, "%s%s=%.6g", c ? ", " : "", in->t.hdr[c], in->t.v[(size_t)in->first[v] * in->t.ncols + c]);
}

/* What a plot draws: the inputs, the columns asked for, the difference panel. */
typedef struct view {
    const char *const *cols;     /* --columns globs (NULL-terminated; none: every column) */
    int ncols;
    int diff;                    /* --diff: a panel of a - b of the first two inputs */
    const nodes *deck;           /* --deck: the nodes' domains (NULL: none) */
    char diffdata[4200];         /* that panel's data */
    int ndiff;
    char **diffname;             /* its columns' titles */
} view;

static char *xasprintf(const char *fmt, const char *a, const char *b)
{
    char *s;
    if (asprintf(&s, fmt, a, b) < 0) ms_oom();
    return s;
}

static int wanted(const view *vw, const char *h)
{
    if (!vw->ncols) return 1;
    for (int i = 0; i < vw->ncols; i++) if (!fnmatch(vw->cols[i], h, FNM_CASEFOLD)) return 1;
    return 0;
}

/* A dB panel's axis: from its curves' top (on 10 dB) down to their bottom,
 * 80 dB at most (a level 150 dB below the others, or -inf, is not the
 * scale), 20 dB at least. */
static void db_range(const input *in, int nf, int *const *pan, double *lo, double *hi)
{
    double top = -INFINITY, bot = INFINITY;
    for (int i = 0; i < nf; i++)
        for (int j = in[i].freq + 1; j < in[i].t.ncols; j++) {
            if (pan[i][j] != P_DB || is_phase(in[i].t.hdr[j])) continue;
            for (int k = 0; k < in[i].t.nrows; k++) {
                double y = in[i].t.v[(size_t)k * in[i].t.ncols + j];
                if (isfinite(y)) top = fmax(top, y), bot = fmin(bot, y);
            }
        }
    if (!isfinite(top)) { *lo = *hi = NAN; return; }
    *hi = 10 * ceil(top / 10 - 1e-9) + 0.0;   /* + 0.0: no -0 */
    *lo = fmax(10 * floor(bot / 10), *hi - 80) + 0.0;
    if (*hi - *lo < 20) *lo = *hi - 20;
}

/* The difference panel's data: for each column both of the first two
 * inputs have, at the rows they share (the first input's frequencies, the
 * second's by their row), a - b where msspice diff takes an absolute
 * tolerance (levels in dB, phases), else (a - b)/|b|. */
static int diff_data(const input *in, view *vw)
{
    const input *a = &in[0], *b = &in[1];
    if (a->t.nrows != b->t.nrows || a->freq != b->freq) {
        fprintf(stderr, "msspice: error: --diff needs two sweeps of the same rows (%s has %d, %s %d)\n", a->path,
                a->t.nrows, b->path, b->t.nrows);
        return -1;
    }
    snprintf(vw->diffdata, sizeof vw->diffdata, "%s/msspice-plot-XXXXXX", ms_tmpdir());
    int fd = mkstemp(vw->diffdata);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) { vw->diffdata[0] = 0; return -1; }
    int *bj = ms_xmalloc((size_t)a->t.ncols * sizeof *bj);
    vw->diffname = ms_xcalloc((size_t)a->t.ncols, sizeof *vw->diffname);
    vw->ndiff = 0;
    for (int j = a->freq + 1; j < a->t.ncols; j++) {
        bj[j] = ms_table_col(&b->t, a->t.hdr[j]);
        if (bj[j] >= 0 && wanted(vw, a->t.hdr[j])) {
            int abs_ = panel_of(a->t.hdr[j]) == P_DB || is_phase(a->t.hdr[j]);
            vw->diffname[vw->ndiff++] = xasprintf("%s %s", a->t.hdr[j], abs_ ? "a - b" : "(a - b)/|b|");
        } else bj[j] = -1;
    }
    for (int v = 0; v < a->nvar; v++) {
        if (v) fputs("\n\n", f);
        for (int k = a->first[v]; k < a->first[v + 1]; k++) {
            fprintf(f, "%.17g", a->t.v[(size_t)k * a->t.ncols + a->freq]);
            for (int j = a->freq + 1; j < a->t.ncols; j++) {
                if (bj[j] < 0) continue;
                double x = a->t.v[(size_t)k * a->t.ncols + j], y = b->t.v[(size_t)k * b->t.ncols + bj[j]];
                int abs_ = panel_of(a->t.hdr[j]) == P_DB || is_phase(a->t.hdr[j]);
                fprintf(f, " %.17g", abs_ ? x - y : (x - y) / fabs(y));
            }
            fputc('\n', f);
        }
    }
    free(bj);
    return fclose(f) ? -1 : 0;
}

static ms_status plot(input *in, int nf, const char *out, const char *title, const yrange *yr, const char *script, view *vw)
{
    /* a phase goes with its magnitude's panel, or with the others if that
     * panel has no magnitude; magnitudes alone get a logarithmic axis */
    int used[NPANEL] = {0}, phase[NPANEL] = {0}, mag[NPANEL] = {0}, rad[NPANEL] = {0}, deg[NPANEL] = {0}, npanel = 0;
    int loglin[NPANEL], nin[NPANEL] = {0};
    for (int pn = 0; pn < NPANEL; pn++) loglin[pn] = 1;
    int **pan = ms_xcalloc((size_t)nf, sizeof *pan);
    for (int i = 0; i < nf; i++)
        for (int j = in[i].freq + 1; j < in[i].t.ncols; j++)
            if (wanted(vw, in[i].t.hdr[j])) mag[panel_of(in[i].t.hdr[j])] |= !is_phase(in[i].t.hdr[j]);
    size_t longest = 0;          /* the longest key entry, in characters */
    for (int i = 0; i < nf; i++) {
        pan[i] = ms_xcalloc((size_t)in[i].t.ncols, sizeof **pan);
        for (int j = in[i].freq + 1; j < in[i].t.ncols; j++) {
            const char *h = in[i].t.hdr[j];
            pan[i][j] = -1;
            if (!wanted(vw, h)) continue;
            int pn = panel_of(h);
            if (is_phase(h) && !mag[pn]) pn = P_OTHER;
            pan[i][j] = pn;
            used[pn] = 1;
            nin[pn] += in[i].nvar;
            phase[pn] |= is_phase(h);
            if (is_phase(h)) { rad[pn] |= in_radians(h); deg[pn] |= !in_radians(h); }
            else if (!is_magnitude(h)) loglin[pn] = 0;
            char vn[400];
            variant_name(&in[i], in[i].nvar - 1, vn, sizeof vn);
            size_t len = strlen(h) + strlen(vn) + 1 + (nf > 1 ? strlen(base(in[i].path)) + 1 : 0);
            if (len > longest) longest = len;
        }
    }
    if (vw->diff) {
        used[P_DIFF] = vw->ndiff > 0;
        nin[P_DIFF] = vw->ndiff * in[0].nvar;
        for (int q = 0; q < vw->ndiff; q++) longest = strlen(vw->diffname[q]) > longest ? strlen(vw->diffname[q]) : longest;
    }
    for (int pn = 0; pn < NPANEL; pn++) npanel += used[pn];
    for (int i = 1; i < nf; i++)
        if (in[i].time != in[0].time) {
            fprintf(stderr, "msspice: error: '%s' and '%s': sweeps and time responses do not share axes\n", in[0].path,
                    in[i].path);
            for (int k = 0; k < nf; k++) free(pan[k]);
            free(pan);
            return MS_ERR_INPUT;
        }
    int tm = in[0].time;   /* time responses: a linear time axis in ms */
    if (!npanel) {
        fprintf(stderr, "msspice: error: --columns selects no column to draw\n");
        for (int i = 0; i < nf; i++) free(pan[i]);
        free(pan);
        return MS_ERR_INPUT;
    }
    const char *ext = strrchr(out, '.');
    const char *term;
    int height = npanel <= 3 ? 620 : 210 * npanel;   /* a panel stays readable */
    if (ext && !strcmp(ext, ".png")) term = "pngcairo size 1000,%d font 'sans,10'";
    else if (ext && !strcmp(ext, ".svg")) term = "svg size 1000,%d dynamic font 'sans,10'";
    else {
        fprintf(stderr, "msspice: error: output '%s' must end in .png or .svg\n", out);
        for (int i = 0; i < nf; i++) free(pan[i]);
        free(pan);
        return MS_ERR_INPUT;
    }
    /* The key stands right of the panels and of their right-hand axis, never
     * over them: the panels' right edge moves left for the longest entry
     * (8 pixels a character at 10 points, and 6 for the line sample), at
     * most to 0.45 of the width, entries longer than that cut; a panel
     * names as many curves as its plot's height holds (16 pixels a line, in
     * one column), the rest are counted in its last entry. */
    int anyphase = 0;
    for (int pn = 0; pn < NPANEL; pn++) anyphase |= used[pn] && phase[pn];
    double y2room = anyphase ? 0.075 : 0.015, keyw = ((double)longest + 6) * 8 / 1000;
    double rmargin = 0.98 - keyw - y2room;
    if (rmargin > 0.80) rmargin = 0.80;
    if (rmargin < 0.45) rmargin = 0.45;
    size_t maxchars = (size_t)floor((0.98 - rmargin - y2room) * 1000 / 8 + 0.5) - 6;
    int rows = (int)(((double)height / npanel - 75) / 16);
    if (rows > MAXTITLED) rows = MAXTITLED;
    if (rows < 2) rows = 2;
    char errpath[sizeof in[0].data] = "";
    FILE *g;
    if (script) g = fopen(script, "w");
    else {   /* gnuplot's own messages to a file: shown if it fails, not otherwise */
        snprintf(errpath, sizeof errpath, "%s/msspice-gnuplot-XXXXXX", ms_tmpdir());
        int fd = mkstemp(errpath);
        if (fd >= 0) close(fd);
        char *cmd = xasprintf("gnuplot 2> '%s'%s", errpath, "");
        g = fd >= 0 ? popen(cmd, "w") : NULL;
        free(cmd);
    }
    if (!g) {
        if (script) fprintf(stderr, "msspice: error: cannot write '%s': %s\n", script, strerror(errno));
        else fprintf(stderr, "msspice: error: cannot run gnuplot\n");
        if (errpath[0]) unlink(errpath);
        for (int i = 0; i < nf; i++) free(pan[i]);
        free(pan);
        return script ? MS_ERR_INPUT : MS_ERR_IO;   /* no gnuplot: the output not made */
    }
    fputs("set terminal ", g);
    fprintf(g, term, height);
    fputs(" noenhanced\nset output ", g);
    quoted(g, out);
    /* time responses: each family's panels (impulse and step) span the times where its impulses live, above
     * 1e-3 of their peak, and a tenth of that span around */
    double tlo[NPANEL], thi[NPANEL];
    for (int pn = 0; pn < NPANEL; pn++) tlo[pn] = INFINITY, thi[pn] = -INFINITY;
    for (int fam = P_IMP; tm && fam <= P_VIMP; fam += 2) {
        double peak = 0, t0 = INFINITY, t1 = -INFINITY;
        for (int pass = 0; pass < 2; pass++)
            for (int i = 0; i < nf; i++)
                for (int j = in[i].freq + 1; j < in[i].t.ncols; j++) {
                    if (pan[i][j] != fam) continue;
                    for (int k = 0; k < in[i].t.nrows; k++) {
                        double v = fabs(in[i].t.v[(size_t)k * in[i].t.ncols + j]), t = in[i].t.v[(size_t)k * in[i].t.ncols + in[i].freq];
                        if (!pass) peak = fmax(peak, v);
                        else if (v >= 1e-3 * peak) t0 = fmin(t0, t), t1 = fmax(t1, t);
                    }
                }
        tlo[fam] = tlo[fam + 1] = t0, thi[fam] = thi[fam + 1] = t1;
    }
    if (tm) fputs("\nunset logscale x\nset grid xtics mxtics ytics\nset xlabel 'time (ms)'\n", g);
    else fputs("\nset logscale x\nset autoscale xfix\nset grid xtics mxtics ytics\n"
               "set xlabel 'frequency (Hz)'\nset format x '%.0s%c'\n", g);
    fprintf(g, "set key at screen %.4f, graph 1 left top vertical Left reverse samplen 3 spacing 1 maxrows %d\n",
            rmargin + y2room, rows);
    if (title) { fputs("set title ", g); quoted(g, title); fputc('\n', g); }
    int stepped = 0;
    for (int i = 0; i < nf; i++) stepped |= in[i].freq > 0;
    if (npanel > 1) fprintf(g, "set multiplot layout %d,1%s\n", npanel, title ? " title ''" : "");
    /* the same margins in every panel: their frequency axes line up whatever their keys */
    fprintf(g, "set lmargin at screen 0.09\nset rmargin at screen %.4f\n", rmargin);
    int ncurve = 0;              /* across the panels: a curve's colour is its own */
    for (int pn = 0; pn < NPANEL; pn++) {
        if (!used[pn]) continue;
        const char *yl = ylabel[pn];
        if (pn == P_V && vw->deck) {
            const char *l = volt_label(vw->deck, in[0].t.hdr, in[0].t.ncols, pan[0]);
            if (l) yl = l;
        }
        fprintf(g, "set ylabel '%s'\n", yl);
        if (tm && thi[pn] > tlo[pn])
            fprintf(g, "set xrange [%.10g:%.10g]\n", 1000 * (tlo[pn] - 0.1 * (thi[pn] - tlo[pn])),
                    1000 * (thi[pn] + 0.1 * (thi[pn] - tlo[pn])));
        else if (tm) fputs("set autoscale xfix\n", g);
        int logy = loglin[pn] && pn != P_DB && pn != P_OHM && pn != P_S && pn != P_DIFF && !(pn >= P_IMP && pn <= P_VSTEP);
        fputs(logy ? "set logscale y\n" : "unset logscale y\n", g);
        fprintf(g, "set format y '%s'\n", logy ? yformat[pn] : yformat_lin[pn]);
        double lo, hi;
        if (yr[pn].set) fprintf(g, "set yrange [%.10g:%.10g]\n", yr[pn].lo, yr[pn].hi);
        else if (pn == P_DB && (db_range(in, nf, pan, &lo, &hi), isfinite(lo)))
            fprintf(g, "set yrange [%.10g:%.10g]\n", lo, hi);
        else fputs("set autoscale y\n", g);
        if (phase[pn])
            fprintf(g, "set y2label 'phase (%s)'\nset y2tics\nset ytics nomirror\nset format y2 '%%g'\n",
                    rad[pn] && deg[pn] ? "deg; vp, ip in rad" : rad[pn] ? "rad" : "deg");
        else fputs("unset y2label\nunset y2tics\nset ytics mirror\n", g);
        fputs("plot ", g);
        /* without stepped files every curve has a colour of its own and
         * phases are dashed; with them a colour is a variant (in every
         * panel) and a dash a quantity */
        static const int dashes[] = {1, 4, 5, 3};
        int first = 1, ntitled = 0, vbase = 0, total = nin[pn];
        if (pn == P_DIFF) {
            for (int v = 0; v < in[0].nvar; v++)
                for (int q = 0; q < vw->ndiff; q++) {
                    if (!first) fputs(", ", g);
                    first = 0;
                    quoted(g, vw->diffdata);
                    fprintf(g, " index %d using 1:%d with lines lw 1.5 lc %d dt %d ", v, q + 2,
                            (stepped ? v : ncurve) + 1, stepped ? dashes[q % 4] : 1);
                    ncurve++;
                    char vn[400], t[600];
                    variant_name(&in[0], v, vn, sizeof vn);
                    snprintf(t, sizeof t, "%s%s%s", vw->diffname[q], vn[0] ? " " : "", vn);
                    if (ntitled++ >= rows - (total > rows)) { fputs("notitle", g); continue; }
                    fputs("title ", g);
                    quoted(g, t);
                }
        }
        for (int i = 0; i < nf && pn != P_DIFF; i++) {
            for (int v = 0; v < in[i].nvar; v++) {
                int nq = 0;
                for (int j = in[i].freq + 1; j < in[i].t.ncols; j++) {
                    if (pan[i][j] != pn) continue;
                    if (!first) fputs(", ", g);
                    first = 0;
                    quoted(g, in[i].data);
                    int ph = is_phase(in[i].t.hdr[j]);
                    int lc = stepped ? vbase + v : ncurve, dt = ph ? 2 : stepped ? dashes[nq % 4] : 1;
                    fprintf(g, " index %d using %s:%d with lines lw 1.5 lc %d dt %d%s ", v, tm ? "($1*1000)" : "1",
                            j - in[i].freq + 1, lc + 1, dt, ph ? " axes x1y2" : "");
                    nq++;
                    ncurve++;
                    if (ntitled++ >= rows - (total > rows)) { fputs("notitle", g); continue; }
                    char t[600], vn[400];
                    variant_name(&in[i], v, vn, sizeof vn);
                    snprintf(t, sizeof t, "%s%s%s%s%s", nf > 1 ? base(in[i].path) : "", nf > 1 ? " " : "", in[i].t.hdr[j],
                             vn[0] ? " " : "", vn);
                    if (strlen(t) > maxchars && maxchars > 3) strcpy(t + maxchars - 3, "...");
                    fputs("title ", g);
                    quoted(g, t);
                }
            }
            vbase += in[i].nvar;
        }
        if (total > rows) fprintf(g, ", keyentry with lines lc rgb 'white' title '... and %d more curves'", total - rows + 1);
        fputc('\n', g);
        if (pn == P_DB && title) fputs("unset title\n", g);
    }
    if (npanel > 1) fputs("unset multiplot\n", g);
    for (int i = 0; i < nf; i++) free(pan[i]);
    free(pan);
    if (script) return fclose(g) ? MS_ERR_INPUT : MS_OK;
    int st = pclose(g);
    if (st != 0) {
        FILE *e = fopen(errpath, "r");
        char line[512];
        while (e && fgets(line, sizeof line, e)) fputs(line, stderr);
        if (e) fclose(e);
        fprintf(stderr, "msspice: error: gnuplot failed (status %d)\n", st);
    }
    unlink(errpath);
    return st != 0 ? MS_ERR_IO : MS_OK;
}

/* "dB=40:110" */
static int parse_yrange(const char *s, yrange *yr)
{
    const char *eq = strchr(s, '=');
    if (!eq) return -1;
    int pn = -1;
    for (int i = 0; i < NPANEL; i++)
        if ((size_t)(eq - s) == strlen(panel_name[i]) && !strncmp(s, panel_name[i], (size_t)(eq - s))) pn = i;
    const char *colon = strchr(eq + 1, ':');
    char lo_s[64];
    double lo, hi;
    const char *trap;
    if (pn < 0 || !colon || colon - (eq + 1) >= (long)sizeof lo_s) return -1;
    memcpy(lo_s, eq + 1, (size_t)(colon - (eq + 1)));
    lo_s[colon - (eq + 1)] = 0;
    /* SPICE numbers, as in a deck: m=10u:10m */
    if (ms_parse_number(lo_s, &lo, &trap) != 1 || ms_parse_number(colon + 1, &hi, &trap) != 1 || !(hi > lo)) return -1;
    yr[pn] = (yrange){1, lo, hi};
    return 0;
}

ms_status ms_cmd_plot(int argc, char **argv)
{
    const char *files[MAXFILES], *out = NULL, *title = NULL, *script = NULL, *deck = NULL;
    const char **cols = ms_xcalloc((size_t)argc + 1, sizeof *cols);
    yrange yr[NPANEL] = {{0}};
    view vw = {.cols = cols};
    int nf = 0, polar = 0;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--title") && i + 1 < argc) title = argv[++i];
        else if (!strcmp(argv[i], "--script") && i + 1 < argc) script = argv[++i];
        else if (!strcmp(argv[i], "--columns") && i + 1 < argc) cols[vw.ncols++] = argv[++i];
        else if (!strcmp(argv[i], "--deck") && i + 1 < argc) deck = argv[++i];
        else if (!strcmp(argv[i], "--diff")) vw.diff = 1;
        else if (!strcmp(argv[i], "--polar")) polar = 1;
        else if (!strcmp(argv[i], "--yrange") && i + 1 < argc) {
            if (parse_yrange(argv[++i], yr)) {
                fprintf(stderr, "msspice: error: --yrange takes PANEL=LO:HI with LO < HI and PANEL one of dB, ohm, m, "
                        "m/s, m^3/s, V, A, W, s, impulse, step, zimpulse, zstep, vimpulse, vstep, other, diff (as --yrange "
                        "dB=40:110), got '%s'\n", argv[i]);
                free(cols);
                return MS_ERR_INPUT;
            }
        }
        else if (argv[i][0] == '-' && argv[i][1]) { free(cols); return ms_bad_option("plot", argv[i]); }
        else if (nf < MAXFILES) files[nf++] = argv[i];
        else { fprintf(stderr, "msspice: error: at most %d files to overlay\n", MAXFILES); free(cols); return MS_ERR_INPUT; }
    }
    if (!nf) { free(cols); return ms_usage(stderr, MS_ERR_INPUT); }
    if (vw.diff && nf != 2) {
        fprintf(stderr, "msspice: error: --diff draws the difference of two files: give two, got %d\n", nf);
        free(cols);
        return MS_ERR_INPUT;
    }
    nodes nd;
    if (deck && read_deck(&nd, deck)) { free(cols); return MS_ERR_INPUT; }
    if (deck) vw.deck = &nd;
    char *def = NULL;
    if (!out) {   /* a.csv -> a.png */
        def = ms_xmalloc(strlen(files[0]) + 5);
        strcpy(def, files[0]);
        char *dot = strrchr(def, '.');
        if (dot && !strchr(dot, '/')) *dot = 0;
        strcat(def, ".png");
        out = def;
    }
    if (ms_is_front_file(files[0])) {   /* a pareto search's history (msspice run --opt FILE) */
        ms_status rc = nf == 1 && !vw.diff && !polar && !deck
                     ? ms_plot_front(files[0], vw.cols, vw.ncols, out, title, script)
                     : (fprintf(stderr, "msspice: error: a pareto history is drawn alone (with -o, --title, --columns, --script)\n"), MS_ERR_INPUT);
        if (deck) nodes_free(&nd);
        free(cols);
        free(def);
        return rc;
    }
    input in[MAXFILES] = {{0}};
    ms_status rc = MS_OK;
    for (int i = 0; i < nf && !rc; i++)
        if (load(&in[i], files[i])) rc = MS_ERR_INPUT;
    for (int q = 0; q < vw.ncols && !rc; q++) {   /* a glob that names no column is a typo */
        int any = 0;
        for (int f = 0; f < nf; f++)
            for (int c = in[f].freq + 1; c < in[f].t.ncols; c++) any |= !fnmatch(cols[q], in[f].t.hdr[c], FNM_CASEFOLD);
        if (any) continue;
        fprintf(stderr, "msspice: error: --columns '%s' matches no column; the columns are", cols[q]);
        for (int c = in[0].freq + 1; c < in[0].t.ncols; c++) fprintf(stderr, "%s %s", c > in[0].freq + 1 ? "," : "", in[0].t.hdr[c]);
        fputc('\n', stderr);
        rc = MS_ERR_INPUT;
    }
    if (!rc && polar) {   /* a polar map: one file stepped over one parameter, its first spl() column (or --columns') */
        int col = -1;
        for (int c = in[0].freq + 1; c < in[0].t.ncols && col < 0; c++)
            if (!strncmp(in[0].t.hdr[c], "spl(", 4) && wanted(&vw, in[0].t.hdr[c])) col = c;
        if (nf != 1 || in[0].freq != 1 || in[0].time || col < 0) {
            fprintf(stderr, "msspice: error: --polar draws one sweep stepped over one parameter (the angle: .step param "
                    "ang -180 180 10 with spl(..., angle={ang})) that has an spl() column\n");
            rc = MS_ERR_INPUT;
        } else rc = ms_plot_polar(&in[0].t, in[0].first, in[0].nvar, col, out, title, script);
        polar = 2;
    }
    if (!rc && vw.diff && diff_data(in, &vw)) rc = MS_ERR_INPUT;
    /* --script: the gnuplot commands to a file, the data beside it (SCRIPT.N.dat), nothing drawn */
    for (int i = 0; i <= nf && !rc && script; i++) {
        char *src = i < nf ? in[i].data : vw.diffdata, dst[sizeof in[0].data];
        if (i == nf && !src[0]) break;
        if (snprintf(dst, sizeof dst, "%s.%d.dat", script, i) >= (int)sizeof dst || rename(src, dst)) {
            fprintf(stderr, "msspice: error: cannot write '%s'\n", dst);
            rc = MS_ERR_INPUT;
        } else memcpy(src, dst, sizeof dst);
    }
    if (!rc && !polar) rc = plot(in, nf, out, title, yr, script, &vw);
    for (int i = 0; i < nf; i++) {
        if (in[i].data[0] && !script) unlink(in[i].data);
        ms_table_free(&in[i].t);
        free(in[i].first);
    }
    if (vw.diffdata[0] && !script) unlink(vw.diffdata);
    for (int q = 0; q < vw.ndiff; q++) free(vw.diffname[q]);
    free(vw.diffname);
    if (deck) nodes_free(&nd);
    free(cols);
    free(def);
    return rc;
}
