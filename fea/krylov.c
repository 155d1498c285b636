/* Block Lanczos in shift-invert mode: the lowest modes of K x = lambda M x
 * from a Krylov space of OP = (K - sigma M)^-1 M built b vectors at a time.
 *
 * The space is the one ARPACK's Lanczos builds one vector at a time, and
 * its test is ARPACK's: a Ritz pair (theta, x) of OP is accepted when its
 * residual ||OP x - theta x||_M, which the recurrence gives for free, is at
 * most tol |theta|. What changes is how the work is done: each step solves
 * with the factor of K - sigma M for b right-hand sides at once (CHOLMOD's
 * supernodal solve then runs on BLAS-3 kernels), multiplies M into b
 * columns, and orthogonalizes them against the whole basis in the M inner
 * product with matrix products (classical Gram-Schmidt twice, then a
 * Cholesky QR twice within the block). No restart: the space grows until
 * the nev modes have converged, and the Ritz vectors are one matrix
 * product with the eigenvectors of the small projected matrix.
 *
 * The projected matrix H = V^T M OP V is block tridiagonal in exact
 * arithmetic; the orthogonalization's coefficients are its upper part and
 * the Cholesky factors its subdiagonal blocks. H is symmetric in theory
 * (OP is self-adjoint in the M inner product): its symmetric part is
 * taken. */
#include "eigen.h"
#include "../util/lapack.h"
#include "../util/numlib.h"
#include "../util/share.h"
#include "../util/xalloc.h"
#include <math.h>
#include <stdint.h>
#include <string.h>
#include <sys/mman.h>


#define KRYLOV_BLOCK 4        /* columns per step: BLAS-3 solves, in a space not much larger than one vector's */
#define KRYLOV_TOL 1e-10      /* ARPACK's, as fea/eigen.c asks of it */
#define KRYLOV_MEM (1u << 30) /* the basis and its M products, bytes: ARPACK's single-vector Lanczos beyond */

typedef struct kry {
    int n, b, kmax, serial;
    ms_share *share;          /* the helper thread of the Gram-Schmidt passes, or NULL */
    const cholmod_sparse *M;
    cholmod_factor *L;
    cholmod_common *cm;
    double *V, *MV;           /* n x (kmax + b): the M-orthonormal basis and M times it, and the next block */
    double *H;                /* kmax x kmax, column-major: V^T M OP V */
    cholmod_dense *X, *Yw, *Ew;   /* the solve's result and workspace, kept from one block to the next */
} kry;

/* The basis's storage, in huge pages where the kernel gives them on asking
 * (transparent huge pages in madvise mode): the basis is written once, a
 * column at a time, and a fault per 4 KiB page cost more than the copies. */
static double *basis_alloc(size_t count)
{
    size_t bytes = sizeof(double) * count, huge = (size_t)2 << 20;
    double *p = ms_xmalloc(bytes);
#ifdef MADV_HUGEPAGE
    uintptr_t a = ((uintptr_t)p + huge - 1) & ~(uintptr_t)(huge - 1), e = ((uintptr_t)p + bytes) & ~(uintptr_t)(huge - 1);
    if (e > a) madvise((void *)a, e - a, MADV_HUGEPAGE);   /* advice only: without it, plain pages */
#endif
    return p;
}

static cholmod_dense dense_view(double *x, int n, int ncol)
{
    cholmod_dense d;
    memset(&d, 0, sizeof d);
    d.nrow = (size_t)n;
    d.ncol = (size_t)ncol;
    d.nzmax = (size_t)n * (size_t)ncol;
    d.d = (size_t)n;
    d.x = x;
    d.xtype = CHOLMOD_REAL;
    d.dtype = CHOLMOD_DOUBLE;
    return d;
}

/* Y = M X, X and Y n x b (M symmetric, one triangle stored). */
static void mass_times(kry *k, double *X, double *Y, int b)
{
    double one[2] = {1, 0}, zero[2] = {0, 0};
    cholmod_dense x = dense_view(X, k->n, b), y = dense_view(Y, k->n, b);
    cholmod_sdmult((cholmod_sparse *)k->M, 0, one, zero, &x, &y, k->cm);
}

/* W = (K - sigma M)^-1 B for b right-hand sides at once. 0, or -1. (On
 * this thread alone: the serial OpenBLAS under CHOLMOD's supernodal solve
 * is not safe to enter from two threads at once.) */
static int shifted_solve(kry *k, double *B, double *W, int b)
{
    cholmod_dense rhs = dense_view(B, k->n, b);
    if (!cholmod_solve2(CHOLMOD_A, k->L, &rhs, NULL, &k->X, NULL, &k->Yw, &k->Ew, k->cm)) return -1;
    memcpy(W, k->X->x, sizeof(double) * (size_t)k->n * (size_t)b);
    return 0;
}

/* One pass of classical Gram-Schmidt, shared with the helper thread (if
 * any) in chunks that each write outputs of their own: the same sums in
 * the same order whoever runs them. */
typedef struct gs_job {
    const double *A;   /* n x cnt: the basis's columns (or their M products) */
    double *W, *dc;    /* n x b; cnt x b */
    int n, cnt, b;
} gs_job;

/* The loops below built for the processor's vector width as well (GCC's
 * function multiversioning, chosen once at load): on one machine the same
 * code runs every time, so the same bytes. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define GS_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GS_CLONES
#endif
#ifdef __clang__
/* clang (the fuzz build) may leave a simd loop scalar (its sums then in
 * another order, in that build alone): not an error */
#pragma clang diagnostic ignored "-Wpass-failed"
#endif

#define GS_COLS 8     /* basis columns per chunk of the coefficients: about 0.5 MB read */
#define GS_ROWS 512   /* rows per chunk of the update: W's share stays in the first-level cache */

/* dc = A^T W for columns [GS_COLS c, ...) of A: each coefficient one dot
 * product over all n rows in row order (the basis read once, W in cache). */
GS_CLONES static void gs_dots(void *ctx, int chunk)
{
    const gs_job *j = ctx;
    int n = j->n, cnt = j->cnt, b = j->b, i1 = (chunk + 1) * GS_COLS < cnt ? (chunk + 1) * GS_COLS : cnt;
    const double *W = j->W;
    int i = chunk * GS_COLS;
    /* two basis columns a pass over W (each coefficient its own sum, as one at a time) */
    for (; i + 2 <= i1 && b == 4; i += 2) {
        const double *a = j->A + (size_t)i * n, *e = a + n;
        const double *w0 = W, *w1 = w0 + n, *w2 = w1 + n, *w3 = w2 + n;
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0, t0 = 0, t1 = 0, t2 = 0, t3 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3, t0, t1, t2, t3)
        for (int r = 0; r < n; r++) {
            double x = a[r], y = e[r], v0 = w0[r], v1 = w1[r], v2 = w2[r], v3 = w3[r];
            s0 += x * v0; s1 += x * v1; s2 += x * v2; s3 += x * v3;
            t0 += y * v0; t1 += y * v1; t2 += y * v2; t3 += y * v3;
        }
        j->dc[i] = s0; j->dc[(size_t)cnt + i] = s1; j->dc[2 * (size_t)cnt + i] = s2; j->dc[3 * (size_t)cnt + i] = s3;
        j->dc[i + 1] = t0; j->dc[(size_t)cnt + i + 1] = t1; j->dc[2 * (size_t)cnt + i + 1] = t2;
        j->dc[3 * (size_t)cnt + i + 1] = t3;
    }
    for (; i < i1; i++) {
        const double *a = j->A + (size_t)i * n;
        int c = 0;
        for (; c + 4 <= b; c += 4) {
            const double *w0 = W + (size_t)c * n, *w1 = w0 + n, *w2 = w1 + n, *w3 = w2 + n;
            double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
            for (int r = 0; r < n; r++) {
                double x = a[r];
                s0 += x * w0[r];
                s1 += x * w1[r];
                s2 += x * w2[r];
                s3 += x * w3[r];
            }
            j->dc[(size_t)c * cnt + i] = s0;
            j->dc[(size_t)(c + 1) * cnt + i] = s1;
            j->dc[(size_t)(c + 2) * cnt + i] = s2;
            j->dc[(size_t)(c + 3) * cnt + i] = s3;
        }
        for (; c < b; c++) {
            const double *w = W + (size_t)c * n;
            double s0 = 0;
#pragma omp simd reduction(+ : s0)
            for (int r = 0; r < n; r++) s0 += a[r] * w[r];
            j->dc[(size_t)c * cnt + i] = s0;
        }
    }
}

/* W -= A dc on rows [GS_ROWS c, ...): the basis columns taken in order,
 * each stretch of a column read once for all of W's columns. */
GS_CLONES static void gs_update(void *ctx, int chunk)
{
    const gs_job *j = ctx;
    int n = j->n, cnt = j->cnt, b = j->b, r0 = chunk * GS_ROWS, r1 = r0 + GS_ROWS < n ? r0 + GS_ROWS : n;
    int c = 0;
    for (; c + 4 <= b; c += 4) {
        double *w0 = j->W + (size_t)c * n, *w1 = w0 + n, *w2 = w1 + n, *w3 = w2 + n;
        const double *d0 = j->dc + (size_t)c * cnt, *d1 = d0 + cnt, *d2 = d1 + cnt, *d3 = d2 + cnt;
        int i = 0;
        /* four basis columns a pass, each entry of W in a register through
         * them: the same subtractions in the same order, less traffic */
        for (; i + 4 <= cnt; i += 4) {
            const double *a0 = j->A + (size_t)i * n, *a1 = a0 + n, *a2 = a1 + n, *a3 = a2 + n;
#pragma omp simd
            for (int r = r0; r < r1; r++) {
                double x0 = a0[r], x1 = a1[r], x2 = a2[r], x3 = a3[r], y;
                y = w0[r]; y -= x0 * d0[i]; y -= x1 * d0[i + 1]; y -= x2 * d0[i + 2]; y -= x3 * d0[i + 3]; w0[r] = y;
                y = w1[r]; y -= x0 * d1[i]; y -= x1 * d1[i + 1]; y -= x2 * d1[i + 2]; y -= x3 * d1[i + 3]; w1[r] = y;
                y = w2[r]; y -= x0 * d2[i]; y -= x1 * d2[i + 1]; y -= x2 * d2[i + 2]; y -= x3 * d2[i + 3]; w2[r] = y;
                y = w3[r]; y -= x0 * d3[i]; y -= x1 * d3[i + 1]; y -= x2 * d3[i + 2]; y -= x3 * d3[i + 3]; w3[r] = y;
            }
        }
        for (; i < cnt; i++) {
            const double *a = j->A + (size_t)i * n;
#pragma omp simd
            for (int r = r0; r < r1; r++) {
                double x = a[r];
                w0[r] -= x * d0[i];
                w1[r] -= x * d1[i];
                w2[r] -= x * d2[i];
                w3[r] -= x * d3[i];
            }
        }
    }
    for (; c < b; c++) {
        double *w = j->W + (size_t)c * n;
        const double *d = j->dc + (size_t)c * cnt;
        for (int i = 0; i < cnt; i++) {
            const double *a = j->A + (size_t)i * n;
            double di = d[i];
#pragma omp simd
            for (int r = r0; r < r1; r++) w[r] -= a[r] * di;
        }
    }
}

/* W less its M-projection on basis columns [from, m), the coefficients
 * added into C (m x b); the squared size of each column's share in took
 * (after G's first b*b + m*b entries). */
static void gram_schmidt(kry *k, int from, int m, double *W, double *C, double *G)
{
    int n = k->n, b = k->b, cnt = m - from;
    double one = 1, mone = -1, zero = 0, *dc = G + (size_t)b * b, *took = dc + (size_t)m * b;
    if (k->serial) {   /* the sums before: one thread, BLAS's order */
        MS_LAPACK(dgemm_("T", "N", &cnt, &b, &n, &one, k->MV + (size_t)from * n, &n, W, &n, &zero, dc, &cnt, 1, 1));
        MS_LAPACK(dgemm_("N", "N", &n, &b, &cnt, &mone, k->V + (size_t)from * n, &n, dc, &cnt, &one, W, &n, 1, 1));
    } else {
        gs_job j = {.A = k->MV + (size_t)from * n, .W = W, .dc = dc, .n = n, .cnt = cnt, .b = b};
        ms_share_run(k->share, gs_dots, &j, (cnt + GS_COLS - 1) / GS_COLS);
        j.A = k->V + (size_t)from * n;
        ms_share_run(k->share, gs_update, &j, (n + GS_ROWS - 1) / GS_ROWS);
    }
    for (int j = 0; j < b; j++) {
        took[j] = 0;
        for (int i = 0; i < cnt; i++) {
            double c = dc[(size_t)j * cnt + i];
            C[(size_t)j * m + from + i] += c;
            took[j] += c * c;
        }
    }
}

/* W (n x b) orthogonal in M to the m basis columns (its coefficients added
 * into C, m x b), then M-orthonormal within itself (Cholesky QR, twice): on return
 * W R = the input less V C, with R upper triangular (b x b), and MW = M W.
 * 0, or -1 when the block has lost rank (a Cholesky factor fails). */
static int orthonormalize(kry *k, int m, double *W, double *MW, double *C, double *R, double *G)
{
    int n = k->n, b = k->b, info = 0;
    double one = 1, zero = 0;
    memset(C, 0, sizeof(double) * (size_t)(m ? m : 1) * (size_t)b);
    /* the recurrence's own terms first (the last two blocks), then the whole
     * basis, which removes what rounding left along the older columns; the
     * whole basis again where that pass took most of a column (DGKS's test,
     * as ARPACK's: the M-norm left below 0.717 of the norm before) */
    int lo = m > 2 * b ? m - 2 * b : 0, again = 0;
    if (m > lo) gram_schmidt(k, lo, m, W, C, G);
    double *took = G + (size_t)b * b + (size_t)m * b;
    if (lo > 0) gram_schmidt(k, 0, m, W, C, G);
    mass_times(k, W, MW, b);
    for (int j = 0; j < b && m > 0; j++) {
        double left = 0;
        for (int i = 0; i < n; i++) left += W[(size_t)j * n + i] * MW[(size_t)j * n + i];
        if (left < 0.717 * 0.717 * (left + took[j])) again = 1;
    }
    if (again) {
        gram_schmidt(k, 0, m, W, C, G);
        mass_times(k, W, MW, b);
    }
    for (int q = 0; q < b * b; q++) R[q] = q % (b + 1) == 0;
    for (int pass = 0; pass < 2; pass++) {
        MS_LAPACK(dgemm_("T", "N", &b, &b, &n, &one, W, &n, MW, &n, &zero, G, &b, 1, 1));
        double dmax = 0;
        for (int i = 0; i < b; i++) if (G[(size_t)i * b + i] > dmax) dmax = G[(size_t)i * b + i];
        MS_LAPACK(dpotrf_("U", &b, G, &b, &info, 1));
        if (info || !(dmax > 0)) return -1;
        for (int i = 0; i < b; i++)   /* a pivot far below the largest: the block has (nearly) lost rank */
            if (!(G[(size_t)i * b + i] > 1e-8 * sqrt(dmax))) return -1;
        MS_LAPACK(dtrsm_("R", "U", "N", "N", &n, &b, &one, G, &b, W, &n, 1, 1, 1, 1));
        MS_LAPACK(dtrsm_("R", "U", "N", "N", &n, &b, &one, G, &b, MW, &n, 1, 1, 1, 1));
        /* R = G R: both upper triangular */
        for (int j = b - 1; j >= 0; j--)
            for (int i = 0; i <= j; i++) {
                double s = 0;
                for (int l = i; l <= j; l++) s += G[(size_t)l * b + i] * R[(size_t)j * b + l];
                R[(size_t)j * b + i] = s;
            }
        for (int j = 0; j < b; j++)
            for (int i = j + 1; i < b; i++) G[(size_t)j * b + i] = 0;
    }
    return 0;
}

/* A deterministic start block in [-1, 1) (splitmix64), so results repeat run to run. */
static void start_block(double *X, int n, int b)
{
    uint64_t z = 0x9e3779b97f4a7c15u;
    for (size_t q = 0; q < (size_t)n * (size_t)b; q++) {
        uint64_t x = (z += 0x9e3779b97f4a7c15u);
        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
        x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
        x ^= x >> 31;
        X[q] = (double)(x >> 11) * 0x1p-52 - 1;
    }
}

/* The eigenpairs of the symmetric part of H's leading m x m block: theta
 * ascending in th, the vectors in Y (m x m). 0, or -1. */
static int ritz(const kry *k, int m, double *Y, double *th)
{
    for (int j = 0; j < m; j++)
        for (int i = 0; i < m; i++)
            Y[(size_t)j * m + i] = 0.5 * (k->H[(size_t)j * k->kmax + i] + k->H[(size_t)i * k->kmax + j]);
    int lwork = -1, liwork = -1, iw = 0, info = 0;
    double wq = 0;
    MS_LAPACK(dsyevd_("V", "U", &m, Y, &m, th, &wq, &lwork, &iw, &liwork, &info, 1, 1));
    lwork = (int)wq;
    liwork = iw;
    double *work = ms_xmalloc(sizeof(double) * (size_t)(lwork > 1 ? lwork : 1));
    int *iwork = ms_xmalloc(sizeof(int) * (size_t)(liwork > 1 ? liwork : 1));
    MS_LAPACK(dsyevd_("V", "U", &m, Y, &m, th, work, &lwork, iwork, &liwork, &info, 1, 1));
    ms_free(work);
    ms_free(iwork);
    return info ? -1 : 0;
}

int fea_eigen_block(fea_system *s, int nev, double sigma, fea_modes *out)
{
    int n = s->n, b = KRYLOV_BLOCK;
    memset(out, 0, sizeof *out);
    /* room for twice the modes and more, as ARPACK's 2 nev + 20, then as
     * much again before giving up; well inside the model */
    int kmax = (4 * nev + 80 + b - 1) / b * b;
    if (nev < 1 || kmax > n / 2 || 2.0 * sizeof(double) * n * kmax > KRYLOV_MEM) return 1;
    kry k = {.n = n, .b = b, .kmax = kmax, .serial = s->serial, .M = s->M, .L = s->Ls, .cm = s->cm};
    if (!k.serial) k.share = ms_share_start();
    k.V = basis_alloc((size_t)n * (size_t)(kmax + b));
    k.MV = basis_alloc((size_t)n * (size_t)(kmax + b));
    k.H = ms_xcalloc((size_t)kmax * (size_t)kmax, sizeof(double));
    double *C = ms_xmalloc(sizeof(double) * (size_t)kmax * (size_t)b), *R = ms_xmalloc(sizeof(double) * (size_t)b * b);
    double *G = ms_xmalloc(sizeof(double) * ((size_t)b * b + (size_t)kmax * b + (size_t)b));
    double *Y = ms_xmalloc(sizeof(double) * (size_t)kmax * (size_t)kmax), *th = ms_xmalloc(sizeof(double) * (size_t)kmax);
    int rc = 1, m = 0;
    /* each block is made in the columns after the basis's m (W, with MW = M W
     * beside it in MV), and joins the basis where it is */
    double *W = k.V, *MW = k.MV;
    /* the first block: OP of the start vectors, which leaves out the massless directions */
    start_block(W, n, b);
    mass_times(&k, W, MW, b);
    if (shifted_solve(&k, MW, W, b) || orthonormalize(&k, 0, W, MW, C, R, G)) goto done;
    int check = 2 * nev + 20;   /* the first Ritz test where ARPACK's space would be full */
    for (;;) {
        m += b;
        W = k.V + (size_t)m * n;
        MW = k.MV + (size_t)m * n;
        /* the next block: OP of the newest one, against the whole basis */
        if (shifted_solve(&k, k.MV + (size_t)(m - b) * n, W, b) || orthonormalize(&k, m, W, MW, C, R, G)) goto done;
        for (int j = 0; j < b; j++) {
            memcpy(k.H + (size_t)(m - b + j) * kmax, C + (size_t)j * m, sizeof(double) * (size_t)m);
            if (m < kmax)
                for (int i = 0; i < b; i++) k.H[(size_t)(m - b + j) * kmax + m + i] = R[(size_t)j * b + i];
        }
        if (m < check && m + b <= kmax) continue;
        if (ritz(&k, m, Y, th)) goto done;
        /* the nev largest theta (the lowest lambda); OP x - theta x = W R y_b,
         * y_b the last b entries of y, and W is M-orthonormal */
        int ok = 1;
        for (int q = 0; q < nev && ok; q++) {
            const double *y = Y + (size_t)(m - 1 - q) * m + (m - b);
            double t = th[m - 1 - q], r2 = 0;
            for (int i = 0; i < b; i++) {
                double ri = 0;
                for (int l = i; l < b; l++) ri += R[(size_t)l * b + i] * y[l];
                r2 += ri * ri;
            }
            if (!(t > 0) || sqrt(r2) > KRYLOV_TOL * t) ok = 0;
        }
        if (ok) break;
        if (m + b > kmax) goto done;   /* not converged in the room given: the caller's fallback */
        check = m + 2 * b;
    }
    /* the small eigenproblem rounds at eps theta_max: where the accepted
     * theta span more than 1e5 (rigid-body modes beside elastic ones, or a
     * low first mode under a high top: (lambda_nev - sigma) > 1e5
     * (lambda_1 - sigma)), the highest modes would be blurred beyond
     * 1e-10, and their shapes mixed: ARPACK's then */
    if (th[m - 1] > 1e5 * th[m - nev]) goto done;
    /* x = V y for the nev largest theta, lambda = sigma + 1/theta, ascending */
    out->n = nev;
    out->ndof = n;
    out->lambda = ms_xmalloc(sizeof(double) * (size_t)nev);
    out->phi = ms_xmalloc(sizeof(double) * (size_t)nev * (size_t)n);
    double *Ys = ms_xmalloc(sizeof(double) * (size_t)m * (size_t)nev);
    for (int q = 0; q < nev; q++) {
        out->lambda[q] = sigma + 1 / th[m - 1 - q];
        memcpy(Ys + (size_t)q * m, Y + (size_t)(m - 1 - q) * m, sizeof(double) * (size_t)m);
    }
    double one = 1, zero = 0;
    MS_LAPACK(dgemm_("N", "N", &n, &nev, &m, &one, k.V, &n, Ys, &m, &zero, out->phi, &n, 1, 1));
    ms_free(Ys);
    for (int q = 0; q < nev; q++) fea_mode_sign(out->phi + (size_t)q * n, n);
    rc = 0;
done:
    ms_share_stop(k.share);
    ms_free(k.V); ms_free(k.MV); ms_free(k.H);
    cholmod_free_dense(&k.X, s->cm); cholmod_free_dense(&k.Yw, s->cm); cholmod_free_dense(&k.Ew, s->cm);
    ms_free(C); ms_free(R); ms_free(G); ms_free(Y); ms_free(th);
    return rc;
}
