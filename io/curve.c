#include "curve.h"
#include <ctype.h>
#include <gsl/gsl_interp.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "../util/csv.h"
#include "../util/xalloc.h"

void ms_curve_free(ms_curve *c)
{
    ms_free(c->f); ms_free(c->mag); ms_free(c->phase);
    memset(c, 0, sizeof *c);
}

static int is_comment(const char *s)
{
    return strchr("*;#!'\"", *s) || (s[0] == '/' && s[1] == '/');
}

/* The number at s (a decimal comma read as a point when comma), its end in
 * *end; 0 if s holds no number there. */
static int number(const char *s, int comma, double *v, const char **end)
{
    char buf[64];
    size_t n = 0;
    while (s[n] && !isspace((unsigned char)s[n]) && s[n] != ';' && (comma || s[n] != ',') && n < sizeof buf - 1) {
        buf[n] = comma && s[n] == ',' ? '.' : s[n];
        n++;
    }
    buf[n] = 0;
    char *e;
    errno = 0;
    *v = strtod(buf, &e);
    *end = s + n;
    return n > 0 && *e == 0;
}

/* The fields of a data line: up to 3 numbers into v; the count, or -1 with
 * the column of the first field that is no number in *bad. */
static int fields(const char *line, double *v, int *bad)
{
    int semi = strchr(line, ';') != NULL, k = 0;
    const char *s = line;
    for (;;) {
        while (*s == ' ' || *s == '\t' || (*s == ',' && !semi) || *s == ';') s++;
        if (!*s) return k;
        const char *end;
        double x;
        if (!number(s, semi, &x, &end)) { *bad = (int)(s - line) + 1; return -1; }
        if (k < 3) v[k] = x;
        k++;
        s = end;
    }
}

static int read_text(ms_curve *c, const char *path, ms_diag *dg, const ms_srcfile *src)
{
    FILE *f = ms_xfopen(path, "r");
    if (!f) {
        ms_loc at = {src->parent, src->parent_line, src->parent_col};
        ms_error(dg, src->parent ? &at : NULL, "cannot open '%s': %s", path, strerror(errno));
        return -1;
    }
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int lineno = 0, ncols = 0, alloc = 0, rc = 0, lastline = 0;
    while (rc == 0 && (len = ms_xgetline(&line, &cap, f)) >= 0) {
        lineno++;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = 0;
        const char *s = line;
        while (*s == ' ' || *s == '\t') s++;
        if (!*s || is_comment(s)) continue;
        ms_loc at = {src, lineno, (int)(s - line) + 1};
        double v[3];
        int bad = 0, k = fields(s, v, &bad);
        if (k < 0) {
            if (c->n == 0) continue;   /* a header line */
            at.col += bad - 1;
            ms_error(dg, &at, "expected numbers (frequency, magnitude[, phase]), found '%.20s'", s + bad - 1);
            rc = -1;
            break;
        }
        if (k < 2) { ms_error(dg, &at, "one number: a line holds frequency, magnitude and optionally the phase"); rc = -1; break; }
        int cols = k >= 3 ? 3 : 2;
        if (c->n == 0) ncols = cols;
        else if (cols != ncols) {
            ms_error(dg, &at, "%s phase here, unlike line %d: every line has a phase or none does",
                     cols == 3 ? "a" : "no", lastline);
            rc = -1;
            break;
        }
        if (!(v[0] > 0) || !isfinite(v[0]) || !isfinite(v[1]) || (cols == 3 && !isfinite(v[2]))) {
            ms_error(dg, &at, v[0] > 0 || !isfinite(v[0]) ? "a value that is not a finite number"
                                                          : "frequency %g Hz: frequencies are positive", v[0]);
            rc = -1;
            break;
        }
        if (c->n > 0 && !(v[0] > c->f[c->n - 1])) {
            ms_error(dg, &at, "frequency %g Hz does not rise above line %d's %g Hz: frequencies increase line by line",
                     v[0], lastline, c->f[c->n - 1]);
            rc = -1;
            break;
        }
        if (c->n == alloc) {
            alloc = alloc ? 2 * alloc : 256;
            c->f = ms_xrealloc(c->f, (size_t)alloc * sizeof *c->f);
            c->mag = ms_xrealloc(c->mag, (size_t)alloc * sizeof *c->mag);
            if (ncols == 3) c->phase = ms_xrealloc(c->phase, (size_t)alloc * sizeof *c->phase);
        }
        c->f[c->n] = v[0];
        c->mag[c->n] = v[1];
        if (ncols == 3) c->phase[c->n] = v[2];
        c->n++;
        lastline = lineno;
    }
    if (rc == 0 && ferror(f)) {
        ms_error(dg, &(ms_loc){src, lineno + 1, 1}, "read error: %s", strerror(errno));
        rc = -1;
    }
    if (rc == 0 && c->n < 2) {
        ms_error(dg, &(ms_loc){src, lineno ? lineno : 1, 1}, "%s: a curve needs at least two lines of numbers",
                 c->n ? "one line of numbers" : "no numbers");
        rc = -1;
    }
    ms_free(line);
    fclose(f);
    return rc;
}

static int read_csv(ms_curve *c, const char *path, const char *magcol, const char *phasecol, ms_diag *dg,
                    const ms_srcfile *src)
{
    ms_table t;
    if (ms_table_read(&t, path, dg->out ? dg->out : stderr)) { dg->nerr++; ms_table_free(&t); return -1; }
    int fc = ms_table_col(&t, "freq");
    int mc = magcol ? ms_table_col(&t, magcol) : 1;
    int pc = phasecol ? ms_table_col(&t, phasecol) : t.ncols > 2 ? 2 : -1;
    ms_loc top = {src, 1, 1};
    int rc = 0;
    if (fc < 0) { ms_error(dg, &top, "no column 'freq'"); rc = -1; }
    else if (mc < 0 || mc >= t.ncols) { ms_error(dg, &top, "no column '%s'", magcol ? magcol : "(second)"); rc = -1; }
    else if (phasecol && pc < 0) { ms_error(dg, &top, "no column '%s'", phasecol); rc = -1; }
    else if (t.nrows < 2) { ms_error(dg, &top, "a curve needs at least two rows"); rc = -1; }
    if (rc == 0) {
        c->n = t.nrows;
        c->f = ms_xmalloc((size_t)c->n * sizeof *c->f);
        c->mag = ms_xmalloc((size_t)c->n * sizeof *c->mag);
        if (pc >= 0) c->phase = ms_xmalloc((size_t)c->n * sizeof *c->phase);
        for (int i = 0; i < c->n && rc == 0; i++) {
            const double *r = t.v + (size_t)i * (size_t)t.ncols;
            c->f[i] = r[fc], c->mag[i] = r[mc];
            if (pc >= 0) c->phase[i] = r[pc];
            ms_loc at = {src, i + 2, 1};
            if (!(r[fc] > 0) || !isfinite(r[fc]) || !isfinite(r[mc]) || (pc >= 0 && !isfinite(r[pc]))) {
                ms_error(dg, &at, "a frequency that is not positive, or a value that is not a finite number");
                rc = -1;
            } else if (i > 0 && !(r[fc] > c->f[i - 1])) {
                ms_error(dg, &at, "frequency %g Hz does not rise above the previous row's %g Hz", r[fc], c->f[i - 1]);
                rc = -1;
            }
        }
    }
    ms_table_free(&t);
    return rc;
}

/* A spline of y over x (linear for two points); NULL from GSL is out of memory. */
static gsl_interp *spline(const double *x, const double *y, int n)
{
    gsl_interp *s = gsl_interp_alloc(n >= 3 ? gsl_interp_cspline : gsl_interp_linear, (size_t)n);
    if (!s || gsl_interp_init(s, x, y, (size_t)n)) ms_oom();
    return s;
}

int ms_curve_eval(const ms_curve *c, int logmag, const double *f, int n, double *mag, double *phase)
{
    return ms_curve_eval_d(c, logmag, f, n, mag, phase, NULL, NULL);
}

int ms_curve_eval_d(const ms_curve *c, int logmag, const double *f, int n, double *mag, double *phase, double *dmag,
                    double *dphase)
{
    for (int k = 0; k < n; k++)
        if (!(f[k] >= c->f[0] * (1 - 1e-12) && f[k] <= c->f[c->n - 1] * (1 + 1e-12))) return -1;
    double *x = ms_xmalloc((size_t)c->n * sizeof *x), *y = ms_xmalloc((size_t)c->n * sizeof *y);
    int rc = 0;
    for (int i = 0; i < c->n; i++) {
        x[i] = log(c->f[i]);
        if (logmag && !(c->mag[i] > 0)) rc = -1;
        y[i] = logmag ? log(c->mag[i]) : c->mag[i];
    }
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    if (!acc) ms_oom();
    /* x clamped to the ends: a frequency equal to an end up to rounding */
#define AT(s, yy, k) gsl_interp_eval(s, x, yy, fmin(fmax(log(f[k]), x[0]), x[c->n - 1]), acc)
#define DAT(s, yy, k) gsl_interp_eval_deriv(s, x, yy, fmin(fmax(log(f[k]), x[0]), x[c->n - 1]), acc)
    if (rc == 0) {
        gsl_interp *s = spline(x, y, c->n);
        for (int k = 0; k < n; k++) mag[k] = logmag ? exp(AT(s, y, k)) : AT(s, y, k);
        for (int k = 0; dmag && k < n; k++) dmag[k] = DAT(s, y, k);
        gsl_interp_free(s);
    }
    if (rc == 0 && phase && c->phase) {
        for (int i = 0; i < c->n; i++)
            y[i] = c->phase[i] + (i ? 360 * round((y[i - 1] - c->phase[i]) / 360) : 0);   /* unwrapped */
        gsl_interp *s = spline(x, y, c->n);
        for (int k = 0; k < n; k++) phase[k] = AT(s, y, k);
        for (int k = 0; dphase && k < n; k++) dphase[k] = DAT(s, y, k);
        gsl_interp_free(s);
    }
#undef AT
#undef DAT
    gsl_interp_accel_free(acc);
    ms_free(x);
    ms_free(y);
    return rc;
}

int ms_curve_read(ms_curve *c, const char *path, const char *magcol, const char *phasecol, ms_diag *dg,
                  const ms_loc *from)
{
    memset(c, 0, sizeof *c);
    ms_srcfile src = {path, from ? from->file : NULL, from ? from->line : 0, from ? from->col : 0};
    size_t n = strlen(path);
    int rc = n > 4 && !strcasecmp(path + n - 4, ".csv") ? read_csv(c, path, magcol, phasecol, dg, &src)
                                                         : read_text(c, path, dg, &src);
    if (rc) ms_curve_free(c);
    return rc;
}
