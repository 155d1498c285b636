/* Diagnostics in GCC's form: "deck.cir:12:7: error: message", followed by the
 * include chain. Every parsed item and element keeps an ms_loc, so errors
 * found at setup or solve time still point at the netlist line. */
#ifndef MS_DIAG_H
#define MS_DIAG_H
#include <stdio.h>
#include "csv.h"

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
    int quiet;            /* count, print nothing (a trial evaluation on a worker thread); a
                           * warning counts each time, a note not at all: nothing formatted */
    /* The same message at the same place is reported once (a subcircuit
     * body line is expanded once per instance): a hash set of the reported
     * messages' hashes, of any size. */
    unsigned long long *seen;
    int nseen, capseen;
    /* recording: every message is kept (counted, not printed) as it would
     * be reported, for ms_diag_replay elsewhere (a worker process's) */
    int recording;
    ms_buf log;
} ms_diag;

void ms_diag_init(ms_diag *dg);
/* 1 where a message's text is not wanted: quiet, not recording. */
static inline int ms_diag_silent(const ms_diag *dg) { return dg->quiet && !dg->recording; }
/* Releases the set of reported messages (the counts stay). */
void ms_diag_free(ms_diag *dg);
void ms_error(ms_diag *dg, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void ms_warning(ms_diag *dg, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void ms_note(ms_diag *dg, const ms_loc *loc, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* A recording diagnostics set (ms_diag_free releases its log). */
void ms_diag_record(ms_diag *dg);
/* The messages of a recording's log (n bytes), reported to d in their
 * order, as if they were reported to d at first. The log's locations point
 * into the files of the process that recorded it: a process forked from
 * this one, whose memory they share. */
void ms_diag_replay(ms_diag *dg, const char *log, size_t n);
/* Print the "too many errors" tail if errors were suppressed. */
void ms_diag_finish(ms_diag *dg);

#endif
