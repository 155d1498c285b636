/* The population methods of pagmo (a C++ library) behind a C interface:
 * differential evolution (de, sade), CMA-ES, particle swarm (pso_gen) and
 * NSGA-II. Every generation's points go to the caller as one batch, so
 * that they are solved side by side as the variants of a .step are.
 *
 * The C++ side (pagmo.cpp) is its own shared object, msspice-pagmo.so,
 * opened (pagmo_open.c) the first time a search asks for it: pagmo's and the
 * C++ library's loading and static initialisation are half of the
 * program's start, paid by no run that does not use them. It is looked for
 * in $MSSPICE_PAGMO (a path) if set, else beside the program or library
 * that holds this code, in the folder above it (build/api's library), and
 * in lib/msspice/ (the installed layout: bin/../lib/msspice, lib/msspice). */
#ifndef MS_PAGMO_H
#define MS_PAGMO_H
#ifdef __cplusplus
extern "C" {
#endif

enum { MS_PG_DE = 1, MS_PG_SADE, MS_PG_CMAES, MS_PG_PSO, MS_PG_NSGA2 };

/* Evaluates the n points x (n * nv, row-major) into f (n * nobj, each
 * objective to be minimised). Nonzero: stop the search (the caller has
 * reported why). */
typedef int (*ms_pg_batch)(void *ctx, int n, const double *x, double *f);

/* Runs gen generations of a population of pop points within [lo, hi],
 * drawn from seed; x0 (may be NULL) is one of the first population.
 * The last population's points go to last (pop * nv; may be NULL).
 * Returns 0, -1 when the batch stopped it, -2 with a message in err
 * (size errlen) when pagmo refused (its own checks of pop, bounds) or
 * msspice-pagmo.so could not be opened, or -3 when pagmo ran out of memory. */
int ms_pagmo_run(int method, int nv, const double *lo, const double *hi, const double *x0, int nobj, int pop, int gen,
                 unsigned seed, ms_pg_batch batch, void *ctx, double *last, char *err, int errlen);

/* The non-domination rank (1: the front) of each of the n points whose
 * objectives (minimised) are f (n * nobj), by pagmo's fast non-dominated
 * sorting. Returns 0, -1 on failure. */
int ms_pagmo_ranks(int n, int nobj, const double *f, int *rank);

/* The shared object's two entry points (the functions above, called
 * through pagmo_open.c once it is open). */
int ms_pagmo_so_run(int method, int nv, const double *lo, const double *hi, const double *x0, int nobj, int pop,
                    int gen, unsigned seed, ms_pg_batch batch, void *ctx, double *last, char *err, int errlen);
int ms_pagmo_so_ranks(int n, int nobj, const double *f, int *rank);

#ifdef __cplusplus
}
#endif
#endif
