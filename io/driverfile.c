/* Driver files: the reading of the text, the choice of the format, and the
 * checks every format's values get (positivity, the values a file states
 * twice). The formats themselves are io/driverfile_*.c. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "driverfile_fmt.h"
#include "../util/xalloc.h"

const char *const ms_df_name[MS_DF_NYD] = {"re", "le", "bl", "mms", "mmd", "cms", "rms", "sd", "l2", "r2", "xmax", "pe"};

char *df_trim(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1])) s[--n] = 0;
    return s;
}

int df_parse(const char *s, size_t n, double *x)
{
    char buf[64];
    if (!n || n >= sizeof buf || isspace((unsigned char)s[0])) return 0;
    memcpy(buf, s, n);
    buf[n] = 0;
    if (!strchr(buf, '.')) {
        char *c = strchr(buf, ',');
        if (c && !strchr(c + 1, ',')) *c = '.';
    }
    char *end;
    *x = strtod(buf, &end);
    return end != buf && !*end && isfinite(*x);
}

int df_number(const df_text *t, int line, int col, const char *key, const char *s, double *x, ms_diag *dg)
{
    if (!df_parse(s, strlen(s), x)) {
        ms_loc at = df_at(t, line, col);
        ms_error(dg, &at, "%s = '%.40s' is not a number", key, s);
        return -1;
    }
    return 0;
}

int df_set(ms_driverfile *df, const df_text *t, int line, const df_field *f, double x, ms_diag *dg)
{
    if (df->line[f->id]) {
        ms_loc at = df_at(t, line, 1);
        ms_error(dg, &at, "%s is given twice (line %d first)", f->key, df->line[f->id]);
        return -1;
    }
    /* a zero for a value a driver may lack is the field left blank */
    if (x == 0 && (f->id == MS_DF_XMAX || f->id == MS_DF_PE || f->id >= MS_DF_NYD)) return 0;
    df->v[f->id] = x * f->scale;
    df->line[f->id] = line;
    return 0;
}

const df_field *df_find(const df_field *tab, const char *key)
{
    for (; tab->key; tab++)
        if (!strcasecmp(tab->key, key)) return tab;
    return NULL;
}

void df_ignore(ms_driverfile *df, const char *key)
{
    size_t n = strlen(df->ignored), k = strlen(key);
    if (!k || n + k + 3 >= sizeof df->ignored) return;
    snprintf(df->ignored + n, sizeof df->ignored - n, "%s%s", n ? ", " : "", key);
}

int df_require(const ms_driverfile *df, const df_text *t, int line, const df_field *tab, const char *where,
               ms_diag *dg)
{
    char the[96];
    snprintf(the, sizeof the, "the %s", df->format);
    if (!where) where = the;
    static const int need[] = {MS_DF_RE, MS_DF_BL, MS_DF_MMS, MS_DF_CMS, MS_DF_RMS, MS_DF_SD};
    for (size_t i = 0; i < sizeof need / sizeof *need; i++) {
        int id = need[i];
        if (!isnan(df->v[id]) || (id == MS_DF_MMS && !isnan(df->v[MS_DF_MMD]))) continue;
        const df_field *f = tab;
        while (f->key && f->id != id) f++;
        const df_field *alt = NULL;
        if (id == MS_DF_MMS)
            for (alt = tab; alt->key && alt->id != MS_DF_MMD; alt++) {}
        ms_loc at = df_at(t, line, 1);
        if (alt && alt->key && f->key)
            ms_error(dg, &at, "no '%s' (%s) or '%s' (%s) in %s", f->key, f->unit, alt->key, alt->unit, where);
        else if (alt && alt->key) ms_error(dg, &at, "no '%s' (%s) in %s", alt->key, alt->unit, where);
        else ms_error(dg, &at, "no '%s' (%s) in %s", f->key ? f->key : ms_df_name[id], f->key ? f->unit : "", where);
        return -1;
    }
    return 0;
}

/* The file as lines; the text must not hold a NUL byte. */
static int read_lines(df_text *t, const char *path, ms_diag *dg, const ms_loc *from)
{
    FILE *f = ms_xfopen(path, "rb");
    if (!f) {
        ms_error(dg, from, "cannot open driver file '%s': %s", path, strerror(errno));
        return -1;
    }
    char *line = NULL;
    size_t cap = 0, lcap = 0;
    ssize_t len;
    while ((len = ms_xgetline(&line, &cap, f)) >= 0) {
        if (memchr(line, 0, (size_t)len)) {
            ms_loc at = df_at(t, t->n + 1, 1);
            ms_error(dg, &at, "a NUL byte: not a text file");
            ms_free(line);
            fclose(f);
            return -1;
        }
        while (len && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = 0;
        if ((size_t)t->n == lcap) t->line = ms_xrealloc(t->line, (lcap = lcap ? 2 * lcap : 64) * sizeof *t->line);
        t->line[t->n++] = ms_xstrdup(line);
    }
    ms_free(line);
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        ms_loc at = df_at(t, t->n + 1, 1);
        ms_error(dg, &at, "read error");
        return -1;
    }
    return 0;
}

/* |a/b - 1| of a value the file states and the one the others give:
 * above 10 % an error, above tol a warning. */
static int agree(const ms_driverfile *df, const df_text *t, int id, const char *what, const char *unit, double want,
                 double tol, const char *from, ms_diag *dg)
{
    double got = df->v[id];
    if (isnan(got) || !(want > 0) || !isfinite(want)) return 0;
    double dev = fabs(got / want - 1);
    if (dev <= tol) return 0;
    ms_loc at = df_at(t, df->line[id], 1);
    if (dev > 0.10) {
        ms_error(dg, &at, "%s = %.4g%s%s here, but %s give %.4g%s%s: a unit slip or a wrong value (the file's values "
                 "are not used)", what, got, *unit ? " " : "", unit, from, want, *unit ? " " : "", unit);
        return -1;
    }
    ms_warning(dg, &at, "%s = %.4g%s%s here, but %s give %.4g%s%s (%.1f %% apart): %s are used", what, got,
               *unit ? " " : "", unit, from, want, *unit ? " " : "", unit, 100 * dev, from);
    return 0;
}

static int check(const ms_driverfile *df, const df_text *t, ms_diag *dg)
{
    static const int pos[] = {MS_DF_RE, MS_DF_BL, MS_DF_MMS, MS_DF_MMD, MS_DF_CMS, MS_DF_RMS, MS_DF_SD, MS_DF_L2,
                              MS_DF_R2, MS_DF_XMAX, MS_DF_PE};
    const double *v = df->v;
    for (size_t i = 0; i < sizeof pos / sizeof *pos; i++) {
        int id = pos[i];
        if (!isnan(v[id]) && !(id == MS_DF_BL ? v[id] != 0 : v[id] > 0)) {
            ms_loc at = df_at(t, df->line[id], 1);
            ms_error(dg, &at, "%s must be %s, not %g", ms_df_name[id], id == MS_DF_BL ? "nonzero" : "positive", v[id]);
            return -1;
        }
    }
    if (!isnan(v[MS_DF_LE]) && v[MS_DF_LE] < 0) {
        ms_loc at = df_at(t, df->line[MS_DF_LE], 1);
        ms_error(dg, &at, "le must not be negative, not %g", v[MS_DF_LE]);
        return -1;
    }
    if (isnan(v[MS_DF_L2]) != isnan(v[MS_DF_R2])) {
        int id = isnan(v[MS_DF_L2]) ? MS_DF_R2 : MS_DF_L2;
        ms_loc at = df_at(t, df->line[id], 1);
        ms_error(dg, &at, "%s without %s: the coil's second branch needs both", ms_df_name[id],
                 ms_df_name[id == MS_DF_L2 ? MS_DF_R2 : MS_DF_L2]);
        return -1;
    }
    double mms = v[MS_DF_MMS], cms = v[MS_DF_CMS], bl = v[MS_DF_BL], re = v[MS_DF_RE], rms = v[MS_DF_RMS];
    double ws = 1 / sqrt(mms * cms), qms = ws * mms / rms, qes = ws * mms * re / (bl * bl);
    /* the first disagreement only: one slip shows in several values */
    return (agree(df, t, MS_DF_FS, "fs", "Hz", ws / (2 * M_PI), 0.03, "Mms and Cms", dg) ||
           agree(df, t, MS_DF_QMS, "Qms", "", qms, 0.03, "Mms, Cms and Rms", dg) ||
           agree(df, t, MS_DF_QES, "Qes", "", qes, 0.03, "Mms, Cms, Re and Bl", dg) ||
           agree(df, t, MS_DF_QTS, "Qts", "", qms * qes / (qms + qes), 0.03, "Mms, Cms, Rms, Re and Bl", dg) ||
           agree(df, t, MS_DF_VAS, "Vas", "m^3", MS_DF_RHOC2 * v[MS_DF_SD] * v[MS_DF_SD] * cms, 0.10,
                "Sd and Cms (rho c^2 = 1.2 x 343^2 Pa)", dg) ||
           agree(df, t, MS_DF_KMS, "Kms", "N/m", 1 / cms, 0.03, "Cms", dg) ||
           agree(df, t, MS_DF_CMES, "Cmes", "F", mms / (bl * bl), 0.03, "Mms and Bl", dg) ||
           agree(df, t, MS_DF_LCES, "Lces", "H", cms * bl * bl, 0.03, "Cms and Bl", dg) ||
           agree(df, t, MS_DF_RES, "Res", "ohm", bl * bl / rms, 0.03, "Bl and Rms", dg)) ? -1 : 0;
}

static const df_format *const formats[] = {&ms_df_sdrv, &ms_df_klippel, &ms_df_hornresp, &ms_df_winisd, NULL};

int ms_driverfile_read(ms_driverfile *df, const char *path, ms_diag *dg, const ms_loc *from)
{
    memset(df, 0, sizeof *df);
    for (int i = 0; i < MS_DF_N; i++) df->v[i] = NAN;
    ms_srcfile src = {path, from ? from->file : NULL, from ? from->line : 0, from ? from->col : 0};
    df_text t = {path, &src, NULL, 0};
    int rc = read_lines(&t, path, dg, from);
    const df_format *fmt = NULL;
    for (int i = 0; !rc && formats[i] && !fmt; i++)
        if (formats[i]->sniff(&t)) fmt = formats[i];
    if (!rc && !fmt) {
        ms_loc at = df_at(&t, 1, 1);
        ms_error(dg, &at, "not a driver file msspice reads (a Hornresp record or parameter file, a WinISD .wdr, a "
                 "Klippel LPM table, a .sdrv JSON object)");
        rc = -1;
    }
    if (!rc) {
        df->format = fmt->name;
        rc = fmt->read(df, &t, dg);
    }
    if (!rc) rc = check(df, &t, dg);
    for (int i = 0; i < t.n; i++) ms_free(t.line[i]);
    ms_free(t.line);
    return rc;
}
