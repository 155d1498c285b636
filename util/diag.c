#include "diag.h"
#include <stdarg.h>
#include <string.h>
#include "hash.h"

void ms_diag_init(ms_diag *d)
{
    d->out = stderr;
    d->nerr = d->nwarn = d->suppressed = d->nseen = d->quiet = 0;
    d->max_errors = 50;
}

/* FNV-1a of the location and the formatted message; 1 if already reported. */
static int repeated(ms_diag *d, const ms_loc *loc, const char *kind, const char *fmt, va_list ap)
{
    char buf[1024];
    va_list aq;
    va_copy(aq, ap);
    vsnprintf(buf, sizeof buf, fmt, aq);
    va_end(aq);
    char head[600];
    snprintf(head, sizeof head, "%s:%d:%d:%s:", loc && loc->file ? loc->file->path : "", loc ? loc->line : 0,
             loc ? loc->col : 0, kind);
    unsigned long long h = ms_hash(ms_hash(MS_HASH_INIT, head, strlen(head)), buf, strlen(buf));
    for (int i = 0; i < d->nseen; i++)
        if (d->seen[i] == h) return 1;
    if (d->nseen < (int)(sizeof d->seen / sizeof d->seen[0])) d->seen[d->nseen++] = h;
    return 0;
}

static void emit(ms_diag *d, const ms_loc *loc, const char *kind, const char *fmt, va_list ap)
{
    if (d->quiet) return;
    FILE *f = d->out ? d->out : stderr;
    if (loc && loc->file)
        fprintf(f, "%s:%d:%d: ", loc->file->path, loc->line, loc->col);
    else
        fputs("msspice: ", f);
    fprintf(f, "%s: ", kind);
    vfprintf(f, fmt, ap);
    fputc('\n', f);
    if (loc && loc->file)
        for (const ms_srcfile *s = loc->file; s->parent; s = s->parent)
            fprintf(f, "  included from %s:%d:%d\n", s->parent->path, s->parent_line, s->parent_col);
}

void ms_error(ms_diag *d, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rep = repeated(d, loc, "error", fmt, ap);
    va_end(ap);
    d->nerr++;
    if (rep) return;
    if (d->max_errors && d->nerr > d->max_errors) { d->suppressed++; return; }
    va_start(ap, fmt);
    emit(d, loc, "error", fmt, ap);
    va_end(ap);
}

void ms_warning(ms_diag *d, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rep = repeated(d, loc, "warning", fmt, ap);
    va_end(ap);
    if (rep) return;
    d->nwarn++;
    va_start(ap, fmt);
    emit(d, loc, "warning", fmt, ap);
    va_end(ap);
}

void ms_note(ms_diag *d, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rep = repeated(d, loc, "note", fmt, ap);
    va_end(ap);
    if (rep) return;
    va_start(ap, fmt);
    emit(d, loc, "note", fmt, ap);
    va_end(ap);
}

void ms_diag_finish(ms_diag *d)
{
    if (d->suppressed)
        fprintf(d->out ? d->out : stderr, "msspice: %d more error%s not shown\n",
                d->suppressed, d->suppressed == 1 ? "" : "s");
}
