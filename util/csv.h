/* CSV as RFC 4180 has it (a header such as vr(a,b) contains a comma, so
 * such fields are written and read in double quotes), the number format of
 * msspice's tables, and a reader of numeric tables. */
#ifndef MS_CSV_H
#define MS_CSV_H
#include <stdio.h>

void ms_csv_put_field(FILE *f, const char *s);
/* A number with `digits` significant digits (%.*e); NaN and infinities
 * spelled the same on every platform, no "-0". */
void ms_csv_put_number(FILE *f, double v, int digits);
/* Its text at p, without a NUL (at most MS_FMT_MAX - 1 bytes); returns the end. */
char *ms_put_number(char *p, double v, int digits);
/* A growing text buffer, so that a variant's rows are formatted apart
 * (on any thread) and written at once. */
typedef struct ms_buf { char *s; size_t n, cap; } ms_buf;
void ms_buf_reserve(ms_buf *b, size_t n);   /* room for n more bytes and a NUL */
void ms_buf_put(ms_buf *b, const char *s, size_t n);
static inline void ms_buf_putc(ms_buf *b, char c) { if (b->n + 1 < b->cap) b->s[b->n++] = c; else ms_buf_put(b, &c, 1); }
/* As ms_csv_put_number, into the buffer. */
void ms_buf_number(ms_buf *b, double v, int digits);
void ms_buf_field(ms_buf *b, const char *s);
void ms_buf_free(ms_buf *b);

/* Splits line in place; returns the number of fields, *out malloc'ed
 * (the caller frees it, not the strings, which point into line). */
int ms_csv_split(char *line, char ***out);

/* A numeric table: a header row, then rows of numbers or empty fields. */
typedef struct ms_table {
    const char *path;
    int ncols, nrows;
    char **hdr;
    double *v;                   /* nrows x ncols; NaN where empty */
    unsigned char *empty;        /* nrows x ncols: 1 where the field is empty */
} ms_table;

/* Reads path; errors as "path:line:col: error: ..." on err. 0 or -1. */
int ms_table_read(ms_table *t, const char *path, FILE *err);
void ms_table_free(ms_table *t);
/* Index of the column named name, or -1. */
int ms_table_col(const ms_table *t, const char *name);

#endif
