#include "harmonic.h"
#include "../util/xalloc.h"
#include <errno.h>
#include <math.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zmumps_c.h>
#include "../util/numlib.h"

double fea_damping_zeta(const fea_damping *d, double f)
{
    for (int i = 0; i < d->nband - 1; i++)
        if (f < d->fedge[i]) return d->zeta[i];
    return d->nband ? d->zeta[d->nband - 1] : 0;
}

/* K x = b by iterative refinement on the factor of K - sigma M the modes
 * were found with: x += (K - sigma M)^-1 (b - K x). Each step shrinks the
 * error by |sigma|/(lambda_1 - sigma), about 1e-6 for the microspeaker and
 * sigma = -(2 pi 1 Hz)^2, until the residual's rounding (K's condition)
 * stops it, near 1e-10 relative on a thin shell: a few solves in place of
 * a factorization of K. Only where the lowest mode is well clear of sigma
 * (at least 1000 |sigma|, 32 Hz): a structure with rigid-body modes keeps
 * K's own factor, which says that it is singular. 0, or 1 when it does
 * not converge. */
static int refined_static(const fea_system *s, const double *b, double *x)
{
    cholmod_common *cm = s->cm;
    size_t n = (size_t)s->n;
    double one[2] = {1, 0}, mone[2] = {-1, 0}, dlast = INFINITY;
    cholmod_dense *R = cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, cm);
    if (!R) return 1;
    memcpy(R->x, b, sizeof(double) * n);
    memset(x, 0, sizeof(double) * n);
    cholmod_dense xv = *R;   /* x as a dense view, for the product K x */
    xv.x = x;
    int st = 1;
    for (int it = 0; it < 12; it++) {
        cholmod_dense *X = cholmod_solve(CHOLMOD_A, s->Ls, R, cm);
        if (!X) break;
        const double *dx = X->x;
        double d = 0, xmax = 0;
        for (size_t i = 0; i < n; i++) {
            x[i] += dx[i];
            if (fabs(dx[i]) > d) d = fabs(dx[i]);
            if (fabs(x[i]) > xmax) xmax = fabs(x[i]);
        }
        cholmod_free_dense(&X, cm);
        /* done: the step is at rounding, or has stopped shrinking near it; not held: stopped above it */
        int stalled = it > 1 && !(d < 0.1 * dlast);
        if (d <= 1e-15 * xmax || (stalled && d <= 1e-8 * xmax)) { st = 0; break; }
        if (stalled) break;
        dlast = d;
        memcpy(R->x, b, sizeof(double) * n);   /* R = b - K x */
        cholmod_sdmult(s->K, 0, mone, one, &xv, R, cm);
    }
    cholmod_free_dense(&R, cm);
    return st;
}

int fea_static_loads(const fea_system *s, int nl, const double *const *b, double *const *x)
{
    cholmod_common *cm = s->cm;
    int j = 0;
    if (s->Ls && s->n > 0 && s->lambda_min >= 1000 * fabs(s->sigma))
        while (j < nl && !refined_static(s, b[j], x[j])) j++;
    if (j == nl) return 0;
    cholmod_factor *L = cholmod_analyze(s->K, cm);
    cholmod_factorize(s->K, L, cm);
    if (cm->status != CHOLMOD_OK || L->minor < (size_t)s->n) { cholmod_free_factor(&L, cm); return -1; }
    cholmod_dense *B = cholmod_allocate_dense((size_t)s->n, 1, (size_t)s->n, CHOLMOD_REAL, cm);
    for (; j < nl; j++) {   /* one load at a time: each x as from a factor of its own */
        memcpy(B->x, b[j], sizeof(double) * (size_t)s->n);
        cholmod_dense *X = cholmod_solve(CHOLMOD_A, L, B, cm);
        memcpy(x[j], X->x, sizeof(double) * (size_t)s->n);
        cholmod_free_dense(&X, cm);
    }
    cholmod_free_dense(&B, cm);
    cholmod_free_factor(&L, cm);
    return 0;
}

int fea_static(const fea_system *s, const double *b, double *x)
{
    return fea_static_loads(s, 1, &b, &x);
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

/* A mode's dynamic stiffness per unit modal mass at w: lambda kappa less
 * w^2, with the damping of d (harmonic.h). */
static double complex modal_den(const fea_damping *d, double lam0, double complex kap, double zeta, double w)
{
    double w2 = w * w, wi = sqrt(fabs(lam0) * cabs(kap));
    double complex lam = lam0 * kap;
    switch (d->kind) {
    case FEA_DAMP_HYST: return lam * (1 + I * d->eta) - w2;
    case FEA_DAMP_STRUCT: return lam * (1 + 2 * I * zeta) - w2;
    case FEA_DAMP_RAYLEIGH: return lam - w2 + I * w * (d->alpha + d->beta * lam0);
    default: return lam - w2 + 2 * I * zeta * wi * w;
    }
}

/* The left-out modes respond statically, their stiffness damped as the kept
 * modes' is (see harmonic.h): the static residual times this. */
static double complex residual_factor(const fea_damping *d, double complex kap, double zeta, double w)
{
    double complex rk = d->kind == FEA_DAMP_HYST ? 1 / (1 + I * d->eta)
                      : d->kind == FEA_DAMP_STRUCT ? 1 / (1 + 2 * I * zeta)
                      : d->kind == FEA_DAMP_RAYLEIGH ? 1 / (1 + I * w * d->beta) : 1;
    return rk / kap;
}

int fea_response_shape(const fea_system *s, const fea_modes *md, const fea_damping *d, double f, const double *l,
                       double complex *x, char *err, size_t errlen)
{
    int n = s->n;
    if (d->visco && !s->visco_all) {
        snprintf(err, errlen, "the modal shape cannot hold a viscoelastic film beside elastic parts");
        return -1;
    }
    double shift = s->Ls ? s->sigma : 0, w = 2 * M_PI * f, zeta = fea_damping_zeta(d, f);
    double complex kap = d->visco ? fea_visco_kappa(d->visco, f) : 1;
    double *st = ms_xmalloc(sizeof(double) * (size_t)(n ? n : 1));
    if (shifted_static(s, l, st)) {
        snprintf(err, errlen, "static residual needs a constrained structure (K is singular)");
        ms_free(st);
        return -1;
    }
    /* the residual's vector: the static response less the kept modes' share of it */
    for (int m = 0; m < md->n; m++) {
        const double *ph = md->phi + (size_t)m * n;
        double g = dotv(ph, l, n), lam = md->lambda[m] - shift;
        if (lam > 0) for (int i = 0; i < n; i++) st[i] -= ph[i] * g / lam;
    }
    double complex rk = residual_factor(d, kap, zeta, w);
    for (int i = 0; i < n; i++) x[i] = rk * st[i];
    for (int m = 0; m < md->n; m++) {
        const double *ph = md->phi + (size_t)m * n;
        double complex c = dotv(ph, l, n) / modal_den(d, md->lambda[m], kap, zeta, w);
        for (int i = 0; i < n; i++) x[i] += c * ph[i];
    }
    ms_free(st);
    return 0;
}

int fea_response_basis(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       const double *const *L, int nl, double *res, double complex *h, double *g, char *err,
                       size_t errlen)
{
    int n = s->n, nm = md->n, nb = nm + nl;
    double shift = s->Ls ? s->sigma : 0;
    if (d->visco && !s->visco_all) {
        snprintf(err, errlen, "the modal basis cannot hold a viscoelastic film beside elastic parts");
        return -1;
    }
    for (int j = 0; j < nl; j++) {
        double *x = res + (size_t)j * n;
        if (shifted_static(s, L[j], x)) {
            snprintf(err, errlen, "static residual needs a constrained structure (K is singular)");
            return -1;
        }
        for (int m = 0; m < nm; m++) {
            const double *ph = md->phi + (size_t)m * n;
            double gm = dotv(ph, L[j], n), lam = md->lambda[m] - shift;
            g[(size_t)m * nl + j] = gm;
            if (lam > 0) for (int i = 0; i < n; i++) x[i] -= ph[i] * gm / lam;
        }
        for (int q = 0; q < nl; q++) g[(size_t)(nm + q) * nl + j] = q == j;
    }
    for (int k = 0; k < nf; k++) {
        double w = 2 * M_PI * f[k], zeta = fea_damping_zeta(d, f[k]);
        double complex kap = d->visco ? fea_visco_kappa(d->visco, f[k]) : 1, rk = residual_factor(d, kap, zeta, w);
        double complex *hk = h + (size_t)k * nb;
        for (int m = 0; m < nm; m++) hk[m] = 1 / modal_den(d, md->lambda[m], kap, zeta, w);
        for (int q = 0; q < nl; q++) hk[nm + q] = rk;
    }
    return 0;
}

int fea_response_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       const double *const *L, int nl, const double *const *W, int nw, int residual,
                       double complex *out, char *err, size_t errlen)
{
    int n = s->n, nm = md->n, npair = nl * nw;
    double shift = s->Ls ? s->sigma : 0;
    if (d->visco && !s->visco_all) {
        snprintf(err, errlen, "the modal method cannot hold a viscoelastic film beside elastic parts (the stiffness is "
                 "not one matrix times kappa(f)): use method=direct");
        return -1;
    }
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
                ms_free(x); ms_free(p); ms_free(wd); ms_free(stat); ms_free(res);
                return -1;
            }
            for (int i = 0; i < nw; i++) res[i * nl + j] = dotv(W[i], x, n) - stat[i * nl + j];
        }
        ms_free(x);
    }
    for (int k = 0; k < nf; k++) {
        double w = 2 * M_PI * f[k];
        double zeta = fea_damping_zeta(d, f[k]);
        double complex kap = d->visco ? fea_visco_kappa(d->visco, f[k]) : 1;   /* every mode's stiffness scales */
        double complex *o = out + (size_t)k * npair;
        for (int q = 0; q < npair; q++) o[q] = 0;
        for (int m = 0; m < nm; m++) {
            double complex r = 1.0 / modal_den(d, md->lambda[m], kap, zeta, w);
            const double *pm = p + (size_t)m * npair;
            for (int q = 0; q < npair; q++) o[q] += pm[q] * r;
        }
        double complex rk = residual_factor(d, kap, zeta, w);
        for (int q = 0; q < npair; q++) o[q] += res[q] * rk;
    }
    ms_free(p); ms_free(wd); ms_free(stat); ms_free(res);
    return 0;
}

int fea_harmonic_modal(const fea_system *s, const fea_modes *md, const fea_damping *d, const double *f, int nf,
                       int residual, double complex *umean, char *err, size_t errlen)
{
    const double *L[1] = {s->f}, *W[1] = {s->r};
    return fea_response_modal(s, md, d, f, nf, L, 1, W, 1, residual, umean, err, errlen);
}

/* The direct method: A(w) = K (1 + j a_k) - w^2 M + j a_m M is complex
 * symmetric (not Hermitian), so MUMPS's symmetric LDL' (SYM=2) on its upper
 * triangle: half the storage and work of a general LU. The analysis (the
 * ordering, on the pattern alone) is done once per solver and reused at
 * every frequency.
 *
 * The solvers run in child processes, each taking the next frequency from a
 * shared counter and writing its result to shared memory, because MUMPS 5.5
 * as Debian builds it (without OpenMP, its local arrays static) is not
 * reentrant: two instances factorizing at once in one process fail with
 * INFOG(1) = -13. A process of its own also contains the library's failures
 * when an allocation fails (its memory-size bookkeeping writes through a null
 * pointer): the parent reports them as errors. Results do not depend on
 * which process solved a frequency. */
#define ICNTL(i) icntl[(i) - 1]
#define INFOG(i) infog[(i) - 1]

typedef struct upper {   /* the union pattern of K and M, upper triangle, 1-based */
    int n;
    int64_t nz;
    MUMPS_INT *irn, *jcn;
    double *kx, *mx;
    double *vx;          /* Kv's values on it (NULL: none) */
    int visco_all;
} upper;

static int upper_pattern(const fea_system *s, upper *u, char *err, size_t errlen)
{
    cholmod_common *cm = s->cm;
    double one[2] = {1, 0}, zero[2] = {0, 0};
    /* the same sum twice, once keeping K's values and once M's: the same pattern */
    cholmod_sparse *Ku = cholmod_add(s->K, s->M, one, zero, 1, 1, cm), *Mu = cholmod_add(s->K, s->M, zero, one, 1, 1, cm);
    if (!Ku || !Mu || Ku->stype <= 0 || ((int *)Ku->p)[s->n] != ((int *)Mu->p)[s->n]) {
        snprintf(err, errlen, "internal error: K and M are not upper-triangular symmetric matrices of one pattern");
        cholmod_free_sparse(&Ku, cm); cholmod_free_sparse(&Mu, cm);
        return -1;
    }
    const int *Ap = Ku->p, *Ai = Ku->i;
    u->n = s->n;
    u->nz = Ap[s->n];
    u->irn = ms_xmalloc(sizeof *u->irn * (size_t)u->nz);
    u->jcn = ms_xmalloc(sizeof *u->jcn * (size_t)u->nz);
    u->kx = ms_xmalloc(sizeof(double) * (size_t)u->nz);
    u->mx = ms_xmalloc(sizeof(double) * (size_t)u->nz);
    for (int j = 0; j < s->n; j++)
        for (int k = Ap[j]; k < Ap[j + 1]; k++) {
            u->irn[k] = Ai[k] + 1;
            u->jcn[k] = j + 1;
        }
    memcpy(u->kx, Ku->x, sizeof(double) * (size_t)u->nz);
    memcpy(u->mx, Mu->x, sizeof(double) * (size_t)u->nz);
    u->vx = NULL;
    u->visco_all = s->visco_all;
    if (s->Kv) {   /* Kv has K's pattern, within the union: its values there */
        cholmod_sparse *Vu = cholmod_add(Ku, s->Kv, zero, one, 1, 1, cm);
        if (!Vu || ((int *)Vu->p)[s->n] != ((int *)Ku->p)[s->n]) {
            snprintf(err, errlen, "internal error: the viscoelastic stiffness lies outside K's pattern");
            cholmod_free_sparse(&Vu, cm); cholmod_free_sparse(&Ku, cm); cholmod_free_sparse(&Mu, cm);
            ms_free(u->irn); ms_free(u->jcn); ms_free(u->kx); ms_free(u->mx);
            return -1;
        }
        u->vx = ms_xmalloc(sizeof(double) * (size_t)u->nz);
        memcpy(u->vx, Vu->x, sizeof(double) * (size_t)u->nz);
        cholmod_free_sparse(&Vu, cm);
    }
    cholmod_free_sparse(&Ku, cm);
    cholmod_free_sparse(&Mu, cm);
    return 0;
}

static void upper_free(upper *u) { ms_free(u->irn); ms_free(u->jcn); ms_free(u->kx); ms_free(u->mx); ms_free(u->vx); }

/* A job; workspace estimates too small (-8, -9) are retried with more. */
static int mumps_call(ZMUMPS_STRUC_C *id, int job)
{
    id->job = job;
    zmumps_c(id);
    for (int tries = 0; (id->INFOG(1) == -8 || id->INFOG(1) == -9) && tries < 4; tries++) {
        id->ICNTL(14) = id->ICNTL(14) * 2 + 20;   /* the workspace margin, percent */
        zmumps_c(id);
    }
    return id->INFOG(1);
}

/* What the solver processes share: the next frequency, the first one's
 * memory estimate, each frequency's MUMPS status and its results. */
typedef struct shared {
    atomic_int next;
    int est_mb;
    int code;   /* the analysis's error, INFOG(1) */
    int status[];
} shared;

enum { CHILD_OOM = 3, CHILD_FAIL = 4 };   /* CHILD_OOM: a forked child's out of memory (util/xalloc.h) */

/* MUMPS's codes of a failed allocation: -5 and -7 (real and integer
 * workspace, analysis), -13 (factorization and solve). */
static int mumps_nomem(int infog1) { return infog1 == -5 || infog1 == -7 || infog1 == -13; }

/* One solver process: never returns; exits 0, CHILD_OOM or CHILD_FAIL. */
static void solver(const upper *u, const fea_damping *d, const double *f, int nf, const double *const *L, int nl,
                   const double *const *W, int nw, shared *sh, double complex *out, int report_fd)
{
    int n = u->n;
    double complex *a = malloc(sizeof *a * (size_t)u->nz), *x = malloc(sizeof *x * (size_t)n * (size_t)nl);
    if (!a || !x) _exit(CHILD_OOM);
    ZMUMPS_STRUC_C id;
    memset(&id, 0, sizeof id);
    id.sym = 2;      /* general symmetric: LDL' with 1x1 and 2x2 pivots */
    id.par = 1;
    id.comm_fortran = -987654;   /* MUMPS's USE_COMM_WORLD: the sequential library ignores it */
    id.job = -1;
    zmumps_c(&id);
    id.ICNTL(1) = id.ICNTL(2) = id.ICNTL(3) = -1;   /* no printing: errors come back as codes */
    id.ICNTL(4) = 0;
    id.ICNTL(7) = 4;    /* PORD: the least fill on the shell meshes tried, and deterministic (SCOTCH 7,
                           the automatic choice, threads its ordering: digits changed run to run) */
    id.ICNTL(12) = 1;   /* the ordering from the pattern alone: the same for every frequency */
    id.n = n;
    id.nnz = u->nz;
    id.irn = u->irn;
    id.jcn = u->jcn;
    int st = id.INFOG(1) < 0 ? id.INFOG(1) : mumps_call(&id, 1);
    if (report_fd >= 0) {   /* the first solver tells the parent the memory a solver needs */
        sh->est_mb = st < 0 ? 0 : id.INFOG(17);
        if (write(report_fd, "", 1) != 1) _exit(CHILD_FAIL);
        close(report_fd);
    }
    if (mumps_nomem(st)) _exit(CHILD_OOM);
    if (st < 0) { sh->code = st; _exit(CHILD_FAIL); }
    for (int q; (q = atomic_fetch_add(&sh->next, 1)) < nf;) {
        double w = 2 * M_PI * f[q];
        double ak, am;
        switch (d->kind) {
        case FEA_DAMP_HYST: ak = d->eta; am = 0; break;
        case FEA_DAMP_RAYLEIGH: ak = w * d->beta; am = w * d->alpha; break;
        default: ak = 2 * fea_damping_zeta(d, f[q]); am = 0; break;
        }
        /* a viscoelastic film: K(f) = K_e + kappa Kv, or kappa K when it is all of it */
        double complex kap = d->visco ? fea_visco_kappa(d->visco, f[q]) : 1;
        for (int64_t k = 0; k < u->nz; k++) {
            double complex kk = u->vx ? u->kx[k] + (kap - 1) * u->vx[k] : d->visco && u->visco_all ? kap * u->kx[k] : u->kx[k];
            a[k] = kk * (1 + I * ak) - w * w * u->mx[k] + I * am * u->mx[k];
        }
        id.a = (ZMUMPS_COMPLEX *)a;
        int r = mumps_call(&id, 2);
        if (r >= 0) {
            for (int j = 0; j < nl; j++)
                for (int i = 0; i < n; i++) x[(size_t)j * n + i] = L[j][i];
            id.rhs = (ZMUMPS_COMPLEX *)x;
            id.nrhs = nl;
            id.lrhs = n;
            r = mumps_call(&id, 3);
        }
        if (mumps_nomem(r)) _exit(CHILD_OOM);
        sh->status[q] = r < 0 ? r : 1;
        for (int j = 0; j < nl && r >= 0; j++)
            for (int i = 0; i < nw; i++) {
                const double complex *xj = x + (size_t)j * n;
                double complex acc = 0;
                for (int k = 0; k < n; k++) acc += W[i][k] * xj[k];
                out[((size_t)q * nw + i) * nl + j] = acc;
            }
    }
    _exit(0);   /* the factor goes with the process: no MUMPS termination, no stdio */
}

/* The solvers' standard error, in a memory file: what a runtime library
 * says when it ends a solver itself (gfortran's "Operating system error:
 * Cannot allocate memory", "Memory allocation failed in ...", "Allocation
 * would exceed memory limit"; MUMPS prints nothing, ICNTL(1-3) = -1),
 * passed on to the run's, and read for those words: a solver that ends so
 * ran out of memory. 1 if it said so. */
static int solver_stderr(int fd)
{
    static const char *const nomem[] = {"Cannot allocate memory", "Memory allocation failed",
                                        "Allocation would exceed memory limit"};
    char buf[4096];
    int said = 0;
    size_t keep = 0;   /* the end of the last read, so that words across two reads are found */
    if (lseek(fd, 0, SEEK_SET) < 0) return 0;
    for (ssize_t n; (n = read(fd, buf + keep, sizeof buf - 1 - keep)) > 0;) {
        if (write(2, buf + keep, (size_t)n) < 0) { /* standard error closed: nothing to pass on */ }
        size_t len = keep + (size_t)n;
        buf[len] = 0;
        for (size_t k = 0; k < sizeof nomem / sizeof nomem[0]; k++) said |= strstr(buf, nomem[k]) != NULL;
        keep = len < 64 ? len : 64;
        memmove(buf, buf + len - keep, keep);
    }
    return said;
}

static long avail_mb(void)
{
    long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (long)((double)pages * size / 1048576) : 0;
}

int fea_response_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, const double *const *L,
                        int nl, const double *const *W, int nw, int procs, double complex *out, char *err,
                        size_t errlen)
{
    if (nf <= 0) return 0;
    upper u;
    if (upper_pattern(s, &u, err, errlen)) return -1;
    size_t nout = (size_t)nf * nw * nl, head = (sizeof(shared) + sizeof(int) * (size_t)nf + 15) / 16 * 16;
    size_t bytes = head + sizeof(double complex) * nout;
    void *map = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (map == MAP_FAILED) ms_oom();
    shared *sh = map;
    double complex *res = (double complex *)((char *)map + head);
    atomic_init(&sh->next, 0);
    int want = procs < 1 ? 1 : procs < nf ? procs : nf, nchild = 0, pfd[2];
    pid_t pid[64];
    if (want > 64) want = 64;
    if (pipe(pfd)) ms_oom();
    int efd = memfd_create("msspice-solver-stderr", MFD_CLOEXEC);   /* -1: the solvers write to the run's */
    fflush(NULL);   /* nothing buffered is written twice */
    for (int c = 0; c < want; c++) {
        pid_t p = fork();
        if (p < 0) {
            if (!nchild) ms_oom();
            break;
        }
        if (p == 0) {
            ms_guard_leave();
            close(pfd[0]);
            if (c) close(pfd[1]);
            if (efd >= 0) dup2(efd, 2);
            solver(&u, d, f, nf, L, nl, W, nw, sh, res, c ? -1 : pfd[1]);
        }
        pid[nchild++] = p;
        if (c == 0) {   /* more solvers only as the memory the first one needs allows */
            close(pfd[1]);
            char b;
            ssize_t got = read(pfd[0], &b, 1);
            close(pfd[0]);
            long fits = sh->est_mb > 0 ? avail_mb() / (2L * sh->est_mb) : 0;
            if (got != 1 || fits < want) want = got != 1 ? 1 : (int)(fits > 1 ? fits : 1);
        }
    }
    int oom = 0, fail = 0, sig = 0, status = 0;
    for (int c = 0; c < nchild; c++) {
        int ws, r;
        while ((r = waitpid(pid[c], &ws, 0)) < 0 && errno == EINTR) {}
        if (r < 0) { fail = 1; continue; }
        if (WIFSIGNALED(ws)) sig = WTERMSIG(ws);
        else if (WEXITSTATUS(ws) == CHILD_OOM) oom = 1;
        else if (WEXITSTATUS(ws)) fail = 1, status = WEXITSTATUS(ws);
    }
    if (efd >= 0) {
        if (solver_stderr(efd) && (fail || sig)) oom = 1;   /* a runtime library ended a solver for want of memory */
        close(efd);
    }
    upper_free(&u);
    int singular = 0;
    for (int q = 0; q < nf; q++) {
        if (sh->status[q] == 0) fail = 1;   /* never solved: a solver ended early */
        if (sh->status[q] < 0) singular = 1;
    }
    for (size_t i = 0; i < nout; i++) out[i] = res[i];
    int sh_code = sh->code;
    munmap(map, bytes);
    if (oom) ms_oom();
    if (sig) {
        snprintf(err, errlen, "the direct solver (MUMPS) ended by signal %d, as it does when an allocation fails", sig);
        return -1;
    }
    if (fail && sh_code) { snprintf(err, errlen, "the direct solver's analysis (MUMPS) failed: INFOG(1) = %d", sh_code); return -1; }
    if (fail && status != CHILD_FAIL && status) {
        snprintf(err, errlen, "the direct solver (MUMPS) ended with status %d", status);
        return -1;
    }
    if (fail) { snprintf(err, errlen, "the direct solver (MUMPS) failed"); return -1; }
    if (singular) { snprintf(err, errlen, "singular dynamic stiffness at some frequency (undamped resonance?)"); return -1; }
    return 0;
}

int fea_harmonic_direct(const fea_system *s, const fea_damping *d, const double *f, int nf, int procs,
                        double complex *umean, char *err, size_t errlen)
{
    const double *L[1] = {s->f}, *W[1] = {s->r};
    return fea_response_direct(s, d, f, nf, L, 1, W, 1, procs, umean, err, errlen);
}
