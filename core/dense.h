/* Dense refactorization of a small complex system in a pivot order found
 * before (KLU's, at a segment's first point): for the AC solve of circuits
 * of a few tens of unknowns, where a sparse refactorization's per-call
 * work (its scaling pass, its pattern walks, its separate condition
 * estimate, its block bookkeeping) costs more than the arithmetic. The
 * same solution as klu_z_refactor, up to rounding, and its pivot ratio
 * (of the rows scaled by their largest modulus, KLU's default scaling):
 * the matrix taken in the pivot order P A Q, no pivoting; each column's
 * work kept to the rows that can be nonzero (its profile with the fill,
 * found once per order).
 *
 * Two points at a time (ms_dense_factor2, the AC loop's default where one
 * order serves both: core/solve.c's ms_ac_block). At a few tens of
 * unknowns each factorization is a chain of dependent operations (each
 * pivot's reciprocal waits for the updates before it), so one point
 * leaves most of the core's arithmetic units idle; two independent
 * points run in the two lanes of an SSE2 register through one pass over
 * the pattern, the second's chain filling the first's latency. Each lane
 * computes exactly what the one-point path does (the same operations in
 * the same order, no fused multiply-add at the build's x86-64 baseline,
 * and where the one-point path skips a step for an exact zero the lane
 * that has it skips it alone), so every point keeps its bits: factors,
 * solution, backward error, pivot ratio. Whatever the one-point path
 * would do next that the pair cannot (a backward error above the loop's
 * threshold: a fresh KLU factorization and a new order for that point and
 * the ones after it; a zero or wide pivot; a segment's first point) falls
 * back: the first point refused, both points take the one-point path in
 * turn; the second alone refused, it takes the one-point path from its
 * start after the first. A fresh factorization whose row order is the
 * one held (most segments of a sweep re-find the last one's) keeps the
 * order's structures instead of rebuilding them. $MSSPICE_DENSE=single:
 * one point at a time and the order rebuilt at each fresh factorization,
 * the same bits (tests/cli/dense-pair.sh). */
#ifndef MS_DENSE_H
#define MS_DENSE_H
#include <complex.h>

#define MS_DENSE_MAX 40          /* unknowns up to which the AC refactorizations are dense */

typedef struct ms_dense {
    int n, nnz;
    double *a;                   /* n x n, column-major, (re, im) pairs: the factors */
    double *inv;                 /* n: 1 / U(k,k), (re, im) pairs */
    double *rs;                  /* n: the largest squared modulus in permuted row i */
    double *u2;                  /* n: |U(k,k)|^2 */
    double *y;                   /* n: the solve's work, (re, im) pairs */
    int *pos;                    /* nnz: where entry q of the pattern goes in a */
    int *rowof, *colof;          /* n: the original row of permuted row i, column of permuted column j */
    int *top, *ext;              /* n: scratch of the ordering */
    int *cp, *ci, *dg;           /* the rows of column j the factors can fill, ascending: ci[cp[j] .. cp[j+1]-1],
                                  * its diagonal at ci[dg[j]] */
    int *up, *upj;               /* the later columns that step k updates: upj[up[k] .. up[k+1]-1] */
    int *fill, nfill;            /* the positions in a the factors fill but no entry sets */
    int *pq, nfirst;             /* the entries q, each position's first (nfirst of them), then the duplicates */
    unsigned char *nz;           /* 2 n x n: the ordering's work */
    int envelope;                /* the pattern is each column's profile, first to last row, with its fill */
    const int *Ap, *Ai;
    double rcond;                /* min |U(k,k)| / max |U(k,k)|: KLU's pivot ratio */
    int weakest;                 /* the column (unknown) of the smallest |U(k,k)| */
    /* two matrices in the same order at once (ms_dense_factor2): each
     * entry of a, inv, y as (re of the first, re of the second, im of the
     * first, im of the second); rs and u2 as pairs */
    double *a2, *inv2, *y2, *rs2, *u22;
    double rcond2[2];
    int weakest2[2];
} ms_dense;

/* For matrices of the n x n pattern Ap, Ai (compressed columns; kept).
 * envelope: each column's work over its whole profile (first to last row
 * with the fill) rather than over the entries the elimination can make
 * nonzero; the same values, since the entries between are exact zeros
 * ($MSSPICE_DENSE=envelope, to compare). */
void ms_dense_init(ms_dense *d, int n, const int *Ap, const int *Ai, int envelope);
void ms_dense_free(ms_dense *d);
/* The pivot order: row P[i], column Q[j] of the matrix first (NULL: the identity). */
void ms_dense_order(ms_dense *d, const int *P, const int *Q);
/* Factors the matrix of the pattern's values Ax ((re, im) pairs,
 * duplicates summed) in that order. 0, or -1 if a pivot or a row is zero
 * (or not a number): the order does not serve this matrix. */
int ms_dense_factor(ms_dense *d, const double *Ax);
/* x = A^-1 x with the factors. */
void ms_dense_solve(ms_dense *d, double complex *x);
/* 1 if the order is row P[i], column Q[j] already (NULL: the identity):
 * ms_dense_order would rebuild what the work holds. */
int ms_dense_same_order(const ms_dense *d, const int *P, const int *Q);

/* Two points at once, in lockstep: the arithmetic of ms_dense_factor and
 * ms_dense_solve on two matrices of the same pattern and order, each
 * operation on both (two lanes of an SSE2 register); each lane's
 * operations are the scalar ones in the same order (no contraction into
 * fused multiply-adds at the build's baseline), so each point's factors,
 * solution, pivot ratio and weakest column are the same bits as the one
 * point's path gives it. Where the two lanes would branch apart (an
 * update or a solve step skipped for an exact zero in one lane alone) that
 * step runs lane by lane. A pivot or row out of the range of squares, a
 * zero or not-a-number pivot in either matrix: -1, and nothing of the
 * pair counts (each is factored alone: ms_dense_factor, whose error or
 * scaled path then decides); else 0, each lane's rcond and weakest column
 * in rcond2, weakest2. */
int ms_dense_factor2(ms_dense *d, const double *Ax0, const double *Ax1);
/* x0 = A0^-1 x0, x1 = A1^-1 x1 with the pair's factors. */
void ms_dense_solve2(ms_dense *d, double complex *x0, double complex *x1);
/* Lane l's pivot ratio and weakest column as the one point's (rcond,
 * weakest), and with factors set its factors too (a, inv): what the
 * point's record and ms_dense_solve then read. */
void ms_dense_lane(ms_dense *d, int l, int factors);

#endif
