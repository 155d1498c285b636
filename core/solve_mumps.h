/* AC points through MUMPS's multifrontal factorization (zmumps, in the
 * process): a point whose matrix is complex symmetric, entry for entry
 * (RC, RLC, acoustic networks of passive elements), is factored as
 * L D L^T (SYM=2) from one triangle; any other (controlled sources,
 * gyrators) as L U (SYM=0). Each route's analysis, a nested-dissection
 * ordering (PORD; AMD on small patterns) of the pattern alone, is made once per work and serves
 * every point, so that a point's factors depend on its own values alone:
 * neither the thread, the block, nor the points solved before.
 * The library keeps state of its own between calls: every call is made
 * under one lock, whichever thread makes it. */
#ifndef MS_SOLVE_MUMPS_H
#define MS_SOLVE_MUMPS_H
#include <complex.h>
#include "stamp.h"

/* Unknowns from which the ordering is PORD's nested dissection (AMD below). */
#define MS_MUMPS_PORD_N 1000
/* The points go to MUMPS when .options acsolver=mumps asks for it; auto
 * never takes it: on this machine it measured faster than KLU only on one
 * thread of the largest meshes, where the reduced basis (core/mor.h) is
 * faster still, and a choice by thread count would make a run's digits
 * depend on -j (docs/benchmarks.md). */

typedef struct ms_mumps ms_mumps;
ms_mumps *ms_mumps_new(const ms_pattern *p);
void ms_mumps_free(ms_mumps **m);
/* Factors A (values of p's CSC pattern): 0, or -1 numerically singular.
 * Out of memory ends the run. */
int ms_mumps_factor(ms_mumps *m, const double complex *Ax);
/* x = A^-1 x with the last factors: 0, or -1 if MUMPS refused. */
int ms_mumps_solve(ms_mumps *m, double complex *x);
/* The reciprocal condition number of the factored A in the 1-norm, from
 * Higham's estimate of ||A^-1||_1 (LAPACK's zlacn2, with solves by the
 * factors); *where: the unknown of the largest entry of the estimate's
 * vector, where A is nearest to losing its rank. */
double ms_mumps_rcond(ms_mumps *m, const double complex *Ax, int *where);
/* Points factored so far by each route: [0] L D L^T, [1] L U. */
void ms_mumps_counts(const ms_mumps *m, long *sym, long *unsym);

#endif
