/* AC solve of one variant: complex MNA over the topology's fixed pattern.
 * The points are taken in segments of MS_AC_SEGMENT counted from the
 * sweep's first: a full KLU factorization at a segment's first point
 * chooses the pivot order, its other points refactor with it (a point
 * those pivots fail factors afresh for itself; a small system refactors
 * dense in those pivots, core/dense.h). The points are solved in
 * blocks, each on any thread in any order; a block that starts inside a
 * segment factors the segment's first point first, so a point's result
 * depends on neither the block size nor the thread count, nor on which
 * variants run beside. */
#ifndef MS_SOLVE_H
#define MS_SOLVE_H
#include "topo.h"

#define MS_AC_SEGMENT 32         /* points of one pivot order */
#define MS_AC_BLOCK 32           /* points a thread takes at a time: a segment */
/* The points of a block: MS_AC_BLOCK, or the run's setting (1 to 1024,
 * $MSSPICE_BLOCK of the command), which the tests set small so that a short
 * sweep is several blocks and its thread-count determinism is tested on
 * more than one thread. */
int ms_ac_block_size(const struct ms_common *cm);

enum { MS_PT_SINGULAR = 1, MS_PT_NEARSING = 2, MS_PT_INACCURATE = 4, MS_PT_DC = 8 /* where: the element */,
       MS_PT_NODERIV = 16 /* an element gives no frequency derivative: group delays from neighbouring points */ };

/* The solved sweep of one variant: every output column at every point. */
typedef struct ms_result {
    int npts, ncols;
    double *val;                 /* npts x ncols, row-major */
    unsigned char *flag;         /* per point: MS_PT_* */
    double *rcond, *berr;        /* per point */
    int *where;                  /* per flagged point: the unknown most to blame (the row of the
                                  * worst backward error, or the column of the smallest pivot) */
    double complex *x;           /* npts x n unknowns, if asked for (raw output) */
    int nfail;                   /* singular points (their values NaN) */
    int noderiv;                 /* the first element without a frequency derivative (MS_PT_NODERIV), or -1 */
    size_t cap_val, cap_pts, cap_x;   /* what the arrays hold room for */
} ms_result;

/* Sizes r for the variant (with room for the unknowns if want_x); r is
 * zeroed or a result used before, whose arrays are reused when large enough. */
void ms_result_init(ms_result *r, const ms_design *dsn, const ms_topo *t, const ms_values *v, int want_x);
void ms_result_free(ms_result *r);

/* A thread's scratch: the value arrays, right-hand side, KLU numeric. */
typedef struct ms_ac_work ms_ac_work;
ms_ac_work *ms_ac_work_new(const ms_topo *t, const ms_common *cm);
void ms_ac_work_free(ms_ac_work **w);
/* Statistics of the work's solves, added into cm (call from one thread). */
void ms_ac_work_stats(const ms_ac_work *w, ms_common *cm);

/* Points k0 .. k1-1 of the variant (attached to t), a full factorization
 * at k0. Thread safe for distinct (variant, block) pairs. */
void ms_ac_block(const ms_topo *t, const ms_values *v, int k0, int k1, ms_ac_work *w, ms_result *r);
/* After every block of a variant: group delays, NaN rows of the singular
 * points; then the point messages in frequency order (variant names the
 * variant in them, NULL if there is one). */
void ms_ac_finish(const ms_values *v, ms_result *r);
/* told: per port of the design, whether its air-speed warning was given in
 * this run (a stepped run warns once per port); NULL: always. */
void ms_ac_report(const ms_values *v, const ms_result *r, const char *variant, ms_diag *dg, unsigned char *told);

/* The whole sweep of one variant, blocks on OpenMP threads. 0 or -1. */
int ms_ac_solve(const ms_topo *t, ms_values *v, ms_result *r, int want_x, ms_common *cm);

#endif
