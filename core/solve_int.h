/* The AC solve's working parts, shared by the point-by-point KLU loop
 * (core/solve.c) and the solvers beside it (core/mor.c): a thread's
 * scratch, the load, factorization, solve and backward error of one
 * point, and the recording of a solved point into the result. */
#ifndef MS_SOLVE_INT_H
#define MS_SOLVE_INT_H
#include "solve.h"
#include "common.h"
#include "dense.h"

#define RESID_TOL 1e-10          /* backward error that triggers re-pivoting, and above which a point is flagged */

struct ms_mor;

struct ms_ac_work {
    klu_common kc;
    struct ms_mumps *mm;         /* the MUMPS factors if the topology's points go there, else NULL */
    ms_stamp st;
    ms_stamp st2;                /* the second point of a pair (dense, two points at a time) */
    ms_stamp dst, tmp;           /* dA/domega, db/domega: for group delays and the reduced basis; tmp:
                                  * el_dload_closed's (both through ms_ac_dstamp) */
    double complex *dx, *scratch;
    double complex *x, *r;
    double *den;
    double complex *x2, *r2;     /* the pair's second point: its solution and residual */
    double *den2;
    int timing;
    int dense;                   /* a small system: refactorizations dense (core/dense.h) */
    int pt_dense;                /* the point's factors are the dense ones (not KLU's) */
    int pair;                    /* dense points two at a time where one order serves both (core/dense.h) */
    int keep_order;              /* a fresh factorization's order kept when it is the one the work holds */
    ms_dense dn;
    ms_stats st_;                /* this work's share of the statistics */
    struct ms_mor *mor;          /* the reduced basis (core/mor.c), made when first used */
};

/* Loads every element at omega (point k) into st; -1, or at 0 Hz the first
 * element whose values there are not finite. */
int ms_ac_load(const ms_values *v, ms_stamp *st, double omega, int k);
/* The elements' frequency derivatives dA/domega, db/domega into d; -1 and
 * the element in *which if one gives none. */
int ms_ac_dload(const ms_values *v, ms_stamp *d, double omega, int k, int *which);
/* w's stamp of the derivatives, allocated when first wanted (a sweep of
 * values alone never touches it). */
ms_stamp *ms_ac_dstamp(ms_ac_work *w);
/* max_i |(Ax - b)_i| / (|A||x| + |b|)_i (complex values as pairs of
 * doubles); *row: the row of the largest. r and den: scratch of n. */
double ms_ac_berr(const ms_pattern *p, const double *A, const double *x, const double *b, double *r, double *den,
                  int *row);
/* Full KLU factorization with pivoting; NULL if singular. */
klu_numeric *ms_ac_factor(const ms_pattern *p, double *Ax, klu_symbolic *sym, klu_common *kc);
/* x = A^-1 x; 0 if KLU refused. */
int ms_ac_ksolve(const ms_topo *t, klu_numeric *num, double complex *x, klu_common *kc);
/* Point k solved into w->x with backward error berr (row: its row):
 * records it in r, with num's rcond (NULL: no factorization at the point),
 * its group delays and its output columns. */
void ms_ac_emit(const ms_topo *t, const ms_values *v, int k, ms_ac_work *w, klu_numeric *num, double berr, int row,
                ms_result *r);

#endif
