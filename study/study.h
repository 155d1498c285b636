/* A study: the runs one call of the simulator makes of a design. It plans
 * them (the variants of the deck's .step or .doe over the caller's
 * overrides, an .optimize search's start and optimum, the reference design
 * that ref() reads, the slice a shard takes), executes them (in this
 * process's threads, or spread over MPI ranks) and hands each variant to a
 * sink: the command's CSV, raw and curve writers (app/run.c), the library's
 * result tables (lib/msspice.c). Every step returns an ms_status and keeps
 * it in the run's ms_common. */
#ifndef MS_STUDY_H
#define MS_STUDY_H
#include <stdio.h>
#include "../analyses/doe.h"
#include "../util/mpi.h"
#include "plan.h"

/* What the caller asks of a study besides its design and overrides. */
typedef struct ms_study_opts {
    int shard_k, shard_n;        /* --shard K/N: the K-th of N contiguous slices (0/0: every variant) */
    int whole;                   /* the sink needs every variant in one process (a .doe analysis, raw
                                  * output): not sharded, on MPI rank 0 alone */
    const char *whole_why;       /* what needs it, for the messages ("raw output") */
    const char *shard_why;       /* why it cannot be sharded, for the message */
    /* an .optimize search's history, on rank 0 where the search starts:
     * with *f NULL opens it (*f stays NULL if none is wanted; MS_ERR_INPUT
     * if it cannot be opened), with *f given closes it (MS_ERR_IO if the
     * writing failed). NULL: no history. */
    ms_status (*history)(void *ctx, FILE **f);
    void *ctx;
} ms_study_opts;

typedef struct ms_study {
    const ms_design *d;
    const ms_override *base;     /* the caller's overrides, before each variant's */
    int nbase;
    ms_variants V;               /* the variants: stepped values, or an .optimize's designs */
    ms_plan P;                   /* their run specs and labels */
    double *ref;                 /* ref(): the reference design's measures (NULL: none used) */
    int first, count;            /* the slice this process runs: variants first .. first+count-1 */
    int spread;                  /* the variants are spread over MPI ranks */
    int idle;                    /* an MPI rank with nothing to run or write */
    ms_common *cm;
} ms_study;

/* A sink: what is done with each variant solved. */
typedef struct ms_study_sink {
    ms_sink pre;                 /* on any thread: what is thread safe, as formatting (NULL: none) */
    ms_sink row;                 /* each variant of a batch in order (i from 0, the batch's first) */
    ms_status (*empty)(void *ctx);   /* a slice without variants: what the outputs hold then (NULL: none) */
    /* MPI: a chunk of variants solved into memory on any rank (it calls
     * ms_study_batch), and written by rank 0 in chunk order */
    ms_chunk_work chunk;
    ms_chunk_write put;
    int want_x;                  /* the results keep the unknowns (raw output) */
    void *ctx;
} ms_study_sink;

/* The variants of design d over the overrides base[0..nbase-1] (kept, not
 * copied): MS_OK, or MS_ERR_INPUT after reporting; *s is to be freed
 * either way. */
ms_status ms_study_variants(ms_study *s, const ms_design *dsn, const ms_override *base, int nbase, ms_common *cm);
/* The rest of the plan: the slice, the reference's measures, an .optimize
 * search (on every MPI rank: the others serve rank 0's batches, and are
 * idle after it) whose start and optimum become the variants. MS_OK, or
 * the status after reporting. */
ms_status ms_study_plan(ms_study *s, const ms_study_opts *o);
/* Runs the study's slice (or, spread, every variant over the ranks) into
 * the sink: MS_OK or the first error, on rank 0. */
ms_status ms_study_run(ms_study *s, const ms_study_sink *k);
/* Variants first .. first+count-1 of the study into the sink's pre and row:
 * a chunk's work (MPI) or a slice's. */
ms_status ms_study_batch(const ms_study *s, int first, int count, const ms_study_sink *k);
/* A .doe's Taguchi analysis of its runs' measures y, ok (run-major) and one
 * confirmation run per measure at its predicted optimum: their measures
 * into conf, conf_ok (one each per measure). MS_OK or the runs' status. */
ms_status ms_study_doe(const ms_study *s, const double *y, const unsigned char *ok, ms_doe_analysis *a, double *conf,
                       unsigned char *conf_ok);
void ms_study_free(ms_study *s);

#endif
