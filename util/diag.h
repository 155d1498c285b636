/* Diagnostics in GCC's form: "deck.cir:12:7: error: message", followed by the
 * include chain. Every parsed item and element keeps an ms_loc, so errors
 * found at setup or solve time still point at the netlist line. */
#ifndef MS_DIAG_H
#define MS_DIAG_H
#include <stdio.h>

typedef struct ms_srcfile {
    const char *path;                 /* as opened (relative to cwd) */
    const struct ms_srcfile *parent;  /* includer, NULL for the top deck */
    int parent_line, parent_col;      /* location of the .include in the parent */
} ms_srcfile;

typedef struct ms_loc {
    const ms_srcfile *file;           /* NULL: no source location (command line) */
    int line, col;                    /* 1-based */
} ms_loc;

typedef struct ms_diag {
    FILE *out;            /* stderr by default */
    int nerr, nwarn;
    int max_errors;       /* stop reporting after this many (0 = no limit) */
    int suppressed;       /* errors counted but not printed */
    int quiet;            /* count, print nothing (a trial evaluation on a worker thread) */
    /* The same message at the same place is reported once (a subcircuit
     * body line is expanded once per instance): a hash set of the reported
     * messages' hashes, of any size. */
    unsigned long long *seen;
    int nseen, capseen;
} ms_diag;

void ms_diag_init(ms_diag *d);
/* Releases the set of reported messages (the counts stay). */
void ms_diag_free(ms_diag *d);
void ms_error(ms_diag *d, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void ms_warning(ms_diag *d, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void ms_note(ms_diag *d, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Print the "too many errors" tail if errors were suppressed. */
void ms_diag_finish(ms_diag *d);

#endif
