#include "diag.h"
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include "hash.h"
#include "xalloc.h"

void ms_diag_init(ms_diag *dg)
{
    dg->out = stderr;
    dg->nerr = dg->nwarn = dg->suppressed = dg->nseen = dg->quiet = 0;
    dg->seen = NULL;
    dg->capseen = 0;
    dg->max_errors = 50;
    dg->recording = 0;
    dg->log = (ms_buf){0};
}

void ms_diag_record(ms_diag *dg)
{
    ms_diag_init(dg);
    dg->recording = 1;
}

void ms_diag_free(ms_diag *dg)
{
    ms_free(dg->seen);
    dg->seen = NULL;
    dg->nseen = dg->capseen = 0;
    ms_buf_free(&dg->log);
}

/* A record: the kind's letter, whether it has a location, the location (its file's address, line and
 * column), the message's length and text. */
typedef struct record { char kind, hasloc; const ms_srcfile *file; int line, col; size_t len; } record;

static void log_record(ms_diag *dg, const ms_loc *loc, char kind, const char *fmt, va_list ap)
{
    char *text;
    int n = vasprintf(&text, fmt, ap);
    if (n < 0) ms_oom();
    record r = {kind, loc != NULL, loc ? loc->file : NULL, loc ? loc->line : 0, loc ? loc->col : 0, (size_t)n};
    ms_buf_put(&dg->log, (const char *)&r, sizeof r);
    ms_buf_put(&dg->log, text, (size_t)n);
    free(text);
    if (kind == 'e') dg->nerr++;
    else if (kind == 'w') dg->nwarn++;
}

void ms_diag_replay(ms_diag *dg, const char *log, size_t n)
{
    for (size_t at = 0; at + sizeof(record) <= n;) {
        record r;
        memcpy(&r, log + at, sizeof r);
        at += sizeof r;
        if (r.len > n - at) break;
        char *text = ms_xmalloc(r.len + 1);
        memcpy(text, log + at, r.len);
        text[r.len] = 0;
        at += r.len;
        ms_loc loc = {r.file, r.line, r.col}, *lp = r.hasloc ? &loc : NULL;
        if (r.kind == 'e') ms_error(dg, lp, "%s", text);
        else if (r.kind == 'w') ms_warning(dg, lp, "%s", text);
        else ms_note(dg, lp, "%s", text);
        ms_free(text);
    }
}

/* Adds h (never 0) to the open-addressing set; 1 if it was there. */
static int seen_add(ms_diag *dg, unsigned long long h)
{
    if (2 * (dg->nseen + 1) > dg->capseen) {
        int cap = dg->capseen ? 2 * dg->capseen : 256;
        unsigned long long *s = ms_xcalloc((size_t)cap, sizeof *s);
        for (int i = 0; i < dg->capseen; i++)
            if (dg->seen[i])
                for (unsigned long long j = dg->seen[i];; j++)
                    if (!s[j & (unsigned long long)(cap - 1)]) { s[j & (unsigned long long)(cap - 1)] = dg->seen[i]; break; }
        ms_free(dg->seen);
        dg->seen = s;
        dg->capseen = cap;
    }
    unsigned long long mask = (unsigned long long)(dg->capseen - 1);
    for (unsigned long long j = h;; j++) {
        if (dg->seen[j & mask] == h) return 1;
        if (!dg->seen[j & mask]) { dg->seen[j & mask] = h; dg->nseen++; return 0; }
    }
}

/* FNV-1a of the location and the whole formatted message; 1 if already reported. */
static int repeated(ms_diag *dg, const ms_loc *loc, const char *kind, const char *fmt, va_list ap)
{
    char *buf;
    va_list aq;
    va_copy(aq, ap);
    int n = vasprintf(&buf, fmt, aq);
    va_end(aq);
    if (n < 0) return 0;
    const char *path = loc && loc->file ? loc->file->path : "";
    int pos[2] = {loc ? loc->line : 0, loc ? loc->col : 0};
    unsigned long long h = ms_hash(ms_hash_str(MS_HASH_INIT, path), pos, sizeof pos);
    h = ms_hash(ms_hash_str(h, kind), buf, (size_t)n);
    ms_free(buf);
    return seen_add(dg, h ? h : 1);
}

static void emit(ms_diag *dg, const ms_loc *loc, const char *kind, const char *fmt, va_list ap)
{
    if (dg->quiet) return;
    FILE *f = dg->out ? dg->out : stderr;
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

void ms_error(ms_diag *dg, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (dg->recording) {
        log_record(dg, loc, 'e', fmt, ap);
        va_end(ap);
        return;
    }
    int rep = repeated(dg, loc, "error", fmt, ap);
    va_end(ap);
    dg->nerr++;
    if (rep) return;
    if (dg->max_errors && dg->nerr > dg->max_errors) { dg->suppressed++; return; }
    va_start(ap, fmt);
    emit(dg, loc, "error", fmt, ap);
    va_end(ap);
}

void ms_warning(ms_diag *dg, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (dg->recording) {
        log_record(dg, loc, 'w', fmt, ap);
        va_end(ap);
        return;
    }
    if (dg->quiet) {             /* whether there are warnings is what a quiet evaluation asks */
        va_end(ap);
        dg->nwarn++;
        return;
    }
    int rep = repeated(dg, loc, "warning", fmt, ap);
    va_end(ap);
    if (rep) return;
    dg->nwarn++;
    va_start(ap, fmt);
    emit(dg, loc, "warning", fmt, ap);
    va_end(ap);
}

void ms_note(ms_diag *dg, const ms_loc *loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (dg->recording) {
        log_record(dg, loc, 'n', fmt, ap);
        va_end(ap);
        return;
    }
    if (dg->quiet) { va_end(ap); return; }
    int rep = repeated(dg, loc, "note", fmt, ap);
    va_end(ap);
    if (rep) return;
    va_start(ap, fmt);
    emit(dg, loc, "note", fmt, ap);
    va_end(ap);
}

void ms_diag_finish(ms_diag *dg)
{
    if (dg->suppressed)
        fprintf(dg->out ? dg->out : stderr, "msspice: %d more error%s not shown\n",
                dg->suppressed, dg->suppressed == 1 ? "" : "s");
}
