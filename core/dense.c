#include "dense.h"
#include <assert.h>
#include <float.h>
#include <math.h>
#include <string.h>
#include "../util/xalloc.h"

void ms_dense_init(ms_dense *d, int n, const int *Ap, const int *Ai, int envelope)
{
    size_t m = (size_t)(n > 0 ? n : 1);
    assert(n <= MS_DENSE_MAX);
    d->n = n;
    d->nnz = Ap[n];
    d->Ap = Ap;
    d->Ai = Ai;
    d->envelope = envelope;
    d->a = ms_xcalloc(2 * m * m, sizeof *d->a);
    d->inv = ms_xmalloc(2 * m * sizeof *d->inv);
    d->y = ms_xmalloc(2 * m * sizeof *d->y);
    d->rs = ms_xmalloc(m * sizeof *d->rs);
    d->u2 = ms_xmalloc(m * sizeof *d->u2);
    d->rowof = ms_xmalloc(m * sizeof *d->rowof);
    d->colof = ms_xmalloc(m * sizeof *d->colof);
    d->top = ms_xmalloc(m * sizeof *d->top);
    d->up = ms_xmalloc((m + 1) * sizeof *d->up);
    d->upj = ms_xmalloc(m * m * sizeof *d->upj);
    d->ext = ms_xmalloc(m * sizeof *d->ext);
    d->pos = ms_xmalloc((size_t)(d->nnz > 0 ? d->nnz : 1) * sizeof *d->pos);
    d->cp = ms_xmalloc((m + 1) * sizeof *d->cp);
    d->ci = ms_xmalloc(m * m * sizeof *d->ci);
    d->dg = ms_xmalloc(m * sizeof *d->dg);
    d->nz = ms_xmalloc(2 * m * m);
    d->fill = ms_xmalloc(m * m * sizeof *d->fill);
    d->pq = ms_xmalloc((size_t)(d->nnz > 0 ? d->nnz : 1) * sizeof *d->pq);
    /* the pair's (glibc's malloc: 16-byte aligned, as SSE2's pairs want) */
    d->a2 = ms_xcalloc(4 * m * m, sizeof *d->a2);
    d->inv2 = ms_xmalloc(4 * m * sizeof *d->inv2);
    d->y2 = ms_xmalloc(4 * m * sizeof *d->y2);
    d->rs2 = ms_xmalloc(2 * m * sizeof *d->rs2);
    d->u22 = ms_xmalloc(2 * m * sizeof *d->u22);
    d->rcond = 0;
    d->weakest = -1;
    ms_dense_order(d, NULL, NULL);
}

void ms_dense_free(ms_dense *d)
{
    ms_free(d->a); ms_free(d->inv); ms_free(d->y); ms_free(d->rs); ms_free(d->u2);
    ms_free(d->rowof); ms_free(d->colof); ms_free(d->top); ms_free(d->ext); ms_free(d->up); ms_free(d->upj); ms_free(d->pos);
    ms_free(d->cp); ms_free(d->ci); ms_free(d->dg); ms_free(d->nz); ms_free(d->fill); ms_free(d->pq);
    ms_free(d->a2); ms_free(d->inv2); ms_free(d->y2); ms_free(d->rs2); ms_free(d->u22);
    memset(d, 0, sizeof *d);
}

int ms_dense_same_order(const ms_dense *d, const int *P, const int *Q)
{
    for (int i = 0; i < d->n; i++)
        if (d->rowof[i] != (P ? P[i] : i) || d->colof[i] != (Q ? Q[i] : i)) return 0;
    return 1;
}

void ms_dense_order(ms_dense *d, const int *P, const int *Q)
{
    int n = d->n, *top = d->top, *ext = d->ext;
    size_t ld = (size_t)n;
    unsigned char *nz = d->nz;   /* nz[j n + i]: entry (i, j) of the factors can be nonzero */
    /* the inverse permutations: in top and ext, filled just after */
    int *rinv = ext, *cinv = top;
    for (int i = 0; i < n; i++) {
        d->rowof[i] = P ? P[i] : i;
        d->colof[i] = Q ? Q[i] : i;
    }
    for (int i = 0; i < n; i++) { rinv[d->rowof[i]] = i; cinv[d->colof[i]] = i; }
    for (int j = 0; j < n; j++)
        for (int q = d->Ap[j]; q < d->Ap[j + 1]; q++) d->pos[q] = cinv[j] * n + rinv[d->Ai[q]];
    memset(nz, 0, ld * ld);
    /* the entries of the pattern: each position's first entry, then the
     * duplicates in their order (summed onto it as they come) */
    int nf = 0, nd = 0;
    for (int q = 0; q < d->nnz; q++) if (!nz[d->pos[q]]) nz[d->pos[q]] = 1, nf++;
    memset(nz, 0, ld * ld);
    for (int q = 0; q < d->nnz; q++) {
        if (!nz[d->pos[q]]) nz[d->pos[q]] = 1, d->pq[nd++] = q;
        else d->pq[nf++] = q;
    }
    d->nfirst = nd;
    unsigned char *ina = d->nz + ld * ld;   /* the positions the pattern's entries set */
    memcpy(ina, nz, ld * ld);
    for (int j = 0; j < n; j++) nz[(size_t)j * ld + (size_t)j] = 1;   /* the diagonal at least */
    if (d->envelope) {
        /* each column's profile, from its first to its last row, with the
         * fill: step k changes rows k+1 .. ext[k] of each later column whose
         * rows reach k (no column's first row moves up) */
        for (int j = 0; j < n; j++) top[j] = ext[j] = j;
        for (int q = 0; q < d->nnz; q++) {
            int jj = d->pos[q] / n, ii = d->pos[q] % n;
            if (ii > ext[jj]) ext[jj] = ii;
            if (ii < top[jj]) top[jj] = ii;
        }
        for (int k = 0; k < n; k++)
            if (ext[k] > k)
                for (int j = k + 1; j < n; j++)
                    if (top[j] <= k && ext[j] >= k && ext[j] < ext[k]) ext[j] = ext[k];
        for (int j = 0; j < n; j++)
            for (int i = top[j]; i <= ext[j]; i++) nz[(size_t)j * ld + (size_t)i] = 1;
    } else
        /* the exact fill: step k changes entry (i, j) where L(i,k) and U(k,j) can be nonzero */
        for (int k = 0; k < n; k++)
            for (int j = k + 1; j < n; j++)
                if (nz[(size_t)j * ld + (size_t)k])
                    for (int i = k + 1; i < n; i++) nz[(size_t)j * ld + (size_t)i] |= nz[(size_t)k * ld + (size_t)i];
    /* the columns' rows, ascending, and the later columns each step updates */
    int nc = 0, nu = 0;
    for (int j = 0; j < n; j++) {
        d->cp[j] = nc;
        for (int i = 0; i < n; i++)
            if (nz[(size_t)j * ld + (size_t)i]) {
                if (i == j) d->dg[j] = nc;
                d->ci[nc++] = i;
            }
    }
    d->cp[n] = nc;
    d->nfill = 0;   /* the positions the factors fill and no entry sets: zeroed at each factorization */
    for (int j = 0; j < n; j++)
        for (int q = d->cp[j]; q < d->cp[j + 1]; q++)
            if (!ina[(size_t)j * ld + (size_t)d->ci[q]]) d->fill[d->nfill++] = j * n + d->ci[q];
    for (int k = 0; k < n; k++) {
        d->up[k] = nu;
        if (d->dg[k] + 1 == d->cp[k + 1]) continue;   /* no multipliers */
        for (int j = k + 1; j < n; j++)
            if (nz[(size_t)j * ld + (size_t)k]) d->upj[nu++] = j;
    }
    d->up[n] = nu;
    memset(d->a, 0, 2 * ld * ld * sizeof *d->a);   /* entries outside the pattern stay zero */
}

static int in_range(double sq) { return sq >= DBL_MIN && sq <= DBL_MAX; }

/* 1 / (re + i im), sq = re^2 + im^2: conj / sq (one division on the
 * factorization's critical path), by Smith's rule where sq leaves the
 * range of doubles; p is not zero. */
static void recip(double re, double im, double sq, double *out)
{
    if (in_range(sq)) {
        double s = 1 / sq;
        out[0] = re * s;
        out[1] = -im * s;
    } else if (fabs(re) >= fabs(im)) {
        double r = im / re, den = re + im * r;
        out[0] = 1 / den;
        out[1] = -r / den;
    } else {
        double r = re / im, den = re * r + im;
        out[0] = r / den;
        out[1] = -1 / den;
    }
}

/* Each row's largest modulus, by hypot, into rm. */
static void row_max(const ms_dense *d, double *rm)
{
    for (int i = 0; i < d->n; i++) rm[i] = 0;
    for (int j = 0; j < d->n; j++)
        for (int q = d->cp[j]; q < d->cp[j + 1]; q++) {
            int i = d->ci[q];
            const double *e = d->a + 2 * ((size_t)j * (size_t)d->n + (size_t)i);
            double h = hypot(e[0], e[1]);
            if (h > rm[i]) rm[i] = h;
        }
}

int ms_dense_factor(ms_dense *d, const double *Ax)
{
    int n = d->n;
    double *a = d->a, *rm = d->rs;
    const int *cp = d->cp, *ci = d->ci, *dg = d->dg;
    size_t ld = (size_t)n;
    /* the pattern alone is written: the fill zeroed, each entry set as
     * 0 + its first value (the sum from zero, a -0 included), then the
     * duplicates added */
    for (int f = 0; f < d->nfill; f++) a[2 * (size_t)d->fill[f]] = a[2 * (size_t)d->fill[f] + 1] = 0;
    for (int f = 0; f < d->nfirst; f++) {
        int q = d->pq[f];
        double *e = a + 2 * (size_t)d->pos[q];
        e[0] = 0.0 + Ax[2 * q];
        e[1] = 0.0 + Ax[2 * q + 1];
    }
    for (int f = d->nfirst; f < d->nnz; f++) {
        int q = d->pq[f];
        double *e = a + 2 * (size_t)d->pos[q];
        e[0] += Ax[2 * q];
        e[1] += Ax[2 * q + 1];
    }
    /* each row's largest squared modulus: the scale of KLU's rows */
    for (int i = 0; i < n; i++) rm[i] = 0;
    for (int j = 0; j < n; j++) {
        const double *c = a + 2 * (size_t)j * ld;
        for (int q = cp[j]; q < cp[j + 1]; q++) {
            int i = ci[q];
            double sq = c[2 * i] * c[2 * i] + c[2 * i + 1] * c[2 * i + 1];
            if (sq > rm[i]) rm[i] = sq;
        }
    }
    /* a square out of the range of doubles: the moduli by hypot */
    int rwide = 0, wide = 0;
    for (int i = 0; i < n; i++) rwide |= !in_range(rm[i]);
    if (rwide) row_max(d, rm);
    for (int k = 0; k < n; k++) {
        double *ck = a + 2 * (size_t)k * ld;
        double pr = ck[2 * k], pi = ck[2 * k + 1], sq = pr * pr + pi * pi;
        if (!in_range(sq)) {
            if ((pr == 0 && pi == 0) || !isfinite(pr) || !isfinite(pi)) return -1;
            wide = 1;
        }
        d->u2[k] = sq;
        int l0 = dg[k] + 1, l1 = cp[k + 1];   /* L's rows of column k */
        double *iv = d->inv + 2 * k;
        recip(pr, pi, sq, iv);
        if (l0 == l1) continue;   /* no multipliers: nothing to update */
        for (int q = l0; q < l1; q++) {
            int i = ci[q];
            double re = ck[2 * i], im = ck[2 * i + 1];
            ck[2 * i] = re * iv[0] - im * iv[1];
            ck[2 * i + 1] = re * iv[1] + im * iv[0];
        }
        for (int u = d->up[k]; u < d->up[k + 1]; u++) {
            double *cj = a + 2 * (size_t)d->upj[u] * ld, ur = cj[2 * k], ui = cj[2 * k + 1];
            if (ur == 0 && ui == 0) continue;
            for (int q = l0; q < l1; q++) {
                int i = ci[q];
                double lr = ck[2 * i], li = ck[2 * i + 1];
                cj[2 * i] -= lr * ur - li * ui;
                cj[2 * i + 1] -= lr * ui + li * ur;
            }
        }
    }
    /* Without pivoting, scaling row k by r(k) scales U's row k by it and
     * leaves the rest of the arithmetic alone: the scaled matrix's pivots
     * are U(k,k) / (row k's largest modulus), whose ratio is KLU's rcond. */
    double umin = INFINITY, umax = 0;
    int kmin = 0;
    for (int k = 0; k < n; k++) {
        double s;
        if (!wide && !rwide) s = d->u2[k] / rm[k];
        else {
            const double *e = a + 2 * ((size_t)k * ld + (size_t)k);
            s = hypot(e[0], e[1]) / (rwide ? rm[k] : sqrt(rm[k]));
        }
        if (s < umin) umin = s, kmin = k;
        if (s > umax) umax = s;
    }
    if (!(umax > 0) || !isfinite(umax)) return -1;   /* a zero row, or one not a number */
    d->rcond = wide || rwide ? umin / umax : sqrt(umin / umax);
    d->weakest = n ? d->colof[kmin] : -1;
    return 0;
}

void ms_dense_solve(ms_dense *d, double complex *xc)
{
    int n = d->n;
    const double *a = d->a;
    const int *cp = d->cp, *ci = d->ci, *dg = d->dg;
    double *x = (double *)xc, *y = d->y;
    size_t ld = (size_t)n;
    for (int i = 0; i < n; i++) {   /* the right-hand side in the pivot order */
        int r = d->rowof[i];
        y[2 * i] = x[2 * r];
        y[2 * i + 1] = x[2 * r + 1];
    }
    for (int k = 0; k < n; k++) {
        double yr = y[2 * k], yi = y[2 * k + 1];
        if (yr == 0 && yi == 0) continue;
        const double *ck = a + 2 * (size_t)k * ld;
        for (int q = dg[k] + 1; q < cp[k + 1]; q++) {
            int i = ci[q];
            y[2 * i] -= ck[2 * i] * yr - ck[2 * i + 1] * yi;
            y[2 * i + 1] -= ck[2 * i] * yi + ck[2 * i + 1] * yr;
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        const double *iv = d->inv + 2 * k, *ck = a + 2 * (size_t)k * ld;
        double re = y[2 * k], im = y[2 * k + 1];
        double yr = re * iv[0] - im * iv[1], yi = re * iv[1] + im * iv[0];
        y[2 * k] = yr; y[2 * k + 1] = yi;
        if (yr == 0 && yi == 0) continue;
        for (int q = cp[k]; q < dg[k]; q++) {
            int i = ci[q];
            y[2 * i] -= ck[2 * i] * yr - ck[2 * i + 1] * yi;
            y[2 * i + 1] -= ck[2 * i] * yi + ck[2 * i + 1] * yr;
        }
    }
    for (int j = 0; j < n; j++) { x[2 * d->colof[j]] = y[2 * j]; x[2 * d->colof[j] + 1] = y[2 * j + 1]; }
}

/* --- two matrices at once ------------------------------------------------ */

typedef double v2d __attribute__((vector_size(16)));
typedef long long v2l __attribute__((vector_size(16)));

static inline int both_in_range(v2d sq) { return in_range(sq[0]) && in_range(sq[1]); }
/* bit l set: lane l's (re, im) is an exact zero (either sign) */
static inline int zero_lanes(v2d re, v2d im)
{
    const v2d zero = {0, 0};
    v2l z = (re == zero) & (im == zero);
    return (int)(z[0] & 1) | (int)(z[1] & 2);
}
/* lane by lane, b where b > a (a NaN b leaves a), as the scalar max's test */
static inline v2d vmax(v2d a, v2d b)
{
    v2l m = b > a;
    return (v2d)(((v2l)b & m) | ((v2l)a & ~m));
}

/* Lane l of column c (pairs as in a2) less the multiple (ur, ui) of lane
 * l of column k, rows ci[q0 .. q1-1]: the scalar update of one lane. */
static void lane_update(double *c, const double *k, int l, double ur, double ui, const int *ci, int q0, int q1)
{
    for (int q = q0; q < q1; q++) {
        size_t i = 4 * (size_t)ci[q] + (size_t)l;
        double lr = k[i], li = k[i + 2];
        c[i] -= lr * ur - li * ui;
        c[i + 2] -= lr * ui + li * ur;
    }
}

int ms_dense_factor2(ms_dense *d, const double *Ax0, const double *Ax1)
{
    int n = d->n;
    v2d *a = (v2d *)d->a2, *rm = (v2d *)d->rs2, *u2 = (v2d *)d->u22, *inv = (v2d *)d->inv2;
    const int *cp = d->cp, *ci = d->ci, *dg = d->dg;
    size_t ld = (size_t)n;
    const v2d zero = {0, 0};
    for (int f = 0; f < d->nfill; f++) a[2 * (size_t)d->fill[f]] = a[2 * (size_t)d->fill[f] + 1] = zero;
    for (int f = 0; f < d->nfirst; f++) {
        int q = d->pq[f];
        v2d *e = a + 2 * (size_t)d->pos[q];
        e[0] = zero + (v2d){Ax0[2 * q], Ax1[2 * q]};
        e[1] = zero + (v2d){Ax0[2 * q + 1], Ax1[2 * q + 1]};
    }
    for (int f = d->nfirst; f < d->nnz; f++) {
        int q = d->pq[f];
        v2d *e = a + 2 * (size_t)d->pos[q];
        e[0] += (v2d){Ax0[2 * q], Ax1[2 * q]};
        e[1] += (v2d){Ax0[2 * q + 1], Ax1[2 * q + 1]};
    }
    for (int i = 0; i < n; i++) rm[i] = zero;
    for (int j = 0; j < n; j++) {
        const v2d *c = a + 2 * (size_t)j * ld;
        for (int q = cp[j]; q < cp[j + 1]; q++) {
            int i = ci[q];
            rm[i] = vmax(rm[i], c[2 * i] * c[2 * i] + c[2 * i + 1] * c[2 * i + 1]);
        }
    }
    for (int i = 0; i < n; i++) if (!both_in_range(rm[i])) return -1;   /* the moduli by hypot: one at a time */
    for (int k = 0; k < n; k++) {
        v2d *ck = a + 2 * (size_t)k * ld;
        v2d pr = ck[2 * k], pi = ck[2 * k + 1], sq = pr * pr + pi * pi;
        if (!both_in_range(sq)) return -1;
        u2[k] = sq;
        int l0 = dg[k] + 1, l1 = cp[k + 1];
        v2d s = (v2d){1, 1} / sq, ivr = pr * s, ivi = -pi * s;
        inv[2 * k] = ivr;
        inv[2 * k + 1] = ivi;
        if (l0 == l1) continue;
        for (int q = l0; q < l1; q++) {
            int i = ci[q];
            v2d re = ck[2 * i], im = ck[2 * i + 1];
            ck[2 * i] = re * ivr - im * ivi;
            ck[2 * i + 1] = re * ivi + im * ivr;
        }
        for (int u = d->up[k]; u < d->up[k + 1]; u++) {
            v2d *cj = a + 2 * (size_t)d->upj[u] * ld, ur = cj[2 * k], ui = cj[2 * k + 1];
            int z = zero_lanes(ur, ui);
            if (z == 3) continue;
            if (z) {   /* one lane skips, as its scalar path does */
                int l = z & 1;
                lane_update((double *)cj, (const double *)ck, l, ur[l], ui[l], ci, l0, l1);
                continue;
            }
            for (int q = l0; q < l1; q++) {
                int i = ci[q];
                v2d lr = ck[2 * i], li = ck[2 * i + 1];
                cj[2 * i] -= lr * ur - li * ui;
                cj[2 * i + 1] -= lr * ui + li * ur;
            }
        }
    }
    v2d umin = {INFINITY, INFINITY}, umax = zero;
    int kmin[2] = {0, 0};
    for (int k = 0; k < n; k++) {
        v2d s = u2[k] / rm[k];
        for (int l = 0; l < 2; l++) {
            if (s[l] < umin[l]) umin[l] = s[l], kmin[l] = k;
            if (s[l] > umax[l]) umax[l] = s[l];
        }
    }
    for (int l = 0; l < 2; l++) if (!(umax[l] > 0) || !isfinite(umax[l])) return -1;
    for (int l = 0; l < 2; l++) {
        d->rcond2[l] = sqrt(umin[l] / umax[l]);
        d->weakest2[l] = n ? d->colof[kmin[l]] : -1;
    }
    return 0;
}

/* Lane l of y (pairs) less the multiple (yr, yi) of lane l of column c, rows ci[q0 .. q1-1]. */
static void lane_step(double *y, const double *c, int l, double yr, double yi, const int *ci, int q0, int q1)
{
    for (int q = q0; q < q1; q++) {
        size_t i = 4 * (size_t)ci[q] + (size_t)l;
        y[i] -= c[i] * yr - c[i + 2] * yi;
        y[i + 2] -= c[i] * yi + c[i + 2] * yr;
    }
}

/* y's rows ci[q0 .. q1-1] less column c times (yr, yi), lane by lane where one lane's (yr, yi) is zero
 * (the scalar solve skips it) */
static inline __attribute__((always_inline)) void pair_step(v2d *y, const v2d *c, v2d yr, v2d yi, const int *ci,
                                                             int q0, int q1)
{
    int z = zero_lanes(yr, yi);
    if (z == 3) return;
    if (z) {
        int l = z & 1;
        lane_step((double *)y, (const double *)c, l, yr[l], yi[l], ci, q0, q1);
        return;
    }
    for (int q = q0; q < q1; q++) {
        int i = ci[q];
        y[2 * i] -= c[2 * i] * yr - c[2 * i + 1] * yi;
        y[2 * i + 1] -= c[2 * i] * yi + c[2 * i + 1] * yr;
    }
}

void ms_dense_solve2(ms_dense *d, double complex *xc0, double complex *xc1)
{
    int n = d->n;
    const v2d *a = (const v2d *)d->a2, *inv = (const v2d *)d->inv2;
    const int *cp = d->cp, *ci = d->ci, *dg = d->dg;
    double *x0 = (double *)xc0, *x1 = (double *)xc1;
    v2d *y = (v2d *)d->y2;
    size_t ld = (size_t)n;
    for (int i = 0; i < n; i++) {
        int r = d->rowof[i];
        y[2 * i] = (v2d){x0[2 * r], x1[2 * r]};
        y[2 * i + 1] = (v2d){x0[2 * r + 1], x1[2 * r + 1]};
    }
    for (int k = 0; k < n; k++) pair_step(y, a + 2 * (size_t)k * ld, y[2 * k], y[2 * k + 1], ci, dg[k] + 1, cp[k + 1]);
    for (int k = n - 1; k >= 0; k--) {
        v2d re = y[2 * k], im = y[2 * k + 1], ivr = inv[2 * k], ivi = inv[2 * k + 1];
        v2d yr = re * ivr - im * ivi, yi = re * ivi + im * ivr;
        y[2 * k] = yr; y[2 * k + 1] = yi;
        pair_step(y, a + 2 * (size_t)k * ld, yr, yi, ci, cp[k], dg[k]);
    }
    for (int j = 0; j < n; j++) {
        int c = d->colof[j];
        x0[2 * c] = y[2 * j][0]; x0[2 * c + 1] = y[2 * j + 1][0];
        x1[2 * c] = y[2 * j][1]; x1[2 * c + 1] = y[2 * j + 1][1];
    }
}

void ms_dense_lane(ms_dense *d, int l, int factors)
{
    d->rcond = d->rcond2[l];
    d->weakest = d->weakest2[l];
    if (!factors) return;
    size_t ld = (size_t)d->n;
    for (int j = 0; j < d->n; j++)
        for (int q = d->cp[j]; q < d->cp[j + 1]; q++) {
            size_t e = (size_t)j * ld + (size_t)d->ci[q];
            d->a[2 * e] = d->a2[4 * e + (size_t)l];
            d->a[2 * e + 1] = d->a2[4 * e + 2 + (size_t)l];
        }
    for (int k = 0; k < d->n; k++) {
        d->inv[2 * k] = d->inv2[4 * (size_t)k + (size_t)l];
        d->inv[2 * k + 1] = d->inv2[4 * (size_t)k + 2 + (size_t)l];
    }
}
