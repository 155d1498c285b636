/* The settings, statistics and status of a run, one struct as klu_common
 * is: every step of the lifecycle takes it. A run keeps no process-wide
 * state, so that several can go on side by side. */
#ifndef MS_COMMON_H
#define MS_COMMON_H
#include "../util/diag.h"
#include "progress.h"
#include "status.h"

typedef struct ms_stats {
    long variants;               /* variants solved */
    long points;                 /* frequency points solved */
    long dense;                  /* points solved by the dense LU of a small system (core/dense.h) */
    long factor, refactor, repivot;  /* KLU full factorizations, refactorizations, re-pivoted points */
    /* the reduced-basis sweep (core/mor.h): points its projection solved and
     * certified, points it handed to a direct solve, basis vectors built */
    long mor_certified, mor_fallback, mor_vectors;
    long mumps_ldlt, mumps_lu;   /* points factored by MUMPS: complex symmetric (L D L^T), other (L U) */
    long fea_solves;             /* FEA impedance sweeps computed (not from the cache) */
    long field_solves;           /* enclosures' sound fields computed (not from a store or the cache) */
    double rcond_min;            /* worst reciprocal pivot ratio seen (1 if none) */
    double berr_max;             /* worst componentwise backward error */
    /* seconds, when timing is on: evaluation of the variants, their
     * preparation (FEA), matrix loads, factorizations and solves, output
     * quantities, and writing */
    double t_eval, t_prep, t_load, t_factor, t_quant, t_output;
} ms_stats;

#define MS_MAX_EXPANDED 1000000L

typedef struct ms_common {
    /* settings */
    int threads;                 /* 0: OpenMP's default */
    int no_cache;                /* recompute FEA and enclosure results */
    int progress;                /* a progress line on standard error, when it is a terminal */
    int timing;                  /* fill the t_ figures of the statistics */
    int block;                   /* points per full factorization (0: MS_AC_BLOCK) */
    int dense_envelope;          /* the dense factors over each column's profile ($MSSPICE_DENSE=envelope) */
    int dense_single;            /* the dense path one point at a time, its order rebuilt at each fresh
                                  * factorization ($MSSPICE_DENSE=single, to compare) */
    char *cache_dir;             /* the FEA disk cache's directory (malloc'ed; NULL: no disk cache) */
    long max_expanded;           /* the most elements and subcircuit instances a deck may expand to
                                  * (0: MS_MAX_EXPANDED); read by the deck's elaboration */
    /* --impulse: 1 the impulse grid (util/impulse.h) replaces each
     * variant's sweep, 2 its 0 Hz point does; measured curves continue
     * beyond their files */
    int impulse;
    ms_diag *d;                  /* the run's diagnostics */
    /* the run's memo of FEA models and tables (core/store.h), shared by all
     * its batches (an optimiser's iterations); made by the first batch */
    struct ms_store *store;
    /* per element of the run's design: its validity message given (made by
     * the first evaluation, core/validity.h; NULL: every evaluation says it) */
    unsigned char *validity_told;
    const void *validity_design; /* the design it is for */
    int checked;                 /* the values were checked before (a batch's second evaluation):
                                  * the checks that only speak (validity, geometry, prints) are skipped */
    /* the run's status: MS_OK, or the first error its steps returned */
    ms_status status;
    /* statistics */
    ms_stats st;
    ms_progress prog;
} ms_common;

void ms_common_init(ms_common *cm, ms_diag *dg);
/* The run's thread count: its setting, or OpenMP's default (1 without
 * OpenMP); what its threads and its FEA solver processes number. */
int ms_common_threads(const ms_common *cm);
/* Records st as the run's status unless an error came first; returns st. */
ms_status ms_common_fail(ms_common *cm, ms_status st);
/* Releases the store and the cache directory's name. */
void ms_common_free(ms_common *cm);
/* Wall-clock seconds (monotonic), for timings and progress. */
double ms_now(void);

#endif
