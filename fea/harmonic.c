#include "harmonic.h"
#include "../util/xalloc.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

double fea_damping_zeta(const fea_damping *d, double f)
{
    for (int i = 0; i < d->nband - 1; i++)
        if (f < d->fedge[i]) return d->zeta[i];
    return d->nband ? d->zeta[d->nband - 1] : 0;
}

int fea_static(const fea_system *s, const double *b, double *x)
{
    cholmod_common *cm = s->cm;
    cholmod_factor *L = cholmod_analyze(s->K, cm);
    cholmod_factorize(s->K, L, cm);
    if (cm->status != CHOLMOD_OK || L->minor < (size_t)s->n) { cholmod_free_factor(&L, cm); return -1; }
    cholmod_dense *B = cholmod_allocate_dense((size_t)s->n, 1, (size_t)s->n, CHOLMOD_REAL, cm);
    memcpy(B->x, b, sizeof(double) * (size_t)s->n);
    cholmod_dense *X = cholmod_solve(CHOLMOD_A, L, B, cm);
    memcpy(x, X->x, sizeof(double) * (size_t)s->n);
    cholmod_free_dense(&X, cm);
    cholmod_free_dense(&B, cm);
    cholmod_free_factor(&L, cm);
    return 0;
}

/* (K - sigma M)^-1 b with the factor the modes were found with: for the
 * residual, sum over the left-out modes of phi phi^T b / (lambda - sigma),
 * which differs from the static sum (lambda) by sigma/lambda, below 1e-8
 * for modes above 10 kHz and sigma = -(2 pi 1 Hz)^2; plain K^-1 b without it. */
static int shifted_static(const fea_system *s, const double *b, double *x)
{
    if (!s->Ls) return fea_static(s, b, x);
    cholmod_common *cm = s->cm;
    cholmod_dense *B = cholmod_allocate_dense((size_t)s->n, 1, (size_t)s->n, CHOLMOD_REAL, cm);
    memcpy(B->x, b, sizeof(double) * (size_t)s->n);
    cholmod_dense *X = cholmod_solve(CHOLMOD_A, s->Ls, B, cm);
    memcpy(x, X->x, sizeof(double) * (size_t)s->n);
    cholmod_free_dense(&X, cm);
    cholmod_free_dense(&B, cm);
    return 0;
}

static double dotv(const double *a, const double *b, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

int fea_response_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       const double *const *L, int nl, const double *const *W, int nw, int residual,
                       double complex *out, char *err, size_t errlen)
{
    int n = s->n, nm = md->n, npair = nl * nw;
    double shift = s->Ls ? s->sigma : 0;
    /* p[m][i][j] = (w_i . phi_m)(phi_m . l_j) */
    double *p = ms_xmalloc(sizeof(double) * (size_t)(nm ? nm : 1) * (size_t)npair), *wd = ms_xmalloc(sizeof(double) * (size_t)(nw + nl));
    double *stat = ms_xcalloc((size_t)npair, sizeof(double)), *res = ms_xcalloc((size_t)npair, sizeof(double));
    for (int m = 0; m < nm; m++) {
        const double *ph = md->phi + (size_t)m * n;
        for (int i = 0; i < nw; i++) wd[i] = dotv(W[i], ph, n);
        for (int j = 0; j < nl; j++) wd[nw + j] = dotv(L[j], ph, n);
        for (int i = 0; i < nw; i++)
            for (int j = 0; j < nl; j++) {
                double v = wd[i] * wd[nw + j];
                p[(size_t)m * npair + i * nl + j] = v;
                double lam = md->lambda[m] - shift;   /* as the residual's solve below */
                if (lam > 0) stat[i * nl + j] += v / lam;
            }
    }
    if (residual) {
        double *x = ms_xmalloc(sizeof(double) * (size_t)n);
        for (int j = 0; j < nl; j++) {
            if (shifted_static(s, L[j], x)) {
                snprintf(err, errlen, "static residual needs a constrained structure (K is singular)");
                free(x); free(p); free(wd); free(stat); free(res);
                return -1;
            }
            for (int i = 0; i < nw; i++) res[i * nl + j] = dotv(W[i], x, n) - stat[i * nl + j];
        }
        free(x);
    }
    for (int k = 0; k < nf; k++) {
        double w = 2 * M_PI * f[k], w2 = w * w;
        double zeta = fea_damping_zeta(d, f[k]);
        double complex *o = out + (size_t)k * npair;
        for (int q = 0; q < npair; q++) o[q] = 0;
        for (int m = 0; m < nm; m++) {
            double lam = md->lambda[m], wi = sqrt(fabs(lam));
            double complex den;
            switch (d->kind) {
            case FEA_DAMP_HYST: den = lam * (1 + I * d->eta) - w2; break;
            case FEA_DAMP_STRUCT: den = lam * (1 + 2 * I * zeta) - w2; break;
            case FEA_DAMP_RAYLEIGH: den = lam - w2 + I * w * (d->alpha + d->beta * lam); break;
            default: den = lam - w2 + 2 * I * zeta * wi * w; break;
            }
            double complex r = 1.0 / den;
            const double *pm = p + (size_t)m * npair;
            for (int q = 0; q < npair; q++) o[q] += pm[q] * r;
        }
        /* the left-out modes respond statically, their stiffness damped as
         * the kept modes' is (see harmonic.h) */
        double complex rk = d->kind == FEA_DAMP_HYST ? 1 / (1 + I * d->eta)
                          : d->kind == FEA_DAMP_STRUCT ? 1 / (1 + 2 * I * zeta)
                          : d->kind == FEA_DAMP_RAYLEIGH ? 1 / (1 + I * w * d->beta) : 1;
        for (int q = 0; q < npair; q++) o[q] += res[q] * rk;
    }
    free(p); free(wd); free(stat); free(res);
    return 0;
}

int fea_harmonic_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       int residual, double complex *umean, char *err, size_t errlen)
{
    const double *L[1] = {s->f}, *W[1] = {s->r};
    return fea_response_modal(s, md, d, f, nf, L, 1, W, 1, residual, umean, err, errlen);
}

/* An UMFPACK status: out of memory (after UMFPACK's own retries with less)
 * ends the run as any allocation does; others are returned. */
static int umfpack_check(int status)
{
    if (status == UMFPACK_ERROR_out_of_memory) ms_oom();
    return status;
}

/* Full (both triangles) copy of a stype-1 matrix on the union pattern of K and M. */
static cholmod_sparse *full(cholmod_sparse *A, cholmod_common *cm) { return cholmod_copy(A, 0, 1, cm); }

int fea_response_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, const double *const *L,
                        int nl, const double *const *W, int nw, double complex *out, char *err, size_t errlen)
{
    cholmod_common *cm = s->cm;
    int n = s->n;
    cholmod_sparse *Kf = full(s->K, cm), *Mf = full(s->M, cm);
    double one[2] = {1, 0}, zero[2] = {0, 0};
    cholmod_sparse *Ku = cholmod_add(Kf, Mf, one, zero, 1, 1, cm), *Mu = cholmod_add(Kf, Mf, zero, one, 1, 1, cm);
    cholmod_free_sparse(&Kf, cm);
    cholmod_free_sparse(&Mf, cm);
    int nz = (int)((int *)Ku->p)[n];
    if (nz != ((int *)Mu->p)[n] || memcmp(Ku->i, Mu->i, sizeof(int) * (size_t)nz)) {
        snprintf(err, errlen, "internal error: K and M patterns differ");
        cholmod_free_sparse(&Ku, cm); cholmod_free_sparse(&Mu, cm);
        return -1;
    }
    const int *Ap = Ku->p, *Ai = Ku->i;
    const double *kx = Ku->x, *mx = Mu->x;
    double *Ax = ms_xmalloc(sizeof(double) * (size_t)nz), *Az = ms_xmalloc(sizeof(double) * (size_t)nz);
    for (int k = 0; k < nz; k++) { Ax[k] = kx[k]; Az[k] = 0; }
    void *sym = NULL;
    int st = umfpack_check(umfpack_zi_symbolic(n, n, Ap, Ai, Ax, Az, &sym, NULL, NULL));
    free(Ax); free(Az);
    if (st != UMFPACK_OK) {
        snprintf(err, errlen, "UMFPACK symbolic analysis failed (%d)", st);
        cholmod_free_sparse(&Ku, cm); cholmod_free_sparse(&Mu, cm);
        return -1;
    }
    int failed = 0;
#pragma omp parallel
    {
        double *ax = ms_xmalloc(sizeof(double) * (size_t)nz), *az = ms_xmalloc(sizeof(double) * (size_t)nz);
        double *xr = ms_xmalloc(sizeof(double) * (size_t)n), *xi = ms_xmalloc(sizeof(double) * (size_t)n);
        double *bz = ms_xcalloc((size_t)n, sizeof(double));
        double ctl[UMFPACK_CONTROL];
        umfpack_zi_defaults(ctl);
#pragma omp for schedule(dynamic, 1)
        for (int q = 0; q < nf; q++) {
            double w = 2 * M_PI * f[q];
            double ak, am;
            switch (d->kind) {
            case FEA_DAMP_HYST: ak = d->eta; am = 0; break;
            case FEA_DAMP_RAYLEIGH: ak = w * d->beta; am = w * d->alpha; break;
            default: ak = 2 * fea_damping_zeta(d, f[q]); am = 0; break;
            }
            for (int k = 0; k < nz; k++) {
                ax[k] = kx[k] - w * w * mx[k];
                az[k] = ak * kx[k] + am * mx[k];
            }
            void *num = NULL;
            int r = umfpack_check(umfpack_zi_numeric(Ap, Ai, ax, az, sym, &num, ctl, NULL));
            for (int j = 0; j < nl && r == UMFPACK_OK; j++) {
                r = umfpack_check(umfpack_zi_solve(UMFPACK_A, Ap, Ai, ax, az, xr, xi, L[j], bz, num, ctl, NULL));
                for (int i = 0; i < nw && r == UMFPACK_OK; i++)
                    out[((size_t)q * nw + i) * nl + j] = dotv(W[i], xr, n) + I * dotv(W[i], xi, n);
            }
            if (num) umfpack_zi_free_numeric(&num);
            if (r != UMFPACK_OK) {
#pragma omp atomic write
                failed = 1;
                for (int i = 0; i < nw * nl; i++) out[(size_t)q * nw * nl + i] = NAN;
                continue;
            }
        }
        free(ax); free(az); free(xr); free(xi); free(bz);
    }
    umfpack_zi_free_symbolic(&sym);
    cholmod_free_sparse(&Ku, cm);
    cholmod_free_sparse(&Mu, cm);
    if (failed) { snprintf(err, errlen, "singular dynamic stiffness at some frequency (undamped resonance?)"); return -1; }
    return 0;
}

int fea_harmonic_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, double complex *umean,
                        char *err, size_t errlen)
{
    const double *L[1] = {s->f}, *W[1] = {s->r};
    return fea_response_direct(s, d, f, nf, L, 1, W, 1, umean, err, errlen);
}
