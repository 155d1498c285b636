/* The numerical libraries that only the FEA, the BEM and the reduced basis
 * call: LAPACK and BLAS (OpenBLAS, and with it gfortran), ARPACK, MUMPS and
 * CHOLMOD. Their loading and relocation were most of the start of every run,
 * so the command does not link them: it opens msspice-numeric.so, the
 * object linked with them, on the first call that needs one of them
 * (app/numlib_open.c). The library (libmsspice) and the programs built on
 * it link them and fill the table directly (util/numlib_fill.c). Code calls
 * them by their own names: below, each name stands for its entry in the
 * table, which ms_numlib() fills on its first use. */
#ifndef MS_NUMLIB_H
#define MS_NUMLIB_H
#include <arpack/arpack.h>
#include <cholmod.h>
#include <complex.h>
#include <dmumps_c.h>
#include <stddef.h>
#include <zmumps_c.h>

/* Fortran LAPACK and BLAS, the hidden string lengths last */
void zgetrf_(const int *m, const int *n, double complex *a, const int *lda, int *ipiv, int *info);
void zgetrs_(const char *trans, const int *n, const int *nrhs, const double complex *a, const int *lda,
             const int *ipiv, double complex *b, const int *ldb, int *info, size_t trans_len);
void zgels_(const char *trans, const int *m, const int *n, const int *nrhs, double complex *a, const int *lda,
            double complex *b, const int *ldb, double complex *work, const int *lwork, int *info, size_t trans_len);
double zlange_(const char *norm, const int *m, const int *n, const double complex *a, const int *lda, double *work,
               size_t norm_len);
void zgecon_(const char *norm, const int *n, const double complex *a, const int *lda, const double *anorm, double *rcond,
             double complex *work, double *rwork, int *info, size_t norm_len);
void zgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double complex *alpha,
            const double complex *a, const int *lda, const double complex *b, const int *ldb, const double complex *beta,
            double complex *c, const int *ldc, size_t la, size_t lb);
void zgesv_(const int *n, const int *nrhs, double complex *a, const int *lda, int *ipiv, double complex *b,
            const int *ldb, int *info);
void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha,
            const double *a, const int *lda, const double *b, const int *ldb, const double *beta, double *c,
            const int *ldc, size_t lta, size_t ltb);
void dtrsm_(const char *side, const char *uplo, const char *ta, const char *diag, const int *m, const int *n,
            const double *alpha, const double *a, const int *lda, double *b, const int *ldb, size_t l1, size_t l2,
            size_t l3, size_t l4);
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info, size_t lu);
void dsyevd_(const char *jobz, const char *uplo, const int *n, double *a, const int *lda, double *w, double *work,
             const int *lwork, int *iwork, const int *liwork, int *info, size_t lj, size_t lu);
/* the generalized symmetric-definite eigensolver (divide and conquer) */
void dsygvd_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a, const int *lda, double *b,
             const int *ldb, double *w, double *work, const int *lwork, int *iwork, const int *liwork, int *info,
             size_t ljobz, size_t luplo);
/* ARPACK's Fortran dseupd (Fortran LOGICAL as a_int): the C binding dseupd_c
 * allocates a copy of select without checking it, so a failed allocation
 * crashed there. */
void dseupd_(const a_int *rvec, const char *howmny, a_int *select, double *d, double *z, const a_int *ldz,
             const double *sigma, const char *bmat, const a_int *n, const char *which, const a_int *nev,
             const double *tol, double *resid, const a_int *ncv, double *v, const a_int *ldv, a_int *iparam,
             a_int *ipntr, double *workd, double *workl, const a_int *lworkl, a_int *info, size_t lhowmny,
             size_t lbmat, size_t lwhich);

#define MS_NUMLIB_NAMES(X)                                                                                    \
    X(zgetrf_) X(zgetrs_) X(zgels_) X(zlange_) X(zgecon_) X(zgemm_) X(zgesv_) X(dgemm_) X(dtrsm_) X(dpotrf_)  \
    X(dsyevd_) X(dsygvd_) X(dseupd_) X(dsaupd_c) X(zmumps_c) X(dmumps_c) X(cholmod_start) X(cholmod_finish)   \
    X(cholmod_add) X(cholmod_copy) X(cholmod_allocate_dense) X(cholmod_free_dense) X(cholmod_free_sparse)     \
    X(cholmod_analyze) X(cholmod_factorize) X(cholmod_free_factor) X(cholmod_solve) X(cholmod_solve2)         \
    X(cholmod_sdmult) X(cholmod_allocate_sparse)

typedef struct ms_numlib {
#define MS_NUMLIB_MEMBER(f) __typeof__(f) *f;
    MS_NUMLIB_NAMES(MS_NUMLIB_MEMBER)
#undef MS_NUMLIB_MEMBER
} ms_numlib_t;

/* The table, filled on the first call (thread-safe). A command whose
 * msspice-numeric.so cannot be opened ends here: "msspice: error: ..." (why:
 * where it was looked for, or the loader's message) and exit status 2. */
const ms_numlib_t *ms_numlib(void);
/* Fills t (size: sizeof *t, the caller's idea of it): 0, or -1 with why. */
int ms_numlib_fill(ms_numlib_t *t, size_t size, char *why, size_t whylen);

#ifndef MS_NUMLIB_DIRECT
#define zgetrf_ (*ms_numlib()->zgetrf_)
#define zgetrs_ (*ms_numlib()->zgetrs_)
#define zgels_ (*ms_numlib()->zgels_)
#define zlange_ (*ms_numlib()->zlange_)
#define zgecon_ (*ms_numlib()->zgecon_)
#define zgemm_ (*ms_numlib()->zgemm_)
#define zgesv_ (*ms_numlib()->zgesv_)
#define dgemm_ (*ms_numlib()->dgemm_)
#define dtrsm_ (*ms_numlib()->dtrsm_)
#define dpotrf_ (*ms_numlib()->dpotrf_)
#define dsyevd_ (*ms_numlib()->dsyevd_)
#define dsygvd_ (*ms_numlib()->dsygvd_)
#define dseupd_ (*ms_numlib()->dseupd_)
#define dsaupd_c (*ms_numlib()->dsaupd_c)
#define zmumps_c (*ms_numlib()->zmumps_c)
#define dmumps_c (*ms_numlib()->dmumps_c)
#define cholmod_start (*ms_numlib()->cholmod_start)
#define cholmod_finish (*ms_numlib()->cholmod_finish)
#define cholmod_add (*ms_numlib()->cholmod_add)
#define cholmod_copy (*ms_numlib()->cholmod_copy)
#define cholmod_allocate_dense (*ms_numlib()->cholmod_allocate_dense)
#define cholmod_free_dense (*ms_numlib()->cholmod_free_dense)
#define cholmod_free_sparse (*ms_numlib()->cholmod_free_sparse)
#define cholmod_analyze (*ms_numlib()->cholmod_analyze)
#define cholmod_factorize (*ms_numlib()->cholmod_factorize)
#define cholmod_free_factor (*ms_numlib()->cholmod_free_factor)
#define cholmod_solve (*ms_numlib()->cholmod_solve)
#define cholmod_solve2 (*ms_numlib()->cholmod_solve2)
#define cholmod_sdmult (*ms_numlib()->cholmod_sdmult)
#define cholmod_allocate_sparse (*ms_numlib()->cholmod_allocate_sparse)
#endif
#endif
