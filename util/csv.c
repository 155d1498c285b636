#include "csv.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "numfmt.h"
#include "xalloc.h"

void ms_csv_put_field(FILE *f, const char *s)
{
    ms_buf b = {0};
    ms_buf_field(&b, s);
    fwrite(b.s, 1, b.n, f);
    ms_buf_free(&b);
}

char *ms_put_number(char *p, double v, int digits)
{
    if (isnan(v)) { memcpy(p, "nan", 3); return p + 3; }
    if (isinf(v)) {
        if (v < 0) *p++ = '-';
        memcpy(p, "inf", 3);
        return p + 3;
    }
    return ms_fmt_e_to(p, v == 0 ? 0.0 : v, digits);   /* no "-0" */
}

void ms_csv_put_number(FILE *f, double v, int digits)
{
    char buf[MS_FMT_MAX];
    fwrite(buf, 1, (size_t)(ms_put_number(buf, v, digits) - buf), f);
}

void ms_buf_reserve(ms_buf *b, size_t n)
{
    if (b->n + n + 1 > b->cap) {
        b->cap = 2 * (b->n + n + 1) > 4096 ? 2 * (b->n + n + 1) : 4096;
        b->s = ms_xrealloc(b->s, b->cap);
    }
}

void ms_buf_put(ms_buf *b, const char *s, size_t n)
{
    ms_buf_reserve(b, n);
    memcpy(b->s + b->n, s, n);
    b->n += n;
}

void ms_buf_number(ms_buf *b, double v, int digits)
{
    ms_buf_reserve(b, MS_FMT_MAX);
    b->n = (size_t)(ms_put_number(b->s + b->n, v, digits) - b->s);   /* formatted in place */
}

void ms_buf_field(ms_buf *b, const char *s)
{
    if (!strpbrk(s, ",\"")) { ms_buf_put(b, s, strlen(s)); return; }
    ms_buf_putc(b, '"');
    for (; *s; s++) {
        if (*s == '"') ms_buf_putc(b, '"');
        ms_buf_putc(b, *s);
    }
    ms_buf_putc(b, '"');
}

void ms_buf_free(ms_buf *b)
{
    ms_free(b->s);
    b->s = NULL;
    b->n = b->cap = 0;
}

int ms_csv_split(char *line, char ***out)
{
    int n = 0, cap = 16;
    char **f = ms_xmalloc((size_t)cap * sizeof *f);
    char *p = line;
    for (;;) {
        if (n == cap) { cap *= 2; f = ms_xrealloc(f, (size_t)cap * sizeof *f); }
        if (*p == '"') {            /* quoted: "" is a quote */
            char *w = ++p;
            f[n++] = w;
            while (*p && !(*p == '"' && p[1] != '"')) {
                if (*p == '"') p++;
                *w++ = *p++;
            }
            if (*p == '"') p++;
            char *end = w;
            while (*p && *p != ',') p++;
            *end = 0;
        } else {
            f[n++] = p;
            while (*p && *p != ',') p++;
        }
        if (*p != ',') { *p = 0; break; }
        *p++ = 0;
    }
    *out = f;
    return n;
}

static char *get_line(FILE *f)
{
    size_t cap = 256, n = 0;
    char *s = ms_xmalloc(cap);
    int ch;
    while ((ch = fgetc(f)) != EOF && ch != '\n') {
        if (n + 1 == cap) { cap *= 2; s = ms_xrealloc(s, cap); }
        s[n++] = (char)ch;
    }
    if (ch == EOF && n == 0) { ms_free(s); return NULL; }
    if (n && s[n - 1] == '\r') n--;
    s[n] = 0;
    return s;
}

static int parse_number(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == 0;
}

int ms_table_read(ms_table *t, const char *path, FILE *err)
{
    memset(t, 0, sizeof *t);
    t->path = path;
    FILE *f = ms_xfopen(path, "r");
    if (!f) { fprintf(err, "%s: error: cannot open: %s\n", path, strerror(errno)); return -1; }
    char *line = get_line(f);
    if (!line || !line[0]) {
        fprintf(err, "%s:1:1: error: no header line\n", path);
        ms_free(line);
        fclose(f);
        return -1;
    }
    char **fld;
    t->ncols = ms_csv_split(line, &fld);
    t->hdr = ms_xmalloc((size_t)t->ncols * sizeof *t->hdr);
    for (int i = 0; i < t->ncols; i++) t->hdr[i] = ms_xstrdup(fld[i]);
    ms_free(fld);
    ms_free(line);
    int cap = 64, rc = 0, lineno = 1;
    t->v = ms_xmalloc((size_t)cap * (size_t)t->ncols * sizeof(double));
    t->empty = ms_xmalloc((size_t)cap * (size_t)t->ncols);
    while ((line = get_line(f))) {
        lineno++;
        if (!line[0]) { ms_free(line); continue; }
        int n = ms_csv_split(line, &fld);
        if (n != t->ncols) {
            fprintf(err, "%s:%d:1: error: %d fields, the header has %d\n", path, lineno, n, t->ncols);
            ms_free(fld);
            ms_free(line);
            rc = -1;
            break;
        }
        if (t->nrows == cap) {
            cap *= 2;
            t->v = ms_xrealloc(t->v, (size_t)cap * (size_t)t->ncols * sizeof(double));
            t->empty = ms_xrealloc(t->empty, (size_t)cap * (size_t)t->ncols);
        }
        for (int j = 0; j < n && rc == 0; j++) {
            size_t at = (size_t)t->nrows * (size_t)t->ncols + j;
            t->empty[at] = fld[j][0] == 0;
            if (t->empty[at]) { t->v[at] = NAN; continue; }
            if (!parse_number(fld[j], &t->v[at])) {
                int col = 1;
                for (int q = 0; q < j; q++) col += (int)strlen(fld[q]) + 1;
                fprintf(err, "%s:%d:%d: error: not a number: '%s'\n", path, lineno, col, fld[j]);
                rc = -1;
            }
        }
        t->nrows++;
        ms_free(fld);
        ms_free(line);
        if (rc) break;
    }
    fclose(f);
    return rc;
}

void ms_table_free(ms_table *t)
{
    for (int i = 0; i < t->ncols; i++) ms_free(t->hdr[i]);
    ms_free(t->hdr);
    ms_free(t->v);
    ms_free(t->empty);
    memset(t, 0, sizeof *t);
}

int ms_table_col(const ms_table *t, const char *name)
{
    for (int i = 0; i < t->ncols; i++)
        if (!strcasecmp(t->hdr[i], name)) return i;   /* names are case-insensitive, as in netlists */
    return -1;
}
