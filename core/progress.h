/* One updating progress line on standard error for runs that take more
 * than about a second: variants done of the total, FEA solves, time spent
 * and left. Only when standard error is a terminal; erased when the run
 * ends, so nothing of it stays in a log or a pipe. */
#ifndef MS_PROGRESS_H
#define MS_PROGRESS_H
#include <pthread.h>

typedef struct ms_progress {
    int on;                      /* standard error is a terminal and progress was asked for */
    int shown;                   /* a line is on the screen */
    double t0, last;             /* start, last redraw */
    long total;                  /* variants */
    /* atomic: written by the run's threads, read by the line's ticker */
    _Atomic long done;           /* variants solved */
    _Atomic long fea;            /* FEA sweeps computed */
    long prepared;               /* variants prepared (their FEA tables made) */
    double tprep, prep_t0;       /* time spent preparing them; the current one's start */
    const char *fea_phase;       /* the phase of the FEA solve under way, NULL if none */
    int ahead_n, ahead_done, ahead_workers;   /* FEA models solved ahead in worker processes (0: none now) */
    /* while an FEA solve runs, a thread redraws the line (its phases take minutes) */
    pthread_mutex_t lock;
    pthread_t ticker;
    int ticking;
} ms_progress;

void ms_progress_start(ms_progress *p, int want, long total);
/* Redraw if due (at most ten times a second, after the first second). Call
 * from one thread. */
void ms_progress_update(ms_progress *p);
void ms_progress_end(ms_progress *p);
/* The FEA solve under way enters a phase ("modes"; NULL: it ended): shown at once. */
void ms_progress_fea(ms_progress *p, const char *phase);
/* FEA models solved ahead in worker processes: done of n, in workers
 * processes (n 0: they ended). */
void ms_progress_ahead(ms_progress *p, int done, int n, int workers);
/* A variant's preparation (its FEA) begins, and ends: the line counts them
 * and estimates the time left from their mean. */
void ms_progress_prep_begin(ms_progress *p);
void ms_progress_prep_end(ms_progress *p);

#endif
