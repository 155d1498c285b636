/* .optimize and .constraint: a design optimised by NLopt.
 *   .optimize sqp max spl400 vb=3u,1u,6u rp=1.785m,1m,3m [xtol=1e-6] [ftol=] [maxeval=200] [maxtime=] [seed=1] [step=1e-4]
 *   .constraint {vb + pi*rp^2*lp} <= 5u       (also >=, and == with tol=)
 * Each variable is a top-level parameter NAME=START,LO,HI; the objective
 * is a measure or an expression of measures and parameters (in braces),
 * constraints likewise. Methods: sqp (SLSQP, central finite differences of
 * relative step `step`, 1e-5), cobyla, bobyqa, neldermead; global direct, crs,
 * isres, mlsl (multistart of SLSQP). Every evaluation is a variant of the
 * design; the finite-difference points of one gradient run in parallel. */
#ifndef MS_OPTIMIZE_H
#define MS_OPTIMIZE_H
#include <stdio.h>
#include "../core/common.h"
#include "../core/design.h"
#include "step.h"

int ms_optimize_given(const ms_design *dsn);
/* Runs the optimisation from the deck's start values (base: the command
 * line's overrides; ref: the reference design's measures for ref()),
 * writing one history row per evaluation to hist (may be NULL). Returns 0
 * with the start and the optimum as two variants in out (columns: design 0
 * or 1, then the variables), or -1 after reporting. On an MPI rank other
 * than 0 it solves rank 0's batches of evaluations until the search ends
 * and returns 1 (out untouched). */
int ms_optimize_run(const ms_design *dsn, const ms_override *base, int nbase, const double *ref, FILE *hist,
                    ms_variants *out, ms_common *cm);

#endif
