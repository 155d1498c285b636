/* msspice diff A.csv B.csv: two sweeps (or two measure files) compared
 * column by column with |a - b| <= atol + rtol |b|, rows matched by their
 * keys: the stepped parameters and freq in a sweep (the columns up to freq);
 * in a measure file, which has no freq, the leading columns whose values
 * the two files share row for row (the stepped parameters, whatever their
 * names). Exit 0 equal, 1 different, 2 bad input. */
#include <fnmatch.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/csv.h"
#include "../io/curve.h"
#include "../util/xalloc.h"
#include "cli.h"

#define KEY_RTOL 1e-9            /* keys are inputs, written with the same digits: equal up to rounding */

typedef struct keyed { const ms_table *t; int nk; } keyed;

static const double *row(const ms_table *t, int k) { return t->v + (size_t)k * (size_t)t->ncols; }

static int key_close(double a, double b) { return a == b || fabs(a - b) <= KEY_RTOL * fabs(b); }

/* -1, 0, 1 by the first nk columns, exactly (for sorting). */
static int cmp_key(const ms_table *t, int nk, int i, int j)
{
    const double *a = row(t, i), *b = row(t, j);
    for (int c = 0; c < nk; c++)
        if (a[c] != b[c]) return a[c] < b[c] ? -1 : 1;
    return 0;
}

static int cmp_rows(const void *x, const void *y, void *ctx)
{
    const keyed *k = ctx;
    int i = *(const int *)x, j = *(const int *)y;
    int c = cmp_key(k->t, k->nk, i, j);
    return c ? c : (i > j) - (i < j);
}

static int *sorted_rows(const ms_table *t, int nk)
{
    int *ord = ms_xmalloc((size_t)(t->nrows ? t->nrows : 1) * sizeof *ord);
    for (int i = 0; i < t->nrows; i++) ord[i] = i;
    keyed k = {t, nk};
    qsort_r(ord, (size_t)t->nrows, sizeof *ord, cmp_rows, &k);
    return ord;
}

static int keys_match(const ms_table *a, int i, const ms_table *b, int j, int nk)
{
    for (int c = 0; c < nk; c++)
        if (!key_close(row(a, i)[c], row(b, j)[c])) return 0;
    return 1;
}

/* Pairs each row of a with a row of b of the same key: map[i] = row of b.
 * Rows in file order first; sorted by key if the orders differ. 0 or -1. */
static int match(const ms_table *a, const ms_table *b, int nk, int *map)
{
    int same = 1;
    for (int i = 0; i < a->nrows && same; i++) same = keys_match(a, i, b, i, nk);
    if (same) {
        for (int i = 0; i < a->nrows; i++) map[i] = i;
        return 0;
    }
    int *oa = sorted_rows(a, nk), *ob = sorted_rows(b, nk), ok = 1;
    for (int i = 0; i < a->nrows && ok; i++) {
        ok = keys_match(a, oa[i], b, ob[i], nk);
        map[oa[i]] = ob[i];
    }
    free(oa);
    free(ob);
    return ok ? 0 : -1;
}

/* Rows of t are told apart by their first nk columns. */
static int unique(const ms_table *t, int nk)
{
    int *ord = sorted_rows(t, nk), ok = 1;
    for (int i = 1; i < t->nrows && ok; i++) ok = cmp_key(t, nk, ord[i - 1], ord[i]) != 0;
    free(ord);
    return ok;
}

/* The measure file's key (it has no freq): the shortest run of leading
 * columns that tells its rows apart and that both files share, row for row
 * (the stepped parameters); none if there is no such run (rows then pair
 * in order, and differing step values show as differing columns). */
static int measure_keys(const ms_table *a, const ms_table *b)
{
    int *map = ms_xmalloc((size_t)(a->nrows ? a->nrows : 1) * sizeof *map), nk = 0;
    for (int p = 0; p <= a->ncols; p++) {
        int filled = 1;
        for (int k = 0; k < a->nrows && filled && p > 0; k++)
            filled = !a->empty[(size_t)k * a->ncols + p - 1] && !b->empty[(size_t)k * b->ncols + p - 1];
        if (!filled) break;
        if (unique(a, p) && !match(a, b, p, map)) { nk = p; break; }
    }
    free(map);
    return nk;
}

/* "vb=3e-06, 100 Hz", or "100 Hz" when only freq is a key. */
static void where(const ms_table *t, int k, int nk, int freq, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = 0;
    for (int c = 0; c < nk; c++) {
        if (c == freq) n += (size_t)snprintf(buf + n, cap - n, "%s%.10g Hz", c ? ", " : "", row(t, k)[c]);
        else n += (size_t)snprintf(buf + n, cap - n, "%s%s=%.10g", c ? ", " : "", t->hdr[c], row(t, k)[c]);
        if (n >= cap) break;
    }
    if (!nk) snprintf(buf, cap, "row %d", k + 1);
}

/* Tolerances: the global rtol and atol, turned for levels and phases into
 * the absolute tolerance they imply (a relative error rtol of a pressure is
 * 20 log10(1 + rtol) dB; of a phase, rtol of a half turn), then the --tol
 * entries whose glob matches the column, the last one winning. */
typedef struct tolspec { const char *glob; double v; int rel; } tolspec;

static int has_kind(const char *col, const char *const *kinds)
{
    for (int i = 0; kinds[i]; i++) {
        size_t n = strlen(kinds[i]);
        if (!strncmp(col, kinds[i], n) && col[n] == '(') return 1;
    }
    return 0;
}

static void col_tol(const char *col, double rtol, double atol, const tolspec *ts, int nts, double *r, double *a)
{
    static const char *const db[] = {"spl", "splmax", "vdb", "idb", NULL};
    static const char *const deg[] = {"zp", "splp", NULL};
    static const char *const rad[] = {"vp", "ip", NULL};
    *r = rtol, *a = atol;
    if (has_kind(col, db)) *r = 0, *a = atol + 20 * log10(1 + rtol);
    else if (has_kind(col, deg)) *r = 0, *a = atol + 180 * rtol;
    else if (has_kind(col, rad)) *r = 0, *a = atol + M_PI * rtol;
    for (int i = 0; i < nts; i++)
        if (!fnmatch(ts[i].glob, col, FNM_CASEFOLD)) {
            if (ts[i].rel) *r = ts[i].v, *a = 0;
            else *r = 0, *a = ts[i].v;
        }
}

/* Every --tol glob matches a compared column (from the first after the keys
 * nk): one that matches none is a typo that would leave the default
 * tolerance in place unseen. 0, or -1 after naming it and the columns. */
static int globs_match(const ms_table *a, int nk, const tolspec *ts, int nts, FILE *err)
{
    for (int i = 0; i < nts; i++) {
        int hit = 0;
        for (int j = nk; j < a->ncols && !hit; j++) hit = !fnmatch(ts[i].glob, a->hdr[j], FNM_CASEFOLD);
        if (hit) continue;
        fprintf(err, "msspice diff: error: --tol '%s' matches no column; the columns are", ts[i].glob);
        for (int j = nk; j < a->ncols; j++) fprintf(err, "%s %s", j > nk ? "," : "", a->hdr[j]);
        fputc('\n', err);
        return -1;
    }
    return 0;
}

static ms_status compare(const ms_table *a, const ms_table *b, int nk, int freq, const int *map, const int *bcol,
                   double rtol_g, double atol_g, const tolspec *ts, int nts, FILE *out)
{
    int ndiff = 0, special = nts > 0;
    for (int j = nk; j < a->ncols; j++) {
        double rtol, atol;
        col_tol(a->hdr[j], rtol_g, atol_g, ts, nts, &rtol, &atol);
        if (rtol != rtol_g || atol != atol_g) special = 1;
        int nbad = 0, first = -1, worst = -1;
        double wdev = 0;
        for (int k = 0; k < a->nrows; k++) {
            size_t ia = (size_t)k * a->ncols + j, ib = (size_t)map[k] * b->ncols + bcol[j];
            double x = a->v[ia], y = b->v[ib];
            int ok;
            double dev;
            if (a->empty[ia] || b->empty[ib]) { ok = a->empty[ia] && b->empty[ib]; dev = ok ? 0 : INFINITY; }
            else if (isnan(x) || isnan(y)) { ok = isnan(x) && isnan(y); dev = ok ? 0 : INFINITY; }
            else if (isinf(x) || isinf(y)) { ok = x == y; dev = ok ? 0 : INFINITY; }
            else { dev = fabs(x - y); ok = dev <= atol + rtol * fabs(y); }
            if (ok) continue;
            if (first < 0) first = k;
            double excess = dev / (atol + rtol * fabs(y) > 0 ? atol + rtol * fabs(y) : 1.0);
            if (worst < 0 || excess > wdev) { wdev = excess; worst = k; }
            nbad++;
        }
        if (!nbad) continue;
        ndiff++;
        double x = a->v[(size_t)worst * a->ncols + j], y = b->v[(size_t)map[worst] * b->ncols + bcol[j]];
        char w[512], f[512];
        where(a, worst, nk, freq, w, sizeof w);
        where(a, first, nk, freq, f, sizeof f);
        fprintf(out, "%s: %d of %d %s differ; worst at %s: %.10g vs %.10g (|a-b| = %.3g, rel %.3g; tolerance "
                "rtol=%g atol=%g); first at %s\n", a->hdr[j], nbad, a->nrows, freq >= 0 ? "points" : "rows", w, x, y,
                fabs(x - y), y != 0 ? fabs(x - y) / fabs(y) : INFINITY, rtol, atol, f);
    }
    if (!ndiff)
        fprintf(out, "equal: %d columns, %d %s within rtol=%g atol=%g%s\n", a->ncols - nk, a->nrows,
                freq >= 0 ? "points" : "rows", rtol_g, atol_g,
                special ? " (levels and phases: the absolute tolerance that implies; --tol where given)" : "");
    return ndiff ? MS_ERR_SOLVE : MS_OK;
}

/* The columns of a found in b by name (bcol), the keys in the same places;
 * the columns that only one file has named. 0 or -1 (reported). */
static int pair_columns(const ms_table *a, const ms_table *b, const char *pa, const char *pb, int nk, int *bcol,
                        FILE *err)
{
    int bad = 0;
    for (int j = 0; j < a->ncols; j++) {
        bcol[j] = -1;
        for (int i = 0; i < b->ncols; i++)
            if (!strcmp(a->hdr[j], b->hdr[i])) { bcol[j] = i; break; }
        if (bcol[j] < 0) { fprintf(err, "msspice diff: error: column '%s' is in %s, not in %s\n", a->hdr[j], pa, pb); bad = 1; }
        else if (j < nk && bcol[j] != j) {
            fprintf(err, "msspice diff: error: key column '%s' is column %d in %s, %d in %s\n", a->hdr[j], j + 1, pa,
                    bcol[j] + 1, pb);
            bad = 1;
        }
    }
    for (int i = 0; i < b->ncols; i++) {
        int found = 0;
        for (int j = 0; j < a->ncols && !found; j++) found = !strcmp(a->hdr[j], b->hdr[i]);
        if (!found) { fprintf(err, "msspice diff: error: column '%s' is in %s, not in %s\n", b->hdr[i], pb, pa); bad = 1; }
    }
    return bad ? -1 : 0;
}

static ms_status diff_files(const char *pa, const char *pb, double rtol, double atol, const tolspec *ts, int nts, FILE *out,
                            FILE *err)
{
    ms_table a, b;
    int ra = ms_table_read(&a, pa, err), rb = ms_table_read(&b, pb, err);
    ms_status rc = MS_ERR_INPUT;
    int *map = NULL, *bcol = NULL;
    if (ra || rb) goto done;
    int freq = ms_table_col(&a, "freq");
    bcol = ms_xmalloc((size_t)(a.ncols ? a.ncols : 1) * sizeof *bcol);
    if (pair_columns(&a, &b, pa, pb, freq >= 0 ? freq + 1 : 0, bcol, err)) goto done;
    for (int j = 0; j < a.ncols; j++)
        if (bcol[j] != j) {   /* the same columns in another order: keys are compared in place, so reorder b */
            ms_table c = b;
            c.v = ms_xmalloc((size_t)b.nrows * (size_t)b.ncols * sizeof *c.v);
            c.empty = ms_xmalloc((size_t)b.nrows * (size_t)b.ncols);
            for (int k = 0; k < b.nrows; k++)
                for (int q = 0; q < a.ncols; q++) {
                    c.v[(size_t)k * b.ncols + q] = b.v[(size_t)k * b.ncols + bcol[q]];
                    c.empty[(size_t)k * b.ncols + q] = b.empty[(size_t)k * b.ncols + bcol[q]];
                }
            free(b.v);
            free(b.empty);
            b.v = c.v;
            b.empty = c.empty;
            for (int q = 0; q < a.ncols; q++) bcol[q] = q;
            break;
        }
    const char *what = freq == 0 ? "frequency columns" : "rows";
    if (a.nrows != b.nrows) {
        fprintf(err, "msspice diff: error: %s differ: %d rows in %s, %d in %s\n", what, a.nrows, pa, b.nrows, pb);
        goto done;
    }
    int nk = freq >= 0 ? freq + 1 : measure_keys(&a, &b);
    map = ms_xmalloc((size_t)(a.nrows ? a.nrows : 1) * sizeof *map);
    if (match(&a, &b, nk, map)) {
        int k = 0;
        while (k < a.nrows && keys_match(&a, k, &b, k, nk)) k++;
        if (freq == 0)
            fprintf(err, "msspice diff: error: frequency columns differ at row %d: %.10g vs %.10g\n", k + 1,
                    row(&a, k)[0], row(&b, k)[0]);
        else {
            char wa[512], wb[512];
            where(&a, k, nk, freq, wa, sizeof wa);
            where(&b, k, nk, freq, wb, sizeof wb);
            fprintf(err, "msspice diff: error: rows differ: %s has %s where %s has %s (row %d)\n", pa, wa, pb, wb, k + 1);
        }
        goto done;
    }
    rc = globs_match(&a, nk, ts, nts, err) ? MS_ERR_INPUT : compare(&a, &b, nk, freq, map, bcol, rtol, atol, ts, nts, out);
done:
    free(map);
    free(bcol);
    ms_table_free(&a);
    ms_table_free(&b);
    return rc;
}

/* A simulated sweep against a measured curve (io/curve.h): the columns
 * magcol (and phasecol) of a at its frequencies inside the curve's range,
 * against the curve interpolated there (ms_curve_eval; the phase taken to
 * the turn nearest the simulated one), through the same comparison. */
static ms_status diff_measured(const char *pa, const char *pb, const char *magcol, const char *phasecol, double rtol,
                         double atol, const tolspec *ts, int nts, FILE *out, FILE *err)
{
    ms_table a;
    ms_curve c = {0};
    ms_diag d;
    ms_diag_init(&d);
    d.out = err;
    ms_status rc = MS_ERR_INPUT;
    if (ms_table_read(&a, pa, err) || ms_curve_read(&c, pb, NULL, NULL, &d, NULL)) goto done;
    int fc = ms_table_col(&a, "freq"), mc = ms_table_col(&a, magcol), pc = phasecol ? ms_table_col(&a, phasecol) : -1;
    if (fc != 0) { fprintf(err, "msspice diff: error: %s is not one sweep (its first column is not freq)\n", pa); goto done; }
    if (mc < 0 || (phasecol && pc < 0)) {
        fprintf(err, "msspice diff: error: no column '%s' in %s\n", mc < 0 ? magcol : phasecol, pa);
        goto done;
    }
    if (phasecol && !c.phase) { fprintf(err, "msspice diff: error: %s has no phase column\n", pb); goto done; }
    int cols[3] = {fc, mc, pc}, nc = pc >= 0 ? 3 : 2, n = 0;
    ms_table sa = {.path = pa, .ncols = nc}, sb = sa;
    const char *hdr[3] = {"freq", magcol, phasecol};
    sa.hdr = sb.hdr = (char **)hdr;
    sa.v = ms_xmalloc((size_t)(a.nrows ? a.nrows : 1) * 3 * sizeof *sa.v);
    sb.v = ms_xmalloc((size_t)(a.nrows ? a.nrows : 1) * 3 * sizeof *sb.v);
    sa.empty = ms_xcalloc((size_t)(a.nrows ? a.nrows : 1) * 3, 1);
    sb.empty = ms_xcalloc((size_t)(a.nrows ? a.nrows : 1) * 3, 1);
    double *f = ms_xmalloc((size_t)(a.nrows ? a.nrows : 1) * sizeof *f);
    for (int k = 0; k < a.nrows; k++) {
        double x = row(&a, k)[fc];
        if (!(x >= c.f[0] && x <= c.f[c.n - 1])) continue;
        f[n] = x;
        for (int j = 0; j < nc; j++) sa.v[(size_t)n * nc + j] = row(&a, k)[cols[j]];
        n++;
    }
    int logmag = 1;
    for (int i = 0; i < c.n; i++) logmag &= c.mag[i] > 0;
    double *mag = ms_xmalloc((size_t)(n ? n : 1) * sizeof *mag), *ph = ms_xmalloc((size_t)(n ? n : 1) * sizeof *ph);
    if (n == 0) fprintf(err, "msspice diff: error: no frequency of %s lies within %s's %g to %g Hz\n", pa, pb, c.f[0], c.f[c.n - 1]);
    else if (ms_curve_eval(&c, logmag, f, n, mag, pc >= 0 ? ph : NULL)) fprintf(err, "msspice diff: error: %s cannot be interpolated\n", pb);
    else {
        for (int k = 0; k < n; k++) {
            double *r = sb.v + (size_t)k * nc;
            r[0] = f[k], r[1] = mag[k];
            if (nc == 3) r[2] = ph[k] + 360 * round((sa.v[(size_t)k * nc + 2] - ph[k]) / 360);
        }
        sa.nrows = sb.nrows = n;
        int *map = ms_xmalloc((size_t)n * sizeof *map), bcol[3] = {0, 1, 2};
        for (int k = 0; k < n; k++) map[k] = k;
        fprintf(err, "msspice diff: %d of %d points of %s lie within %s's %g to %g Hz\n", n, a.nrows, pa, pb, c.f[0],
                c.f[c.n - 1]);
        rc = globs_match(&sa, 1, ts, nts, err) ? MS_ERR_INPUT : compare(&sa, &sb, 1, 0, map, bcol, rtol, atol, ts, nts, out);
        free(map);
    }
    free(mag), free(ph), free(f), free(sa.v), free(sb.v), free(sa.empty), free(sb.empty);
done:
    ms_table_free(&a);
    ms_curve_free(&c);
    ms_diag_free(&d);
    return rc;
}

ms_status ms_cmd_diff(int argc, char **argv)
{
    const char *f[2] = {NULL, NULL}, *magcol = NULL, *phasecol = NULL;
    int nf = 0, nts = 0, rc;
    double rtol = 1e-9, atol = 0;
    tolspec *ts = ms_xcalloc((size_t)argc + 1, sizeof *ts);
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if ((!strcmp(a, "--rtol") || !strcmp(a, "--atol") || !strcmp(a, "--tol") || !strcmp(a, "--mag") ||
             !strcmp(a, "--phase")) && i + 1 >= argc) {
            fprintf(stderr, "msspice: error: %s needs a value\n", a);
            free(ts);
            return MS_ERR_INPUT;
        }
        if (!strcmp(a, "--rtol") || !strcmp(a, "--atol")) {
            double *v = a[2] == 'r' ? &rtol : &atol;
            if (ms_parse_num(a, argv[++i], v)) { free(ts); return MS_ERR_INPUT; }
            if (!(*v >= 0)) {
                fprintf(stderr, "msspice: error: %s must not be negative, got '%s'\n", a, argv[i]);
                free(ts);
                return MS_ERR_INPUT;
            }
        } else if (!strcmp(a, "--tol")) {
            /* GLOB=VALUE (absolute, in the column's unit) or GLOB=VALUE% (relative) */
            const char *s = argv[++i], *eq = strrchr(s, '=');
            char *end = NULL;
            double v = eq ? strtod(eq + 1, &end) : 0;
            int rel = end && *end == '%';
            if (!eq || eq == s || !end || end == eq + 1 || (*end && !(rel && !end[1])) || !(v >= 0)) {
                fprintf(stderr, "msspice: error: --tol takes COLUMNS=VALUE or COLUMNS=VALUE%% (as 'spl*=0.05' or "
                        "'zm*=0.5%%'), got '%s'\n", s);
                free(ts);
                return MS_ERR_INPUT;
            }
            char *glob = ms_xmalloc((size_t)(eq - s) + 1);
            memcpy(glob, s, (size_t)(eq - s));
            glob[eq - s] = 0;
            ts[nts++] = (tolspec){glob, rel ? v / 100 : v, rel};
        } else if (!strcmp(a, "--mag")) magcol = argv[++i];
        else if (!strcmp(a, "--phase")) phasecol = argv[++i];
        else if (a[0] == '-' && a[1]) { free(ts); return ms_bad_option("diff", a); }
        else if (nf < 2) f[nf++] = a;
        else { fprintf(stderr, "msspice: error: diff takes two files\n"); free(ts); return MS_ERR_INPUT; }
    }
    if (nf != 2) { free(ts); return ms_usage(stderr, MS_ERR_INPUT); }
    size_t lb = strlen(f[1]);
    int measured = !(lb > 4 && !strcasecmp(f[1] + lb - 4, ".csv"));
    if (phasecol && !magcol) {
        fprintf(stderr, "msspice: error: --phase needs --mag\n");
        rc = MS_ERR_INPUT;
    } else if (measured && !magcol) {
        fprintf(stderr, "msspice: error: %s is a measured curve: name the simulated column it is compared with, "
                "--mag COLUMN [--phase COLUMN]\n", f[1]);
        rc = MS_ERR_INPUT;
    } else if (magcol) rc = diff_measured(f[0], f[1], magcol, phasecol, rtol, atol, ts, nts, stdout, stderr);
    else rc = diff_files(f[0], f[1], rtol, atol, ts, nts, stdout, stderr);
    for (int i = 0; i < nts; i++) free((void *)ts[i].glob);
    free(ts);
    return rc;
}
