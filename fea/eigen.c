#include "eigen.h"
#include "../util/lapack.h"
#include "../util/numlib.h"
#include "../util/xalloc.h"
#include <arpack/arpack.h>
#include <dmumps_c.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* The count runs in a child process, as the direct method's solvers do
 * (fea/harmonic.c): MUMPS 5.5 is not reentrant, and an allocation it fails
 * writes through a null pointer. The child sends the count down a pipe;
 * the parent is free meanwhile (fea_count_start, then fea_count_finish). */
int fea_count_start(fea_system *s, double lambda, fea_count *c)
{
    c->pid = -1;
    c->fd = -1;
    int fd[2];
    if (pipe(fd)) return -2;
    fflush(NULL);   /* nothing buffered is written twice */
    pid_t pid = fork();
    if (pid < 0) { close(fd[0]); close(fd[1]); ms_oom(); }
    if (pid == 0) {
        ms_guard_leave();
        close(fd[0]);
        /* K - lambda M here too, off the parent's time */
        cholmod_sparse *A = fea_k_plus_m(s, -lambda);   /* upper triangle, as K and M */
        int count = -1;
        if (!A || A->stype <= 0) {
            ssize_t w = write(fd[1], &count, sizeof count);
            _exit(w == (ssize_t)sizeof count ? 0 : 1);
        }
        int n = (int)A->ncol;
        const int *Ap = A->p, *Ai = A->i;
        MUMPS_INT *irn = ms_xmalloc(sizeof *irn * (size_t)Ap[n]), *jcn = ms_xmalloc(sizeof *jcn * (size_t)Ap[n]);
        for (int j = 0; j < n; j++)
            for (int k = Ap[j]; k < Ap[j + 1]; k++) irn[k] = Ai[k] + 1, jcn[k] = j + 1;
        DMUMPS_STRUC_C id;
        memset(&id, 0, sizeof id);
        id.sym = 2;      /* symmetric indefinite: LDL' with 1x1 and 2x2 pivots, its inertia in INFOG(12) */
        id.par = 1;
        id.comm_fortran = -987654;
        id.job = -1;
        dmumps_c(&id);
        id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;   /* ICNTL(1-3): no printing */
        id.icntl[3] = 0;
        id.icntl[6] = 4;    /* ICNTL(7): PORD, deterministic (as the direct method) */
        id.icntl[23] = 0;   /* ICNTL(24): no null-pivot detection: a zero pivot is reported, not counted */
        id.n = n;
        id.nnz = Ap[n];
        id.irn = irn;
        id.jcn = jcn;
        id.a = A->x;
        if (id.infog[0] >= 0) {
            id.job = 4;     /* analysis and factorization */
            dmumps_c(&id);
            for (int tries = 0; (id.infog[0] == -8 || id.infog[0] == -9) && tries < 4; tries++) {
                id.icntl[13] = id.icntl[13] * 2 + 20;   /* ICNTL(14): the workspace margin */
                dmumps_c(&id);
            }
            /* INFOG(1) = 0: factored; a warning (> 0) may mean a pivot near zero: no count then;
             * an error: -3 for memory (-5, -7: the analysis's workspace; -13), -2 for the rest */
            if (id.infog[0] == 0) count = id.infog[11];
            else if (id.infog[0] < 0) count = id.infog[0] == -5 || id.infog[0] == -7 || id.infog[0] == -13 ? -3 : -2;
        } else count = id.infog[0] == -13 ? -3 : -2;
        ssize_t w = write(fd[1], &count, sizeof count);
        _exit(w == (ssize_t)sizeof count ? 0 : 1);   /* the factor goes with the process */
    }
    close(fd[1]);
    c->pid = pid;
    c->fd = fd[0];
    return 0;
}

int fea_count_finish(fea_count *c)
{
    if (c->pid < 0) return -2;
    int count = -2;
    ssize_t r;
    while ((r = read(c->fd, &count, sizeof count)) < 0 && errno == EINTR) {}
    if (r != (ssize_t)sizeof count) count = -2;
    int ws = 0;
    pid_t got;
    while ((got = waitpid(c->pid, &ws, 0)) < 0 && errno == EINTR) {}
    if (got == c->pid && WIFEXITED(ws) && WEXITSTATUS(ws) == 3) count = -3;   /* its out of memory (util/xalloc.h) */
    else if (got != c->pid || !WIFEXITED(ws) || WEXITSTATUS(ws)) count = -2;   /* MUMPS ends by a signal when memory fails */
    close(c->fd);
    c->pid = -1;
    c->fd = -1;
    if (count == -3) ms_oom();
    return count;
}

int fea_count_below(fea_system *s, double lambda)
{
    fea_count c;
    int r = fea_count_start(s, lambda, &c);
    return r ? r : fea_count_finish(&c);
}

void fea_mode_sign(double *ph, int n)
{
    int im = 0;
    for (int k = 1; k < n; k++) if (fabs(ph[k]) > fabs(ph[im]) + 1e-12 * fabs(ph[im])) im = k;
    if (ph[im] < 0) for (int k = 0; k < n; k++) ph[k] = -ph[k];
}

void fea_modes_free(fea_modes *m)
{
    ms_free(m->lambda);
    ms_free(m->phi);
    memset(m, 0, sizeof *m);
}

/* y = M x with M stored in full (both triangles): column j of a symmetric
 * matrix is its row j, so each y_j is one dot product (no scatter). Serial:
 * at these sizes threads cost more than they save. */
static void full_mv(const cholmod_sparse *A, const double *x, double *y)
{
    const int *Ap = A->p, *Ai = A->i;
    const double *Ax = A->x;
    int n = (int)A->ncol;
    for (int j = 0; j < n; j++) {
        double sum = 0;
        for (int k = Ap[j]; k < Ap[j + 1]; k++) sum += Ax[k] * x[Ai[k]];
        y[j] = sum;
    }
}

/* The factor of K - sigma M (kept in s for the next solve with the same
 * sigma and for the modal residual). 0, or -1 (message in err). */
int fea_shift_factor(fea_system *s, double sigma, char *err, size_t errlen)
{
    cholmod_common *cm = s->cm;
    if (s->Ls && s->sigma == sigma) return 0;
    cholmod_free_factor(&s->Ls, cm);
    cholmod_sparse *A = fea_k_plus_m(s, -sigma);
    s->Ls = cholmod_analyze(A, cm);
    cholmod_factorize(A, s->Ls, cm);
    cholmod_free_sparse(&A, cm);
    s->sigma = sigma;
    if (cm->status != CHOLMOD_OK || s->Ls->minor < (size_t)s->n) {
        snprintf(err, errlen, "K - sigma M is not positive definite (shift %g): the structure may be unstable", sigma);
        cholmod_free_factor(&s->Ls, cm);
        return -1;
    }
    return 0;
}


/* A symmetric stype-1 sparse matrix into a dense column-major n x n (both triangles). */
static void dense_of(const cholmod_sparse *A, double *D, int n)
{
    const int *Ap = A->p, *Ai = A->i;
    const double *Ax = A->x;
    memset(D, 0, sizeof(double) * (size_t)n * (size_t)n);
    for (int j = 0; j < n; j++)
        for (int k = Ap[j]; k < Ap[j + 1]; k++) {
            D[(size_t)j * n + Ai[k]] = Ax[k];
            D[(size_t)Ai[k] * n + j] = Ax[k];
        }
}

/* Every mode of a small model, densely: M phi = mu (K - sigma M) phi with
 * K - sigma M positive definite (LAPACK dsygvd), mu = 1/(lambda - sigma);
 * the massless directions (the drilling freedoms) have mu = 0 and no mode.
 * The nev lowest of the finite modes, mass-normalised. */
static int eigen_dense(fea_system *s, int nev, double sigma, fea_modes *out, char *err, size_t errlen)
{
    if (fea_shift_factor(s, sigma, err, errlen)) return -1;   /* the modal residual solves with it */
    int n = s->n, info = 0, itype = 1, lwork = -1, liwork = -1, iw = 0;
    double *A = ms_xmalloc(sizeof(double) * (size_t)n * (size_t)n), *B = ms_xmalloc(sizeof(double) * (size_t)n * (size_t)n);
    double *mu = ms_xmalloc(sizeof(double) * (size_t)n), wq = 0;
    dense_of(s->M, A, n);
    dense_of(s->K, B, n);
    for (size_t k = 0; k < (size_t)n * (size_t)n; k++) B[k] -= sigma * A[k];
    MS_LAPACK(dsygvd_(&itype, "V", "U", &n, A, &n, B, &n, mu, &wq, &lwork, &iw, &liwork, &info, 1, 1));
    lwork = (int)wq;
    liwork = iw;
    double *work = ms_xmalloc(sizeof(double) * (size_t)(lwork > 1 ? lwork : 1));
    int *iwork = ms_xmalloc(sizeof(int) * (size_t)(liwork > 1 ? liwork : 1));
    MS_LAPACK(dsygvd_(&itype, "V", "U", &n, A, &n, B, &n, mu, work, &lwork, iwork, &liwork, &info, 1, 1));
    ms_free(work);
    ms_free(iwork);
    ms_free(B);
    if (info) {
        snprintf(err, errlen, "the dense eigensolver (LAPACK dsygvd) failed (info %d)%s", info,
                 info > n ? ": K - sigma M is not positive definite (the structure may be unstable)" : "");
        ms_free(A); ms_free(mu);
        return -1;
    }
    /* mu ascending: the largest mu are the lowest modes; those with mass only */
    double top = n ? mu[n - 1] : 0;
    int finite = 0;
    for (int k = n - 1; k >= 0 && mu[k] > 1e-10 * top; k--) finite++;
    if (nev > finite) nev = finite;
    out->n = nev;
    out->ndof = n;
    out->lambda = ms_xmalloc(sizeof(double) * (size_t)(nev ? nev : 1));
    out->phi = ms_xmalloc(sizeof(double) * (size_t)(nev ? nev : 1) * (size_t)n);
    for (int i = 0; i < nev; i++) {
        int k = n - 1 - i;
        out->lambda[i] = sigma + 1 / mu[k];
        double *ph = out->phi + (size_t)i * n, sc = 1 / sqrt(mu[k]);   /* phi^T M phi = mu phi^T B phi = mu */
        for (int q = 0; q < n; q++) ph[q] = A[(size_t)k * n + q] * sc;
        fea_mode_sign(ph, n);
    }
    ms_free(A);
    ms_free(mu);
    return 0;
}

static int eigen_run(fea_system *s, int nev, double sigma, fea_modes *out, char *err, size_t errlen)
{
    cholmod_common *cm = s->cm;
    int n = s->n;
    memset(out, 0, sizeof *out);
    if (n < 1 || nev < 1) { snprintf(err, errlen, "too few free degrees of freedom (%d)", n); return -1; }
    /* ARPACK needs its Krylov space (2 nev + 20 vectors) well inside the
     * model; a small model, or one asked for most of its modes, is solved
     * whole (a dense problem of n <= 2500 takes seconds at most) */
    if (2 * nev + 20 > n / 2 && n <= 2500) return eigen_dense(s, nev, sigma, out, err, errlen);
    if (nev > n - 1) nev = n - 1;
    if (fea_shift_factor(s, sigma, err, errlen)) return -1;
    /* the block solver unless the model asks for ARPACK's; ARPACK's where
     * the block solver has no room or does not converge in it */
    if (!s->lanczos && !fea_eigen_block(s, nev, sigma, out)) return 0;
    cholmod_factor *L = s->Ls;
    int ncv = 2 * nev + 20;
    if (ncv > n) ncv = n;
    int lworkl = ncv * (ncv + 8);
    double *resid = ms_xcalloc((size_t)n, sizeof(double)), *v = ms_xcalloc((size_t)n * ncv, sizeof(double));
    double *workd = ms_xcalloc(3 * (size_t)n, sizeof(double)), *workl = ms_xcalloc((size_t)lworkl, sizeof(double));
    double *tmp = ms_xcalloc((size_t)n, sizeof(double));
    /* a deterministic start vector, so results repeat run to run */
    for (int i = 0; i < n; i++) resid[i] = 1.0 + 0.1 * sin(1.0 + i);
    a_int iparam[11] = {0}, ipntr[14] = {0}, ido = 0, info = 1;
    iparam[0] = 1;          /* exact shifts */
    iparam[2] = 1000;       /* max iterations */
    iparam[6] = 3;          /* shift-invert */
    cholmod_dense *B = cholmod_allocate_dense((size_t)n, 1, (size_t)n, CHOLMOD_REAL, cm);
    cholmod_sparse *Mf = cholmod_copy(s->M, 0, 1, cm);
    for (;;) {
        dsaupd_c(&ido, "G", n, "LM", nev, 1e-10, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl, &info);
        double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
        if (ido == -1 || ido == 1) {
            /* y = (K - sigma M)^-1 M x; for ido = 1 M x is given at ipntr[2] */
            if (ido == -1) full_mv(Mf, x, tmp);
            else memcpy(tmp, workd + ipntr[2] - 1, sizeof(double) * (size_t)n);
            memcpy(B->x, tmp, sizeof(double) * (size_t)n);
            cholmod_dense *X = cholmod_solve(CHOLMOD_A, L, B, cm);
            memcpy(y, X->x, sizeof(double) * (size_t)n);
            cholmod_free_dense(&X, cm);
        } else if (ido == 2) {
            full_mv(Mf, x, y);
        } else break;
    }
    cholmod_free_dense(&B, cm);
    cholmod_free_sparse(&Mf, cm);
    int rc = 0;
    if (info < 0) { snprintf(err, errlen, "ARPACK dsaupd failed (info %d)", (int)info); rc = -1; }
    else {
        a_int *sel = ms_xcalloc((size_t)ncv, sizeof(a_int));
        double *d = ms_xcalloc((size_t)nev, sizeof(double)), *z = ms_xcalloc((size_t)n * nev, sizeof(double));
        a_int rvec = 1, nn = n, nnev = nev, nncv = ncv, nlworkl = lworkl;
        double tol = 1e-10;
        dseupd_(&rvec, "A", sel, d, z, &nn, &sigma, "G", &nn, "LM", &nnev, &tol, resid, &nncv, v, &nn, iparam, ipntr,
                workd, workl, &nlworkl, &info, 1, 1, 2);
        if (info != 0) { snprintf(err, errlen, "ARPACK dseupd failed (info %d)", (int)info); rc = -1; ms_free(d); ms_free(z); }
        else {
            int got = (int)iparam[4];
            /* ascending order; ARPACK returns them ascending already for "LM" in shift-invert, but be sure */
            int *ord = ms_xmalloc(sizeof(int) * (size_t)got);
            for (int i = 0; i < got; i++) ord[i] = i;
            for (int i = 1; i < got; i++)
                for (int j = i; j > 0 && d[ord[j]] < d[ord[j - 1]]; j--) { int t = ord[j]; ord[j] = ord[j - 1]; ord[j - 1] = t; }
            out->n = got;
            out->ndof = n;
            out->lambda = ms_xmalloc(sizeof(double) * (size_t)got);
            out->phi = ms_xmalloc(sizeof(double) * (size_t)got * n);
            for (int i = 0; i < got; i++) {
                out->lambda[i] = d[ord[i]];
                double *ph = out->phi + (size_t)i * n;
                memcpy(ph, z + (size_t)ord[i] * n, sizeof(double) * (size_t)n);
                fea_mode_sign(ph, n);
            }
            ms_free(ord); ms_free(d); ms_free(z);
        }
        ms_free(sel);
    }
    ms_free(resid); ms_free(v); ms_free(workd); ms_free(workl); ms_free(tmp);
    return rc;
}

int fea_eigen(fea_system *s, int nev, double sigma, fea_modes *out, char *err, size_t errlen)
{
    int r = eigen_run(s, nev, sigma, out, err, errlen);
    s->lambda_min = !r && out->n ? out->lambda[0] : 0;
    return r;
}
