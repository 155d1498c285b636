/* What the readers of io/driverfile_*.c share: the file as lines, the
 * reading of a number, the record of a value and of an ignored field. */
#ifndef MS_DRIVERFILE_FMT_H
#define MS_DRIVERFILE_FMT_H
#include "../util/diag.h"
#include "driverfile.h"

typedef struct df_text {
    const char *path;
    const ms_srcfile *src;       /* for locations */
    char **line;                 /* without the end of line (LF or CRLF) */
    int n;
} df_text;

/* One field of a format: its name in the file, the value it gives, the
 * factor to SI and the unit as the format writes it (for messages). */
typedef struct df_field { const char *key; int id; double scale; const char *unit; } df_field;

typedef struct df_format {
    const char *name;            /* "WinISD file" */
    /* 1 if the text is of this format (path for its extension) */
    int (*sniff)(const df_text *t);
    /* the values into df (NaN prefilled); 0, or -1 after reporting */
    int (*read)(ms_driverfile *df, const df_text *t, ms_diag *dg);
} df_format;

extern const df_format ms_df_hornresp, ms_df_winisd, ms_df_klippel, ms_df_sdrv;

static inline ms_loc df_at(const df_text *t, int line, int col) { return (ms_loc){t->src, line, col}; }
/* s with blanks stripped at both ends, in place */
char *df_trim(char *s);
/* The n bytes at s as a finite number, a decimal comma read as a point when
 * there is no point: 1 and *x, or 0. */
int df_parse(const char *s, size_t n, double *x);
/* The number s (in line `line`, at column col), as df_parse reads it. 0, or
 * -1 after "KEY = 'text' is not a number". */
int df_number(const df_text *t, int line, int col, const char *key, const char *s, double *x, ms_diag *dg);
/* Records x * f->scale as the value of f (an error if it was read already). */
int df_set(ms_driverfile *df, const df_text *t, int line, const df_field *f, double x, ms_diag *dg);
/* The field of that name (case ignored) in a NULL-key terminated table. */
const df_field *df_find(const df_field *tab, const char *key);
/* Notes a field that gives no value here (for the import's comment). */
void df_ignore(ms_driverfile *df, const char *key);
/* Reports the first of re, bl, cms, rms, sd, and of mms and mmd together,
 * that the file lacks, naming it as the table does ("no 'BL' (T m) in
 * the WinISD file", or in `where` if not NULL), at `line`. 0, or -1 after reporting. */
int df_require(const ms_driverfile *df, const df_text *t, int line, const df_field *tab, const char *where,
               ms_diag *dg);

#endif
