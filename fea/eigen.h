/* Modal analysis: ARPACK's symmetric driver in shift-invert mode on a
 * CHOLMOD factorization of K - sigma M. A negative sigma keeps K - sigma M
 * positive definite for free or partly free structures (rigid-body modes
 * come out at ~0 Hz). */
#ifndef FEA_EIGEN_H
#define FEA_EIGEN_H
#include "assemble.h"

typedef struct fea_modes {
    int n, ndof;
    double *lambda;          /* omega^2, ascending */
    double *phi;             /* ndof x n, mass-normalised, column k at phi + k ndof */
} fea_modes;

/* The nev lowest modes. Returns 0, or -1 (message in err). */
/* The factor of K - sigma M is kept in s (s->Ls) and reused by the next call
 * with the same sigma and by the modal residual. */
int fea_eigen(fea_system *s, int nev, double sigma, fea_modes *out, char *err, size_t errlen);
/* Up to this many free DOF, a modal basis takes all the modes densely
 * (LAPACK) and keeps those it needs: a fraction of a second. */
#define FEA_DENSE_ALL 600
void fea_modes_free(fea_modes *m);
/* The nev lowest modes by block Lanczos (fea/krylov.c) on the factor of
 * K - sigma M in s->Ls: 0, or 1 when it has no room in the model or does
 * not converge (out left empty), and fea_eigen then takes ARPACK's. */
int fea_eigen_block(fea_system *s, int nev, double sigma, fea_modes *out);
/* A mode's sign convention: its largest component positive (deterministic output). */
void fea_mode_sign(double *ph, int n);
/* The number of eigenvalues of K x = lambda M x below lambda (Sylvester's
 * inertia: the negative pivots of MUMPS's multifrontal LDL' of K - lambda M,
 * 1x1 and 2x2 pivots, INFOG(12)); -1 if the factorization warns (a pivot
 * near zero: lambda is an eigenvalue, to rounding), and the caller then
 * sizes the basis from the modes found; -2 if it fails (ends the run's
 * process as out of memory where that was the cause). */
int fea_count_below(fea_system *s, double lambda);
/* The same count in two halves, so that other work runs while the child
 * process forms and factors K - lambda M: start returns 0 (the count under
 * way) or -2 (no pipe); finish waits for it and returns what
 * fea_count_below would. Every successful start is finished. */
typedef struct fea_count { int pid, fd; } fea_count;
int fea_count_start(fea_system *s, double lambda, fea_count *c);
int fea_count_finish(fea_count *c);
/* The factor of K - sigma M into s->Ls, unless it is there for this sigma
 * (fea_eigen's first step, callable ahead of it): 0, or -1 (message in err). */
int fea_shift_factor(fea_system *s, double sigma, char *err, size_t errlen);

#endif
