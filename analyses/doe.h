/* .doe: designs of experiments over named parameters with levels.
 *   .doe taguchi L9 hdome=0.25m,0.5m,0.75m hroll=0.2m,0.4m,0.6m d=2m,3m,4m t=28u,29u,30u [sn=larger]
 *   .doe full a=1,2 b=10,20,30
 * Orthogonal arrays L4(2^3), L8(2^7), L9(3^4), L16(4^5), L18(2^1 3^7),
 * L27(3^13), factors assigned to columns in the order written; full: every
 * combination, the first factor slowest. The runs are the design's
 * variants (as .step's), and after them the Taguchi analysis of every
 * measure: level means, S/N ratios (sn=larger|smaller|nominal:TARGET), the
 * factors ranked, the predicted optimum (additive model) and its
 * confirmation run. */
#ifndef MS_DOE_H
#define MS_DOE_H
#include <stdio.h>
#include "../core/common.h"
#include "../core/design.h"
#include "step.h"

/* The orthogonal array NAME ("L9"): its runs, columns, the levels of each
 * column and the table of 1-based levels, row-major (malloc'd). 0, or -1 if
 * there is no such array. */
int ms_doe_array(const char *name, int *nrun, int *ncol, int *levels, int **table);

/* The runs of the design's .doe as variants (a run column, then the
 * factors' values); 0 if the design has none, 1 if it has, -1 after reporting. */
int ms_doe_variants(const ms_design *dsn, const ms_override *base, int nbase, ms_variants *out, ms_common *cm);

/* The Taguchi analysis of the runs' measures y[run * nm + j] (ok: found):
 * per measure, the optimum levels it predicts, to be confirmed by a run. */
typedef struct ms_doe_analysis {
    int nm, nf, nrun;
    int *best;                   /* nm x nf: the optimum's level (0-based) of each factor */
    double *predicted, *predicted_sn;   /* nm */
    double *mean, *sn, *delta;   /* level means (nm x nf x maxlev), S/N level means, ranges (nm x nf) */
    int *rank;                   /* nm x nf: 1 = the largest effect */
    int maxlev;
    int *sense;                  /* nm: 0 larger, 1 smaller, 2 nominal */
    double *target;              /* nm */
} ms_doe_analysis;

int ms_doe_analyze(const ms_design *dsn, const double *y, const unsigned char *ok, int nm, ms_doe_analysis *a);
/* The overrides of measure j's optimum (nf of them, to a run of its own). */
void ms_doe_optimum(const ms_design *dsn, const ms_variants *V, const ms_doe_analysis *a, int j, ms_override *ov);
/* The analysis as CSV tables; confirmed[j] (cok[j]) the confirmation run's value of measure j. */
void ms_doe_write(FILE *f, const ms_design *dsn, const ms_variants *V, const ms_doe_analysis *a, const double *confirmed,
                  const unsigned char *cok, int digits);
void ms_doe_analysis_free(ms_doe_analysis *a);
int ms_doe_given(const ms_design *dsn);

#endif
